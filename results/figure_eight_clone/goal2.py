#!/usr/bin/env python3
"""Goal 2 as REPORT.md judges it, on the development sweeps (seed 1000): per radius, the seeds'
mean image speed over the seeds' mean precise speed (runs/teacher-s*), and the worst seed's
speed over all-HV's.   python3 goal2.py PREFIX...   (runs/PREFIX-s{0,1,2}/sweep.csv)"""
import csv
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))


def rows(run):
    with open(os.path.join(HERE, "runs", run, "sweep.csv")) as f:
        return {r["setting"]: (float(r["policy_mean"]), float(r["hv_mean"])) for r in csv.DictReader(f)}


teacher = [rows(f"teacher-s{s}") for s in range(3)]
for prefix in sys.argv[1:]:
    img = [rows(f"{prefix}-s{s}") for s in range(3)]
    cells, at98 = [], 0
    for k in teacher[0]:
        ratio = sum(i[k][0] for i in img) / sum(t[k][0] for t in teacher)
        worst = min(i[k][0] / i[k][1] for i in img) - 1
        at98 += ratio >= 0.98
        cells.append(f"{k} {100 * ratio:.1f} % (worst seed {100 * worst:+.1f} %)")
    print(f"{prefix}: at 98 % of precise at {at98} of {len(cells)} radii; " + ", ".join(cells))
