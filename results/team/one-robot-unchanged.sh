#!/bin/bash
# Usage: OLD=path/to/old/exsched [NEW=build/release/bin/exsched] results/team/one-robot-unchanged.sh FILES...
# Solves every file with hill-climb, random and none (and, for JSON files, with
# --opt request-solver=mip) at seed 7 by both binaries and compares the
# solution JSON without the wall times (trajectory times dropped, values kept).
# Prints "N runs compared, K differ" (and each differing run).
A=${OLD:?set OLD to an exsched built before teams}; B=${NEW:-build/release/bin/exsched}
strip() { python3 -c "
import json,sys
d=json.load(sys.stdin)
for k in ['wall_time_s']: d.pop(k,None)
if 'trajectory' in d: d['trajectory']=[p[1] if isinstance(p,list) else p for p in d['trajectory']]
st=d.get('stats',{})
for k in list(st):
  if 'time' in k or k.endswith('_s'): st.pop(k)
print(json.dumps(d,sort_keys=True))"; }
n=0; bad=0
for f in "$@"; do for b in hill-climb random none; do for opt in "" "--opt request-solver=mip"; do
  case $f in *.txt) [ -n "$opt" ] && continue;; esac
  x=$($A solve $f -b $b --seed 7 $opt 2>/dev/null | strip); y=$($B solve $f -b $b --seed 7 $opt 2>/dev/null | strip)
  n=$((n+1)); if [ "$x" != "$y" ]; then bad=$((bad+1)); echo "DIFF $f $b $opt"; fi
done; done; done
echo "$n runs compared, $bad differ"
