#!/usr/bin/env bash
# Installs what is missing, builds, and runs the whole test suite (GoogleTest via ctest):
# first the Release build, then the Debug build under AddressSanitizer + UndefinedBehaviorSanitizer,
# then scripts/check-determinism.sh across the two builds.
#   ./scripts/test.sh            both builds
#   ./scripts/test.sh release    Release only
#   ./scripts/test.sh debug      Debug (ASan + UBSan) only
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
case "$which" in
  all)
    run_preset release
    run_preset debug
    echo "== determinism (Release and Debug builds, same seeds)"
    ./scripts/check-determinism.sh build/release/bin/exsched build/debug/bin/exsched
    ;;
  release|debug) run_preset "$which" ;;
  *) echo "test.sh: unknown argument '$which' (expected release, debug or nothing)" >&2; exit 2 ;;
esac
echo "== all tests passed ($which)"
