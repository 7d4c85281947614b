#!/usr/bin/env bash
# The main job: installs what is missing, builds the Release preset, runs the
# default suite (suites/default.json: every registered backend on the office
# world, random OPTW instances and the 39 OPTW benchmark files) through the
# bench runner, and prints the comparison table.
#
#   ./scripts/run.sh
#
# Writes results/default/results.jsonl (one JSON line per job), report.md,
# report.csv and plots/*.png (scripts/plots.py). It starts from scratch each time, so that the committed
# comparison is what this checkout produces (git diff shows what changed); set
# EXSCHED_RESUME=1 to continue an interrupted run instead. Parallel jobs:
# $EXSCHED_JOBS (default: the number of cores). Data: ../shared/instances or
# $EXSCHED_DATA; without it the OPTW files are skipped and the rest runs.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh
./scripts/build.sh release --target exsched
exsched=build/release/bin/exsched
out=results/default
jobs="${EXSCHED_JOBS:-$(nproc)}"
mkdir -p "$out"
if [ "${EXSCHED_RESUME:-0}" != "1" ]; then rm -f "$out/results.jsonl"; fi
"$exsched" bench run suites/default.json -o "$out/results.jsonl" --jobs "$jobs"
"$exsched" bench report "$out/results.jsonl" --markdown "$out/report.md" --csv "$out/report.csv" \
  --note "Made by \`./scripts/run.sh\` (= \`$exsched bench run suites/default.json -o $out/results.jsonl --jobs $jobs\`, then \`bench report\`)."
if /usr/bin/python3 -c 'import matplotlib' 2>/dev/null; then
  /usr/bin/python3 scripts/plots.py "$out/results.jsonl" --out "$out/plots"
fi
