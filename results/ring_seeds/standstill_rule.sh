#!/usr/bin/env bash
# The standstill-start pick rule of results/ring_seeds/README.md ("Selection"): every kept
# checkpoint of a run scored by 4 deterministic episodes at L = 260 m whose RV is held still
# for the warm-up's last 30 s (seed base 1000003, as the old rule), standstill_rule_it<NNNN>.json;
# prints the pick (the highest, the earliest on a tie). Sweep it as run.sh sweeps its pick.
# Usage: bash results/ring_seeds/standstill_rule.sh OUT SEED...   (resumable)
set -euo pipefail
mtc=${MTC:-build/release/mtc}
out=$1
shift
for seed in "$@"; do
  dir=$out/s$seed
  for ck in "$dir"/checkpoints/it*.pt; do
    name=$(basename "$ck" .pt)
    f=$dir/standstill_rule_$name.json
    [[ -s $f ]] && continue
    $mtc eval "$dir" --checkpoint "checkpoints/$name.pt" --rollouts 4 --seed 1000003 \
      --standstill-starts 1 --threads 1 --json > "$f.tmp"
    mv "$f.tmp" "$f"
  done
  echo "seed $seed: $(python3 "$(dirname "$0")/../selection/old_rule_pick.py" "$dir" standstill_rule)"
done
