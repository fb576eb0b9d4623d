"""Merge sweeps side by side: per arm and inflow pair, the seeds' in-network mean speed, the
mean speed with the waiting vehicles at 0, and the vehicles waiting at the end, against
all-HV on the same rollout seeds. Usage: compare.py ARM=DIR [ARM=DIR ...], each DIR holding
run folders <obs>-s<seed>/sweep.json (written by `mtc sweep RUN --checkpoint best.pt
--rollouts 10 --seed 1000`)."""
import glob
import json
import os
import sys


def rows(path):
    d = json.load(open(path))
    for r in d["rows"]:
        p, h = r["policy"], r["all_hv"]
        yield r["setting"], p, h


def main():
    print("| arm | obs | setting | all-HV | policy (seeds) | vs all-HV | with waiting at 0: all-HV / policy | vs all-HV | waiting: all-HV / policy | seeds below all-HV (honest) |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for arg in sys.argv[1:]:
        arm, folder = arg.split("=", 1)
        for obs in ("image", "precise"):
            runs = sorted(glob.glob(os.path.join(folder, f"{obs}-s*", "sweep.json")))
            if not runs:
                continue
            table = {}
            for run in runs:
                for label, p, h in rows(run):
                    table.setdefault(label, []).append((p, h))
            for label, cells in table.items():
                n = len(cells)
                mean = lambda f: sum(f(c) for c in cells) / n
                hv = mean(lambda c: c[1]["mean_speed"]["mean"])
                pol = mean(lambda c: c[0]["mean_speed"]["mean"])
                hvb = mean(lambda c: c[1]["mean_speed_with_backlog"]["mean"])
                polb = mean(lambda c: c[0]["mean_speed_with_backlog"]["mean"])
                hvw = mean(lambda c: c[1]["backlog_at_end"]["mean"])
                polw = mean(lambda c: c[0]["backlog_at_end"]["mean"])
                below = sum(c[0]["mean_speed_with_backlog"]["mean"] < c[1]["mean_speed_with_backlog"]["mean"] for c in cells)
                per = " / ".join(f'{c[0]["mean_speed"]["mean"]:.2f}' for c in cells)
                print(f"| {arm} | {obs} | {label} | {hv:.2f} | {pol:.2f} ({per}) | {100 * (pol / hv - 1):+.1f} % "
                      f"| {hvb:.2f} / {polb:.2f} | {100 * (polb / hvb - 1):+.1f} % | {hvw:.1f} / {polw:.1f} | {below}/{n} |")


if __name__ == "__main__":
    main()
