#!/usr/bin/env python3
"""Prints a run folder's pick under reproduce's best.pt rule, as it<NNNN>: the highest
metric_mean of its old_rule_it*.json (2 deterministic episodes at L = 260), the earliest on
a tie. Used by results/selection/run.sh and results/speedometer/*_sweeps.sh.
Usage: python3 results/selection/old_rule_pick.py RUN_DIR
"""
import glob
import json
import os
import sys

best = None
for f in sorted(glob.glob(os.path.join(sys.argv[1], "old_rule_it*.json"))):
    v = json.load(open(f))["metric_mean"]
    if best is None or v > best[0]:
        best = (v, os.path.basename(f)[len("old_rule_"):-len(".json")])
if best is None:
    sys.exit(f"{sys.argv[1]}: no old_rule_it*.json")
print(best[1])
