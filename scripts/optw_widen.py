#!/usr/bin/env python3
"""Writes an OPTW file (Cordeau or Solomon format, docs/formats.md) as native JSON
with every visit's window widened FACTOR times around its centre, clipped to the
depot's window: the wide-window variants of results/team/heuristics.md.

    python3 scripts/optw_widen.py IN.txt OUT.json [--factor 2]
"""
import argparse
import json
import math
import os
import sys


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("inp")
    ap.add_argument("out")
    ap.add_argument("--factor", type=float, default=2.0)
    a = ap.parse_args()
    tok_lines = [l.split() for l in open(a.inp) if l.strip()]
    head = tok_lines[0]
    decimals = 1 if head[0] == "4" else 2  # as the OPTW reader: k = 4 Solomon, else Cordeau
    rows = [list(map(float, t)) for t in tok_lines[2:]]
    depot = rows[0]
    o0, c0 = depot[-2], depot[-1]
    sites, visits = [], []
    for r in rows:
        i = int(r[0])
        sites.append({"name": str(i), "x": r[1], "y": r[2]})
        if i == 0:
            continue
        o, c = r[-2], r[-1]
        mid, half = (o + c) / 2.0, (c - o) * a.factor / 2.0
        lo, hi = max(o0, mid - half), min(c0, mid + half)
        visits.append({"name": str(i), "from": str(i), "duration": r[3], "window": [lo, hi],
                       "reward": r[4], "required": False})
    stem = os.path.splitext(os.path.basename(a.inp))[0]
    prob = {"format": "exsched-problem", "version": 1, "name": f"{stem}-wide{a.factor:g}", "sites": sites,
            "travel": {"kind": "euclidean", "decimals": decimals},
            "robots": [{"name": "robot", "start": "0", "end": "0", "interval": [o0, c0]}],
            "visits": visits, "objectives": [{"kind": "optional_reward", "name": "prize"}]}
    tmp = a.out + ".tmp"
    with open(tmp, "w") as f:
        json.dump(prob, f, indent=1)
    os.replace(tmp, a.out)


if __name__ == "__main__":
    sys.exit(main())
