#!/usr/bin/env bash
# Every kept checkpoint of the selection study on the paper's 7 ring lengths, mean actions,
# 5 rollouts each, with an evaluation seed base (2000000011) used nowhere else: how each
# iteration does over the whole grid, to see what a selection rule could pick at best.
# Output: OUT/s<seed>/grid_all.csv (iteration,length_m,metric_mean,stalled,rollouts).
# Usage: bash results/selection/grid_all.sh OUT SEED...   (resumable per checkpoint)
# LENGTHS, SEED_BASE and NAME change the lengths, the seed base and the file (rule_strat.sh).
set -euo pipefail
mtc=${MTC:-build/release/mtc}
out=$1
shift
for seed in "$@"; do
  dir=$out/s$seed
  csv=$dir/${NAME:-grid_all}.csv
  [[ -s $csv ]] || echo "iteration,length_m,metric_mean,stalled,rollouts" > "$csv"
  for ck in "$dir"/checkpoints/it*.pt; do
    name=$(basename "$ck" .pt)
    it=$((10#${name#it}))
    for L in ${LENGTHS:-290 275 259 244 232 220 210}; do
      grep -q "^$it,$L," "$csv" && continue
      $mtc eval "$dir" --checkpoint "checkpoints/$name.pt" --rollouts 5 --seed "${SEED_BASE:-2000000011}" \
        --threads 1 --set network.length_m=$L --json 2>/dev/null |
        python3 -c "import json,sys; j=json.load(sys.stdin); print(f\"$it,$L,{j['metric_mean']:.4f},{j['stalled']},{len(j['rollouts'])}\")" >> "$csv"
    done
  done
done
