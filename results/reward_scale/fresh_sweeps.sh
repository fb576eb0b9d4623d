#!/usr/bin/env bash
# The fresh-seed sweeps of results/reward_scale/README.md: each run's best.pt over the 7 ring
# lengths x 10 rollouts, mean actions, seed base 8000000009 (used by nothing else), written as
# fresh_<it>.csv/.json into the run folder; then the all-HV check at L = 260 on the 2 episodes
# of the 2 x L = 260 rule. ROOT holds the run folders with their checkpoints (not in git):
# ROOT/sel/s<seed> the recipe's (results/selection/run.sh), ROOT/rs/s<seed> the reward-scale runs.
# Usage: bash results/reward_scale/fresh_sweeps.sh ROOT   (resumable)
set -euo pipefail
mtc=${MTC:-build/release/mtc}
root=$1
for pair in sel/s0:it0002 rs/s0:it0002 sel/s3:it0006 rs/s3:it0010 sel/s4:it0008 rs/s4:it0010 sel/s5:it0002 rs/s5:it0002; do
  dir=$root/${pair%:*}
  name=${pair#*:}
  [[ -s $dir/fresh_$name.json ]] && continue
  $mtc sweep "$dir" --checkpoint "checkpoints/$name.pt" --rollouts 10 --seed 8000000009 --threads 1 > /dev/null
  mv "$dir/sweep.csv" "$dir/fresh_$name.csv"
  mv "$dir/sweep.json" "$dir/fresh_$name.json"
done
$mtc eval "$root/rs/s0" --all-hv --rollouts 2 --seed 1000003 --threads 1 --json > "$root/rs/s0/all_hv_L260_1000003.json"
