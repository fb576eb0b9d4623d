#!/bin/bash
# Image figure-eight variants distilled from reproduce's precise runs (q3fe), seeds 0-2.
M=/work/main/build/release/mtc
R=/work/main/configs/recipes/figure_eight-image.yaml
cd /work/exp/fe2
job() {  # name seed extra...
  local n=$1 s=$2; shift 2
  [ -f $n-s$s/summary.json ] && return
  $M train figure_eight --obs image --profile fast --config $R --threads 1 --seed $s --iterations 100 \
    --set train.teacher_run=/work/exp/q3fe/runs/figure_eight-precise-s$s "$@" --out $n-s$s > $n-s$s.log 2>&1
  $M sweep $n-s$s --checkpoint best.pt --rollouts 10 --seed 1000 --threads 1 > $n-s$s.sweep.log 2>&1
}
for s in 0 1 2; do
  job grid $s --set train.select_by=grid_min_gain &
  job gridwide $s --set train.select_by=grid_min_gain --set network.radius_range_m=[18,32] &
  wait
done
