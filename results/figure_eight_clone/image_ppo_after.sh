#!/bin/bash
# The image recipe (distils 100 iterations from reproduce's precise run), then 50 iterations of
# PPO from the student (lr 5e-5, the precise critic), seeds 0-2; sweeps on dev seed 1000.
M=/work/main/build/release/mtc
R=/work/main/configs/recipes/figure_eight-image.yaml
cd /work/exp/fe3
job() {
  local n=$1 s=$2; shift 2
  [ -f $n-s$s/sweep.csv ] && return
  $M train figure_eight --obs image --profile fast --config $R --threads 1 --seed $s --iterations 150 \
    --set train.teacher_run=/work/exp/q3fe/runs/figure_eight-precise-s$s "$@" --out $n-s$s > $n-s$s.log 2>&1
  $M sweep $n-s$s --checkpoint best.pt --rollouts 10 --seed 1000 --threads 1 > $n-s$s.sweep.log 2>&1
}
job ppo50 0 --set train.teacher_iterations=100 --set train.lr=0.00005 &
job ppo50 1 --set train.teacher_iterations=100 --set train.lr=0.00005 &
wait
job ppo50 2 --set train.teacher_iterations=100 --set train.lr=0.00005
