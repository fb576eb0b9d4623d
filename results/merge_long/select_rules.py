"""Merge checkpoints over the paper's grid: per run and swept iteration, each pair's gain over
all-HV (same rollout seeds) by the in-network mean speed (the paper's metric, the REPORT's
goal) and by the speed with the waiting vehicles at 0 (honest). Then selection rules, each
picking one iteration per run on the selection seed's sweeps and judged on the judge seed's:
  python3 select_rules.py EXP SEL_SEED JUDGE_SEED RUN...
EXP holds sel-<seed>/<run>-it<NNNN>/sweep.json (sweep_checkpoints.sh) and <run>/best.json, or
is this folder: sweeps.csv (export.py) and runs/<run>/best.json, the committed copies."""
import csv
import glob
import json
import os
import sys

PAIRS = ["F=1100/M=200", "F=1300/M=100", "F=1300/M=200", "F=1500/M=200", "F=1500/M=300"]


def gains(path):
    """{pair: (paper gain %, honest gain %)} of one sweep.json."""
    out = {}
    for r in json.load(open(path))["rows"]:
        p, h = r["policy"], r["all_hv"]
        g = lambda k: 100.0 * (p[k]["mean"] / h[k]["mean"] - 1.0)
        out[r["setting"]] = (g("mean_speed"), g("mean_speed_with_backlog"))
    return out


def gains_from_csv(rows):
    g = lambda r, k: 100.0 * (float(r["policy_" + k]) / float(r["all_hv_" + k]) - 1.0)
    return {r["setting"]: (g(r, "mean_speed"), g(r, "mean_speed_with_backlog")) for r in rows}


def swept(exp, seed, run):
    res = {}
    table = os.path.join(exp, "sweeps.csv")
    if os.path.exists(table):
        by = {}
        for r in csv.DictReader(open(table)):
            if r["kind"] == "sel" and r["seed"] == str(seed) and r["folder"].startswith(run + "-it"):
                by.setdefault(int(r["folder"].split("-it")[-1]), []).append(r)
        return {it: gains_from_csv(rows) for it, rows in by.items()}
    for f in glob.glob(os.path.join(exp, f"sel-{seed}", f"{run}-it*", "sweep.json")):
        it = int(f.split("-it")[-1].split("/")[0])
        res[it] = gains(f)
    return res


RULES = {
    # what training's best.pt picked: 2 episodes at 1500/200 (this run's best.json)
    "best.pt (2 episodes at 1500/200)": None,
    "last iteration": lambda table: max(table),
    "grid mean of honest gains": lambda t: max(t, key=lambda i: sum(t[i][p][1] for p in PAIRS)),
    "grid min of honest gains": lambda t: max(t, key=lambda i: min(t[i][p][1] for p in PAIRS)),
    "grid min of paper gains": lambda t: max(t, key=lambda i: min(t[i][p][0] for p in PAIRS)),
}


def main():
    exp, sel_seed, judge_seed, runs = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4:]
    print(f"| run | rule | iteration | " + " | ".join(f"{p} paper / honest" for p in PAIRS) + " | pairs above all-HV (paper) |")
    print("|---|---|---|" + "---|" * (len(PAIRS) + 1))
    need = set()
    for run in runs:
        sel, judge = swept(exp, sel_seed, run), swept(exp, judge_seed, run)
        runs = os.path.join(exp, "runs") if os.path.exists(os.path.join(exp, "sweeps.csv")) else exp
        best = json.load(open(os.path.join(runs, run, "best.json")))["iteration"]
        for name, rule in RULES.items():
            it = best if rule is None else rule(sel)
            if it not in judge:
                need.add(f"{run} {it}")
                continue
            g = judge[it]
            cells = " | ".join(f"{g[p][0]:+.1f} / {g[p][1]:+.1f}" for p in PAIRS)
            above = sum(g[p][0] > 0 for p in PAIRS)
            print(f"| {run} | {name} | {it} | {cells} | {above}/5 |")
    for n in sorted(need):
        print("not swept on the judge seed:", n, file=sys.stderr)


if __name__ == "__main__":
    main()
