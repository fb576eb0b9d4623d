#!/usr/bin/env python3
"""The tables of results/ring_seeds/README.md: per run folder (RUNS_DIR/s<seed>/), the sweep
of its pick by reproduce's rule on a fresh seed base (TAG_it<NNNN>.csv, results/ring_seeds/run.sh): the pick's
iteration, its mean over the 7 lengths, rollouts stalled (< 0.5 m/s), lengths above all-HV,
and each length's mean speed as % of the IDM uniform-flow speed, with the seeds' mean.
Usage: [TAG=fresh99] [PICK=best] python3 results/ring_seeds/table.py LABEL=RUNS_DIR...
PICK=best reads TAG_best.csv instead, the sweep of the trainer's own best.pt (its iteration
from best.json).
"""
import csv
import glob
import json
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from ring_uniform_flow import uniform_flow  # noqa: E402

TAG = os.environ.get("TAG", "fresh99")


def runs(root):
    for d in sorted(glob.glob(os.path.join(root, "s*")), key=lambda d: int(d.rsplit("s", 1)[1])):
        if os.environ.get("PICK") == "best":
            f = os.path.join(d, f"{TAG}_best.csv")
            if os.path.exists(f):
                it = json.load(open(os.path.join(d, "best.json")))["iteration"]
                yield int(os.path.basename(d)[1:]), it, list(csv.DictReader(open(f)))
            continue
        found = sorted(glob.glob(os.path.join(d, f"{TAG}_it*.csv")))
        if len(found) == 1:  # run.sh sweeps one pick per folder and tag
            it = int(found[0][-8:-4])
            yield int(os.path.basename(d)[1:]), it, list(csv.DictReader(open(found[0])))
        elif found:
            sys.exit(f"{d}: several {TAG}_it*.csv")


cols = [a.split("=", 1) for a in sys.argv[1:]]
print("| run | seed | pick | mean m/s | stalled | above all-HV | L = 290 | 275 | 259 | 244 | 232 | 220 | 210 | at 95 % UF |")
print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
for label, root in cols:
    pcts, tot = [], [0, 0, 0, 0, 0.0]
    for seed, it, rows in runs(root):
        mean = sum(float(r["policy_mean"]) for r in rows) / len(rows)
        stalled = sum(int(r["policy_stalled"]) for r in rows)
        n = sum(int(r["rollouts"]) for r in rows)
        above = sum(float(r["policy_mean"]) > float(r["hv_mean"]) for r in rows)
        pct = [100 * float(r["policy_mean"]) / uniform_flow(float(r["setting"].split("=")[1])) for r in rows]
        pcts.append(pct)
        tot = [tot[0] + stalled, tot[1] + n, tot[2] + above, tot[3] + len(rows), tot[4] + mean]
        print(f"| {label} | {seed} | it {it} | {mean:.2f} | {stalled}/{n} | {above}/{len(rows)} | "
              + " | ".join(f"{p:.0f}" for p in pct) + f" | {sum(p >= 95 for p in pct)}/{len(pct)} |")
    if pcts:
        m = [sum(c) / len(c) for c in zip(*pcts)]
        good = sum(p >= 95 for pct in pcts for p in pct)
        print(f"| {label} | mean | - | {tot[4] / len(pcts):.2f} | {tot[0]}/{tot[1]} | {tot[2]}/{tot[3]} | "
              + " | ".join(f"{p:.0f}" for p in m) + f" | {sum(p >= 95 for p in m)}/{len(m)} (pairs: {good}/{len(pcts) * len(m)}) |")
