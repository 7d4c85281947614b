#!/usr/bin/python3
"""Beyond the paper: earliest against Ipopt request timing in the Section 6
simulation (docs/timing.md), from the JSON Lines of `exsched simulate` alone.

    /usr/bin/python3 scripts/request_timing_figures.py RUN.json [--out DIR]

RUN.json (written by scripts/reproduce-paper.sh) lists two runs that differ
only in --request-timing (earliest, ipopt; same seed: the same truths and
requests): for each, the command, its results file (JSON Lines, maybe
gzipped) and its wall time. Writes into DIR (default: the folder of RUN.json):
  request_timing.png  the success the robot's own deliveries achieved per
                      interval (true probability at the minute it served
                      them, per delivery; mean over trials, 10-interval
                      moving average), per algorithm and timing
  request_timing.csv  the table below
  README.md           the tables and what they show, generated from the data
Per interval unless stated: means over trials of each trial's mean; ± is the
standard error over trials.
"""
import csv
import math
import os
import time

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import simrecords  # noqa: E402

TIMINGS = ["earliest", "ipopt"]
COLORS = {"earliest": "tab:blue", "ipopt": "tab:red"}


def success_per_delivery(r):
    return r["expected_delivered"] / r["deliveries"] if r["deliveries"] else None


# (name, value of a record, only the last interval, digits)
METRICS = [
    ("achieved success per delivery", success_per_delivery, False, 4),
    ("deliveries to an open door (drawn)", lambda r: r["delivered"] / r["deliveries"] if r["deliveries"] else None,
     False, 4),
    ("planned request reward (model)", lambda r: r["objective"]["request_reward"], False, 3),
    ("request start sum (minutes)", lambda r: r["objective"]["request_start_sum"], False, 1),
    ("exploration reward (planned)", lambda r: r["objective"]["exploration_reward"], False, 2),
    ("exploration tasks", lambda r: r["tasks"], False, 2),
    ("door observations", lambda r: sum(r["passes"].values()), False, 1),
    ("model error after the last interval", lambda r: r["model_error"], True, 4),
    ("500-request success rate after the last interval", lambda r: r["success_rate"], True, 4),
]


def per_trial(trials, fn, last_only):
    """Each trial's mean of fn over its intervals (or its last interval's value)."""
    out = []
    for recs in trials.values():
        chosen = [recs[max(recs)]] if last_only else recs.values()
        v = [x for x in (fn(r) for r in chosen) if x is not None]
        if v:
            out.append(sum(v) / len(v))
    return out


def plot(data, algorithms, path):
    fig, axes = plt.subplots(1, len(algorithms), figsize=(6 * len(algorithms), 4.5), sharey=True, squeeze=False)
    for ax, a in zip(axes[0], algorithms):
        for timing in TIMINGS:
            trials = data.get((timing, a))
            if not trials:
                continue
            intervals = sorted({i for recs in trials.values() for i in recs})
            mean = [np.nanmean([success_per_delivery(recs[i]) if i in recs and recs[i]["deliveries"] else np.nan
                                for recs in trials.values()]) for i in intervals]
            k = min(10, len(mean))
            smooth = np.convolve(mean, np.ones(k) / k, mode="valid")
            ax.plot(intervals[k - 1:], smooth, color=COLORS[timing], label=f"request-timing={timing}")
        ax.set_title(a)
        ax.set_xlabel("interval")
        ax.grid(alpha=0.3)
        ax.legend(fontsize="small")
    axes[0][0].set_ylabel("true success per delivery (10-interval mean)")
    fig.suptitle("The success the robot's own deliveries achieve: earliest against Ipopt timing")
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def main():
    started = time.time()
    run, out, data = simrecords.load_runs("request_timing_figures", __doc__,
                                          lambda r: (r["request_timing"], r["algorithm"]),
                                          required=("request_timing",))
    for timing in TIMINGS:
        if not any(k[0] == timing for k in data):
            simrecords.fail("request_timing_figures", f"no records with request_timing {timing}")
    algorithms = []
    for k in data:
        if k[1] not in algorithms:
            algorithms.append(k[1])
    plot(data, algorithms, os.path.join(out, "request_timing.png"))

    table, rows = {}, []
    for a in algorithms:
        for name, fn, last_only, digits in METRICS:
            e, i = (simrecords.mean_se(per_trial(data.get((t, a), {}), fn, last_only)) for t in TIMINGS)
            table[(a, name)] = (e, i)
            rows.append([a, name, e[0], e[1], i[0], i[1], i[0] - e[0]])
        for t in TIMINGS:
            recs = [r for trial in data.get((t, a), {}).values() for r in trial.values()]
            table[(a, t, "rejected")] = sum(r["rejected"] for r in recs)
            table[(a, t, "no_schedule")] = sum(r["no_schedule"] for r in recs)
    with open(os.path.join(out, "request_timing.csv"), "w", newline="", encoding="utf-8") as f:
        w = csv.writer(f)
        w.writerow(["algorithm", "measure", "earliest_mean", "earliest_se", "ipopt_mean", "ipopt_se", "change"])
        for r in rows:
            w.writerow([f"{x:.6g}" if isinstance(x, float) else x for x in r])

    some = next(iter(data.values()))
    trials = len(some)
    intervals = max(max(recs) for recs in some.values())
    L = ["# Request timing: earliest against Ipopt (beyond the paper)", ""]
    L += simrecords.generated_by("request_timing_figures", "reproduce-paper.sh",
                                 "docs/timing.md describes the timing, docs/simulation.md the simulation.")
    L += ["The robot's own deliveries in the Section 6 simulation, with the requests served as early as possible "
          "in their restricted windows (the paper's step 2, `--request-timing earliest`) or, in the same order, at "
          "the times Ipopt finds to maximise the modelled success (the robot's learned model) inside those windows "
          "(`--request-timing ipopt`). Same seed: the same truths and requests; the robots' observations, and so "
          "their models, differ from the first interval on.", "",
          f"- trials: {trials}; intervals: {intervals}; seed {run.get('seed')}; threads {run.get('threads')}; "
          + simrecords.commit_of(run),
          f"- machine: {run.get('nproc')} cores ({run.get('cpu')})",
          f"- schedules rejected by the checker or missing: **@BAD@**",
          f"- wall time of these runs: **{sum(r['wall_s'] for r in run['runs']):.1f} s**"
          + ("; of the whole reproduction (build, the paper's runs, the learner runs, these runs and all "
             "their figures): **@TOTAL@**" if "total_wall_s" in run else ""), "",
          "## Results", "",
          "\"Achieved success per delivery\" is the figure this comparison is about: the true probability that the "
          "door is open at the minute the robot served it, averaged over the interval's deliveries "
          "(`expected_delivered / deliveries`). \"Deliveries to an open door\" is the same drawn once from the "
          "truth.", "",
          f"{trials} trials x {intervals} intervals; per interval unless stated; ± one standard error over trials "
          "(of a change below: the square root of the two squared, the runs taken as independent).", ""]
    for a in algorithms:
        L += [f"**{a}**", "", "| measure | earliest | ipopt | change |", "|---|---|---|---|"]
        for name, _, _, d in METRICS:
            e, i = table[(a, name)]
            L.append(f"| {name} | {e[0]:.{d}f} ± {e[1]:.{d}f} | {i[0]:.{d}f} ± {i[1]:.{d}f} | {i[0] - e[0]:+.{d}f} |")
        L.append(f"| schedules rejected by the checker | {table[(a, 'earliest', 'rejected')]} | "
                 f"{table[(a, 'ipopt', 'rejected')]} | |")
        L += [f"| solves without a schedule | {table[(a, 'earliest', 'no_schedule')]} | "
              f"{table[(a, 'ipopt', 'no_schedule')]} | |", ""]
    L += ["![achieved success per delivery](request_timing.png)", "", "CSV: `request_timing.csv`.", "",
          "## What it shows", ""]

    def change(a, name):
        (em, es), (im, is_) = table[(a, name)]
        d, se = im - em, math.hypot(es, is_)
        return d, (abs(d) / se if se > 0 else float("inf"))

    bad = sum(table[(a, t, k)] for a in algorithms for t in TIMINGS for k in ("rejected", "no_schedule"))
    for a in algorithms:
        (em, _), (im, _) = table[(a, "achieved success per delivery")]
        d, z = change(a, "achieved success per delivery")
        L.append(f"- `{a}`: timing the requests by the model {'raises' if d > 0 else 'does not raise'} the success "
                 f"its own deliveries achieve, {em:.4f} to {im:.4f} per delivery ({d:+.4f}, {z:.1f} standard "
                 f"errors); the request start sum (the paper's second objective, which `earliest` minimises) "
                 f"moves by {change(a, 'request start sum (minutes)')[0]:+.1f} minutes per interval.")
        parts = []
        digits = {name: d for name, _, _, d in METRICS}
        for name in ("exploration reward (planned)", "exploration tasks", "door observations",
                     "model error after the last interval", "500-request success rate after the last interval"):
            d, z = change(a, name)
            if math.isnan(d):
                continue
            parts.append(f"{name} unchanged" if d == 0 and math.isinf(z)
                         else f"{name} {d:+.{digits[name] + 1}f} ({z:.1f} standard errors)")
        L.append("  What it gives up or gains elsewhere: " + "; ".join(parts) + ".")
    L += [f"- Schedules rejected by the checker or missing, both timings, all algorithms: **{bad}**.",
          "- The gain is bounded by the restricted windows: Eq. 1/2 already keep each request near its modelled "
          "best minutes, and `ipopt` only moves it inside that window."]
    L = [line.replace("@BAD@", str(bad)) for line in simrecords.with_total(L, run, started)]
    simrecords.write_readme("request_timing_figures", out, L, run, "request_timing.png, request_timing.csv")


if __name__ == "__main__":
    main()
