#!/usr/bin/env python3
"""Tables of the selection study (results/selection/README.md) from its run folders.

For every training seed: each kept checkpoint's in-training evaluation over 6 randomised
rings (the new rule, progress.csv), its score under the old rule (2 episodes at L = 260:
the trainer's own values where an identical earlier training logged them, else
old_rule_it*.json), and its grid result (grid_all.csv: 7 lengths x 5 rollouts, evaluation
seed base 2000000011). The third rule (strat): the mean over 4 lengths of the training range, 5 episodes each
(rule_strat.csv, seed base 3000000019); rand20: the mean over 20 rings drawn once from
U{220..270}, one episode each (rule_rand20.csv, seeds 4000000000 + k). Then what each rule picks and how its pick does on the grid and in
the reproduce-protocol sweep (sweep_it*.json, 10 rollouts, seed base 1000000007).
Usage: python3 results/selection/analyze.py RUNS_DIR [OLD_RULE_PROGRESS_DIR]
"""
import csv
import glob
import json
import os
import sys


def in_training(progress):
    out = {}
    for r in csv.DictReader(open(progress)):
        if r["eval_metric_mean"]:
            out[int(r["iteration"])] = float(r["eval_metric_mean"])
    return out


def pick(scores):
    """The first iteration with the highest score (training's best.pt rule)."""
    best = None
    for it in sorted(scores):
        if best is None or scores[it] > scores[best]:
            best = it
    return best


def grid(path):
    g = {}
    for r in csv.DictReader(open(path)):
        it = int(r["iteration"])
        g.setdefault(it, {})[int(r["length_m"])] = (float(r["metric_mean"]), int(r["stalled"]),
                                                     int(r["rollouts"]))
    return g


def sweep_summary(path):
    j = json.load(open(path))
    rows = j["rows"]
    return (sum(r["policy"]["metric_mean"] for r in rows) / len(rows),
            sum(r["policy"]["stalled"] for r in rows),
            sum(len(r["policy"]["rollouts"]) for r in rows),
            sum(r["policy"]["metric_mean"] > r["all_hv"]["metric_mean"] for r in rows), len(rows))


def main():
    runs = sys.argv[1]
    old_dir = sys.argv[2] if len(sys.argv) > 2 else None
    seeds = sorted(int(os.path.basename(d)[1:]) for d in glob.glob(os.path.join(runs, "s*"))
                   if os.path.exists(os.path.join(d, "grid_all.csv")))
    print("| seed | iteration | new rule (6 random rings) | old rule (2 x L=260) | grid mean (7 L x 5) | grid stalled |")
    print("|---|---|---|---|---|---|")
    picks = {}
    for s in seeds:
        d = os.path.join(runs, f"s{s}")
        new = in_training(os.path.join(d, "progress.csv"))
        old, source = {}, "post hoc"
        trainer_log = old_dir and os.path.join(old_dir, f"ring-img-h2s5-small-floor1-w1-s{s}",
                                               "progress.csv")
        if trainer_log and os.path.exists(trainer_log):
            old, source = in_training(trainer_log), "trainer"
        else:
            for f in glob.glob(os.path.join(d, "old_rule_it*.json")):
                old[int(f[-9:-5])] = json.load(open(f))["metric_mean"]
        g = grid(os.path.join(d, "grid_all.csv"))
        gm = {it: sum(v[0] for v in g[it].values()) / len(g[it]) for it in g if len(g[it]) == 7}
        gs = {it: sum(v[1] for v in g[it].values()) for it in g}
        if not gm or set(gm) != set(new):
            continue  # the grid of this seed is not complete yet
        for it in sorted(gm):
            print(f"| {s} | {it} | {new.get(it, float('nan')):.2f} | {old.get(it, float('nan')):.2f} ({source}) | {gm[it]:.2f} | {gs[it]}/35 |")
        strat = {}
        strat_file = os.path.join(d, "rule_strat.csv")
        if os.path.exists(strat_file):
            sg = grid(strat_file)
            strat = {it: sum(v[0] for v in sg[it].values()) / 4 for it in sg if len(sg[it]) == 4}
        rand20 = {}
        rand_file = os.path.join(d, "rule_rand20.csv")
        if os.path.exists(rand_file):
            per = {}
            for r in csv.DictReader(open(rand_file)):
                per.setdefault(int(r["iteration"]), []).append(float(r["metric"]))
            rand20 = {it: sum(v) / len(v) for it, v in per.items() if len(v) == 20}
        picks[s] = {"old": pick(old), "new": pick(new), "oracle": pick(gm), "first": min(gm),
                    "rand20": pick(rand20) if set(rand20) == set(gm) else None,
                    "strat": pick(strat) if set(strat) == set(gm) else None,
                    "last": max(gm), "grid": (gm, gs), "dir": d}
    seeds = sorted(picks)
    print()
    print("| rule | " + " | ".join(f"seed {s}" for s in seeds) + " | grid mean over seeds | stalled |")
    print("|---|" + "---|" * len(seeds) + "---|---|")
    for rule in ["old", "new", "rand20", "strat", "oracle", "first", "last"]:
        if any(picks[s][rule] is None for s in seeds):
            continue
        cells, tot, st = [], 0.0, 0
        for s in seeds:
            it = picks[s][rule]
            gm, gs = picks[s]["grid"]
            cells.append(f"it {it}: {gm[it]:.2f}, {gs[it]} st.")
            tot += gm[it]
            st += gs[it]
        print(f"| {rule} | " + " | ".join(cells) + f" | {tot / len(seeds):.3f} | {st}/{35 * len(seeds)} |")
    print()
    print("Reproduce-protocol sweeps of the picks (10 rollouts x 7 L, seed base 1000000007):")
    print()
    print("| seed | rule | iteration | sweep mean | stalled | above all-HV |")
    print("|---|---|---|---|---|---|")
    for s in seeds:
        for rule in ["old", "new", "rand20", "strat"]:
            it = picks[s][rule]
            if it is None:
                continue
            f = os.path.join(picks[s]["dir"], f"sweep_it{it:04d}.json")
            if os.path.exists(f):
                m, st, n, above, k = sweep_summary(f)
                print(f"| {s} | {rule} | {it} | {m:.3f} | {st}/{n} | {above}/{k} |")


if __name__ == "__main__":
    main()
