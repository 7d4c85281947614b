#!/usr/bin/python3
"""Beyond the paper: the Section 6 experiment with teams of 1, 2 and 3 robots,
from the JSON Lines of `exsched simulate --robots M` alone.

    /usr/bin/python3 scripts/team_figures.py RUN.json [--out DIR]

RUN.json (written by scripts/team-simulation.sh) lists the runs: for each, the
command, its results file (JSON Lines, maybe gzipped; one team size, several
algorithms) and its wall time. Writes into DIR (default: the folder of RUN.json):
  team_error.png    model error after each interval, per algorithm, one curve per team size
  team_success.png  success rate of the request test, the same way
  team_minutes.png  share of the stored observations per minute of the interval
  team.csv          the table below (robots, algorithm, ...)
  README.md         the table and the comparisons, generated from the data
                    (every number in it is computed here)
Standard deviations are over trials (sample std, ddof = 1).
"""
import csv
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import simrecords  # noqa: E402
from simrecords import last_values, mean_std, series  # noqa: E402

COLORS = ["tab:blue", "tab:orange", "tab:green", "tab:red", "tab:purple", "tab:brown"]
STYLES = ["-", "--", ":", "-."]


def team_key(r):
    """(robots, algorithm); an algorithm run with backend options is named
    with them ("informed, retime=ipopt")."""
    opts = ", ".join(f"{k}={v}" for k, v in sorted(r["options"].items()))
    return r["robots"], r["algorithm"] + (", " + opts if opts else "")


def grid(n, height):
    """A figure of n panels, two per row."""
    cols = min(n, 2)
    rows = (n + cols - 1) // cols
    fig, axes = plt.subplots(rows, cols, figsize=(6.5 * cols, height * rows), sharey=True, squeeze=False)
    flat = [ax for row in axes for ax in row]
    for ax in flat[n:]:
        ax.set_visible(False)
    for row in axes:
        row[0].set_ylabel("")
    return fig, flat[:n], [row[0] for row in axes]


def plot(data, teams, algorithms, key, ylabel, title, path, marker=None):
    fig, panels, left = grid(len(algorithms), 4.0)
    for ax, alg in zip(panels, algorithms):
        for k, m in enumerate(teams):
            trials = data.get((m, alg))
            if trials:
                simrecords.band(ax, trials, key, COLORS[k % len(COLORS)], f"{m} robot{'s' if m > 1 else ''}",
                                STYLES[k % len(STYLES)], marker)
        ax.set_title(alg)
        ax.set_xlabel("interval")
        ax.grid(alpha=0.3)
        ax.legend(fontsize="small")
    for ax in left:
        ax.set_ylabel(ylabel)
    if key == "model_error":
        panels[0].set_ylim(bottom=0)
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def minute_shares(trials):
    """Share of the stored observations in each minute of the interval after
    the last interval, summed over trials (`minute_observations`)."""
    tot = None
    for recs in trials.values():
        last = recs[max(recs)].get("minute_observations")
        if last:
            tot = list(last) if tot is None else [a + b for a, b in zip(tot, last)]
    if not tot or sum(tot) == 0:
        return []
    return [x / sum(tot) for x in tot]


def plot_minutes(data, teams, algorithms, path):
    fig, panels, left = grid(len(algorithms), 3.6)
    for ax, alg in zip(panels, algorithms):
        for k, m in enumerate(teams):
            shares = minute_shares(data.get((m, alg), {}))
            if shares:
                ax.plot(range(len(shares)), [100 * x for x in shares], color=COLORS[k % len(COLORS)],
                        linestyle=STYLES[k % len(STYLES)], label=f"{m} robot{'s' if m > 1 else ''}")
        ax.set_title(alg)
        ax.set_xlabel("minute of the interval")
        ax.grid(alpha=0.3)
        ax.legend(fontsize="small")
    for ax in left:
        ax.set_ylabel("% of the observations stored")
    fig.suptitle("When in the half hour the model has its data (after the last interval, all trials)")
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def per_interval_mean(trials, key):
    """Mean over trials of the per-trial mean of `key` over every interval."""
    return mean_std([sum(r[key] for r in recs.values()) / len(recs) for recs in trials.values()])


def main():
    run, out, data = simrecords.load_runs("team_figures", __doc__, team_key, required=("robots", "options"))
    teams = sorted({m for m, _ in data})
    algorithms = []
    for _, a in sorted(data, key=lambda k: k[0]):
        if a not in algorithms:
            algorithms.append(a)

    plot(data, teams, algorithms, "model_error", "mean |learned - true| probability",
         "Model error with a team (mean over trials, band: one std)", os.path.join(out, "team_error.png"))
    plot(data, teams, algorithms, "success_rate", "reward / optimal reward",
         "Request success rate relative to optimal with a team", os.path.join(out, "team_success.png"), marker="o")
    plot_minutes(data, teams, algorithms, os.path.join(out, "team_minutes.png"))

    rows, table = [], {}
    for alg in algorithms:
        for m in teams:
            trials = data.get((m, alg))
            if not trials:
                continue
            intervals = max(max(recs) for recs in trials.values())
            err = mean_std(last_values(trials, "model_error"))
            early = series(trials, "model_error").get(10, (float("nan"), float("nan")))
            suc = mean_std(last_values(trials, "success_rate"))
            obs = mean_std(last_values(trials, "observations"))
            tasks = per_interval_mean(trials, "tasks")
            explore = mean_std([sum(r["passes"]["explore"] for r in recs.values()) / len(recs)
                                for recs in trials.values()])
            rejected = sum(r["rejected"] + r["no_schedule"] for recs in trials.values() for r in recs.values())
            shares = minute_shares(trials)
            late = sum(shares[len(shares) * 2 // 3:]) if shares else float("nan")
            table[(m, alg)] = (err, suc, obs, tasks, late)
            rows.append([m, alg, len(trials), intervals, early[0], err[0], err[1], suc[0], suc[1], obs[0], tasks[0],
                         explore[0], rejected, late])
    with open(os.path.join(out, "team.csv"), "w", newline="", encoding="utf-8") as f:
        w = csv.writer(f)
        w.writerow(["robots", "algorithm", "trials", "intervals", "error_at_10", "error_mean", "error_std",
                    "success_mean", "success_std", "observations_mean", "tasks_per_interval",
                    "explore_passes_per_interval", "rejected_or_no_schedule", "late_third_share"])
        for r in rows:
            w.writerow([f"{x:.6g}" if isinstance(x, float) else x for x in r])

    L = ["# Beyond the paper: the Section 6 experiment with a team", ""]
    L += simrecords.generated_by("team_figures", "team-simulation.sh",
                                 "docs/simulation.md describes `--robots`, docs/teams.md the team model.")
    L += [f"- team sizes: {', '.join(map(str, teams))}; algorithms: {', '.join(algorithms)}",
          f"- trials per run: {', '.join(sorted({str(r[2]) for r in rows}))}; intervals: "
          f"{', '.join(sorted({str(r[3]) for r in rows}))}; seed {run.get('seed')}; threads {run.get('threads')}; "
          + simrecords.commit_of(run),
          f"- machine: {run.get('nproc')} cores ({run.get('cpu')}); date {run.get('date')}",
          f"- schedules rejected by the checker or solves without a schedule: **{sum(r[12] for r in rows)}**",
          f"- wall time of all runs: **{sum(r['wall_s'] for r in run['runs']):.1f} s**", ""]
    L += ["## After the last interval (mean ± one std over trials)", "",
          "Tasks and exploration passes are per interval, averaged over the whole run; observations are the "
          "model's store after the last interval; \"last third\" is the share of those observations made in "
          "the last third of the half hour (a third if they were spread evenly).", "",
          "| robots | algorithm | trials | model error at 10 | model error | success rate | observations | "
          "tasks / interval | exploration passes / interval | last third |",
          "|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        L.append(f"| {r[0]} | {r[1]} | {r[2]} | {r[4]:.4f} | {r[5]:.4f} ± {r[6]:.4f} | {r[7]:.4f} ± {r[8]:.4f} | "
                 f"{r[9]:.0f} | {r[10]:.2f} | {r[11]:.1f} | {100 * r[13]:.1f}% |")
    L += ["", "![model error](team_error.png)", "", "![success rate](team_success.png)", "",
          "![observations per minute](team_minutes.png)", "",
          "CSV: `team.csv`.", "", "## What a larger team changes", ""]
    for alg in algorithms:
        present = [m for m in teams if (m, alg) in table]
        if len(present) < 2:
            continue
        parts = []
        for a, b in zip(present, present[1:]):
            ea, eb = table[(a, alg)][0][0], table[(b, alg)][0][0]
            oa, ob = table[(a, alg)][2][0], table[(b, alg)][2][0]
            word = "lower" if eb < ea else "higher" if eb > ea else "the same"
            la, lb = table[(a, alg)][4], table[(b, alg)][4]
            parts.append(f"{a} → {b} robots: observations {oa:.0f} → {ob:.0f}, in the last third "
                         f"{100 * la:.1f}% → {100 * lb:.1f}%, final model error {ea:.4f} → {eb:.4f} ({word})")
        L.append(f"- `{alg}`: " + "; ".join(parts) + ".")
    simrecords.write_readme("team_figures", out, L, run, "team_error.png, team_success.png, team.csv")


if __name__ == "__main__":
    main()
