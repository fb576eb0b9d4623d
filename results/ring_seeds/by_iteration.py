#!/usr/bin/env python3
"""Per run and evaluated iteration: the deterministic score reproduce picks by (2 episodes at
L = 260, old_rule_it<NNNN>.json) beside the training's own sampled-action metric of that
iteration (progress.csv paper_metric_mean: 6 episodes on random rings), as in
results/ring_seeds/README.md ("Training moves the image policy towards all-HV").
Usage: python3 results/ring_seeds/by_iteration.py LABEL=RUNS_DIR...
"""
import csv
import glob
import json
import os
import sys

for arg in sys.argv[1:]:
    label, root = arg.split("=", 1)
    for d in sorted(glob.glob(os.path.join(root, "s*")), key=lambda d: int(d.rsplit("s", 1)[1])):
        prog = {int(r["iteration"]): float(r["paper_metric_mean"]) for r in csv.DictReader(open(os.path.join(d, "progress.csv")))}
        cells = []
        for f in sorted(glob.glob(os.path.join(d, "old_rule_it*.json"))):
            it = int(f[-9:-5])
            cells.append(f"{it}: {json.load(open(f))['metric_mean']:.2f} ({prog[it]:.2f})")
        print(f"{label} {os.path.basename(d)}: " + ", ".join(cells))
