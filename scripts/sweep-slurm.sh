#!/usr/bin/env bash
#SBATCH --job-name=exsched-sweep
#SBATCH --cpus-per-task=1
#SBATCH --mem=4G
#SBATCH --time=04:00:00
#SBATCH --output=slurm-%x-%A_%a.out
#
# A suite as a Slurm job array: one array task per shard, then a merge job.
#
#   scripts/sweep-slurm.sh submit SUITE OUTDIR N [extra sbatch options...]
#       submits `sbatch --array=1-N` of this script (each task: `shard`) and a merge
#       job that runs once every task has ended (--dependency=afterany).
#   scripts/sweep-slurm.sh shard SUITE OUTDIR
#       what each array task runs: exsched bench run SUITE --shard K/N with
#       K = $SLURM_ARRAY_TASK_ID, N = $SLURM_ARRAY_TASK_COUNT (or $SHARDS),
#       writing OUTDIR/shard-K-of-N.jsonl. Resubmitting resumes each shard.
#   scripts/sweep-slurm.sh merge OUTDIR
#       exsched bench merge OUTDIR/shard-*.jsonl -o OUTDIR/results.jsonl
#
# Example (a cluster with the checkout on a shared file system):
#   ./scripts/build.sh release
#   scripts/sweep-slurm.sh submit suites/default.json /scratch/$USER/sweep 32 --partition=short
#   squeue -u $USER                      # 32 tasks, then exsched-merge
#   build/release/bin/exsched bench report /scratch/$USER/sweep/results.jsonl
#
# The binary is $EXSCHED (default: build/release/bin/exsched of the checkout the
# job was submitted from); $EXSCHED_DATA names the data folder as for `bench run`.
# Give each task as many --cpus-per-task as its --jobs (set JOBS_PER_SHARD).
# EXSCHED_ALLOW_COMMANDS=1 passes --allow-commands (a suite with `command` entries, docs/bench.md).
set -euo pipefail
repo="${EXSCHED_REPO:-$(cd "$(dirname "$0")/.." && pwd)}"
if [ -n "${SLURM_JOB_ID:-}" ] && [ -z "${EXSCHED_REPO:-}" ]; then
  repo="${SLURM_SUBMIT_DIR:-$repo}"  # sbatch runs a copy of this script from its spool folder
fi
exsched="${EXSCHED:-$repo/build/release/bin/exsched}"
die() { echo "sweep-slurm.sh: $*" >&2; exit 2; }

mode="${1:-}"; shift || true
case "$mode" in
  submit)
    [ $# -ge 3 ] || die "usage: submit SUITE OUTDIR N [sbatch options...]"
    suite="$(realpath "$1")"; outdir="$(realpath -m "$2")"; n="$3"; shift 3
    [[ "$n" =~ ^[1-9][0-9]*$ ]] || die "N must be a positive integer, got '$n'"
    [ -x "$exsched" ] || die "no exsched binary at $exsched (./scripts/build.sh release)"
    mkdir -p "$outdir"
    "$exsched" bench run "$suite" -o "$outdir/shard-1-of-$n.jsonl" --shard "1/$n" --list >/dev/null  # suite errors now, not in 1000 tasks
    export EXSCHED="$exsched" EXSCHED_REPO="$repo" SHARDS="$n"
    array_id="$(sbatch --parsable --array="1-$n" --chdir="$outdir" "$@" "$repo/scripts/sweep-slurm.sh" shard "$suite" "$outdir")"
    sbatch --parsable --job-name=exsched-merge --dependency="afterany:${array_id%%;*}" --chdir="$outdir" "$@" \
      "$repo/scripts/sweep-slurm.sh" merge "$outdir"
    echo "sweep-slurm.sh: submitted array ${array_id} ($n shards) and its merge job; results: $outdir/results.jsonl"
    ;;
  shard)
    [ $# -eq 2 ] || die "usage: shard SUITE OUTDIR (inside an array task)"
    k="${SLURM_ARRAY_TASK_ID:?not inside a Slurm array task (SLURM_ARRAY_TASK_ID unset)}"
    n="${SLURM_ARRAY_TASK_COUNT:-${SHARDS:?set SHARDS or run as an array task}}"
    mkdir -p "$2"
    allow=()
    [ "${EXSCHED_ALLOW_COMMANDS:-0}" = 1 ] && allow=(--allow-commands)
    exec "$exsched" bench run "$1" -o "$2/shard-$k-of-$n.jsonl" --shard "$k/$n" --jobs "${JOBS_PER_SHARD:-1}" "${allow[@]}"
    ;;
  merge)
    [ $# -eq 1 ] || die "usage: merge OUTDIR"
    shopt -s nullglob
    files=("$1"/shard-*-of-*.jsonl)
    [ ${#files[@]} -gt 0 ] || die "no shard files in $1"
    exec "$exsched" bench merge "${files[@]}" -o "$1/results.jsonl"
    ;;
  *) die "usage: submit SUITE OUTDIR N [sbatch options] | shard SUITE OUTDIR | merge OUTDIR" ;;
esac
