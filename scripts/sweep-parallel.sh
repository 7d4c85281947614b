#!/usr/bin/env bash
# Spreads a suite over N shards with GNU parallel -- on this machine's cores or
# on ssh workers (--sshloginfile) -- then merges the shard files into one.
#
#   scripts/sweep-parallel.sh SUITE OUT.jsonl [--shards N] [--workers W] [--jobs-per-shard J]
#                             [--sshloginfile FILE] [--exsched PATH] [--data DIR] [--allow-commands]
#
#   --shards N          slices of the job list (default: W); shard K runs `bench run --shard K/N`
#   --workers W         shards run at once on each machine (default: nproc)
#   --jobs-per-shard J  parallel children inside one shard (default 1)
#   --sshloginfile F    GNU parallel's ssh login file (one "[ncores/]host" a line, ":" is this machine).
#                       Every worker must see the same paths (shared file system) and have exsched built there.
#   --exsched PATH      the binary (default: build/release/bin/exsched of this checkout)
#   --data DIR          passed on to `bench run --data`
#   --allow-commands    passed on to `bench run`: the suite's `command` entries may run (docs/bench.md)
#
# Shard files go to OUT.shards/shard-K-of-N.jsonl. Re-running the same command
# resumes every shard where it stopped. The merge runs even when a shard failed
# (it joins what exists); the exit code is then non-zero.
set -euo pipefail
repo="$(cd "$(dirname "$0")/.." && pwd)"
usage() { sed -n '2,19p' "$0" | sed 's/^# \{0,1\}//'; exit 2; }
[ $# -ge 2 ] || usage
suite="$(realpath "$1")"; out="$(realpath -m "$2")"; shift 2
workers="$(nproc)"; shards=""; per_shard=1; sshlogin=""; exsched="$repo/build/release/bin/exsched"; data=()
while [ $# -gt 0 ]; do
  case "$1" in
    --shards) shards="$2"; shift 2 ;;
    --workers) workers="$2"; shift 2 ;;
    --jobs-per-shard) per_shard="$2"; shift 2 ;;
    --sshloginfile) sshlogin="$(realpath "$2")"; shift 2 ;;
    --exsched) exsched="$(realpath "$2")"; shift 2 ;;
    --data) data=(--data "$(realpath "$2")"); shift 2 ;;
    --allow-commands) data+=(--allow-commands); shift ;;
    -h|--help) usage ;;
    *) echo "sweep-parallel.sh: unknown argument '$1'" >&2; exit 2 ;;
  esac
done
shards="${shards:-$workers}"
command -v parallel >/dev/null || { echo "sweep-parallel.sh: GNU parallel not found (./scripts/setup.sh installs it)" >&2; exit 2; }
[ -x "$exsched" ] || { echo "sweep-parallel.sh: no exsched binary at $exsched (./scripts/build.sh release)" >&2; exit 2; }
shard_dir="$out.shards"
mkdir -p "$shard_dir"

remote=()
[ -n "$sshlogin" ] && remote=(--sshloginfile "$sshlogin" --workdir "$PWD")
status=0
# {} is the shard number K; --tag prefixes each output line with it.
parallel --halt never --line-buffer --tag -j "$workers" "${remote[@]}" \
  "$exsched" bench run "$suite" -o "$shard_dir/shard-{}-of-$shards.jsonl" --shard "{}/$shards" \
  --jobs "$per_shard" "${data[@]}" ::: $(seq 1 "$shards") || status=$?
[ "$status" -eq 0 ] || echo "sweep-parallel.sh: $status shard(s) failed; merging what exists" >&2

shopt -s nullglob
files=("$shard_dir"/shard-*-of-"$shards".jsonl)
[ ${#files[@]} -gt 0 ] || { echo "sweep-parallel.sh: no shard file written" >&2; exit 1; }
"$exsched" bench merge "${files[@]}" -o "$out"
exit "$status"
