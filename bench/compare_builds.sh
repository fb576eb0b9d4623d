#!/usr/bin/env bash
# Two builds' benchmarks side by side on a quiet machine: the cases a refactoring touched, run
# alternately (before, after, before, after, ...) so that drift hits both alike, the best of
# the rounds kept. Writes bench/results/<machine>/<name>.csv: case, time per iteration before and
# after, after/before (below 1: faster).
#   bench/compare_builds.sh NAME BEFORE_DIR AFTER_DIR [ROUNDS]
# Each DIR holds an `mtc` binary; the google-benchmark cases come from `mtc bench` (one core),
# the PPO update cases from `mtc bench --train` (2 threads).
set -euo pipefail
name=$1 before=$2 after=$3 rounds=${4:-3}
sim_filter='^(render/.*|env_step/.*/precise)$'
train_filter='^ppo_update/(libtorch_fp32|sharded_fp32)/c(1|5)/'
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for r in $(seq "$rounds"); do
  for side in before after; do
    dir=$before; [[ $side == after ]] && dir=$after
    "$dir/mtc" bench --filter "$sim_filter" --min-time 1 --repetitions 1 --results-dir "$tmp/$side-$r" >/dev/null
    "$dir/mtc" bench --train --filter "$train_filter" --repetitions 1 --results-dir "$tmp/$side-$r" >/dev/null
  done
done
python3 - "$tmp" "$rounds" "$name" <<'PY'
import csv, glob, os, sys
tmp, rounds, name = sys.argv[1], int(sys.argv[2]), sys.argv[3]
best = {}  # (side, case) -> fastest time per iteration (ms) over the rounds
machine = None
for side in ("before", "after"):
    for r in range(1, rounds + 1):
        for path in glob.glob(f"{tmp}/{side}-{r}/*/*.csv"):
            machine = os.path.basename(os.path.dirname(path))
            for row in csv.DictReader(open(path)):
                if row.get("ms_per_iteration"):
                    ms = float(row["ms_per_iteration"])
                elif row.get("ns_per_iteration"):
                    ms = float(row["ns_per_iteration"]) / 1e6
                else:
                    continue
                k = (side, row["case"])
                best[k] = min(best.get(k, float("inf")), ms)
cases = sorted({c for (_, c) in best})
out = os.path.join("bench/results", machine, f"{name}.csv")
os.makedirs(os.path.dirname(out), exist_ok=True)
with open(out, "w") as f:
    f.write("case,before_ms_per_iteration,after_ms_per_iteration,after_over_before,rounds_best_of\n")
    for c in cases:
        b, a = best.get(("before", c)), best.get(("after", c))
        if b and a:
            f.write(f"{c},{b:.6f},{a:.6f},{a / b:.3f},{rounds}\n")
print(open(out).read(), end="")
print("wrote", out)
PY
