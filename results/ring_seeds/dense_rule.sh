#!/usr/bin/env bash
# The dense-ring pick rule of results/ring_seeds/README.md: every kept checkpoint of a run
# scored by 2 deterministic episodes at L = 220 m (the training range's densest ring; seed
# base 1000003, as the old rule at L = 260), dense_rule_it<NNNN>.json; the pick (the highest,
# the earliest on a tie) swept over the 7 lengths x 10 rollouts on seed base BASE (default
# 9900000053) as TAG_dense_it<NNNN>.csv/.json.
# Usage: bash results/ring_seeds/dense_rule.sh OUT SEED...   (resumable)
set -euo pipefail
mtc=${MTC:-build/release/mtc}
base=${BASE:-9900000053}
tag=${TAG:-fresh99}
out=$1
shift
for seed in "$@"; do
  dir=$out/s$seed
  name=$(bash "$(dirname "$0")/score_checkpoints.sh" "$dir" dense_rule 2 --set network.length_m=220)
  if [[ ! -s $dir/${tag}_dense_$name.json ]]; then
    $mtc sweep "$dir" --checkpoint "checkpoints/$name.pt" --rollouts 10 --seed "$base" \
      --threads 1 > /dev/null
    mv "$dir/sweep.csv" "$dir/${tag}_dense_$name.csv"
    mv "$dir/sweep.json" "$dir/${tag}_dense_$name.json"
  fi
  echo "seed $seed: $name"
done
