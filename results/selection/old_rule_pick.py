#!/usr/bin/env python3
"""Prints a run folder's pick under reproduce's best.pt rule, as it<NNNN>: the highest
metric_mean of its old_rule_it*.json (2 deterministic episodes at L = 260), the earliest on
a tie. Used by results/selection/run.sh, results/speedometer/*_sweeps.sh and
results/ring_seeds/*.sh. PREFIX (default old_rule) reads PREFIX_it*.json instead: the dense
rule's dense_rule_it*.json (2 episodes at L = 220, results/ring_seeds/dense_rule.sh).
Usage: python3 results/selection/old_rule_pick.py RUN_DIR [PREFIX]
"""
import glob
import json
import os
import sys

prefix = sys.argv[2] if len(sys.argv) > 2 else "old_rule"
best = None
for f in sorted(glob.glob(os.path.join(sys.argv[1], prefix + "_it*.json"))):
    v = json.load(open(f))["metric_mean"]
    if best is None or v > best[0]:
        best = (v, os.path.basename(f)[len(prefix) + 1:-len(".json")])
if best is None:
    sys.exit(f"{sys.argv[1]}: no {prefix}_it*.json")
print(best[1])
