#!/usr/bin/env bash
# Same seed, same result, measured: every registered backend solves the same
# instances with the same seed under a node/iteration limit, and the solution
# files must be byte-identical once the timings are taken out
#   - between two runs of the same binary,
#   - between two builds (when a second binary is given: Release and Debug),
# and a small suite run with `bench run --jobs 1` and `--jobs 2` must give the
# same records (timings, machine and finish times aside).
#   ./scripts/check-determinism.sh BUILD_A_EXSCHED [BUILD_B_EXSCHED]
# Prints one summary line; exits 1 with the first difference otherwise.
set -euo pipefail
cd "$(dirname "$0")/.."
a="${1:?usage: check-determinism.sh EXSCHED [EXSCHED_OTHER_BUILD]}"
b="${2:-}"
py=/usr/bin/python3
[ -x "$py" ] || py=python3
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT

"$a" generate office --seed 5 -o "$tmp/office.json"
"$a" generate optw-random --seed 2 --visits 40 -o "$tmp/optw40.json"
instances=("$tmp/office.json" "$tmp/optw40.json" tests/data/good/tiny-solomon.txt)
mapfile -t backends < <("$a" backends | cut -f1)

# Every solve, $lanes at a time (EXSCHED_JOBS, default the core count): the
# results must not depend on what else runs beside them.
lanes="${EXSCHED_JOBS:-$(nproc)}"
run_solve() {  # run_solve EXSCHED INSTANCE BACKEND OUT
  "$1" solve "$2" -b "$3" --seed 3 --node-limit 30 --time-limit 300 -o "$4" 2>/dev/null ||
    { echo "check-determinism: $1 solve $2 -b $3 failed" >&2; return 255; }
}
export -f run_solve
: > "$tmp/solves"
: > "$tmp/pairs"
for inst in "${instances[@]}"; do
  for be in "${backends[@]}"; do
    name="$(basename "$inst" | tr . _)-$be"
    for run in ${b:+"b:$b"} "a1:$a" "a2:$a"; do
      tag="${run%%:*}" bin="${run#*:}"
      printf '%s\0%s\0%s\0%s\0' "$bin" "$inst" "$be" "$tmp/$name.$tag.json" >> "$tmp/solves"
    done
    printf '%s\t%s\t%s\n' "$tmp/$name" "$be" "$inst" >> "$tmp/pairs"
  done
done
xargs -0 -n 4 -P "$lanes" bash -c 'run_solve "$@"' _ < "$tmp/solves"

# Run a1 against a2 (and b) once what depends on the clock is dropped: wall
# and solve times, any stat named *time_s, the trajectory's time stamps.
solves=$("$py" - "$tmp/pairs" ${b:+b} <<'EOF'
import difflib, json, sys
def normalise(path):
    d = json.load(open(path))
    d.pop("wall_time_s", None)
    d["stats"] = {k: v for k, v in (d.get("stats") or {}).items() if not k.endswith("time_s") and not k.endswith("_s")}
    d["trajectory"] = [p[1] for p in (d.get("trajectory") or [])]
    return json.dumps(d, sort_keys=True)
tags = ["a2"] + sys.argv[2:]
count = 0
for line in open(sys.argv[1]):
    stem, be, inst = line.rstrip("\n").split("\t")
    first = normalise(f"{stem}.a1.json")
    for tag in tags:
        other = normalise(f"{stem}.{tag}.json")
        if other != first:
            print(f"check-determinism: {be} on {inst} differs between run a1 and run {tag}:", file=sys.stderr)
            diff = difflib.unified_diff(first.split(","), other.split(","), lineterm="", n=0)
            print("\n".join(list(diff)[:20]), file=sys.stderr)
            sys.exit(1)
    count += 1
print(count)
EOF
)

# The runner: one job or two at a time, the same records.
cat > "$tmp/suite.json" <<EOF
{"format": "exsched-suite", "version": 1, "name": "determinism",
 "instances": [{"family": "optw-random", "generator": "optw-random", "params": {"visits": [15, 30]}, "seeds": [1, 2]}],
 "backends": "all", "seeds": [4], "time_limit_s": 120, "grace_s": 30, "node_limit": 30}
EOF
# The two runs go side by side: the records must not depend on the load either.
"$a" bench run "$tmp/suite.json" -o "$tmp/j1.jsonl" --jobs 1 >/dev/null 2>&1 &
j1=$!
"$a" bench run "$tmp/suite.json" -o "$tmp/j2.jsonl" --jobs 2 >/dev/null 2>&1
wait "$j1"
jobs=$("$py" - "$tmp/j1.jsonl" "$tmp/j2.jsonl" <<'EOF'
import json, sys
clock = {"wall_time_s", "solve_time_s", "cpu_time_s", "peak_memory_mb", "finished_at", "machine", "exsched", "stderr"}
def records(path):
    out = {}
    for line in open(path):
        r = json.loads(line)
        r["stats"] = {k: v for k, v in (r.get("stats") or {}).items() if not k.endswith("time_s") and not k.endswith("_s")}
        r["trajectory"] = [p[1] for p in (r.get("trajectory") or [])]
        out[r["job"]] = {k: v for k, v in r.items() if k not in clock}
    return out
one, two = records(sys.argv[1]), records(sys.argv[2])
if one.keys() != two.keys():
    sys.exit("check-determinism: --jobs 1 and --jobs 2 ran different job sets")
for job in sorted(one):
    if one[job] != two[job]:
        diff = [k for k in one[job] if one[job][k] != two[job].get(k)]
        sys.exit(f"check-determinism: job {job} differs between --jobs 1 and --jobs 2 in {diff}")
print(len(one))
EOF
)
runs=2
[ -n "$b" ] && runs=3
echo "check-determinism: $solves solves identical over $runs runs (${b:+two builds, }timings aside); bench run --jobs 1 and --jobs 2 gave the same $jobs records"
