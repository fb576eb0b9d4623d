"""What the 24-iteration arm's runs did after iteration 12 (results/shared_trunk/README.md,
"The 12 extra iterations mostly do not learn"): per seed, the first iteration on the log-std
floor (entropy 0.418939, log_std_min -1), the entropy range and the sampled mean speed over
iterations 13-24 against 1-12, and the in-training evaluations (mean actions).
Usage: python3 results/shared_trunk/late_iterations.py [results/shared_trunk/runs-vf-coeff-24it]"""
import csv
import sys

root = sys.argv[1] if len(sys.argv) > 1 else "results/shared_trunk/runs-vf-coeff-24it"
for s in range(6):
    rows = list(csv.DictReader(open(f"{root}/s{s}/progress.csv")))
    ent = [float(r["entropy"]) for r in rows]
    sampled = [float(r["paper_metric_mean"]) for r in rows]
    evals = [(int(r["iteration"]), float(r["eval_metric_mean"])) for r in rows
             if r["eval_metric_mean"]]
    floor = next((i + 1 for i, e in enumerate(ent) if abs(e - 0.418939) < 1e-5), None)
    print(f"seed {s}: on the floor from iteration {floor}; entropy 13-24 "
          f"{min(ent[12:]):.2f}-{max(ent[12:]):.2f}; sampled m/s: 1-12 max {max(sampled[:12]):.2f}, "
          f"13-24 {min(sampled[12:]):.2f}-{max(sampled[12:]):.2f}, last {sampled[-1]:.2f}; "
          "evaluations " + " ".join(f"{i}:{v:.2f}" for i, v in evals))
