#!/usr/bin/env bash
# Installs what is missing, builds, and runs the whole test suite (GoogleTest via ctest):
# first the Release build, then scripts/kill-resume.sh (a sweep killed 20 times and resumed),
# scripts/test-slurm.sh (a real one-node Slurm cluster) and
# every libFuzzer target for 10 s (scripts/fuzz.sh 10), then the Debug build under
# AddressSanitizer + UndefinedBehaviorSanitizer, then scripts/check-determinism.sh across
# the Release and Debug builds.
#   ./scripts/test.sh            all of it
#   ./scripts/test.sh release    Release only
#   ./scripts/test.sh debug      Debug (ASan + UBSan) only
#   ./scripts/test.sh slurm      the Slurm test (needs the Release build)
#   ./scripts/test.sh fuzz       the fuzz targets, 10 s each ($FUZZ_SECONDS to change)
# Tests that need ../shared/instances (or $EXSCHED_DATA) print "skipped: ..." when it is absent.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh
which="${1:-all}"
jobs="${EXSCHED_JOBS:-$(nproc)}"
run_preset() {
  local preset="$1"
  echo "== build ($preset)"
  ./scripts/build.sh "$preset"
  echo "== test ($preset)"
  ctest --preset "$preset" -j "$jobs" --timeout 900
}
run_slurm() { echo "== slurm"; ./scripts/test-slurm.sh; }
run_fuzz() { ./scripts/fuzz.sh "${FUZZ_SECONDS:-10}"; }
case "$which" in
  all)
    run_preset release
    echo "== kill and resume (up to 20 SIGKILLs of a sweep's runner, then resumed to the end)"
    ./scripts/kill-resume.sh build/release/bin/exsched 20 1
    run_slurm
    run_fuzz
    run_preset debug
    echo "== determinism (Release and Debug builds, same seeds)"
    ./scripts/check-determinism.sh build/release/bin/exsched build/debug/bin/exsched
    ;;
  release|debug) run_preset "$which" ;;
  slurm) run_slurm ;;
  fuzz) run_fuzz ;;
  *) echo "test.sh: unknown argument '$which' (expected release, debug, slurm, fuzz or nothing)" >&2; exit 2 ;;
esac
echo "== all tests passed ($which)"
