#!/usr/bin/env bash
# Configures and builds one preset (release or debug). Used by run.sh, test.sh and fuzz.sh.
#   ./scripts/build.sh [PRESET] [--target TARGET...]   (run.sh and the reproductions build only
#                                                     the `exsched` program: --target exsched)
set -euo pipefail
cd "$(dirname "$0")/.."
preset="${1:-release}"
shift || true
jobs="${EXSCHED_JOBS:-$(nproc)}"
out="$(cmake --preset "$preset" 2>&1)" || { echo "$out" >&2; exit 1; }
grep -v '^-- ' <<<"$out" >&2 || true  # warnings, if any
# A build folder made with another compiler (build/debug was gcc's before the
# preset named clang): CMake resets the cache and drops the preset's other
# variables on that run, so configure once more to set them again.
if grep -q "require your cache to be deleted" <<<"$out"; then
  cmake --preset "$preset" >/dev/null
fi
cmake --build --preset "$preset" -j "$jobs" "$@"
