#!/bin/bash
# The ppo50 image runs (image_ppo_after.sh: 100 iterations distilled, 50 of PPO) continued to
# ITERS iterations of PPO in all (constant lr 5e-5: the same as training ITERS from scratch),
# then best.pt (ranked by the worst radius, grid_min_gain) swept on dev seed 1000.
#   OUT=DIR (holding ppo100-s{0,1,2}: copies of ppo50-s*'s checkpoint.pt, best.pt, best.json,
#   config.yaml, progress.csv) MTC=build/release/mtc ITERS=200 bash image_ppo_longer.sh
B=$(realpath "${MTC:-build/release/mtc}")
cd "${OUT:?}"
ITERS=${ITERS:-200}
job() { s=$1
  [ -f ppo100-s$s/summary.json ] && grep -q "\"iterations\": $ITERS" ppo100-s$s/summary.json ||
    $B train figure_eight --resume --iterations $ITERS --threads 1 --out ppo100-s$s --quiet
  [ -f ppo100-s$s/sweep.csv ] || $B sweep ppo100-s$s --checkpoint best.pt --rollouts 10 --seed 1000 --threads 1 > ppo100-s$s.sweep.log 2>&1
}
job 0 & job 1; wait; job 2
