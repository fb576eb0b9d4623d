#!/usr/bin/env python3
"""The fresh-seed table of results/speedometer/README.md: each run's fresh9_<it>.csv (its
2 x L = 260 pick swept over 7 lengths x 10 rollouts, mean actions, seed base 9100000019)
per seed, and their totals: mean over the lengths, rollouts stalled (< 0.5 m/s), lengths
above all-HV.
Usage: python3 results/speedometer/fresh_table.py LABEL=RUNS_DIR...   (RUNS_DIR/s<seed>/)
"""
import csv
import glob
import os
import sys


def load(path):
    return list(csv.DictReader(open(path)))


cols = [a.split("=", 1) for a in sys.argv[1:]]
print("| seed | " + " | ".join(label for label, _ in cols) + " |")
print("|---|" + "---|" * len(cols))
totals = {label: [] for label, _ in cols}
seeds = sorted({int(os.path.basename(d)[1:]) for _, root in cols
                for d in glob.glob(os.path.join(root, "s*")) if glob.glob(os.path.join(d, "fresh9_*.csv"))})
for s in seeds:
    cells = []
    for label, root in cols:
        found = sorted(glob.glob(os.path.join(root, f"s{s}", "fresh9_*.csv")))
        if not found:
            cells.append("-")
            continue
        rows = load(found[0])
        it = int(os.path.basename(found[0])[9:13])
        mean = sum(float(r["policy_mean"]) for r in rows) / len(rows)
        stalled = sum(int(r["policy_stalled"]) for r in rows)
        n = sum(int(r["rollouts"]) for r in rows)
        above = sum(float(r["policy_mean"]) > float(r["hv_mean"]) for r in rows)
        totals[label].append((mean, stalled, n, above, len(rows)))
        cells.append(f"it {it}: {mean:.2f} m/s, {stalled}/{n} stalled, above all-HV {above}/{len(rows)}")
    print(f"| {s} | " + " | ".join(cells) + " |")
cells = []
for label, _ in cols:
    t = totals[label]
    if not t:
        cells.append("-")
        continue
    cells.append(f"{sum(x[0] for x in t) / len(t):.2f} m/s, {sum(x[1] for x in t)}/{sum(x[2] for x in t)} stalled, "
                 f"above all-HV {sum(x[3] for x in t)}/{sum(x[4] for x in t)}")
print("| all | " + " | ".join(cells) + " |")
