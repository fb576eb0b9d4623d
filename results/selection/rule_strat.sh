#!/usr/bin/env bash
# A third selection rule, scored after training: every kept checkpoint at 4 lengths spread
# over the training range (220, 235, 250, 265 m), 5 rollouts each, mean actions, its own
# evaluation seed base (3000000019): 20 episodes instead of the in-training 6 or 2.
# Output: OUT/s<seed>/rule_strat.csv (iteration,length_m,metric_mean,stalled,rollouts).
# Usage: bash results/selection/rule_strat.sh OUT SEED...   (resumable per checkpoint)
set -euo pipefail
mtc=${MTC:-build/release/mtc}
out=$1
shift
for seed in "$@"; do
  dir=$out/s$seed
  csv=$dir/rule_strat.csv
  [[ -s $csv ]] || echo "iteration,length_m,metric_mean,stalled,rollouts" > "$csv"
  for ck in "$dir"/checkpoints/it*.pt; do
    name=$(basename "$ck" .pt)
    it=$((10#${name#it}))
    for L in 220 235 250 265; do
      grep -q "^$it,$L," "$csv" && continue
      $mtc eval "$dir" --checkpoint "checkpoints/$name.pt" --rollouts 5 --seed 3000000019 \
        --threads 1 --set network.length_m=$L --json 2>/dev/null |
        python3 -c "import json,sys; j=json.load(sys.stdin); print(f\"$it,$L,{j['metric_mean']:.4f},{j['stalled']},{len(j['rollouts'])}\")" >> "$csv"
    done
  done
done
