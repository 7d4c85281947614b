#!/usr/bin/python3
"""Plots from exsched bench results (JSON Lines only; no C++ involved).

    /usr/bin/python3 scripts/plots.py RESULTS.jsonl [MORE.jsonl ...] [--out DIR]

Writes into DIR (default: a "plots" folder next to the first results file):
  profile.png         Dolan-More performance profiles, one panel per family. The
                      measure is the ratio of the best mean value on an instance
                      to the backend's (maximised objectives; inverted for
                      minimised ones) on the family's *deciding objective*: the
                      first objective, in priority order, on which the backends
                      differ somewhere. A backend without a valid schedule on an
                      instance has ratio infinity there.
  time_to_target.png  share of jobs whose anytime trajectory reaches the target
                      (the best final trajectory value of any backend on the
                      instance) within t seconds.
  latency.png         solve time against instance size (visits), log-log.
  anytime.png         mean of value(t) / target over each family's jobs.
  scaling.png         per backend against instance size (visits), one row per
                      family: the median solve time (log-log; killed or failed
                      jobs at their wall time) and the mean quality, the first
                      objective over the best valid value of any backend on
                      the instance (0 without a valid schedule).
Needs matplotlib (Debian's python3-matplotlib, installed by scripts/setup.sh).
"""
import argparse
import collections
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def legend(ax):
    if ax.get_legend_handles_labels()[0]:
        ax.legend(fontsize="small")
    else:
        ax.text(0.5, 0.5, "no data", ha="center", va="center", transform=ax.transAxes)


def read_records(paths):
    recs, seen = [], set()
    for path in paths:
        with open(path, encoding="utf-8") as f:
            data = f.read()
        lines = data.split("\n")
        if lines and lines[-1] != "":
            lines = lines[:-1]  # a torn last line: not a record yet
        for n, line in enumerate(lines, 1):
            if not line.strip():
                continue
            try:
                r = json.loads(line)
            except json.JSONDecodeError as e:
                sys.exit(f"plots.py: {path}: line {n}: not JSON ({e})")
            if r.get("format") != "exsched-bench-result" or r.get("job") in seen:
                continue
            seen.add(r["job"])
            recs.append(r)
    return recs


def valid(r):
    return isinstance(r.get("check"), dict) and r["check"].get("valid") is True


def solve_time(r):
    t = r.get("solve_time_s")
    return t if isinstance(t, (int, float)) else r.get("wall_time_s", 0.0)


def by_family(recs):
    fams = collections.OrderedDict()
    for r in recs:
        fams.setdefault(r.get("family", "?"), []).append(r)
    return fams


def labels_of(recs):
    return list(collections.OrderedDict((r.get("label", r.get("backend")), None) for r in recs))


def instance_key(r):
    return (r.get("instance"), r.get("instance_hash"))


def mean_values(recs):
    """{instance: {label: [mean objective values in priority order]}} over valid runs."""
    acc = collections.defaultdict(lambda: collections.defaultdict(list))
    names = None
    for r in recs:
        if valid(r) and r.get("objective"):
            names = names or list(r["objective"].keys())
            acc[instance_key(r)][r.get("label")].append([r["objective"].get(n) for n in names])
    means = {i: {l: [sum(c) / len(c) for c in zip(*vs)] for l, vs in ls.items()} for i, ls in acc.items()}
    return means, names or []


def deciding_objective(means, n_obj):
    for k in range(n_obj):
        for ls in means.values():
            vals = [v[k] for v in ls.values()]
            if vals and max(vals) - min(vals) > 1e-9 * max(1.0, max(abs(x) for x in vals)):
                return k
    return max(n_obj - 1, 0)


def plot_profiles(fams, out):
    fig, axes = plt.subplots(1, len(fams), figsize=(5 * len(fams), 4), squeeze=False)
    for ax, (fam, recs) in zip(axes[0], fams.items()):
        means, names = mean_values(recs)
        labels = labels_of(recs)
        if not names:
            ax.set_title(f"{fam}: no valid schedule")
            continue
        k = deciding_objective(means, len(names))
        senses = next((r.get("senses") for r in recs if r.get("senses")), ["max"] * len(names))
        maximize = senses[k] == "max" if k < len(senses) else True
        instances = sorted({instance_key(r) for r in recs}, key=str)
        ratios = {l: [] for l in labels}
        for inst in instances:
            ls = means.get(inst, {})
            vals = {l: v[k] for l, v in ls.items()}
            if not vals:
                continue
            best = max(vals.values()) if maximize else min(vals.values())
            for l in labels:
                v = vals.get(l)
                if v is None:
                    ratios[l].append(math.inf)
                elif abs(v - best) <= 1e-9 * max(1.0, abs(best)):
                    ratios[l].append(1.0)
                elif maximize:
                    ratios[l].append(best / v if v > 0 and best > 0 else math.inf)
                else:
                    ratios[l].append(v / best if best > 0 and v > 0 else math.inf)
        finite = [x for rs in ratios.values() for x in rs if math.isfinite(x)]
        tau_max = max(finite + [1.0]) * 1.1
        taus = [1.0 + (tau_max - 1.0) * i / 200 for i in range(201)]
        for l, rs in ratios.items():
            if rs:
                ax.step(taus, [sum(1 for x in rs if x <= t) / len(rs) for t in taus], where="post", label=l)
        ax.set_title(f"{fam}: {names[k]} ({'max' if maximize else 'min'})")
        ax.set_xlabel("ratio to the best, tau")
        ax.set_ylabel("share of instances within tau")
        ax.set_ylim(0, 1.05)
        legend(ax)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "profile.png"), dpi=120)
    plt.close(fig)


def trajectory_targets(recs):
    """Per instance: the best final trajectory value of any backend, and whether larger is better."""
    finals = collections.defaultdict(list)
    direction = {}
    for r in recs:
        tr = r.get("trajectory") or []
        if valid(r) and tr:
            finals[instance_key(r)].append(tr[-1][1])
            if len(tr) > 1:
                direction[instance_key(r)] = tr[-1][1] >= tr[0][1]
    return {i: (max(v) if direction.get(i, True) else min(v), direction.get(i, True)) for i, v in finals.items()}


def reach_time(r, target, larger_better):
    for t, v in r.get("trajectory") or []:
        if (v >= target - 1e-9 * max(1.0, abs(target))) if larger_better else (v <= target + 1e-9 * max(1.0, abs(target))):
            return t
    return math.inf


def plot_time_to_target(fams, out):
    fig, axes = plt.subplots(1, len(fams), figsize=(5 * len(fams), 4), squeeze=False)
    for ax, (fam, recs) in zip(axes[0], fams.items()):
        targets = trajectory_targets(recs)
        for l in labels_of(recs):
            mine = [r for r in recs if r.get("label") == l and instance_key(r) in targets]
            if not mine:
                continue
            ts = sorted(reach_time(r, *targets[instance_key(r)]) if valid(r) else math.inf for r in mine)
            xs = [max(t, 1e-6) for t in ts if math.isfinite(t)]
            if xs:
                ax.step(xs, [(i + 1) / len(ts) for i in range(len(xs))], where="post", label=l)
        ax.set_xscale("log")
        ax.set_title(f"{fam}: time to target")
        ax.set_xlabel("seconds")
        ax.set_ylabel("share of jobs at target")
        ax.set_ylim(0, 1.05)
        legend(ax)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "time_to_target.png"), dpi=120)
    plt.close(fig)


def plot_latency(recs, out):
    fig, ax = plt.subplots(figsize=(6, 4.5))
    for l in labels_of(recs):
        pts = sorted((r["visits"], max(solve_time(r), 1e-7)) for r in recs
                     if r.get("label") == l and isinstance(r.get("visits"), int) and r.get("visits") > 0)
        if pts:
            ax.scatter([p[0] for p in pts], [p[1] for p in pts], s=10, alpha=0.5, label=l)
            med = collections.defaultdict(list)
            for n, t in pts:
                med[n].append(t)
            xs = sorted(med)
            ax.plot(xs, [sorted(med[x])[len(med[x]) // 2] for x in xs], linewidth=1)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("visits")
    ax.set_ylabel("solve time (s)")
    ax.set_title("latency against instance size (dots: jobs, lines: medians)")
    legend(ax)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "latency.png"), dpi=120)
    plt.close(fig)


def plot_anytime(fams, out):
    fig, axes = plt.subplots(1, len(fams), figsize=(5 * len(fams), 4), squeeze=False)
    for ax, (fam, recs) in zip(axes[0], fams.items()):
        targets = trajectory_targets(recs)
        horizon = max([solve_time(r) for r in recs] + [1e-3])
        grid = [horizon * 10 ** (-6 + 6 * i / 100) for i in range(101)]
        for l in labels_of(recs):
            mine = [r for r in recs if r.get("label") == l and valid(r) and r.get("trajectory")
                    and instance_key(r) in targets and targets[instance_key(r)][0] != 0]
            if not mine:
                continue
            curve = []
            for t in grid:
                tot = 0.0
                for r in mine:
                    target, larger = targets[instance_key(r)]
                    v = None
                    for tt, vv in r["trajectory"]:
                        if tt <= t:
                            v = vv
                    q = 0.0 if v is None else (v / target if larger else (target / v if v else 0.0))
                    tot += q
                curve.append(tot / len(mine))
            ax.step(grid, curve, where="post", label=l)
        ax.set_xscale("log")
        ax.set_title(f"{fam}: anytime (value / target)")
        ax.set_xlabel("seconds")
        ax.set_ylim(0, 1.05)
        legend(ax)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "anytime.png"), dpi=120)
    plt.close(fig)


def plot_scaling(fams, out):
    fig, axes = plt.subplots(len(fams), 2, figsize=(11, 4 * len(fams)), squeeze=False)
    for (ax_t, ax_q), (fam, recs) in zip(axes, fams.items()):
        sized = [r for r in recs if isinstance(r.get("visits"), int) and r["visits"] > 0]
        senses = next((r.get("senses") for r in sized if r.get("senses")), ["max"])
        maximize = senses[0] != "min"
        best = {}
        for r in sized:
            if valid(r) and r.get("objective"):
                v = next(iter(r["objective"].values()))
                k = instance_key(r)
                if isinstance(v, (int, float)):
                    best[k] = v if k not in best else (max(best[k], v) if maximize else min(best[k], v))
        for l in labels_of(sized):
            mine = [r for r in sized if r.get("label") == l]
            times, quality = collections.defaultdict(list), collections.defaultdict(list)
            for r in mine:
                n = r["visits"]
                times[n].append(max(solve_time(r) if r.get("killed") is None else r.get("wall_time_s", 0.0), 1e-7))
                b = best.get(instance_key(r))
                q = 0.0
                if valid(r) and r.get("objective") and b:
                    v = next(iter(r["objective"].values()))
                    q = v / b if maximize else (b / v if v else 0.0)
                quality[n].append(q)
            xs = sorted(times)
            if not xs:
                continue
            ax_t.plot(xs, [sorted(times[x])[len(times[x]) // 2] for x in xs], marker="o", markersize=3, label=l)
            ax_q.plot(xs, [sum(quality[x]) / len(quality[x]) for x in xs], marker="o", markersize=3, label=l)
        ax_t.set_xscale("log")
        ax_t.set_yscale("log")
        ax_t.set_xlabel("visits")
        ax_t.set_ylabel("median solve time (s)")
        ax_t.set_title(f"{fam}: time against size")
        ax_q.set_xscale("log")
        ax_q.set_xlabel("visits")
        ax_q.set_ylabel("mean value / best value on the instance")
        ax_q.set_ylim(-0.02, 1.05)
        ax_q.set_title(f"{fam}: quality against size")
        legend(ax_t)
        legend(ax_q)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "scaling.png"), dpi=120)
    plt.close(fig)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("results", nargs="+")
    ap.add_argument("--out", help="output folder (default: plots/ next to the first results file)")
    a = ap.parse_args()
    recs = read_records(a.results)
    if not recs:
        sys.exit("plots.py: no records")
    out = a.out or os.path.join(os.path.dirname(os.path.abspath(a.results[0])), "plots")
    os.makedirs(out, exist_ok=True)
    fams = by_family(recs)
    plot_profiles(fams, out)
    plot_time_to_target(fams, out)
    plot_latency(recs, out)
    plot_anytime(fams, out)
    plot_scaling(fams, out)
    print(f"plots.py: {len(recs)} records -> {out}/{{profile,time_to_target,latency,anytime,scaling}}.png")


if __name__ == "__main__":
    main()
