#!/usr/bin/env bash
# Why late ring/image iterations stall (results/selection/README.md, "The stall"): seed 3's
# iteration 12 with mean and with sampled actions (30 rollouts at L = 260), and one stalled
# rollout's time-space diagram (evaluation seed base 3: its rollout 0 stalls).
# Usage: bash results/selection/diagnose.sh OUT DEST
set -euo pipefail
mtc=${MTC:-build/release/mtc}
run=$1/s3
dest=$2
mkdir -p "$dest/run/checkpoints"
cp "$run/config.yaml" "$dest/run/"
cp "$run/checkpoints/it0012.pt" "$dest/run/checkpoints/"
$mtc eval "$dest/run" --checkpoint checkpoints/it0012.pt --rollouts 30 --seed 777 --threads 1 \
  --json > "$dest/it12_mean_30.json"
$mtc eval "$dest/run" --checkpoint checkpoints/it0012.pt --rollouts 30 --seed 777 --threads 1 \
  --stochastic --json > "$dest/it12_sampled_30.json"
$mtc eval "$dest/run" --checkpoint checkpoints/it0012.pt --rollouts 1 --seed 3 --threads 1 \
  --time-space --json > "$dest/it12_stalled_rollout.json"
mv "$dest/run/time_space.png" "$dest/run/time_space.csv" "$dest/run/time_space.gp" "$dest/"
rm -r "$dest/run"
