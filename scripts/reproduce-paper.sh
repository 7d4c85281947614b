#!/usr/bin/env bash
# Reproduces the paper's Section 6 (Figures 6, 7, 8) from scratch:
#   ./scripts/reproduce-paper.sh
# installs what is missing (scripts/setup.sh), builds Release
# (scripts/build.sh release --target exsched: the program only), runs the full protocol (30 trials x 100
# intervals x the five algorithms, and informed ILS beyond the paper,
# --threads $(nproc)) into
# results/paper/simulation.jsonl (then gzipped), then scripts/paper_figures.py writes
# results/paper/fig{6,7,8}.{png,csv} and results/paper/README.md.
#
# Environment (optional):
#   EXSCHED_CLI=path   use this exsched binary; skip setup and build
#   TRIALS, INTERVALS, SEED, THREADS, ALGORITHMS   override the protocol
#   OUT=dir            output folder (default results/paper)
#   LEARNER_TRIALS=n   trials of each beyond-the-paper learner run (default 10;
#                      0 skips them): informed and uninformed with
#                      --learner kernel|gaussian|spline on --truth eq3|two-bump,
#                      into OUT/learners/, figures by scripts/learner_figures.py
#   TIMING_TRIALS=n    trials of the request-timing comparison (default TRIALS;
#                      0 skips it): informed and none with --request-timing
#                      earliest and ipopt into OUT/request-timing/, figure and
#                      table by scripts/request_timing_figures.py
# docs/simulation.md describes the protocol and the output.
set -euo pipefail
cd "$(dirname "$0")/.."

TRIALS="${TRIALS:-30}"
INTERVALS="${INTERVALS:-100}"
SEED="${SEED:-1}"
THREADS="${THREADS:-$(nproc)}"
ALGORITHMS="${ALGORITHMS:-paper,ils}"
OUT="${OUT:-results/paper}"
LEARNER_TRIALS="${LEARNER_TRIALS:-10}"
TIMING_TRIALS="${TIMING_TRIALS:-$TRIALS}"

source scripts/simlib.sh
t_start=$(now)
need_cli reproduce-paper
code_state  # before this script writes its outputs
mkdir -p "$OUT"
cmd=("$EXSCHED_CLI" simulate --algorithms "$ALGORITHMS" --trials "$TRIALS" --intervals "$INTERVALS"
     --seed "$SEED" --threads "$THREADS" -o "$OUT/simulation.jsonl")
echo "reproduce-paper: ${cmd[*]}"
t_sim=$(now)
set +e
"${cmd[@]}" 2> >(tee "$OUT/simulate.log" >&2)
sim_rc=$?
set -e
sim_s=$(elapsed "$t_sim")
if [ "$sim_rc" -ne 0 ] && [ "$sim_rc" -ne 1 ]; then
  echo "reproduce-paper: exsched simulate failed (exit $sim_rc)" >&2
  exit "$sim_rc"
fi

cat > "$OUT/run.json" <<JSON
{"command": "$(printf '%s ' "${cmd[@]}" | sed 's/ $//')",
 "trials": $TRIALS, "intervals": $INTERVALS, "seed": $SEED, "threads": $THREADS,
 "algorithms": "$ALGORITHMS", "nproc": $(nproc), "cpu": "$cpu",
 "simulate_exit_code": $sim_rc, "simulate_wall_s": $sim_s, "build_wall_s": $build_s,
 "commit": "$commit", "dirty_tree": $dirty}
JSON

t_fig=$(now)
# Kept compressed (about a tenth of the size); paper_figures.py reads either.
gzip -9 -f "$OUT/simulation.jsonl"
/usr/bin/python3 scripts/paper_figures.py "$OUT/simulation.jsonl.gz" --run "$OUT/run.json" --out "$OUT" \
  --total-start "$t_start"
echo "reproduce-paper: simulate ${sim_s} s, figures $(elapsed "$t_fig") s, total $(elapsed "$t_start") s"

# Beyond the paper: every learner on both truths (docs/learning.md).
if [ "$LEARNER_TRIALS" -gt 0 ]; then
  mkdir -p "$OUT/learners"
  runs=""
  for truth in eq3 two-bump; do
    for learner in kernel gaussian spline; do
      timed_run reproduce-paper "$OUT/learners/$learner-$truth.jsonl" "" \
        "$EXSCHED_CLI" simulate --algorithms informed,uninformed --learner "$learner" --truth "$truth" \
        --trials "$LEARNER_TRIALS" --intervals "$INTERVALS" --seed "$SEED" --threads "$THREADS" --quiet \
        -o "$OUT/learners/$learner-$truth.jsonl"
    done
  done
  write_run_json "$OUT/learners/run.json" "\"total_wall_s\": $(elapsed "$t_start")"
  /usr/bin/python3 scripts/learner_figures.py "$OUT/learners/run.json"
  echo "reproduce-paper: with the learner runs, total $(elapsed "$t_start") s"
fi

# Beyond the paper: the robot's own deliveries, earliest against Ipopt request timing (docs/timing.md).
if [ "$TIMING_TRIALS" -gt 0 ]; then
  mkdir -p "$OUT/request-timing"
  runs=""
  for timing in earliest ipopt; do
    timed_run reproduce-paper "$OUT/request-timing/$timing.jsonl" "" \
      "$EXSCHED_CLI" simulate --algorithms informed,none --request-timing "$timing" --trials "$TIMING_TRIALS" \
      --intervals "$INTERVALS" --seed "$SEED" --threads "$THREADS" --quiet -o "$OUT/request-timing/$timing.jsonl"
  done
  write_run_json "$OUT/request-timing/run.json" "\"total_wall_s\": $(elapsed "$t_start")"
  /usr/bin/python3 scripts/request_timing_figures.py "$OUT/request-timing/run.json"
  echo "reproduce-paper: with the request-timing runs, total $(elapsed "$t_start") s"
fi
exit "$sim_rc"
