#!/usr/bin/env bash
# The office world with 1, 2 and 3 robots (results/team/office.md): for each
# seed, `exsched generate office --seed S --robots M`, then hill-climb, random
# and none on it; prints one markdown row per (robots, backend): means over
# the seeds of the gaps, exploration tasks, exploration reward, request
# start sum and wall time. Usage: results/team/office.sh [EXSCHED] [SEEDS]
set -euo pipefail
exsched=${1:-build/release/bin/exsched}
seeds=${2:-20}
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
for m in 1 2 3; do
  for s in $(seq 1 "$seeds"); do
    "$exsched" generate office --seed "$s" --robots "$m" -o "$dir/o.json"
    for b in hill-climb random none; do
      "$exsched" solve "$dir/o.json" -b "$b" --seed "$s" -o "$dir/$m-$b-$s.json"
    done
  done
done
python3 - "$dir" "$seeds" <<'PY'
import json, sys, statistics as st
d, n = sys.argv[1], int(sys.argv[2])
print("| robots | backend | valid | mean gaps | mean tasks | mean exploration reward | mean request start sum | mean f | mean time ms | max time ms |")
print("|---|---|---|---|---|---|---|---|---|---|")
for m in (1, 2, 3):
    for b in ("hill-climb", "random", "none"):
        rs = [json.load(open(f"{d}/{m}-{b}-{s}.json")) for s in range(1, n + 1)]
        valid = sum(r["check"]["valid"] and r["status"] == "feasible" for r in rs)
        g = lambda k: st.mean(r["stats"].get(k, 0.0) for r in rs)
        t = [1000 * r["wall_time_s"] for r in rs]
        print(f"| {m} | `{b}` | {valid}/{n} | {g('gaps'):.2f} | {g('tasks'):.2f} | "
              f"{st.mean(r['objective']['exploration_reward'] for r in rs):.2f} | "
              f"{st.mean(r['objective']['request_start_sum'] for r in rs):.2f} | {g('f'):.3f} | "
              f"{st.mean(t):.3f} | {max(t):.3f} |")
PY
