#!/usr/bin/python3
"""Beyond the paper: the door learners (docs/learning.md) on the Eq. 3 truth
and on the two-bump truth, from the JSON Lines of `exsched simulate` alone.

    /usr/bin/python3 scripts/learner_figures.py RUN.json [--out DIR]

RUN.json (written by scripts/reproduce-paper.sh) lists the runs: for each, the
command, its results file (JSON Lines, maybe gzipped; one learner, one truth,
the algorithms informed and uninformed) and its wall time. Writes into DIR
(default: the folder of RUN.json):
  learners_error.png    model error after each interval, per truth
  learners_success.png  success rate of the 500-request test, per truth
  learners.csv          the table below (truth, learner, algorithm, ...)
  README.md             the table, the targets and the runs, generated from
                        the data (every number in it is computed here)
Standard deviations are over trials (sample std, ddof = 1).
"""
import csv
import os
import time

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import simrecords  # noqa: E402
from simrecords import last_values, mean_std  # noqa: E402

LEARNERS = ["kernel", "gaussian", "spline"]
TRUTHS = ["eq3", "two-bump"]
ALGORITHMS = ["informed", "uninformed"]
COLORS = {"kernel": "tab:blue", "gaussian": "tab:red", "spline": "tab:green"}
TRUTH_TEXT = {"eq3": "Eq. 3 truth (the paper's)", "two-bump": "two-bump truth"}
KERNEL_FLOOR = 0.062  # results/paper/README.md: Eq. 4's error with unlimited data (eq4_limits)


def plot(data, key, ylabel, title, path, marker=None):
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.5), sharey=True)
    for ax, truth in zip(axes, TRUTHS):
        for learner in LEARNERS:
            for alg in ALGORITHMS:
                trials = data.get((truth, learner, alg))
                if not trials:
                    continue
                simrecords.band(ax, trials, key, COLORS[learner], f"{learner}, {alg}",
                                "-" if alg == "informed" else "--", marker)
        ax.set_title(TRUTH_TEXT[truth])
        ax.set_xlabel("interval")
        ax.grid(alpha=0.3)
        ax.legend(fontsize="small")
    axes[0].set_ylabel(ylabel)
    if key == "model_error":
        axes[0].set_ylim(bottom=0)
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def eq3_prior_mean(minutes=30):
    """The gaussian learner's prior mean curve at minutes 0..minutes, for Eq. 3's
    box (a in [0.75, 1], mu in [0, 30], sigma in [2, 17]): E[a] times the mean
    over the box of the bump, the mu integral by erf, the sigma integral by the
    midpoint rule on 400 cells. The C++ eq3_prior_mean computes the same; a
    test (tests/office/learners_test.cpp) holds the two equal."""
    import numpy as np
    from scipy.special import erf

    t = np.arange(minutes + 1.0)
    sig = 2.0 + (np.arange(400) + 0.5) * 15.0 / 400
    k = sig[:, None] * np.sqrt(2.0)
    return 0.875 * (sig[:, None] * np.sqrt(np.pi / 2) * (erf((30.0 - t[None, :]) / k)
                                                         - erf((0.0 - t[None, :]) / k)) / 30.0).mean(axis=0)


def eq3_limits(door_counts, minute_counts, seed=12345, repeats=1, requests_per_door=50):
    """What a learner of Eq. 3's family can reach from as many observations per
    door, spread over the minutes, as a run gave the robot: the run's per-door
    counts (`door_counts`, each used `repeats` times) and its observations per
    minute (`minute_counts`, the share of each minute; uniform inside it).
    Synthetic doors (numpy generator, fixed seed): truths uniform in Eq. 3's
    box, observations drawn from them, then two estimates per door:
    - mle: the maximum of the gaussian learner's objective (docs/learning.md:
      the likelihood plus its 0.5 pseudo-observations at the prior mean
      curve), from the best point of a grid (a 6, mu 61, sigma 31 values)
      refined by L-BFGS-B in the box;
    - bayes: the posterior mean curve under the uniform prior on the box
      (the distribution the truths are drawn from; the likelihood alone),
      by quadrature on the same grid.
    Each is scored as the simulation scores a learner: the mean |estimate -
    truth| over whole minutes 0..30 and the Section 6.3.2 test
    (`requests_per_door` windows of 5 to 30 minutes per door, the estimate's
    best whole minute, the earliest on ties, against the truth's best).
    Returns {"mle": (error, success, its standard error over doors), "bayes":
    (the same), "doors": n, "observations_per_door": mean}."""
    import numpy as np
    from scipy.optimize import minimize

    rng = np.random.default_rng(seed)
    counts = np.tile(np.asarray(door_counts, dtype=int), repeats)
    share = np.asarray(minute_counts, dtype=float)
    share /= share.sum()
    minutes = np.arange(31.0)
    lo, hi = np.array([0.75, 0.0, 2.0]), np.array([1.0, 30.0, 17.0])
    grid = np.array(np.meshgrid(np.linspace(0.75, 1, 6), np.linspace(0, 30, 61), np.linspace(2, 17, 31),
                                indexing="ij")).reshape(3, -1).T

    def curve(th, t):  # th: (..., 3) parameters, t: times -> (..., len(t))
        th = np.atleast_2d(th)
        return th[:, 0:1] * np.exp(-((t[None, :] - th[:, 1:2]) ** 2) / (2 * th[:, 2:3] ** 2))

    prior = eq3_prior_mean()
    w_prior = 0.5 / 31.0
    grid_m = curve(grid, minutes)

    def loglik(pt, y):  # pt: (k, n) at the observations
        pt = np.clip(pt, 1e-9, 1 - 1e-9)
        return (y * np.log(pt) + (1 - y) * np.log1p(-pt)).sum(axis=1)

    def objective(pt, pm, y):  # the gaussian learner's: the likelihood and its pseudo-observations at the minutes
        pm = np.clip(pm, 1e-9, 1 - 1e-9)
        return loglik(pt, y) + w_prior * (prior * np.log(pm) + (1 - prior) * np.log1p(-pm)).sum(axis=1)

    err = {"mle": [], "bayes": []}
    got = {"mle": [], "bayes": []}  # per door: the test's reward and the best possible
    best = []
    for n in counts:
        truth = lo + rng.random(3) * (hi - lo)
        t = rng.choice(share.size, size=n, p=share) + rng.random(n)
        y = (rng.random(n) < curve(truth, t)[0]).astype(float)
        at_t = curve(grid, t)
        obj = objective(at_t, grid_m, y)
        r = minimize(lambda th: -objective(curve(th, t), curve(th, minutes), y)[0], grid[obj.argmax()],
                     method="L-BFGS-B", bounds=list(zip(lo, hi)))
        mle = curve(r.x if r.fun <= -obj.max() else grid[obj.argmax()], minutes)[0]
        ll = loglik(at_t, y)  # the posterior under the uniform prior: the likelihood alone
        post = np.exp(ll - ll.max())
        bayes = post @ grid_m / post.sum()
        true_m = curve(truth, minutes)[0]
        for name, est in (("mle", mle), ("bayes", bayes)):
            err[name].append(np.abs(est - true_m).mean())
        length = rng.uniform(5.0, 30.0, requests_per_door)
        opening = rng.uniform(0.0, 1.0, requests_per_door) * (30.0 - length)
        inside = (minutes[None, :] >= np.ceil(opening)[:, None]) & (minutes[None, :] <= (opening + length)[:, None])
        best.append(np.where(inside, true_m, -1.0).max(axis=1).sum())
        for name, est in (("mle", mle), ("bayes", bayes)):
            got[name].append(true_m[np.where(inside, est, -1.0).argmax(axis=1)].sum())

    def ratio(g):  # sum g / sum best, and its standard error over doors (delta method)
        g, b = np.asarray(g), np.asarray(best)
        r = g.sum() / b.sum()
        return float(r), float(np.std(g - r * b, ddof=1) / np.sqrt(g.size) / b.mean())

    out = {k: (float(np.mean(err[k])),) + ratio(got[k]) for k in err}
    out["doors"] = int(counts.size)
    out["observations_per_door"] = float(counts.mean())
    return out


def fmt(m_s, digits=3):
    m, s = m_s
    return f"{m:.{digits}f} ± {s:.{digits}f}"


def observation_counts(data, key):
    """Over the trials of `key` in data, the observations per door (every
    trial's doors, one after the other) and per minute (summed), from each
    trial's last record; None when a trial has none."""
    doors, minutes = [], None
    for recs in (data.get(key) or {}).values():
        r = recs[max(recs)]
        if not r.get("door_observations") or not r.get("minute_observations"):
            return None
        doors += r["door_observations"]
        m = r["minute_observations"]
        minutes = m if minutes is None else [x + y for x, y in zip(minutes, m)]
    return (doors, minutes) if doors and sum(minutes) > 0 else None


def main():
    started = time.time()
    run, out, data = simrecords.load_runs("learner_figures", __doc__, lambda r: (r["truth"], r["learner"], r["algorithm"]), required=("learner", "truth"))

    plot(data, "model_error", "mean |learned - true| probability",
         "Model error per learner (mean over trials, band: one std; dashed: uninformed)",
         os.path.join(out, "learners_error.png"))
    plot(data, "success_rate", "reward / optimal reward",
         "Request success rate relative to optimal per learner (dashed: uninformed)",
         os.path.join(out, "learners_success.png"), marker="o")

    rows, table = [], {}
    for truth in TRUTHS:
        for learner in LEARNERS:
            for alg in ALGORITHMS:
                trials = data.get((truth, learner, alg))
                if not trials:
                    continue
                intervals = max(max(recs) for recs in trials.values())
                err = mean_std(last_values(trials, "model_error"))
                suc = mean_std(last_values(trials, "success_rate"))
                obs = mean_std(last_values(trials, "observations"))
                rejected = sum(r["rejected"] for recs in trials.values() for r in recs.values())
                table[(truth, learner, alg)] = (err, suc)
                rows.append([truth, learner, alg, len(trials), intervals, err[0], err[1], suc[0], suc[1], obs[0],
                             rejected])
    with open(os.path.join(out, "learners.csv"), "w", newline="", encoding="utf-8") as f:
        w = csv.writer(f)
        w.writerow(["truth", "learner", "algorithm", "trials", "intervals", "error_mean", "error_std",
                    "success_mean", "success_std", "observations_mean", "rejected"])
        for r in rows:
            w.writerow([f"{x:.6g}" if isinstance(x, float) else x for x in r])

    L = ["# Beyond the paper: door learners on two truths", ""]
    L += simrecords.generated_by("learner_figures", "reproduce-paper.sh", "docs/learning.md describes the learners.")
    trials_used = sorted({r[3] for r in rows})
    L += [f"- trials per run: {', '.join(map(str, trials_used))} (the paper's figures in `../` use 30; "
          f"the learner runs use `LEARNER_TRIALS` to keep the whole reproduction within 10 minutes on 2 cores)",
          f"- intervals: {', '.join(sorted({str(r[4]) for r in rows}))}; seed {run.get('seed')}; "
          f"threads {run.get('threads')}; " + simrecords.commit_of(run),
          f"- machine: {run.get('nproc')} cores ({run.get('cpu')})",
          f"- schedules rejected by the checker: **{sum(r[10] for r in rows)}**",
          f"- wall time of the learner runs: **{sum(r['wall_s'] for r in run['runs']):.1f} s**; "
          f"of the reproduction up to here (build, the paper's runs and figures, these runs and figures): "
          "**@TOTAL@**", ""]
    L += ["## After the last interval (mean ± one std over trials)", "",
          "| truth | learner | algorithm | trials | model error | success rate | observations |",
          "|---|---|---|---|---|---|---|"]
    for r in rows:
        L.append(f"| {r[0]} | {r[1]} | {r[2]} | {r[3]} | {r[5]:.4f} ± {r[6]:.4f} | {r[7]:.4f} ± {r[8]:.4f} | "
                 f"{r[9]:.0f} |")
    L += ["", "![model error](learners_error.png)", "", "![success rate](learners_success.png)", "",
          "CSV: `learners.csv`.", "", "## Targets", ""]

    def get(truth, learner, alg):
        return table.get((truth, learner, alg))

    g = get("eq3", "gaussian", "informed")
    if g:
        (e, _), (s, _) = g
        L.append(f"- gaussian on the Eq. 3 truth, informed: model error {e:.4f} "
                 f"({'below' if e < KERNEL_FLOOR else 'not below'} Eq. 4's floor {KERNEL_FLOOR}), "
                 f"success rate {s:.4f} ({'at least' if s >= 0.99 else 'below'} 0.99).")
    counts = observation_counts(data, ("eq3", "gaussian", "informed"))
    if g and counts:
        lim = eq3_limits(*counts)
        L.append(f"  - What Eq. 3's family can reach from as many observations per door "
                 f"({lim['observations_per_door']:.1f} on average) and minute as this run gave "
                 f"(`eq3_limits`: {lim['doors']} synthetic doors, one per door of every trial): the learner's "
                 f"maximum-likelihood fit, model "
                 f"error {lim['mle'][0]:.4f} and success rate {lim['mle'][1]:.4f} ± {lim['mle'][2]:.4f} "
                 f"(one standard error over doors); the Bayes posterior mean under Eq. 3's uniform box, "
                 f"{lim['bayes'][0]:.4f} and {lim['bayes'][1]:.4f} ± {lim['bayes'][2]:.4f}. The simulated "
                 f"learner's error is {e - lim['mle'][0]:+.4f}"
                 + (f" and its success rate {s - lim['mle'][1]:+.4f}" if s == s else "") +
                 f" from that fit's: with this much data, 0.99 is "
                 + ("within two standard errors of" if abs(lim['mle'][1] - 0.99) <= 2 * lim['mle'][2]
                    else "above" if lim['mle'][1] < 0.99 else "below") +
                 " what maximum likelihood in Eq. 3's family reaches (synthetic doors: observation times "
                 "independent and uniform within each minute, a kinder spread than a robot's passes).")
    gu = get("eq3", "gaussian", "uninformed")
    if gu:
        (e, _), (s, _) = gu
        L.append(f"- gaussian on the Eq. 3 truth, uninformed: model error {e:.4f}, success rate {s:.4f}.")
    for truth in TRUTHS:
        for alg in ALGORITHMS:
            k, sp = get(truth, "kernel", alg), get(truth, "spline", alg)
            if k and sp:
                verdict = "lower than" if sp[0][0] < k[0][0] else "NOT lower than"
                L.append(f"- spline on the {TRUTH_TEXT[truth]}, {alg}: model error {sp[0][0]:.4f}, {verdict} "
                         f"kernel's {k[0][0]:.4f}.")
    gk = get("two-bump", "gaussian", "informed"), get("two-bump", "kernel", "informed")
    if all(gk):
        L += ["", f"On the two-bump truth the Gaussian learner's knowledge of Eq. 3 is wrong: its informed "
                  f"error is {gk[0][0][0]:.4f} against kernel's {gk[1][0][0]:.4f} (success "
                  f"{gk[0][1][0]:.4f} against {gk[1][1][0]:.4f})."]
        best = min((l for l in LEARNERS if get("two-bump", l, "informed")),
                   key=lambda l: get("two-bump", l, "informed")[0][0])
        L.append(f"The learner with the lowest informed error on the two-bump truth: {best}.")
    L = simrecords.with_total(L, run, started)
    simrecords.write_readme("learner_figures", out, L, run, "learners_error.png, learners_success.png, learners.csv")


if __name__ == "__main__":
    main()
