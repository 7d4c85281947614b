#!/usr/bin/env bash
# scripts/sweep-slurm.sh on a real one-node Slurm cluster on this machine.
#
#   ./scripts/test-slurm.sh            (scripts/test.sh runs it after the Release tests)
#
# Installs Debian's slurm-wlm and munge when missing (as root, or with sudo),
# starts a private munged, slurmctld and slurmd on localhost from a generated
# slurm.conf in a temporary folder (own ports, own munge socket and key: any
# system daemons are left alone), submits a small suite as a job array of 4
# shards and its merge job, waits, and checks that the merged results hold the
# same jobs with the same objectives as an unsharded `bench run`. Stops the
# daemons it started and removes the folder on exit.
# Exit 0: passed; 1: failed; 0 with "test-slurm: SKIPPED: <why>" when the
# daemons cannot start here (no root and no sudo to install, a daemon that
# does not come up). $EXSCHED names the binary (default build/release/bin/exsched).
set -euo pipefail
repo="$(cd "$(dirname "$0")/.." && pwd)"
exsched="${EXSCHED:-$repo/build/release/bin/exsched}"
say() { echo "test-slurm: $*"; }
skip() { say "SKIPPED: $*"; exit 0; }
fail() { say "FAILED: $*"; exit 1; }
[ -x "$exsched" ] || fail "no exsched binary at $exsched (./scripts/build.sh release)"

# ---- packages
missing=()
for p in slurm-wlm munge; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  SUDO=""
  if [ "$(id -u)" -ne 0 ]; then
    command -v sudo >/dev/null 2>&1 && sudo -n true 2>/dev/null || skip "${missing[*]} not installed and no root or sudo to install them"
    SUDO="sudo -n"
  fi
  say "installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  if ! $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null; then
    $SUDO apt-get update -qq && $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null ||
      skip "apt-get could not install ${missing[*]}"
  fi
fi
# The daemons run as the current user; slurmd needs root to start jobs as other users, not for its own.
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null 2>&1 && sudo -n true 2>/dev/null || skip "slurmd needs root (or password-less sudo)"
  exec sudo -n -E "$0" "$@"
fi

# ---- a private cluster
tmp="$(mktemp -d /tmp/exsched-slurm.XXXXXX)"
chmod 755 "$tmp"
pids=()
cleanup() {
  local p
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done
  for p in "${pids[@]}"; do
    for _ in $(seq 50); do kill -0 "$p" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$p" 2>/dev/null || true
  done
  if [ -n "${KEEP_SLURM_TMP:-}" ]; then say "kept $tmp"; else rm -rf "$tmp"; fi
}
trap cleanup EXIT

node="$(hostname -s)"
base=$((20000 + ($$ % 20000)))
ctld_port=$base slurmd_port=$((base + 1))
mkdir -p "$tmp"/{munge,state,spool,log,out}
chmod 700 "$tmp/munge"
dd if=/dev/urandom of="$tmp/munge/munge.key" bs=1024 count=1 status=none
chmod 400 "$tmp/munge/munge.key"
munged --force --key-file="$tmp/munge/munge.key" --socket="$tmp/munge/munge.socket" \
  --pid-file="$tmp/munge/munged.pid" --log-file="$tmp/log/munged.log" --seed-file="$tmp/munge/seed" \
  || skip "munged does not start: $(tail -1 "$tmp/log/munged.log" 2>/dev/null)"
pids+=("$(cat "$tmp/munge/munged.pid")")

cpus="$(nproc)"
mem_mb=$(( $(awk '/MemTotal/ {print $2}' /proc/meminfo) / 1024 / 2 ))
export SLURM_CONF="$tmp/slurm.conf"
cat >"$SLURM_CONF" <<EOF
ClusterName=exsched-test
SlurmctldHost=$node(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=$(id -un)
AuthType=auth/munge
AuthInfo=socket=$tmp/munge/munge.socket
CredType=cred/munge
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool/%n
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/log/slurmctld.log
SlurmdLogFile=$tmp/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
SlurmdTimeout=30
InactiveLimit=0
KillWait=5
MailProg=/bin/true
NodeName=$node NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=$mem_mb State=UNKNOWN
PartitionName=test Nodes=$node Default=YES MaxTime=INFINITE State=UP
EOF
slurmctld -i || skip "slurmctld does not start: $(tail -1 "$tmp/log/slurmctld.log" 2>/dev/null)"
for _ in $(seq 100); do [ -s "$tmp/slurmctld.pid" ] && break; sleep 0.1; done
[ -s "$tmp/slurmctld.pid" ] || skip "slurmctld wrote no pid file: $(tail -1 "$tmp/log/slurmctld.log" 2>/dev/null)"
pids+=("$(cat "$tmp/slurmctld.pid")")
slurmd -N "$node" || skip "slurmd does not start: $(tail -1 "$tmp/log/slurmd.log" 2>/dev/null)"
for _ in $(seq 100); do [ -s "$tmp/slurmd.pid" ] && break; sleep 0.1; done
[ -s "$tmp/slurmd.pid" ] || skip "slurmd wrote no pid file: $(tail -1 "$tmp/log/slurmd.log" 2>/dev/null)"
pids+=("$(cat "$tmp/slurmd.pid")")
up=""
for _ in $(seq 150); do
  state="$(sinfo -h -n "$node" -o %T 2>/dev/null || true)"
  case "$state" in idle*|mixed*|allocated*) up=1; break ;; esac
  sleep 0.2
done
[ -n "$up" ] || skip "node $node not idle after 30 s (state '${state:-none}'): $(tail -1 "$tmp/log/slurmd.log" 2>/dev/null)"
say "cluster up: $(sinfo -h -o '%P %D node(s) %c CPUs %T') (Slurm $(sinfo -V | cut -d' ' -f2), ports $ctld_port/$slurmd_port)"

# ---- the sweep: 8 jobs (4 instances x 2 backends), 4 shards
cat >"$tmp/suite.json" <<'EOF'
{"format": "exsched-suite", "version": 1, "name": "slurm-test",
 "instances": [{"generator": "optw-random", "params": {"visits": 10}, "seeds": {"from": 1, "count": 4}}],
 "backends": ["hill-climb", "nearest"], "time_limit_s": 5, "memory_mb": 1024}
EOF
t0=$(date +%s)
"$repo/scripts/sweep-slurm.sh" submit "$tmp/suite.json" "$tmp/out" 4 --mem=200M --time=5 | sed 's/^/  /'
done_=""
for _ in $(seq 600); do
  [ -z "$(squeue -h 2>/dev/null)" ] && [ -f "$tmp/out/results.jsonl" ] && { done_=1; break; }
  sleep 0.2
done
[ -n "$done_" ] || { squeue; fail "the array and merge job did not finish within 120 s"; }
say "array of 4 shards and the merge job finished in $(( $(date +%s) - t0 )) s"
for f in "$tmp"/out/slurm-*.out; do [ -s "$f" ] && sed "s|^|  $(basename "$f"): |" "$f" | tail -2; done

"$exsched" bench run "$tmp/suite.json" -o "$tmp/unsharded.jsonl" 2>"$tmp/unsharded.err" || { cat "$tmp/unsharded.err"; fail "unsharded run"; }
python3 - "$tmp/out/results.jsonl" "$tmp/unsharded.jsonl" "$tmp"/out/shard-*-of-4.jsonl <<'EOF' || fail "merged and unsharded results differ"
import json, sys
def load(p):
    return [json.loads(l) for l in open(p) if l.strip()]
def key(r):
    return (r["job"], r["status"], json.dumps(r.get("objective"), sort_keys=True), r["check"]["valid"])
merged, plain = load(sys.argv[1]), load(sys.argv[2])
shards = {p: len(load(p)) for p in sys.argv[3:]}
a, b = sorted(map(key, merged)), sorted(map(key, plain))
print(f"test-slurm: shards {sorted(shards.values())} records; merged {len(merged)} jobs, unsharded {len(plain)} jobs")
if len(shards) != 4 or sum(shards.values()) != len(plain) or a != b or len(a) != 8:
    for x, y in zip(a, b):
        if x != y: print("  merged:", x, "\n  plain: ", y)
    sys.exit(1)
for r in sorted(merged, key=lambda r: r["index"]):
    print(f"  {r['index']} {r['instance']:28} {r['label']:11} {r['status']:9} objective {json.dumps(r['objective'])}")
EOF
say "passed: the merged job set and objectives equal the unsharded run's"
