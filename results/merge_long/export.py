"""The experiment's sweeps in one small CSV (the run folders with their checkpoints stay out of
the repository): one row per (sweep seed, swept folder, inflow pair) with the policy's and
all-HV's in-network and honest mean speeds and waiting vehicles.
  python3 export.py EXP > sweeps.csv    (EXP holds sel-<seed>/ and picks-<seed>/)"""
import csv
import glob
import json
import os
import sys

KEYS = ["mean_speed", "mean_speed_with_backlog", "backlog_at_end"]


def main():
    exp = sys.argv[1]
    w = csv.writer(sys.stdout, lineterminator="\n")
    w.writerow(["seed", "kind", "folder", "setting"] + [f"{who}_{k}" for who in ("policy", "all_hv") for k in KEYS])
    for path in sorted(glob.glob(os.path.join(exp, "*-*", "*", "sweep.json"))):
        kind, seed = os.path.basename(os.path.dirname(os.path.dirname(path))).rsplit("-", 1)
        folder = os.path.basename(os.path.dirname(path))
        for r in json.load(open(path))["rows"]:
            vals = [repr(r[who][k]['mean']) for who in ("policy", "all_hv") for k in KEYS]
            w.writerow([seed, kind, folder, r["setting"]] + vals)


if __name__ == "__main__":
    main()
