#!/usr/bin/env bash
# Installs what is missing, builds, and runs the whole test suite (GoogleTest via ctest):
# first the Release build (gcc), then scripts/kill-resume.sh (a sweep killed 20 times and
# resumed), scripts/test-slurm.sh (a real one-node Slurm cluster), then the Debug build
# (clang, AddressSanitizer + UndefinedBehaviorSanitizer; it holds the libFuzzer targets too):
# every libFuzzer target for 10 s with a fixed seed (FUZZ_SEED=1 scripts/fuzz.sh 10), the suite, and
# scripts/check-determinism.sh across the Release and Debug builds.
#   ./scripts/test.sh            all of it
#   ./scripts/test.sh release    Release only
#   ./scripts/test.sh debug      Debug (ASan + UBSan) only
#   ./scripts/test.sh slurm      the Slurm test (needs the Release build)
#   ./scripts/test.sh fuzz       the fuzz targets, 10 s each ($FUZZ_SECONDS to change)
# Tests that need ../shared/instances (or $EXSCHED_DATA) print "skipped: ..." when it is absent.
set -euo pipefail
cd "$(dirname "$0")/.."
which="${1:-all}"
jobs="${EXSCHED_JOBS:-$(nproc)}"
# Every stage's wall time, printed at the end (the CI budget is read from it).
timings=""
stage_start=$SECONDS
stage() {  # stage NAME: ends the running stage, starts NAME
  [ -n "${stage_name:-}" ] && timings+="$(printf '%6d s  %s' $((SECONDS - stage_start)) "$stage_name")"$'\n'
  stage_name="$1" stage_start=$SECONDS
  [ -n "$1" ] && echo "== $1"
  return 0
}
build_preset() { stage "build ($1)"; ./scripts/build.sh "$1"; }
test_preset() { stage "test ($1)"; ctest --preset "$1" -j "$jobs" --timeout 900; }
run_preset() { build_preset "$1"; test_preset "$1"; }
run_slurm() { stage "slurm"; ./scripts/test-slurm.sh; }
run_fuzz() { stage "fuzz (${FUZZ_SECONDS:-10} s per target)"; FUZZ_SEED="${FUZZ_SEED:-1}" ./scripts/fuzz.sh "${FUZZ_SECONDS:-10}"; }
# The stage times are printed on failure too (the stage that failed last).
trap 'status=$?; if [ $status -ne 0 ]; then stage ""; printf "== stage times until the failure (total %d s)\n%s" "$SECONDS" "$timings"; fi' EXIT
stage "setup (installs what is missing)"
./scripts/setup.sh
case "$which" in
  all)
    run_preset release
    stage "kill and resume (up to 20 SIGKILLs of a sweep's runner, then resumed to the end)"
    ./scripts/kill-resume.sh build/release/bin/exsched 20 1
    run_slurm
    build_preset debug
    run_fuzz
    test_preset debug
    stage "determinism (Release and Debug builds, same seeds)"
    ./scripts/check-determinism.sh build/release/bin/exsched build/debug/bin/exsched
    ;;
  release|debug) run_preset "$which" ;;
  slurm) run_slurm ;;
  fuzz) run_fuzz ;;
  *) echo "test.sh: unknown argument '$which' (expected release, debug, slurm, fuzz or nothing)" >&2; exit 2 ;;
esac
stage ""
printf '== stage times (total %d s)\n%s' "$SECONDS" "$timings"
echo "== all tests passed ($which)"
