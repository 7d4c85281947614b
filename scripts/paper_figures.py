#!/usr/bin/python3
"""Figures 6, 7 and 8 of the paper, and the claims of its Section 6.3, from
the JSON Lines of `exsched simulate` alone (no C++ involved).

    /usr/bin/python3 scripts/paper_figures.py SIMULATION.jsonl[.gz] [--run RUN.json]
                     [--out DIR] [--total-start EPOCH_SECONDS]

Writes into DIR (default: the folder of SIMULATION.jsonl):
  fig6.png, fig6.csv  model error after each interval (mean, one-std band)
  fig7.png, fig7.csv  success rate of the 500-request test, relative to optimal
  fig8.png, fig8.csv  doors with at least k observations after the last interval
  README.md           the paper's claims beside what was measured, generated
                      from the data (every number in it is computed here)
RUN.json (written by scripts/reproduce-paper.sh) gives the command, commit and
wall times. Standard deviations are over trials (sample std, ddof = 1).
Needs matplotlib (Debian's python3-matplotlib, installed by scripts/setup.sh).
"""
import argparse
import csv
import gzip
import json
import math
import os
import sys
import time

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402  (a dependency of Debian's matplotlib)
from simrecords import mean_std  # noqa: E402

SCHEMA = "exsched-simulate/1"
PAPER_ORDER = ["informed", "uninformed", "random", "none", "no-learning"]
LABELS = {
    "informed": "informed hill-climbing",
    "uninformed": "uninformed hill-climbing",
    "random": "random exploration",
    "none": "no exploration",
    "no-learning": "no learning",
}
COLORS = {
    "informed": "tab:blue",
    "uninformed": "tab:orange",
    "random": "tab:green",
    "none": "tab:red",
    "no-learning": "tab:purple",
}
EXTRA_COLORS = ["tab:brown", "tab:pink", "tab:gray", "tab:olive", "tab:cyan"]


def fail(msg):
    print("paper_figures: " + msg, file=sys.stderr)
    sys.exit(2)


# ---------------------------------------------------------------- loading


def load(path):
    """data[alg][trial][interval] = record; algorithms in file order."""
    data, order = {}, []
    try:
        f = gzip.open(path, "rt", encoding="utf-8") if path.endswith(".gz") else open(path, encoding="utf-8")
    except OSError as e:
        fail(f"{path}: {e.strerror}")
    with f:
        for n, line in enumerate(f, 1):
            try:
                r = json.loads(line)
            except json.JSONDecodeError as e:
                fail(f"{path}:{n}: not JSON ({e.msg})")
            if r.get("schema") != SCHEMA:
                fail(f"{path}:{n}: schema is not {SCHEMA}")
            a = r["algorithm"]
            if a not in data:
                data[a] = {}
                order.append(a)
            data[a].setdefault(r["trial"], {})[r["interval"]] = r
    if not data:
        fail(f"{path}: no records")
    return data, order


def color(alg, order):
    if alg in COLORS:
        return COLORS[alg]
    extras = [a for a in order if a not in COLORS]
    return EXTRA_COLORS[extras.index(alg) % len(EXTRA_COLORS)]


def label(alg):
    return LABELS.get(alg, alg + " (beyond the paper)")


# ---------------------------------------------------------------- series


def series(data, alg, key):
    """{interval: (mean, std, n)} of record[key] over trials, where not null."""
    by_interval = {}
    for recs in data[alg].values():
        for i, r in recs.items():
            if r.get(key) is not None:
                by_interval.setdefault(i, []).append(r[key])
    return {i: (*mean_std(v), len(v)) for i, v in sorted(by_interval.items())}


def doors_at_least(counts, kmax):
    c = np.asarray(counts)
    return [int((c >= k).sum()) for k in range(kmax + 1)]


def fig8_series(data, alg):
    """(kmax, [(k, mean, std)]) of doors with >= k observations after the last interval."""
    per_trial = []
    for recs in data[alg].values():
        last = recs[max(recs)]
        if last.get("door_observations") is not None:
            per_trial.append(last["door_observations"])
    return per_trial


# ---------------------------------------------------------------- outputs


def write_csv(path, header, rows):
    with open(path, "w", newline="", encoding="utf-8") as f:
        w = csv.writer(f)
        w.writerow(header)
        for r in rows:
            w.writerow([f"{x:.6g}" if isinstance(x, float) else x for x in r])


def band_plot(ax, xs, ms, ss, alg, order, marker=None):
    xs, ms, ss = np.asarray(xs), np.asarray(ms), np.asarray(ss)
    c = color(alg, order)
    ax.plot(xs, ms, color=c, label=label(alg), marker=marker, markersize=4,
            linestyle="-" if alg in PAPER_ORDER else "--")
    ax.fill_between(xs, ms - ss, ms + ss, color=c, alpha=0.18, linewidth=0)


def make_figures(data, order, out):
    rows6, rows7, rows8 = [], [], []
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for a in order:
        s = series(data, a, "model_error")
        band_plot(ax, list(s), [v[0] for v in s.values()], [v[1] for v in s.values()], a, order)
        rows6 += [[a, i, v[2], v[0], v[1]] for i, v in s.items()]
    ax.set_xlabel("interval")
    ax.set_ylabel("mean |learned - true| probability")
    ax.set_title("Figure 6: model error (mean over trials, band: one std)")
    ax.set_ylim(bottom=0)
    ax.grid(alpha=0.3)
    ax.legend(fontsize="small")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "fig6.png"), dpi=120)
    plt.close(fig)
    write_csv(os.path.join(out, "fig6.csv"), ["algorithm", "interval", "trials", "mean", "std"], rows6)

    fig, ax = plt.subplots(figsize=(7, 4.5))
    for a in order:
        s = series(data, a, "success_rate")
        if s:
            band_plot(ax, list(s), [v[0] for v in s.values()], [v[1] for v in s.values()], a, order, "o")
            rows7 += [[a, i, v[2], v[0], v[1]] for i, v in s.items()]
    ax.set_xlabel("interval")
    ax.set_ylabel("reward / optimal reward")
    ax.set_title("Figure 7: request success rate relative to optimal")
    ax.grid(alpha=0.3)
    ax.legend(fontsize="small")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "fig7.png"), dpi=120)
    plt.close(fig)
    write_csv(os.path.join(out, "fig7.csv"), ["algorithm", "interval", "trials", "mean", "std"], rows7)

    fig, ax = plt.subplots(figsize=(7, 4.5))
    kmax = 0
    for a in order:
        for c in fig8_series(data, a):
            kmax = max(kmax, max(c))
    for a in order:
        per_trial = fig8_series(data, a)
        if not per_trial:
            continue
        curves = np.asarray([doors_at_least(c, kmax) for c in per_trial], dtype=float)
        ms = curves.mean(axis=0)
        ss = curves.std(axis=0, ddof=1) if len(per_trial) > 1 else np.zeros(kmax + 1)
        band_plot(ax, list(range(kmax + 1)), ms, ss, a, order)
        rows8 += [[a, k, len(per_trial), float(ms[k]), float(ss[k])] for k in range(kmax + 1)]
    ax.set_xlabel("observations k")
    ax.set_ylabel("doors with at least k observations")
    ax.set_title("Figure 8: observations per door after the last interval")
    ax.grid(alpha=0.3)
    ax.legend(fontsize="small")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "fig8.png"), dpi=120)
    plt.close(fig)
    write_csv(os.path.join(out, "fig8.csv"), ["algorithm", "k", "trials", "doors_mean", "doors_std"], rows8)


# ---------------------------------------------------------------- claims


def first_separation(data, better, worse, key="model_error"):
    """First interval at which `better`'s mean error is below `worse`'s by more
    than one std: (a) the one-std bands no longer overlap (difference > std_b +
    std_w), (b) the difference exceeds the larger of the two stds."""
    sb, sw = series(data, better, key), series(data, worse, key)
    bands = larger = None
    for i in sorted(set(sb) & set(sw)):
        d = sw[i][0] - sb[i][0]
        if larger is None and d > max(sb[i][1], sw[i][1]):
            larger = i
        if bands is None and d > sb[i][1] + sw[i][1]:
            bands = i
    return bands, larger


def fmt(x, digits=3):
    if x is None or (isinstance(x, float) and math.isnan(x)):
        return "n/a"
    return f"{x:.{digits}f}"


def pm(m_s, digits=3):
    return f"{fmt(m_s[0], digits)} ± {fmt(m_s[1], digits)}"


def eq4_limits(doors=20000, step=0.05, seed=12345):
    """What Eq. 4 reaches with unlimited, evenly spread observations over
    [0, 30]: the prior's 0.5 vanishes and the estimate at minute t is the truth
    smoothed by the kernel exp(-d^2/50) cut at |d| <= 10 (and at the
    interval's ends). For random Eq. 3 doors (numpy generator, fixed seed),
    returns (floor, ceiling):
    - floor: the mean |estimate - truth| over whole minutes 0..30, an error
      that no amount of data removes (Figure 6);
    - ceiling: the Section 6.3.2 test scored by that estimate (one random
      window of 5 to 30 minutes per door, drawn as the simulation draws them;
      the estimate's best whole minute, the earliest on ties, against the
      truth's), the success rate Eq. 4 reaches with all the data in the world
      (Figure 7)."""
    rng = np.random.default_rng(seed)
    a = rng.uniform(0.75, 1.0, doors)[:, None]
    mu = rng.uniform(0.0, 30.0, doors)[:, None]
    sg = rng.uniform(2.0, 17.0, doors)[:, None]
    s = np.arange(0.0, 30.0 + step / 2, step)  # sample times
    minutes = np.arange(31)
    d = s[:, None] - minutes[None, :]
    k = np.where(np.abs(d) <= 10.0, np.exp(-(d**2) / 50.0), 0.0)
    k /= k.sum(axis=0, keepdims=True)
    est = (a * np.exp(-((s[None, :] - mu) ** 2) / (2 * sg**2))) @ k  # doors x minutes
    truth = a * np.exp(-((minutes[None, :] - mu) ** 2) / (2 * sg**2))
    floor = float(np.abs(est - truth).mean())
    length = rng.uniform(5.0, 30.0, doors)
    opening = rng.uniform(0.0, 1.0, doors) * (30.0 - length)
    inside = (minutes[None, :] >= np.ceil(opening)[:, None]) & (minutes[None, :] <= (opening + length)[:, None])
    chosen = np.where(inside, est, -1.0).argmax(axis=1)
    best = np.where(inside, truth, -1.0).max(axis=1)
    ceiling = float(truth[np.arange(doors), chosen].sum() / best.sum())
    return floor, ceiling


def gini(counts):
    c = np.sort(np.asarray(counts, dtype=float))
    if c.sum() == 0:
        return float("nan")
    n = c.size
    return float((2 * np.arange(1, n + 1) - n - 1).dot(c) / (n * c.sum()))


def readme(data, order, run, out, total_start, source):
    present = [a for a in PAPER_ORDER if a in data]
    trials = max(len(data[a]) for a in order)
    intervals = max(max(r) for a in order for r in data[a].values())
    last = intervals
    err = {a: series(data, a, "model_error") for a in order}
    suc = {a: series(data, a, "success_rate") for a in order}
    last_test = max((i for a in order for i in suc[a]), default=None)
    rejected = sum(r["rejected"] for a in order for t in data[a].values() for r in t.values())
    no_sched = sum(r["no_schedule"] for a in order for t in data[a].values() for r in t.values())
    records = sum(len(t) for a in order for t in data[a].values())
    floor, ceiling = eq4_limits()
    L = []
    add = L.append
    add("# The paper's Section 6, reproduced")
    add("")
    add(f"Generated by `scripts/paper_figures.py` from `{source}` (schema "
        f"`{SCHEMA}`, docs/simulation.md); every number below is computed from that file "
        "or from `run.json`. Do not edit by hand: rerun `./scripts/reproduce-paper.sh`.")
    add("")
    full = trials == 30 and intervals == 100 and all(a in data for a in PAPER_ORDER)
    if not full:
        add(f"**Reduced run**: {trials} trials x {intervals} intervals, algorithms "
            f"{', '.join(order)} (the paper: 30 x 100, the five algorithms).")
        add("")
    add("## Run")
    add("")
    add(f"- records: {records} ({trials} trials x {len(order)} algorithms x {intervals} intervals)")
    add(f"- schedules rejected by the checker: **{rejected}**; solves without a schedule: **{no_sched}**")
    if run:
        add(f"- command: `{run.get('command', '?')}`")
        add(f"- commit: `{run.get('commit', '?')}`" + (" (with uncommitted changes)" if run.get("dirty_tree") else ""))
        add(f"- machine: {run.get('nproc', '?')} cores ({run.get('cpu', '?')}), {run.get('threads', '?')} threads")
        sim_s = run.get("simulate_wall_s")
        add(f"- wall time of `exsched simulate`: **{fmt(sim_s, 1)} s**"
            + (f"; build: {fmt(run.get('build_wall_s'), 1)} s" if run.get("build_wall_s") else " (existing build)"))
        if total_start:
            add("- wall time of the whole reproduction (build, simulation, figures, this README): @TOTAL@")
    add("")

    # ---- the claims
    add("## The paper's claims beside ours")
    add("")
    add("| paper (Section 6.3) | measured here | agrees |")
    add("|---|---|---|")
    final_order = sorted(present, key=lambda a: err[a][last][0])
    ok_order = final_order == present
    add(f"| Model error (Fig. 6), best to worst: {', '.join(present)} | after interval {last}: "
        + ", ".join(f"{a} {fmt(err[a][last][0])}" for a in final_order)
        + f" | {'yes' if ok_order else 'no'} |")
    both = [i for i in err[present[0]] if all(i in err[a] for a in present)]
    same = [i for i in both if sorted(present, key=lambda a, i=i: err[a][i][0]) == present]
    add(f"| (the same order throughout) | the paper's order holds after {len(same)} of {len(both)} intervals"
        + (f" (every one from interval {min(i for i in both if all(j in same for j in both if j >= i))})"
           if same and both[-1] in same else "") + " | — |")
    claims = {}
    for better, worse, within in (("informed", "uninformed", 15), ("uninformed", "random", 5)):
        if better in data and worse in data:
            bands, larger = first_separation(data, better, worse)
            claims[(better, worse)] = (bands, larger)
            gap = {i: err[worse][i][0] - err[better][i][0] for i in (within, 50, last) if i in err[better]}
            agrees = "yes" if bands is not None and bands <= within else (
                "partly" if larger is not None and larger <= within else "no")
            add(f"| {better} beats {worse} by more than one std within {within} intervals | "
                f"first interval where the one-std bands separate: {bands if bands else 'never'}; "
                f"where the difference exceeds the larger std: {larger if larger else 'never'}; "
                f"difference of the means " + ", ".join(f"{fmt(v)} at {i}" for i, v in gap.items())
                + f" | {agrees} |")
    if "informed" in data and "uninformed" in data:
        marks = [i for i in (15, 50, last) if i in err["informed"] and i in err["uninformed"]]
        gap = [err["uninformed"][i][0] - err["informed"][i][0] for i in marks]
        excess = [(err["uninformed"][i][0] - floor) / (err["informed"][i][0] - floor) for i in marks]
        grows = all(x < y for x, y in zip(gap, gap[1:]))
        add("| the informed-uninformed gap continues to grow with further exploration | difference of the "
            "mean errors " + ", ".join(f"{fmt(g)} at {i}" for g, i in zip(gap, marks))
            + "; uninformed's excess over the Eq. 4 floor divided by informed's: "
            + ", ".join(f"{fmt(x, 2)} at {i}" for x, i in zip(excess, marks))
            + f" | {'yes' if grows else 'no (absolute); see the analysis'} |")
    if "informed" in data and last_test is not None and last_test in suc["informed"]:
        s = suc["informed"][last_test]
        add(f"| informed reaches over 97% of the optimal success rate after 100 intervals (Fig. 7) | "
            f"{pm(s)} after interval {last_test} (min over trials "
            f"{fmt(min(t[last_test]['success_rate'] for t in data['informed'].values()))}); Eq. 4's ceiling "
            f"with unlimited data: {fmt(ceiling)} | "
            f"{'yes' if s[0] >= 0.97 else 'no'} |")
    if last_test is not None:
        test_order = sorted(present, key=lambda a: -suc[a][last_test][0])
        add(f"| success rates rank in the same order as the model errors (Fig. 7) | after interval {last_test}: "
            + ", ".join(f"{a} {fmt(suc[a][last_test][0])}" for a in test_order)
            + f" | {'yes' if test_order == present else 'no'} |")
    obs = {}
    for a in order:
        pt = fig8_series(data, a)
        if pt:
            obs[a] = (mean_std([sum(c) for c in pt]), mean_std([gini(c) for c in pt]),
                      mean_std([sum(1 for x in c if x == 0) for c in pt]))
    if "informed" in obs and "uninformed" in obs:
        tg = [a for a in ("informed", "uninformed") if a in obs]
        others = [a for a in present if a in obs and a not in tg]
        more = all(obs[t][0][0] > obs[o][0][0] for t in tg for o in others)
        add("| both hill-climbing variants acquire considerably more observations (Fig. 8) | "
            "observations per trial: " + ", ".join(f"{a} {fmt(obs[a][0][0], 0)}" for a in present if a in obs)
            + f" | {'yes' if more else 'no'} |")
        even = obs["informed"][1][0] < obs["uninformed"][1][0]
        add("| informed spreads its observations more evenly over the doors than uninformed (Fig. 8) | "
            f"Gini coefficient of the per-door counts: informed {pm(obs['informed'][1])}, uninformed "
            f"{pm(obs['uninformed'][1])}; doors never observed: informed {fmt(obs['informed'][2][0], 1)}, "
            f"uninformed {fmt(obs['uninformed'][2][0], 1)} | {'yes' if even else 'no'} |")
    add(f"| every schedule is valid (ours) | checker rejections: {rejected} of {records} | "
        f"{'yes' if rejected == 0 and no_sched == 0 else 'no'} |")
    add("")

    # ---- per-algorithm table
    add("## Numbers per algorithm (mean ± one std over trials)")
    add("")
    marks = [i for i in (1, 5, 10, 15, 25, 50, last) if i <= last]
    marks = sorted(set(marks))
    add("| algorithm | " + " | ".join(f"error after {i}" for i in marks) + " | success after "
        + f"{last_test} | observations | doors never seen |")
    add("|---|" + "---|" * (len(marks) + 3))
    for a in order:
        row = [label(a)] + [pm(err[a][i]) if i in err[a] else "n/a" for i in marks]
        row.append(pm(suc[a][last_test]) if last_test in suc[a] else "n/a")
        row.append(pm(obs[a][0], 0) if a in obs else "n/a")
        row.append(pm(obs[a][2], 1) if a in obs else "n/a")
        add("| " + " | ".join(row) + " |")
    add("")
    add("![Figure 6](fig6.png)")
    add("")
    add("![Figure 7](fig7.png)")
    add("")
    add("![Figure 8](fig8.png)")
    add("")
    add("CSVs: `fig6.csv`, `fig7.csv` (algorithm, interval, trials, mean, std), `fig8.csv` (algorithm, k, "
        "trials, doors_mean, doors_std).")
    add("")

    # ---- analysis (prose; every number is generated)
    add("## Analysis")
    add("")
    for para in analysis(data, order, present, err, suc, obs, claims, last, last_test, floor, ceiling):
        add(para)
        add("")
    add("**Other learners.** Eq. 4 against maximum-likelihood learners (an Eq. 3 fit and a penalised "
        "logistic spline) on the Eq. 3 truth and on a two-bump truth: `learners/README.md`, written by "
        "`scripts/learner_figures.py` in the same reproduction.")
    text = "\n".join(L).rstrip() + "\n"
    if total_start:
        text = text.replace("@TOTAL@", f"**{fmt(time.time() - total_start, 1)} s**")
    with open(os.path.join(out, "README.md"), "w", encoding="utf-8") as f:
        f.write(text)


def spread_text(data):
    """Per-door counts of informed and uninformed: the mean over trials of the
    minimum, median and maximum, and what they say about evenness."""
    q = {}
    for a in ("informed", "uninformed"):
        pt = fig8_series(data, a)
        q[a] = [mean_std([float(np.percentile(c, p)) for c in pt])[0] for p in (0, 50, 100)]
    txt = ("Observations per door, minimum / median / maximum (means over trials): "
           + ", ".join(f"{a} {fmt(v[0], 0)} / {fmt(v[1], 0)} / {fmt(v[2], 0)}" for a, v in q.items()) + ". ")
    if q["informed"][0] > q["uninformed"][0] and q["informed"][2] < q["uninformed"][2]:
        txt += ("The informed robot has the higher minimum and the lower maximum: the more even "
                "distribution the paper describes.")
    else:
        txt += "The informed distribution is not both higher at the bottom and lower at the top here."
    return txt


def analysis(data, order, present, err, suc, obs, claims, last, last_test, floor, ceiling):
    """Paragraphs of analysis. The wording is fixed; every number is computed."""
    P = []
    best_alg = min(order, key=lambda a: err[a][last][0])
    best = err[best_alg][last][0]
    if "no-learning" in err:
        nl = err["no-learning"][last][0]
        P.append(f"**Error floor.** Eq. 4 cannot reach zero error. With unlimited, evenly spread "
                 f"observations its estimate is the truth smoothed by a Gaussian kernel of standard deviation "
                 f"5 minutes cut at 10 minutes; for random Eq. 3 doors (sigma as small as 2) that alone leaves a "
                 f"mean error of {fmt(floor)} (`eq4_limits` in this script). The constant 0.5 scores "
                 f"{fmt(nl)}. The learnable range is therefore {fmt(nl)} down to about {fmt(floor)}, and after "
                 f"{last} intervals the best algorithm ({best_alg}) is at {fmt(best)}, {fmt(best - floor)} above "
                 f"the floor. The paper's Figure 6 carries the same smoothing bias (same Eq. 3 ranges, same "
                 f"Eq. 4); beyond it, absolute error values depend on the building and its routes, which the "
                 f"paper does not give in full (docs/office.md describes ours).")
    if ("informed", "uninformed") in claims:
        bands, larger = claims[("informed", "uninformed")]
        gi = {i: err["uninformed"][i][0] - err["informed"][i][0] for i in (15, 50, last) if i in err["informed"]}
        ex = {i: (err["uninformed"][i][0] - floor) / (err["informed"][i][0] - floor) for i in gi}
        txt = ("**Informed against uninformed.** The informed reward (Eq. 5) pays most for doors and minutes "
               "with few observations, the uniform one the same for every traversal. ")
        txt += (f"The informed error falls below the uninformed one by more than the sum of the two standard "
                f"deviations from interval {bands} on" if bands else
                "The one-std bands of the two never separate in this run")
        txt += (f" (by more than the larger of the two from interval {larger})" if larger else "")
        txt += "; the paper reports 'within fifteen iterations'. "
        if len(gi) >= 2:
            ks = sorted(gi)
            growing = all(gi[x] < gi[y] for x, y in zip(ks, ks[1:]))
            txt += ("The paper also says the gap keeps growing. Here the difference of the means is "
                    + ", ".join(f"{fmt(gi[i])} after {i}" for i in ks)
                    + (": it grows. " if growing else
                       ": in absolute terms it does not grow, because both curves approach the same floor. ")
                    + "Measured against the floor, the uninformed robot's excess error is "
                    + ", ".join(f"{fmt(ex[i], 2)} times the informed one's after {i}" for i in ks) + ".")
        P.append(txt)
    if ("uninformed", "random") in claims:
        bands, larger = claims[("uninformed", "random")]
        P.append("**Uninformed against random.** The random baseline adds only 4 to 7 tasks to the whole "
                 "interval, while hill-climbing fills every gap; "
                 + (f"the bands separate from interval {bands}" if bands else "the bands never separate")
                 + (f" (difference above the larger std from interval {larger})" if larger else "")
                 + "; the paper reports 'within five iterations'.")
    if last_test is not None and "informed" in suc and last_test in suc["informed"]:
        inf = suc["informed"][last_test][0]
        learners = [a for a in present if a != "no-learning"]
        lo = min(learners, key=lambda a: suc[a][last_test][0])
        txt = (f"**Success rate.** After interval {last_test} the informed model earns {fmt(inf)} of the "
               f"optimal expected reward (the paper: over 0.97). Eq. 4 itself limits this: with unlimited, "
               f"evenly spread data its smoothed estimate would score {fmt(ceiling)} on the same test "
               f"(`eq4_limits`), so the informed robot has closed "
               f"{fmt((inf - suc[lo][last_test][0]) / (ceiling - suc[lo][last_test][0]) * 100, 0)}% of the way "
               f"from {lo} ({fmt(suc[lo][last_test][0])}) to that ceiling; its last tests: "
               + ", ".join(f"{fmt(suc['informed'][i][0])} after {i}" for i in sorted(suc["informed"])[-3:])
               + ". ")
        if lo in err:
            rel_err = err[lo][last][0] / err["informed"][last][0] - 1
            rel_suc = 1 - suc[lo][last_test][0] / inf
            txt += (f"As in the paper, the differences are smaller than those of the model errors: {lo}'s "
                    f"error is {fmt(rel_err * 100, 0)}% above informed's, its success rate only "
                    f"{fmt(rel_suc * 100, 1)}% below. ")
        if "no-learning" in suc and last_test in suc["no-learning"]:
            txt += (f"The constant model scores {fmt(suc['no-learning'][last_test][0])}: it takes the first "
                    f"whole minute of every window.")
        P.append(txt)
    if obs:
        P.append("**Observations.** Figure 8 counts every stored observation, travelling included "
                 "(the paper's robot also learns while passing doors): "
                 + ", ".join(f"{a} {fmt(obs[a][0][0], 0)}" for a in order if a in obs)
                 + " per trial. The no-learning robot's counts are the doors it passed and did not use. "
                 + (spread_text(data) if "informed" in obs and "uninformed" in obs else ""))
    extras = [a for a in order if a not in PAPER_ORDER]
    if extras and "informed" in data:
        def explore_reward(a):
            return mean_std([sum(r["objective"]["exploration_reward"] for r in t.values()) / len(t)
                             for t in data[a].values()])[0]
        base = ("informed", explore_reward("informed"))
        rows = []
        for a in extras:
            backend = next(iter(next(iter(data[a].values())).values()))["backend"]
            reward = next(iter(next(iter(data[a].values())).values()))["reward"]
            txt = (f"{a} (backend `{backend}`, {reward} reward): error {fmt(err[a][last][0])} after {last}, "
                   f"success {fmt(suc[a][last_test][0]) if last_test in suc.get(a, {}) else 'n/a'}, "
                   f"{fmt(obs[a][0][0], 0) if a in obs else 'n/a'} observations, exploration reward "
                   f"{fmt(explore_reward(a), 2)} per interval")
            rows.append(txt)
        P.append("**Beyond the paper.** Other gap backends in place of Algorithm 1, on the same worlds "
                 "(common random numbers): " + "; ".join(rows)
                 + f". Informed hill-climbing for comparison: error {fmt(err['informed'][last][0])}, success "
                 + (f"{fmt(suc['informed'][last_test][0])}, " if last_test in suc["informed"] else "n/a, ")
                 + f"{fmt(obs['informed'][0][0], 0) if 'informed' in obs else 'n/a'} observations, "
                 f"exploration reward {fmt(base[1], 2)} per interval (the checker's recomputed objective)."
                 + "".join(f" {a} reaches the paper's 97% success rate ({fmt(suc[a][last_test][0])}) where "
                           f"Algorithm 1 does not: with the same Eq. 4 and Eq. 5, better exploration schedules "
                           f"close part of the gap." for a in extras
                           if last_test in suc.get(a, {}) and last_test in suc["informed"]
                           and suc[a][last_test][0] >= 0.97 > suc["informed"][last_test][0]))
    return P


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("results")
    ap.add_argument("--run", help="run.json written by scripts/reproduce-paper.sh")
    ap.add_argument("--out", help="output folder (default: the results file's folder)")
    ap.add_argument("--total-start", type=float, help="epoch seconds at which the reproduction started")
    args = ap.parse_args()
    out = args.out or os.path.dirname(os.path.abspath(args.results))
    os.makedirs(out, exist_ok=True)
    data, order = load(args.results)
    order = [a for a in PAPER_ORDER if a in data] + [a for a in order if a not in PAPER_ORDER]
    run = None
    if args.run:
        try:
            with open(args.run, encoding="utf-8") as f:
                run = json.load(f)
        except (OSError, json.JSONDecodeError) as e:
            fail(f"{args.run}: {e}")
    make_figures(data, order, out)
    readme(data, order, run, out, args.total_start, os.path.basename(args.results))
    print(f"paper_figures: wrote fig6/7/8 .png/.csv and README.md in {out}")


if __name__ == "__main__":
    main()
