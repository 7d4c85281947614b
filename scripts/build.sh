#!/usr/bin/env bash
# Configures and builds one preset (release or debug). Used by run.sh and test.sh.
#   ./scripts/build.sh [PRESET] [TARGET...]   every target, or only those named
#                                             (run.sh and the reproductions build
#                                             only the `exsched` program)
set -euo pipefail
cd "$(dirname "$0")/.."
preset="${1:-release}"
shift || true
jobs="${EXSCHED_JOBS:-$(nproc)}"
cmake --preset "$preset" >/dev/null
if [ $# -gt 0 ]; then
  cmake --build --preset "$preset" -j "$jobs" --target "$@"
else
  cmake --build --preset "$preset" -j "$jobs"
fi
