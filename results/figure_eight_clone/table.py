#!/usr/bin/env python3
"""Tables of results/figure_eight_clone from the run records in runs/ (no checkpoints needed).

    python3 table.py curve RUN [EVERY]   # iteration, sampled metric, policy loss, evaluation at r = 25
    python3 table.py sweeps RUN...       # each run's gain over all-HV per radius (sweep.csv, seed 1000)
    python3 table.py best RUN...         # best.json: the selected iteration and its evaluation
    python3 table.py phases RUN...       # evaluations at r = 25 while distilling and after (PPO)
"""
import csv
import json
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))


def rows(run, name):
    with open(os.path.join(HERE, "runs", run, name)) as f:
        return list(csv.DictReader(f))


def curve(run, every=10):
    print(f"{'iteration':>9} {'sampled':>8} {'policy_loss':>11} {'eval r=25':>9}")
    for r in rows(run, "progress.csv"):
        if int(r["iteration"]) % every == 0:
            print(f"{r['iteration']:>9} {float(r['paper_metric_mean']):8.3f} "
                  f"{float(r['policy_loss']):11.4f} {r['eval_metric_mean'] or '':>9.9}")


def sweeps(runs):
    radii = [r["setting"] for r in rows(runs[0], "sweep.csv")]
    print("| run | " + " | ".join(radii) + " |")
    print("|---|" + "---|" * len(radii))
    hv = rows(runs[0], "sweep.csv")
    print("| all-HV (m/s) | " + " | ".join(f"{float(r['hv_mean']):.2f}" for r in hv) + " |")
    for run in runs:
        cells = [f"{float(r['policy_mean']):.2f} ({float(r['gain_pct']):+.1f} %)"
                 for r in rows(run, "sweep.csv")]
        print(f"| {run} | " + " | ".join(cells) + " |")


def best(runs):
    for run in runs:
        with open(os.path.join(HERE, "runs", run, "best.json")) as f:
            b = json.load(f)
        what = ("m/s at r = 25" if b["selected_by"] == "mean_speed"
                else "worst radius over all-HV (grid_min_gain)")
        print(f"{run}: iteration {b['iteration']}, {b['eval_metric_mean']:.3f} {what}")


def phases(runs):
    print("| run | distils for | evaluation while distilling (min-max, last) | after, PPO (min-max, last) |")
    print("|---|---|---|---|")
    for run in runs:
        k = 0
        with open(os.path.join(HERE, "runs", run, "config.yaml")) as f:
            for line in f:
                if line.strip().startswith("teacher_iterations:"):
                    k = int(line.split(":")[1].split("#")[0])
        ev = [(int(r["iteration"]), float(r["eval_metric_mean"]))
              for r in rows(run, "progress.csv") if r["eval_metric_mean"]]
        n = max(i for i, _ in ev)
        cells = []
        for part in ([e for i, e in ev if k == 0 or i <= k], [e for i, e in ev if k and i > k]):
            cells.append(f"{min(part):.2f}-{max(part):.2f}, {part[-1]:.2f}" if part else "—")
        print(f"| {run} | {k or n} of {n} | {cells[0]} | {cells[1]} |")


if __name__ == "__main__":
    mode, args = sys.argv[1], sys.argv[2:]
    if mode == "curve":
        curve(args[0], int(args[1]) if len(args) > 1 else 10)
    elif mode == "sweeps":
        sweeps(args)
    elif mode == "phases":
        phases(args)
    elif mode == "best":
        best(args)
    else:
        sys.exit(__doc__)
