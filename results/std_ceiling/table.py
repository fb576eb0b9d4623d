#!/usr/bin/env python3
"""Tables of the std-ceiling ablation (results/std_ceiling/README.md) beside the selection
study's runs of the same seeds without it (results/selection/runs): the in-training
evaluation (6 rings drawn from U{220..270}, mean actions) at every second iteration, and the
reproduce-protocol sweeps (7 lengths x 10 rollouts, seed base 1000000007) of each run's picks.
Usage: python3 results/std_ceiling/table.py [ABLATION_RUNS [BASELINE_RUNS [LABEL]]]
(also for results/reward_scale: table.py results/reward_scale/runs results/selection/runs "reward scale 0.01")
"""
import csv
import glob
import json
import os
import sys

here = os.path.dirname(os.path.abspath(__file__))
ceil_dir = sys.argv[1] if len(sys.argv) > 1 else os.path.join(here, "runs")
base_dir = sys.argv[2] if len(sys.argv) > 2 else os.path.join(here, "..", "selection", "runs")
label = sys.argv[3] if len(sys.argv) > 3 else "ceiling 0.1"


def evals(run):
    out = {}
    for r in csv.DictReader(open(os.path.join(run, "progress.csv"))):
        if r["eval_metric_mean"]:
            out[int(r["iteration"])] = float(r["eval_metric_mean"])
    return out


def sweep(path):
    rows = list(csv.DictReader(open(path)))
    mean = sum(float(r["policy_mean"]) for r in rows) / len(rows)
    stalled = sum(int(r["policy_stalled"]) for r in rows)
    above = sum(float(r["policy_mean"]) > float(r["hv_mean"]) for r in rows)
    n = sum(int(r["rollouts"]) for r in rows)
    return f"{mean:.2f}, {stalled}/{n} stalled, above all-HV {above}/{len(rows)}"


seeds = sorted(int(os.path.basename(d)[1:]) for d in glob.glob(os.path.join(ceil_dir, "s*")))
print("| seed | run | " + " | ".join(f"it {i}" for i in range(2, 13, 2)) + " |")
print("|---|---|" + "---|" * 6)
for s in seeds:
    for name, root in (("recipe as is", base_dir), (label, ceil_dir)):
        e = evals(os.path.join(root, f"s{s}"))
        print(f"| {s} | {name} | " + " | ".join(f"{e[i]:.2f}" if i in e else "-" for i in range(2, 13, 2)) + " |")
print()
print("| seed | run | sweep of each pick (iteration, best.pt = the 6 rings' pick; the others: the 2 x L = 260 rule's or another rule's of results/selection: mean over 7 lengths, stalled, above all-HV) |")
print("|---|---|---|")
for s in seeds:
    for name, root in (("recipe as is", base_dir), (label, ceil_dir)):
        run = os.path.join(root, f"s{s}")
        picks = sorted(glob.glob(os.path.join(run, "sweep_it*.csv")))
        best = json.load(open(os.path.join(run, "best.json")))["iteration"]

        def rule(p):
            it = int(os.path.basename(p)[8:12])
            return f"it {it}{' (best.pt)' if it == best else ''}"

        text = "; ".join(f"{rule(p)}: {sweep(p)}" for p in picks)
        print(f"| {s} | {name} | {text} |")
