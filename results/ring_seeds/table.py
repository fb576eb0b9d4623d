#!/usr/bin/env python3
"""The tables of results/ring_seeds/README.md: per run folder (RUNS_DIR/s<seed>/), the sweep
of its pick by reproduce's rule on a fresh seed base (TAG_it<NNNN>.csv, results/ring_seeds/run.sh): the pick's
iteration, its mean over the 7 lengths, rollouts stalled (< 0.5 m/s), lengths above all-HV,
and each length's mean speed as % of the IDM uniform-flow speed, with the seeds' mean.
Usage: [TAG=fresh99] python3 results/ring_seeds/table.py LABEL=RUNS_DIR...
"""
import csv
import glob
import os
import sys

TAG = os.environ.get("TAG", "fresh99")


def uniform_flow(length_m, v0=30.0, headway_s=1.0, min_gap_m=2.0):
    """The IDM uniform-flow speed of 22 evenly spaced 5 m vehicles on the ring (network
    length L + 0.4 m; docs/dynamics.md: 4.834 m/s at L = 260), by bisection."""
    gap = (length_m + 0.4 - 22 * 5.0) / 22
    lo, hi = 0.0, v0 * (1 - 1e-12)
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if (min_gap_m + mid * headway_s) / (1 - (mid / v0) ** 4) ** 0.5 < gap:
            lo = mid
        else:
            hi = mid
    return lo


def runs(root):
    for d in sorted(glob.glob(os.path.join(root, "s*")), key=lambda d: int(d.rsplit("s", 1)[1])):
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
