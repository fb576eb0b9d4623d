#!/usr/bin/env python3
"""Gains over all-HV per inflow pair of swept runs, as "paper / honest" (honest: the vehicles
still waiting to enter counted at speed 0), with each arm's cells below all-HV and mean gain.
  python3 table.py SWEEP_SEED ARM=DIR/RUN_PREFIX ...
reads DIR/RUN_PREFIX-s{0,1,2}/sweep-SWEEP_SEED.json (the committed runs/) or, in an experiment
folder of train.sh, DIR/picks-SWEEP_SEED/RUN_PREFIX-s{0,1,2}/sweep.json.
  python3 table.py 1000 recipe=runs/recipe ego=runs/precise-ego"""
import json
import os
import sys


def gains(path):
    rows = json.load(open(path))["rows"]
    out = []
    for r in rows:
        p, h = r["policy"], r["all_hv"]
        paper = 100 * (p["mean_speed"]["mean"] / h["mean_speed"]["mean"] - 1)
        hon = 100 * (p["mean_speed_with_backlog"]["mean"] / h["mean_speed_with_backlog"]["mean"] - 1)
        out.append((r["setting"], paper, hon))
    return out


def main():
    seed = sys.argv[1]
    print(f"sweep seed {seed}; gains over all-HV in %, paper / honest\n")
    header = None
    summary = []
    for arg in sys.argv[2:]:
        arm, prefix = arg.split("=", 1)
        d, run = os.path.split(prefix)
        seeds, below_p, below_h, mean_h, worst_h = [], 0, 0, [], []
        for s in range(3):
            path = os.path.join(d, f"{run}-s{s}", f"sweep-{seed}.json")
            if not os.path.exists(path):
                path = os.path.join(d, f"picks-{seed}", f"{run}-s{s}", "sweep.json")
            g = gains(path)
            seeds.append(g)
            if header is None:
                header = len(g)
                print("| arm | seed | " + " | ".join(name for name, _, _ in g) + " |")
                print("|---" * (len(g) + 2) + "|")
            print(f"| {arm} | {s} | " + " | ".join(f"{p:+.1f} / {h:+.1f}" for _, p, h in g) + " |")
            below_p += sum(p < 0 for _, p, _ in g)
            below_h += sum(h < 0 for _, _, h in g)
            mean_h += [h for _, _, h in g]
            worst_h.append(min(h for _, _, h in g))
        per_pair = [(sum(seeds[s][i][1] for s in range(3)) / 3, sum(seeds[s][i][2] for s in range(3)) / 3)
                    for i in range(len(seeds[0]))]
        print(f"| {arm} | mean | " + " | ".join(f"{p:+.1f} / {h:+.1f}" for p, h in per_pair) + " |")
        summary.append((arm, below_p, below_h, sum(mean_h) / len(mean_h), worst_h))
    print("\n| arm | cells below all-HV, paper / honest (of 15) | mean honest gain | worst pair per seed, honest |")
    print("|---|---|---|---|")
    for arm, bp, bh, m, w in summary:
        print(f"| {arm} | {bp} / {bh} | {m:+.1f} % | " + ", ".join(f"{x:+.1f}" for x in w) + " |")


main()
