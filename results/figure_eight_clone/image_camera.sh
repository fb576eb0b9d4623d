#!/bin/bash
# The image recipe (100 iterations distilled from reproduce's precise run of the seed, then 50
# of PPO) with a wider view: observation.camera.radius_m=R (the paper's 21.25 m), seeds 0-2;
# best.pt swept on dev seed 1000. Resumable. TAG and SET (space-separated key=value) add
# --set overrides into cam<R><TAG>-s<seed>.
#   OUT=DIR MTC=build/release/mtc R=32 TEACHERS=/work/exp/q3fe/runs bash image_camera.sh
#   ... TAG=-e6 SET="train.eval_envs=6" bash image_camera.sh
B=$(realpath "${MTC:-build/release/mtc}")
RECIPE=$(realpath "$(dirname "$0")/../../configs/recipes/figure_eight-image.yaml")
R=${R:-32}
cd "${OUT:?}"
job() { s=$1; out=cam$R$TAG-s$s
  if [ ! -f $out/summary.json ]; then
    if [ -f $out/checkpoint.pt ]; then $B train figure_eight --resume --threads 1 --out $out --quiet
    else rm -rf $out; $B train figure_eight --obs image --profile fast --config $RECIPE --threads 1 \
      --seed $s --iterations 150 --set train.teacher_run=${TEACHERS:?}/figure_eight-precise-s$s \
      --set observation.camera.radius_m=$R $(for kv in $SET; do printf -- '--set %s ' "$kv"; done) \
      --out $out --quiet; fi
  fi
  [ -f $out/sweep.csv ] || $B sweep $out --checkpoint best.pt --rollouts 10 --seed 1000 --threads 1 > $out.sweep.log 2>&1
}
job 0 & job 1; wait; job 2
