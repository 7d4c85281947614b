#!/usr/bin/env bash
# Kill-and-resume, measured: a sweep whose runner is killed (SIGKILL, with its
# children) at KILLS random moments and resumed each time must end with the
# same job set as an uninterrupted run: no result line lost, none doubled,
# none half-written.
#   ./scripts/kill-resume.sh [EXSCHED] [KILLS] [SEED]
# (defaults: build/release/bin/exsched, 20 kills, seed 1; the moments are drawn
# from the seed, between 0.1 and 0.8 s after each start.) Prints one summary
# line; exits 1 when a line was lost, doubled or malformed.
set -euo pipefail
cd "$(dirname "$0")/.."
exsched="${1:-build/release/bin/exsched}"
kills="${2:-20}"
seed="${3:-1}"
py=/usr/bin/python3
[ -x "$py" ] || py=python3
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
cat > "$tmp/suite.json" <<EOF
{"format": "exsched-suite", "version": 1, "name": "kill-resume",
 "instances": [{"family": "optw-random", "generator": "optw-random", "params": {"visits": [20, 40, 80]}, "seeds": {"from": 1, "count": 8}}],
 "backends": ["hill-climb", "ils", "sails", "nearest", "mip", "dp"], "seeds": [1], "time_limit_s": 0.2, "grace_s": 5, "node_limit": 200}
EOF
"$exsched" bench run "$tmp/suite.json" -o "$tmp/reference.jsonl" --jobs 2 >/dev/null 2>&1

RANDOM="$seed"
done_kills=0
while [ "$done_kills" -lt "$kills" ]; do
  setsid "$exsched" bench run "$tmp/suite.json" -o "$tmp/killed.jsonl" --jobs 2 >/dev/null 2>&1 &
  pid=$!
  sleep "$(( 100 + RANDOM % 700 ))e-3"
  if ! kill -0 "$pid" 2>/dev/null; then
    wait "$pid" || true
    break  # finished before this moment: nothing left to kill
  fi
  kill -KILL -- "-$pid" 2>/dev/null || true
  wait "$pid" 2>/dev/null || true
  done_kills=$((done_kills + 1))
done
"$exsched" bench run "$tmp/suite.json" -o "$tmp/killed.jsonl" --jobs 2 >/dev/null 2>&1

"$py" - "$tmp/reference.jsonl" "$tmp/killed.jsonl" "$done_kills" <<'EOF'
import json, sys
from collections import Counter
def jobs(path):
    ids, bad = Counter(), 0
    for line in open(path):
        try:
            ids[json.loads(line)["job"]] += 1
        except (ValueError, KeyError):
            bad += 1
    return ids, bad
ref, ref_bad = jobs(sys.argv[1])
got, bad = jobs(sys.argv[2])
lost = len(set(ref) - set(got))
doubled = sum(k - 1 for k in got.values() if k > 1)
extra = len(set(got) - set(ref))
print(f"kill-resume: {sys.argv[3]} kills (SIGKILL to the runner and its children), {len(ref)} jobs: "
      f"lost {lost}, doubled {doubled}, malformed lines {bad}, unknown jobs {extra}")
sys.exit(1 if lost or doubled or bad or extra or ref_bad else 0)
EOF
