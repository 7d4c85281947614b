"""Reading `exsched simulate` output (schema exsched-simulate/1, docs/simulation.md)
for the figure scripts: records by key, means and sample standard deviations
over trials, and the curve of one field against the interval."""
import argparse
import gzip
import json
import os
import sys

import numpy as np  # a dependency of Debian's matplotlib

SCHEMA = "exsched-simulate/1"


def fail(prog, msg):
    print(f"{prog}: {msg}", file=sys.stderr)
    sys.exit(2)


def load(prog, path, key, required=()):
    """{key(record): {trial: {interval: record}}} from a JSON Lines file (maybe
    gzipped). Every line must be a SCHEMA record with the fields `required`;
    anything else ends the program with one line naming the file and line."""
    out = {}
    try:
        f = gzip.open(path, "rt", encoding="utf-8") if path.endswith(".gz") else open(path, encoding="utf-8")
    except OSError as e:
        fail(prog, f"{path}: {e.strerror}")
    with f:
        for n, line in enumerate(f, 1):
            try:
                r = json.loads(line)
            except json.JSONDecodeError as e:
                fail(prog, f"{path}:{n}: not JSON ({e.msg})")
            if not isinstance(r, dict) or r.get("schema") != SCHEMA or any(k not in r for k in required):
                fail(prog, f"{path}:{n}: not a {SCHEMA} record with {', '.join(required) or 'its fields'}")
            out.setdefault(key(r), {}).setdefault(r["trial"], {})[r["interval"]] = r
    return out


def load_runs(prog, description, key, required=()):
    """The command line `RUN.json [--out DIR]` of a figure script: RUN.json
    lists its runs ({"runs": [{"file": ..., ...}]}, files relative to it).
    Returns (run, out, data) with data as load() makes it, over every file."""
    ap = argparse.ArgumentParser(description=description, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run")
    ap.add_argument("--out")
    args = ap.parse_args()
    try:
        with open(args.run, encoding="utf-8") as f:
            run = json.load(f)
    except (OSError, json.JSONDecodeError) as e:
        fail(prog, f"{args.run}: {e}")
    base = os.path.dirname(os.path.abspath(args.run))
    data = {}
    for r in run.get("runs", []):
        data.update(load(prog, os.path.join(base, r["file"]), key, required))
    if not data:
        fail(prog, "no records")
    out = args.out or base
    try:
        os.makedirs(out, exist_ok=True)
    except OSError as e:
        fail(prog, f"--out {out}: {e.strerror}")
    return run, out, data


def mean_std(values):
    """Mean and sample standard deviation (ddof = 1; 0 for one value)."""
    v = np.asarray(values, dtype=float)
    if v.size == 0:
        return float("nan"), float("nan")
    return float(v.mean()), float(v.std(ddof=1)) if v.size > 1 else 0.0


def series(trials, key):
    """{interval: (mean, std) over trials} of the field `key` where it is set."""
    by = {}
    for recs in trials.values():
        for i, r in recs.items():
            if r.get(key) is not None:
                by.setdefault(i, []).append(r[key])
    return {i: mean_std(v) for i, v in sorted(by.items())}


def last_values(trials, key):
    """Per trial, the field `key` at the last interval where it is set."""
    vals = []
    for recs in trials.values():
        with_key = [i for i, r in recs.items() if r.get(key) is not None]
        if with_key:
            vals.append(recs[max(with_key)][key])
    return vals


def band(ax, trials, key, color, label, linestyle="-", marker=None):
    """The mean curve of `key` with a one-std band."""
    s = series(trials, key)
    xs = np.asarray(list(s))
    ms = np.asarray([v[0] for v in s.values()])
    ss = np.asarray([v[1] for v in s.values()])
    ax.plot(xs, ms, color=color, marker=marker, markersize=4, linestyle=linestyle, label=label)
    ax.fill_between(xs, ms - ss, ms + ss, color=color, alpha=0.12, linewidth=0)
