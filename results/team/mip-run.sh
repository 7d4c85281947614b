#!/bin/sh
# The team runs of results/team/mip.md: mip, cbc and glpk (defaults, 60 s,
# one run at a time) on a sample of the Solomon OPTW files and on seeded
# optw-random instances, m = 2, 3, 4 identical robots (--robots M).
# Usage: results/team/mip-run.sh OUTDIR   (EXSCHED_DATA: the data folder,
# default ../shared/instances; EXSCHED: the binary, default
# build/release/bin/exsched). Prints one tab-separated line per run:
# instance m backend status objective bound root_bound wall_time_s nodes
# (root_bound nan: no root LP was solved, the start met the box bound).
set -eu
out=${1:?usage: mip-run.sh OUTDIR}
data=${EXSCHED_DATA:-../shared/instances}
bin=${EXSCHED:-build/release/bin/exsched}
mkdir -p "$out"
run() {  # instance-file name m backend
  f=$out/$2-m$3-$4.json
  # (an output left by an earlier, interrupted call of this script is kept)
  [ -s "$f" ] || "$bin" solve "$1" --robots "$3" --backend "$4" --time-limit 60 -o "$f" >/dev/null 2>&1 || true
  python3 - "$f" "$2" "$3" "$4" <<'PY'
import json, sys
f, name, m, b = sys.argv[1:5]
try:
    d = json.load(open(f))
except Exception as e:
    print(name, m, b, "no-output", sep="\t"); sys.exit(0)
obj = next(iter(d.get("objective", {}).values()), "")
st = d.get("stats", {})
assert d.get("check", {}).get("valid", True), f + ": invalid schedule"
print(name, m, b, d["status"], obj, d.get("bound", ""), round(st.get("root_bound") or float("nan"), 2),
      round(d["wall_time_s"], 1), int(st.get("nodes", 0)), sep="\t")
PY
}
for s in 1 2 3; do
  v=$((10 + 10 * s))  # 20, 30, 40 visits
  [ -s "$out/rand$v.json" ] || "$bin" generate optw-random --seed "$s" --visits "$v" -o "$out/rand$v.json"
done
for m in 2 3 4; do
  for n in c101 c105 r101 r105 rc101; do run "$data/optw/solomon/$n.txt" "$n" "$m" mip; done
  for v in 20 30 40; do run "$out/rand$v.json" "rand$v" "$m" mip; done
done
for m in 2 3 4; do
  for b in cbc glpk; do
    for n in c101 r101; do run "$data/optw/solomon/$n.txt" "$n" "$m" "$b"; done
    run "$out/rand20.json" rand20 "$m" "$b"
  done
done
