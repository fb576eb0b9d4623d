"""Section 6's table from sweeps.csv: per ranking arm (3 seeds) and development seed, the
picks' cells below all-HV by the paper's metric and honestly, and the mean honest gain.
  python3 picks_table.py [sweeps.csv]"""
import csv
import sys

ARMS = {"2 episodes at 1500/200 (before)": "merge-precise-s",
        "worst pair, 2 episodes per pair": "precise-g2-i90-s",
        "worst pair, 10 episodes per pair": "precise-g10-i90-s"}


def main():
    rows = [r for r in csv.DictReader(open(sys.argv[1] if len(sys.argv) > 1 else "sweeps.csv"))
            if r["kind"] == "picks"]
    g = lambda r, k: 100.0 * (float(r["policy_" + k]) / float(r["all_hv_" + k]) - 1.0)
    for seed in ("1000", "2000"):
        for arm, prefix in ARMS.items():
            cells = [r for r in rows if r["seed"] == seed and r["folder"].startswith(prefix)]
            paper = sum(g(r, "mean_speed") <= 0 for r in cells)
            honest = [g(r, "mean_speed_with_backlog") for r in cells]
            print(f"seed {seed} | {arm} | below paper {paper}/{len(cells)}, honest "
                  f"{sum(h <= 0 for h in honest)}/{len(cells)} | mean honest {sum(honest) / len(cells):+.1f} %")


if __name__ == "__main__":
    main()
