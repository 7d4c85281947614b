#!/usr/bin/env bash
# Beyond the paper: the Section 6 experiment with teams of robots.
#   ./scripts/team-simulation.sh
# installs what is missing (scripts/setup.sh), builds Release, then for each
# team size M runs
#   exsched simulate --robots M --algorithms $ALGORITHMS --trials $TRIALS ...
# into OUT/m<M>.jsonl (gzipped afterwards), writes OUT/run.json and
# scripts/team_figures.py writes OUT/team_error.png, team_success.png,
# team.csv and README.md.
#
# Environment (optional):
#   EXSCHED_CLI=path   use this exsched binary; skip setup and build
#   ROBOTS="1 2 3"     team sizes
#   ALGORITHMS=...     default informed,uninformed,none
#   TRIALS, INTERVALS, SEED, THREADS   the protocol (default 30, 100, 1, nproc)
#   VARIANT_OPT=K=V    a second run per team size with `--opt K=V` (default
#                      retime=ipopt: the exploration tours retimed for the
#                      exact-time reward; empty skips it) of
#   VARIANT_ALGORITHMS (default informed) with VARIANT_TRIALS trials (default 10)
#   OUT=dir            output folder (default results/team/simulation)
# docs/simulation.md describes --robots and the output.
set -euo pipefail
cd "$(dirname "$0")/.."

ROBOTS="${ROBOTS:-1 2 3}"
ALGORITHMS="${ALGORITHMS:-informed,uninformed,none}"
VARIANT_OPT="${VARIANT_OPT-retime=ipopt}"
VARIANT_ALGORITHMS="${VARIANT_ALGORITHMS:-informed}"
VARIANT_TRIALS="${VARIANT_TRIALS:-10}"
TRIALS="${TRIALS:-30}"
INTERVALS="${INTERVALS:-100}"
SEED="${SEED:-1}"
THREADS="${THREADS:-$(nproc)}"
OUT="${OUT:-results/team/simulation}"

source scripts/simlib.sh
need_cli team-simulation
for m in $ROBOTS; do
  [[ "$m" =~ ^[1-9][0-9]*$ ]] || { echo "team-simulation: ROBOTS: '$m' is not a team size" >&2; exit 2; }
done

# The code's state before the runs write into OUT (which may be in the tree).
code_state
mkdir -p "$OUT"
# one_run FILE TRIALS ALGORITHMS [--opt K=V]: a simulate run into OUT/FILE.gz, listed in run.json
one_run() {
  local file="$1" trials="$2" algorithms="$3"
  shift 3
  timed_run team-simulation "$OUT/$file" "\"robots\": $m" \
    "$EXSCHED_CLI" simulate --robots "$m" --algorithms "$algorithms" --trials "$trials" \
    --intervals "$INTERVALS" --seed "$SEED" --threads "$THREADS" "$@" --quiet -o "$OUT/$file"
}
for m in $ROBOTS; do
  one_run "m$m.jsonl" "$TRIALS" "$ALGORITHMS"
  if [ -n "$VARIANT_OPT" ] && [ "$VARIANT_TRIALS" -gt 0 ]; then
    one_run "m$m-${VARIANT_OPT//[^a-z0-9]/-}.jsonl" "$VARIANT_TRIALS" "$VARIANT_ALGORITHMS" --opt "$VARIANT_OPT"
  fi
done

write_run_json "$OUT/run.json" "\"date\": \"$(date -u +%Y-%m-%d)\""
/usr/bin/python3 scripts/team_figures.py "$OUT/run.json"
