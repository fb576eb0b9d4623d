#!/usr/bin/env python3
"""Image over precise per (seed, radius) on the development sweeps (seed 1000):
python3 ratio.py PREFIX... with runs/PREFIX-s{0,1,2}/sweep.csv and runs/teacher-s{0,1,2}/sweep.csv."""
import csv
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))


def speeds(run):
    with open(os.path.join(HERE, "runs", run, "sweep.csv")) as f:
        return {r["setting"]: float(r["policy_mean"]) for r in csv.DictReader(f)}


for prefix in sys.argv[1:]:
    ratios = []
    for s in range(3):
        img, pre = speeds(f"{prefix}-s{s}"), speeds(f"teacher-s{s}")
        ratios += [img[k] / pre[k] for k in pre]
    at98 = sum(r >= 0.98 for r in ratios)
    print(f"{prefix}: image / precise {min(ratios):.3f}..{max(ratios):.3f}, "
          f"mean {sum(ratios) / len(ratios):.3f}, at 98 % or more in {at98} of {len(ratios)} cells")
