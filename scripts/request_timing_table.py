#!/usr/bin/python3
"""Earliest against Ipopt request timing, from two runs of `exsched simulate`
that differ only in --request-timing (same seed: the same truths and requests).

    /usr/bin/python3 scripts/request_timing_table.py EARLIEST.jsonl IPOPT.jsonl

Prints a Markdown table per algorithm: the success the robot's own deliveries
achieved (true probability at the minute it served them, per delivery), the
modelled request reward it planned for, the exploration reward, exploration
tasks and door observations per interval, the model error and the 500-request
success rate after the last interval, and schedules rejected or missing.
Means over trials of each trial's mean; +- is the standard error over trials.
"""
import gzip
import json
import math
import sys
from collections import defaultdict


def read(path):
    opener = gzip.open if path.endswith(".gz") else open
    with opener(path, "rt") as f:
        return [json.loads(line) for line in f if line.strip()]


def mean_se(values):
    n = len(values)
    m = sum(values) / n
    if n < 2:
        return m, 0.0
    var = sum((v - m) ** 2 for v in values) / (n - 1)
    return m, math.sqrt(var / n)


def per_trial(records, fn, last_only=False):
    by_trial = defaultdict(list)
    last = max(r["interval"] for r in records)
    for r in records:
        if last_only and r["interval"] != last:
            continue
        v = fn(r)
        if v is not None:
            by_trial[r["trial"]].append(v)
    return [sum(v) / len(v) for v in by_trial.values() if v]


METRICS = [
    ("achieved success per delivery", lambda r: r["expected_delivered"] / r["deliveries"] if r["deliveries"] else None, False, 4),
    ("deliveries to an open door (drawn)", lambda r: r["delivered"] / r["deliveries"] if r["deliveries"] else None, False, 4),
    ("planned request reward (model)", lambda r: r["objective"]["request_reward"], False, 3),
    ("request start sum (minutes)", lambda r: r["objective"]["request_start_sum"], False, 1),
    ("exploration reward (planned)", lambda r: r["objective"]["exploration_reward"], False, 2),
    ("exploration tasks", lambda r: r["tasks"], False, 2),
    ("door observations", lambda r: sum(r["passes"].values()), False, 1),
    ("model error after the last interval", lambda r: r["model_error"], True, 4),
    ("500-request success rate after the last interval", lambda r: r["success_rate"], True, 4),
]


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    runs = [read(sys.argv[1]), read(sys.argv[2])]
    algorithms = sorted({r["algorithm"] for r in runs[0]}, key=[r["algorithm"] for r in runs[0]].index)
    trials = len({r["trial"] for r in runs[0]})
    intervals = max(r["interval"] for r in runs[0])
    print(f"{trials} trials x {intervals} intervals; per interval unless stated.\n")
    for a in algorithms:
        recs = [[r for r in run if r["algorithm"] == a] for run in runs]
        print(f"**{a}**\n")
        print("| measure | earliest | ipopt | change |")
        print("|---|---|---|---|")
        for name, fn, last_only, digits in METRICS:
            e = mean_se(per_trial(recs[0], fn, last_only))
            i = mean_se(per_trial(recs[1], fn, last_only))
            print(f"| {name} | {e[0]:.{digits}f} ± {e[1]:.{digits}f} | {i[0]:.{digits}f} ± {i[1]:.{digits}f} "
                  f"| {i[0] - e[0]:+.{digits}f} |")
        rejected = [sum(r["rejected"] for r in run) for run in recs]
        missing = [sum(r["no_schedule"] for r in run) for run in recs]
        print(f"| schedules rejected by the checker | {rejected[0]} | {rejected[1]} | |")
        print(f"| solves without a schedule | {missing[0]} | {missing[1]} | |\n")


if __name__ == "__main__":
    main()
