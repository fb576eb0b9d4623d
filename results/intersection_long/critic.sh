#!/bin/bash
# Intersection image with the value network over the precise state (train.critic_obs: precise)
# on top of the REPORT's intersection/image config (cfg-image.yaml = a reproduce run's resolved
# config.yaml: 60 iterations), seeds 0-2; best.pt evaluated on development seed 1000.
#   OUT=DIR (holding cfg-image.yaml) MTC=build/release/mtc TAG=critic SET="train.critic_obs=precise" bash critic.sh
B=$(realpath "${MTC:-build/release/mtc}")
cd "${OUT:?}"
TAG=${TAG:-critic}
SET=${SET:-train.critic_obs=precise}
job() { s=$1; out=img-$TAG-s$s
  if [ ! -f $out/summary.json ]; then
    if [ -f $out/checkpoint.pt ]; then $B train intersection --resume --threads 1 --out $out --quiet
    else rm -rf $out; $B train intersection --obs image --config cfg-image.yaml --seed $s --threads 1 \
      $(for kv in $SET; do printf -- '--set %s ' "$kv"; done) --out $out --quiet; fi
  fi
  [ -f $out/dev1000/eval.json ] || $B eval $out --checkpoint best.pt --rollouts 10 --seed 1000 --threads 1 --out $out/dev1000
}
job 0 & job 1; wait; job 2
