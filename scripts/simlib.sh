# Shared by the simulation scripts (reproduce-paper.sh, team-simulation.sh):
# sourced, not run. Defines
#   now, elapsed START          wall clock (seconds) and the seconds since START
#   need_cli NAME               EXSCHED_CLI, or setup.sh + a Release build of the
#                               program (its wall seconds in build_s); exits 2
#                               naming NAME when there is no such executable
#   code_state                  commit, dirty (uncommitted changes to tracked
#                               files: call it before the script writes its
#                               outputs, which are tracked files) and cpu
#   timed_run NAME FILE EXTRA CMD...   one run of a run.json list ($runs)
#   write_run_json FILE EXTRA   the run.json of those runs
# The caller has run `cd` to the repository's top and `set -euo pipefail`.

now() { date +%s.%N; }
elapsed() { awk -v a="$1" -v b="$(now)" 'BEGIN { printf "%.1f", b - a }'; }

need_cli() {
  build_s=0
  if [ -z "${EXSCHED_CLI:-}" ]; then
    ./scripts/setup.sh
    local t_build
    t_build=$(now)
    ./scripts/build.sh release --target exsched
    build_s=$(elapsed "$t_build")
    EXSCHED_CLI=build/release/bin/exsched
  fi
  [ -x "$EXSCHED_CLI" ] || { echo "$1: no executable $EXSCHED_CLI" >&2; exit 2; }
}

code_state() {
  commit=$(git rev-parse --short=12 HEAD 2>/dev/null || echo unknown)
  dirty=$(git status --porcelain --untracked-files=no 2>/dev/null | grep -q . && echo true || echo false)
  cpu=$(grep -m1 'model name' /proc/cpuinfo 2>/dev/null | sed 's/.*: //' || echo unknown)
}

# timed_run NAME FILE EXTRA CMD...: runs CMD, which writes FILE, then gzips
# FILE and appends {"command", "file" (FILE's name, .gz), "wall_s"} and the
# JSON members EXTRA (may be empty; e.g. `"robots": 2`) to $runs, the list of
# run.json. A command that fails ends the script with its exit code, the
# message naming NAME.
runs=""
timed_run() {
  local name="$1" file="$2" extra="$3"
  shift 3
  echo "$name: $*"
  local t_run rc=0 run_s
  t_run=$(now)
  "$@" || rc=$?
  if [ "$rc" -ne 0 ]; then
    echo "$name: run failed (exit $rc): $*" >&2
    exit "$rc"
  fi
  run_s=$(elapsed "$t_run")
  gzip -9 -f "$file"
  [ -n "$runs" ] && runs="$runs,"
  runs="$runs
  {\"command\": \"$*\", \"file\": \"$(basename "$file").gz\"${extra:+, $extra}, \"wall_s\": $run_s}"
}

# write_run_json FILE EXTRA: the run.json of $runs (SEED, THREADS, the
# machine, the code state of code_state, the JSON members EXTRA, the runs).
write_run_json() {
  cat >"$1" <<JSON
{"seed": $SEED, "threads": $THREADS, "nproc": $(nproc), "cpu": "$cpu", "commit": "$commit", "dirty_tree": $dirty,
 $2,
 "runs": [$runs
 ]}
JSON
}
