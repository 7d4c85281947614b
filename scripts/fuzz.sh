#!/usr/bin/env bash
# Builds the libFuzzer targets (in the sanitizer build, build/debug: the debug
# preset, clang, ASan + UBSan, -fsanitize=fuzzer) and runs each for SECONDS
# (default 60), two at a time.
#   ./scripts/fuzz.sh [SECONDS] [TARGET...]     targets: optw tsptw problem_json
#                                               solution_json suite_json results_jsonl door_model check
# Corpora grow in build/fuzz/corpus/TARGET (kept between runs); seeds come from
# tests/data, tests/fuzz/seeds, suites/, results/ and, when present,
# ../shared/instances (or $EXSCHED_DATA), linked under build/fuzz/seeds, never
# copied into the repository. A finding (crash, sanitizer report, an exception
# other than InputError, a message that is not one line) is saved as
# build/fuzz/findings/TARGET/crash-*; the script then prints how to replay it
# and exits 1. FUZZ_SEED=N fixes libFuzzer's random seed (scripts/test.sh sets
# 1, so CI's short run is reproducible); unset, every run draws its own.
# FUZZ_TIMEOUT (default 10) is the wall-clock seconds one input may take
# before libFuzzer calls it a hang; raise it for a long run beside other
# work (under nice, 10 s of wall time can be a fraction of a CPU second).
# FUZZ_CPU=N repeats each target's run of SECONDS (on its grown corpus; with
# FUZZ_SEED, run k has seed FUZZ_SEED + k) until the runs have used N CPU
# seconds: a CPU budget that holds on a shared machine. The line per target
# gives the totals over its runs. The corpora of every target but optw are
# kept in tests/fuzz/corpus/TARGET.tar.gz: unpacked before the runs, and with
# FUZZ_KEEP=1 minimised (-merge=1) and packed again after a run without
# findings.
# docs/reliability.md describes the targets.
set -euo pipefail
cd "$(dirname "$0")/.."
root="$(pwd)"
seconds="${1:-60}"
shift || true
[[ "$seconds" =~ ^[1-9][0-9]*$ ]] || { echo "fuzz.sh: SECONDS must be a positive integer, got '$seconds'" >&2; exit 2; }
all=(optw tsptw problem_json solution_json suite_json results_jsonl door_model check)
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=("${all[@]}")
for t in "${targets[@]}"; do
  [[ " ${all[*]} " == *" $t "* ]] || { echo "fuzz.sh: unknown target '$t' (known: ${all[*]})" >&2; exit 2; }
done
parallel="${FUZZ_PARALLEL:-2}"
timeout="${FUZZ_TIMEOUT:-10}"
[[ "$timeout" =~ ^[1-9][0-9]*$ ]] || { echo "fuzz.sh: FUZZ_TIMEOUT must be a positive integer, got '$timeout'" >&2; exit 2; }
if [ -n "${FUZZ_SEED:-}" ]; then
  [[ "$FUZZ_SEED" =~ ^[1-9][0-9]*$ ]] || { echo "fuzz.sh: FUZZ_SEED must be a positive integer, got '$FUZZ_SEED'" >&2; exit 2; }
fi
cpu_target="${FUZZ_CPU:-0}"
[[ "$cpu_target" =~ ^[0-9]+$ ]] || { echo "fuzz.sh: FUZZ_CPU must be a whole number of CPU seconds, got '$cpu_target'" >&2; exit 2; }

echo "== build (fuzz targets in build/debug)"
./scripts/build.sh debug --target "${targets[@]/#/fuzz_}"

bin="$root/build/debug/bin"
out="$root/build/fuzz"
data="${EXSCHED_DATA:-$root/../shared/instances}"
[ -d "$data" ] || { echo "fuzz.sh: no data folder at $data: seeding from tests/data only"; data=""; }

# seed DIR FILE...: symbolic links to the seed files (the names keep their folder).
seed() {
  local dir="$1"; shift
  mkdir -p "$dir"
  local f
  for f in "$@"; do
    [ -f "$f" ] || continue
    ln -sf "$(realpath "$f")" "$dir/$(realpath --relative-to="$root/.." "$f" | tr / _)"
  done
}
# The kept corpora (tests/fuzz/corpus/TARGET.tar.gz, every target but optw,
# whose corpus holds mutated copies of the shared instances): unpacked into
# the target's corpus, so a run on a new machine goes on from where the kept
# one stopped.
keep="$root/tests/fuzz/corpus"
for t in "${targets[@]}"; do
  [ "$t" != optw ] && [ -f "$keep/$t.tar.gz" ] || continue
  mkdir -p "$out/corpus/$t"
  tar -xzf "$keep/$t.tar.gz" -C "$out/corpus/$t"
done
rm -rf "$out/seeds"
shopt -s nullglob globstar
seed "$out/seeds/optw" tests/data/good/*.txt tests/data/bad/optw_* tests/data/bad/empty.txt
[ -z "$data" ] || seed "$out/seeds/optw" "$data"/optw/**/*.txt
seed "$out/seeds/tsptw" tests/data/good/*.tsptw tests/data/bad/tsptw_*
seed "$out/seeds/problem_json" tests/data/bad/json_* tests/data/bad/whitespace_only.json problems/examples/*.json
seed "$out/seeds/solution_json" tests/fuzz/seeds/solution_json/*
seed "$out/seeds/suite_json" suites/*.json
seed "$out/seeds/results_jsonl"
for f in results/**/*.jsonl; do  # the first records of each results file (whole files are large)
  head -n 12 "$f" >"$out/seeds/results_jsonl/$(echo "$f" | tr / _)"
done
seed "$out/seeds/door_model" tests/data/good/door_model.txt tests/data/bad/door_model_*
seed "$out/seeds/check"

# run_one TARGET: runs of SECONDS each on the target's corpus, one, or with
# FUZZ_CPU until they have used that many CPU seconds (or made a finding);
# prints one line with the totals over the runs.
run_one() {
  local t="$1" log="$out/logs/$1.log"
  mkdir -p "$out/corpus/$t" "$out/findings/$t" "$out/logs"
  local start end cpu_ms=0 execs=0 runs=0 cov="" crashes=0 run_ms run_execs chunk_seed=()
  start="$(date +%s)"
  : >"$log"
  while :; do
    # A fixed FUZZ_SEED gives run k the seed FUZZ_SEED + k: reproducible, and not the same mutations again.
    [ -z "${FUZZ_SEED:-}" ] || chunk_seed=(-seed="$((FUZZ_SEED + runs))")
    # -timeout: one input taking FUZZ_TIMEOUT s is a finding (a hang); -rss_limit_mb: so is 2 GB.
    # -report_slow_units at the same threshold: a slower input that is not yet a hang is not saved.
    rm -f "$out/logs/$t.time"
    # -q: no "Command exited with non-zero status" line before the times (a finding exits non-zero).
    /usr/bin/time -q -f "%U %S" -o "$out/logs/$t.time" \
      "$bin/fuzz_$t" "${chunk_seed[@]}" -max_total_time="$seconds" -timeout="$timeout" -report_slow_units="$timeout" -rss_limit_mb=2048 -print_final_stats=1 \
        -artifact_prefix="$out/findings/$t/" "$out/corpus/$t" "$out/seeds/$t" >"$log.run" 2>&1 || true
    cat "$log.run" >>"$log"
    runs=$((runs + 1))
    # CPU milliseconds of the run (0 when time wrote nothing: the run then ends the loop below).
    run_ms="$(awk 'END { if (NF >= 2) printf "%d", ($1 + $2) * 1000; else print 0 }' "$out/logs/$t.time" 2>/dev/null || echo 0)"
    run_execs="$(sed -n 's/^stat::number_of_executed_units: *//p' "$log.run" | tail -1)"
    cpu_ms=$((cpu_ms + run_ms)) execs=$((execs + ${run_execs:-0}))
    cov="$(grep -o 'cov: [0-9]*' "$log.run" | tail -1 | cut -d' ' -f2 || true)"
    crashes=$(find "$out/findings/$t" -type f | wc -l)
    # Go on while there is no finding, the budget is not spent, and the run fuzzed at all.
    [ "$crashes" -eq 0 ] && [ "$cpu_ms" -lt $((cpu_target * 1000)) ] && [ "${run_execs:-0}" -gt 0 ] && [ "$run_ms" -gt 0 ] || break
  done
  rm -f "$log.run"
  end="$(date +%s)"
  printf 'fuzz %-14s %4ss wall %5ss cpu  %9s execs  cov %5s  corpus %5s  findings %s%s\n' "$t" "$((end - start))" \
    "$(( (cpu_ms + 500) / 1000 ))" "$execs" "${cov:-?}" "$(find "$out/corpus/$t" -type f | wc -l)" "$crashes" \
    "$([ "$runs" -gt 1 ] && echo "  ($runs runs)")"
}

if [ "$cpu_target" -gt 0 ]; then
  echo "== fuzz (runs of ${seconds} s until each target has used ${cpu_target} CPU s, $parallel at a time, seed ${FUZZ_SEED:-random})"
else
  echo "== fuzz (${seconds} s per target, $parallel at a time, seed ${FUZZ_SEED:-random})"
fi
pids=()
for t in "${targets[@]}"; do
  rm -f "$out/findings/$t"/* 2>/dev/null || true
  run_one "$t" &
  pids+=($!)
  if [ ${#pids[@]} -ge "$parallel" ]; then wait "${pids[0]}" || true; pids=("${pids[@]:1}"); fi
done
for p in "${pids[@]}"; do wait "$p" || true; done  # the findings are counted below, from the files

status=0
for t in "${targets[@]}"; do
  for f in "$out/findings/$t"/*; do
    status=1
    echo "fuzz.sh: FINDING in $t: $f"
    echo "  replay: $bin/fuzz_$t '$f'    (log: $out/logs/$t.log)"
    grep -m1 -E 'ERROR|fuzz finding|runtime error' "$out/logs/$t.log" | sed 's/^/  /' || true
  done
done
[ $status -eq 0 ] && echo "== fuzz: no findings (${#targets[@]} targets)"

# FUZZ_KEEP=1, after a run without findings: each target's corpus, minimised
# by libFuzzer's -merge=1 (the inputs that add coverage), packed into
# tests/fuzz/corpus/TARGET.tar.gz (sorted, no owners or times: the same
# inputs give the same bytes).
if [ "${FUZZ_KEEP:-0}" = 1 ] && [ $status -eq 0 ]; then
  mkdir -p "$keep"
  for t in "${targets[@]}"; do
    [ "$t" != optw ] || { echo "fuzz.sh: optw's corpus is not kept (mutated copies of the shared instances)"; continue; }
    min="$out/minimised/$t"
    rm -rf "$min" && mkdir -p "$min"
    "$bin/fuzz_$t" -merge=1 -timeout="$timeout" -rss_limit_mb=2048 "$min" "$out/corpus/$t" >"$out/logs/$t.merge.log" 2>&1 ||
      { echo "fuzz.sh: merging $t's corpus failed (log: $out/logs/$t.merge.log)" >&2; exit 1; }
    tar --sort=name --mtime=@0 --owner=0 --group=0 --numeric-owner -C "$min" -cf - . | gzip -9 -n >"$keep/$t.tar.gz.tmp"
    mv "$keep/$t.tar.gz.tmp" "$keep/$t.tar.gz"
    echo "fuzz.sh: kept $t: $(find "$min" -type f | wc -l) inputs of $(find "$out/corpus/$t" -type f | wc -l), $(du -k "$keep/$t.tar.gz" | cut -f1) KB"
  done
fi
exit $status
