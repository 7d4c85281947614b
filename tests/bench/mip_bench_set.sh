#!/bin/sh
# exsched_mip_bench --set: a value without '=' and a value the backends refuse
# are one-line errors naming the problem, with exit code 2, and no solve.
# Usage: mip_bench_set.sh BINARY OUTDIR
bin=$1
out=$2
expect_error() {  # expect_error SET-ARGUMENT TEXT
  msg=$("$bin" office --instances 1 --set "$1" --csv "$out/set.csv" --summary "$out/set.md" 2>&1)
  rc=$?
  if [ "$rc" -ne 2 ]; then echo "--set $1: exit code $rc, expected 2"; exit 1; fi
  case "$msg" in
    *"$2"*) ;;
    *) echo "--set $1: message '$msg' does not say '$2'"; exit 1 ;;
  esac
}
expect_error formulation "expected KEY=VALUE"
expect_error formulation=nope "unknown value 'nope'"
echo "ok"
