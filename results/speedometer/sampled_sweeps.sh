#!/usr/bin/env bash
# Goal 1's "sampled actions reported beside": each standstill-start run's pick (the 2 x L = 260
# rule's, as fresh_sweeps.sh picks it) swept over the 7 ring lengths x 10 rollouts with sampled
# actions on seed base 9200000023, as sampled92_<it>.csv/.json in the run folder. ROOT/ss/s<seed>
# holds the runs with their checkpoints (not in git).
# Usage: bash results/speedometer/sampled_sweeps.sh ROOT SEED...   (resumable)
set -euo pipefail
mtc=${MTC:-build/release/mtc}
root=$1
shift
for seed in "$@"; do
  dir=$root/ss/s$seed
  name=$(python3 "$(dirname "$0")/../selection/old_rule_pick.py" "$dir")
  [[ -s $dir/sampled92_$name.json ]] && continue
  $mtc sweep "$dir" --checkpoint "checkpoints/$name.pt" --rollouts 10 --seed 9200000023 \
    --stochastic --threads 1 > /dev/null
  mv "$dir/sweep.csv" "$dir/sampled92_$name.csv"
  mv "$dir/sweep.json" "$dir/sampled92_$name.json"
  echo "seed $seed: $name (sampled)"
done
