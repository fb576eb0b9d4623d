#!/usr/bin/env python3
"""Per-iteration time of the runs in each folder (results/shared_trunk/README.md): the mean
rollout_s and update_s over the iterations (with their range) of every RUNS_DIR/s<seed>/progress.csv, and the
mean of the training's final wall_s.
Usage: python3 results/shared_trunk/times.py LABEL=RUNS_DIR...
"""
import csv
import glob
import os
import sys

print("| runs | seeds | rollout s/iteration | update s/iteration | training wall s (last row of progress.csv, mean) |")
print("|---|---|---|---|---|")
for arg in sys.argv[1:]:
    label, root = arg.split("=", 1)
    roll, upd, wall, seeds = [], [], [], []
    for path in sorted(glob.glob(os.path.join(root, "s*", "progress.csv"))):
        rows = list(csv.DictReader(open(path)))
        seeds.append(os.path.basename(os.path.dirname(path))[1:])
        roll += [float(r["rollout_s"]) for r in rows]
        upd += [float(r["update_s"]) for r in rows]
        wall.append(float(rows[-1]["wall_s"]))
    print(f"| {label} | {','.join(seeds)} | {sum(roll) / len(roll):.1f} ({min(roll):.1f}-{max(roll):.1f}) | "
          f"{sum(upd) / len(upd):.1f} ({min(upd):.1f}-{max(upd):.1f}) | {sum(wall) / len(wall):.0f} |")
