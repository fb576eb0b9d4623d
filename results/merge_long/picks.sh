#!/bin/bash
# Section 6: merge/precise, 3 seeds x {grid_min_gain with 2 or 10 episodes per pair}, 90
# iterations (the quick budget), and each run's best.pt swept on development seeds 1000 and
# 2000 beside quick3's picks (2 episodes at 1500/200). OUT holds cfg-precise.yaml.
#   OUT=DIR QUICK3=DIR bash picks.sh
B=$(realpath "${MTC:-build/release/mtc}")
here=$(dirname "$(realpath "$0")")
for e in 2 10; do
  MTC=$B TAG=g$e ITERS=90 SET="train.select_by=grid_min_gain train.eval_envs=$e" bash "$here/train.sh" 0 1 2
done
cd "${OUT:?}"
for seed in 1000 2000; do
  for src in precise-g2-i90-s{0,1,2} precise-g10-i90-s{0,1,2} "${QUICK3:?}"/runs/merge-precise-s{0,1,2}; do
    d=picks-$seed/$(basename $src)
    [ -f $d/sweep.json ] && continue
    mkdir -p $d && cp $src/config.yaml $src/best.json $d/ && cp $src/best.pt $d/checkpoint.pt
    $B sweep $d --checkpoint checkpoint.pt --rollouts 10 --seed $seed --threads 1 > /dev/null
  done
done
