#!/usr/bin/env bash
# The rule the ring/image recipe switches to, scored after training: every kept checkpoint on
# 20 rings drawn from the training range U{220..270} (one fixed draw, the same for every
# checkpoint, as train.eval_randomize's episodes are the same at every evaluation), one
# rollout each, mean actions, evaluation seeds 4000000000 + k.
# Output: OUT/s<seed>/rule_rand20.csv (iteration,episode,length_m,metric,stalled).
# Usage: bash results/selection/rule_rand20.sh OUT SEED...   (resumable per episode)
set -euo pipefail
mtc=${MTC:-build/release/mtc}
out=$1
shift
lengths=$(python3 -c "import random; r = random.Random(20261223); print(' '.join(str(r.randint(220, 270)) for _ in range(20)))")
for seed in "$@"; do
  dir=$out/s$seed
  csv=$dir/rule_rand20.csv
  [[ -s $csv ]] || echo "iteration,episode,length_m,metric,stalled" > "$csv"
  for ck in "$dir"/checkpoints/it*.pt; do
    name=$(basename "$ck" .pt)
    it=$((10#${name#it}))
    k=0
    for L in $lengths; do
      if ! grep -q "^$it,$k," "$csv"; then
        $mtc eval "$dir" --checkpoint "checkpoints/$name.pt" --rollouts 1 --seed $((4000000000 + k)) \
          --threads 1 --set network.length_m=$L --json 2>/dev/null |
          python3 -c "import json,sys; j=json.load(sys.stdin); print(f\"$it,$k,$L,{j['metric_mean']:.4f},{j['stalled']}\")" >> "$csv"
      fi
      k=$((k + 1))
    done
  done
done
