#!/usr/bin/env python3
"""The fresh-seed table of results/speedometer/README.md: each run's fresh9_<it>.csv (its
2 x L = 260 pick swept over 7 lengths x 10 rollouts, mean actions, seed base 9100000019)
per seed, and their totals: mean over the lengths, rollouts stalled (< 0.5 m/s), lengths
above all-HV.
Usage: python3 results/speedometer/fresh_table.py LABEL=RUNS_DIR...   (RUNS_DIR/s<seed>/)
TAG=fresh92 reads fresh92_<it>.csv instead (the second fresh base, 9200000023).
Where a run folder holds several TAG_<it>.csv (TAG=sweep: results/selection/run.sh sweeps
both rules' picks), the one of reproduce's pick (old_rule_it*.json) is read.
"""
import csv
import glob
import json
import os
import re
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from ring_uniform_flow import uniform_flow  # noqa: E402

TAG = os.environ.get("TAG", "fresh9")


def load(path):
    return list(csv.DictReader(open(path)))


def pick_file(run_dir):
    """The run's TAG_<it>.csv, that of reproduce's pick where there are several (None: none)."""
    found = sorted(glob.glob(os.path.join(run_dir, TAG + "_it*.csv")))
    if len(found) > 1:
        best = None
        for f in sorted(glob.glob(os.path.join(run_dir, "old_rule_it*.json"))):
            v = json.load(open(f))["metric_mean"]
            if best is None or v > best[0]:
                best = (v, os.path.basename(f)[len("old_rule_"):-len(".json")])
        found = [f for f in found if best and f.endswith(f"_{best[1]}.csv")]
    return found[0] if found else None


cols = [a.split("=", 1) for a in sys.argv[1:]]
print("| seed | " + " | ".join(label for label, _ in cols) + " |")
print("|---|" + "---|" * len(cols))
totals = {label: [] for label, _ in cols}
seeds = sorted({int(os.path.basename(d)[1:]) for _, root in cols
                for d in glob.glob(os.path.join(root, "s*")) if glob.glob(os.path.join(d, TAG + "_it*.csv"))})
for s in seeds:
    cells = []
    for label, root in cols:
        found = pick_file(os.path.join(root, f"s{s}"))
        if not found:
            cells.append("-")
            continue
        rows = load(found)
        it = int(re.search(r"_it(\d+)\.csv$", found).group(1))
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


print()
print("Each pick's mean speed as % of the IDM uniform-flow speed, per ring length:")
print()
print("| run | seed | L = 290 | 275 | 259 | 244 | 232 | 220 | 210 | at 95 % or more |")
print("|---|---|---|---|---|---|---|---|---|---|")
for label, root in cols:
    runs = []
    for s in seeds:
        found = pick_file(os.path.join(root, f"s{s}"))
        if not found:
            continue
        rows = load(found)
        pct = [100 * float(r["policy_mean"]) / uniform_flow(float(r["setting"].split("=")[1])) for r in rows]
        runs.append(pct)
        print(f"| {label} | {s} | " + " | ".join(f"{p:.0f}" for p in pct) +
              f" | {sum(p >= 95 for p in pct)}/{len(pct)} |")
    if len(runs) > 1:  # the seeds' mean per length (issue 13's goal 3 is judged on it)
        mean = [sum(col) / len(col) for col in zip(*runs)]
        print(f"| {label} | mean | " + " | ".join(f"{p:.0f}" for p in mean) +
              f" | {sum(p >= 95 for p in mean)}/{len(mean)} |")
