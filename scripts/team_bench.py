#!/usr/bin/env python3
"""Team OPTW runs of one backend through `exsched solve --robots M`, and their gap
tables (results/team/heuristics.md), for as long as a suite cannot say `robots`.

    python3 scripts/team_bench.py run --backend sails --time-limit 10 --robots 2 3 4 \
        --seed 1 -o runs.csv FILE...            # one solve per (file, m), sequentially
    python3 scripts/team_bench.py report runs.csv [--known known-team.csv] [--best-of CSV...]

`report` prints per m: runs, checker-valid, mean and worst gap % to the reference,
files at it, mean time to best and wall time. The reference is the known value of
(instance, m) in --known, else the best value of (instance, m) in any --best-of file
(and in the reported file itself).
"""
import argparse
import csv
import json
import os
import subprocess
import sys
from collections import defaultdict

FIELDS = ["instance", "robots", "backend", "seed", "time_limit", "status", "value", "valid", "ttb_s", "wall_s"]


def run(a):
    rows = []
    for path in a.files:
        for m in a.robots:
            cmd = [a.exsched, "solve", path, "--robots", str(m), "-b", a.backend, "--time-limit",
                   str(a.time_limit), "--seed", str(a.seed)]
            for o in a.opt or []:
                cmd += ["--opt", o]
            out = subprocess.run(cmd, capture_output=True, text=True, check=True).stdout
            sol = json.loads(out)
            value = sum(sol["objective"].values())
            row = {"instance": sol["instance"], "robots": m, "backend": a.backend, "seed": a.seed,
                   "time_limit": a.time_limit, "status": sol["status"], "value": value,
                   "valid": sol["check"]["valid"], "ttb_s": sol["stats"].get("time_to_best_s", ""),
                   "wall_s": sol["wall_time_s"]}
            rows.append(row)
            print(",".join(str(row[f]) for f in FIELDS), flush=True)
    tmp = a.out + ".tmp"
    with open(tmp, "w", newline="") as f:
        w = csv.DictWriter(f, FIELDS)
        w.writeheader()
        w.writerows(rows)
    os.replace(tmp, a.out)


def read(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def report(a):
    rows = read(a.runs)
    ref = {}
    if a.known:
        for r in read(a.known):
            ref[(r["instance"], int(r["robots"]))] = float(r["value"])
    best = defaultdict(float)
    for p in (a.best_of or []) + [a.runs]:
        for r in read(p):
            if r["valid"] == "True":
                k = (r["instance"], int(r["robots"]))
                best[k] = max(best[k], float(r["value"]))
    by_m = defaultdict(list)
    for r in rows:
        by_m[int(r["robots"])].append(r)
    print("| m | runs | checker-valid | mean gap % | worst gap % | at reference | mean ttb s | mean wall s |")
    print("|---|---|---|---|---|---|---|---|")
    for m in sorted(by_m):
        gaps, at, valid, ttb, wall = [], 0, 0, [], []
        for r in by_m[m]:
            k = (r["instance"], m)
            reference = ref.get(k, best.get(k))
            v = float(r["value"])
            g = 100.0 * (reference - v) / reference
            gaps.append(g)
            at += v >= reference - 1e-6
            valid += r["valid"] == "True"
            ttb.append(float(r["ttb_s"] or 0))
            wall.append(float(r["wall_s"]))
            if a.verbose:
                print(f"  {r['instance']} m={m}: {v:g} / {reference:g} ({g:.2f}%)", file=sys.stderr)
        n = len(gaps)
        print(f"| {m} | {n} | {valid}/{n} | {sum(gaps) / n:.2f} | {max(gaps):.2f} | {at}/{n} | "
              f"{sum(ttb) / n:.3f} | {sum(wall) / n:.2f} |")


def main():
    ap = argparse.ArgumentParser()
    sub = ap.add_subparsers(dest="cmd", required=True)
    r = sub.add_parser("run")
    r.add_argument("--exsched", default="build/release/bin/exsched")
    r.add_argument("--backend", default="sails")
    r.add_argument("--time-limit", type=float, default=10)
    r.add_argument("--robots", type=int, nargs="+", default=[2, 3, 4])
    r.add_argument("--seed", type=int, default=1)
    r.add_argument("--opt", action="append")
    r.add_argument("-o", "--out", required=True)
    r.add_argument("files", nargs="+")
    p = sub.add_parser("report")
    p.add_argument("runs")
    p.add_argument("--known")
    p.add_argument("--best-of", nargs="*")
    p.add_argument("-v", "--verbose", action="store_true")
    a = ap.parse_args()
    run(a) if a.cmd == "run" else report(a)


if __name__ == "__main__":
    main()
