#!/bin/bash
# Merge/precise with the ego layout (observation.precise_layout: ego) on top of the REPORT's
# merge/precise recipe config (cfg-precise.yaml = a reproduce run's resolved config.yaml), 90
# iterations as the quick budget, then each run's best.pt swept on development seeds 1000 and
# 2000 (10 rollouts per pair). Resumable: finished runs and sweeps are skipped.
#   OUT=DIR TAG=ego SET="observation.precise_layout=ego" bash train.sh SEED...
B=$(realpath "${MTC:-build/release/mtc}")
cd "${OUT:?set OUT to the experiment folder, holding cfg-precise.yaml}"
TAG=${TAG:-ego}
SET=${SET:-observation.precise_layout=ego}
for s in "$@"; do
  out=precise-$TAG-s$s
  if [ ! -f $out/summary.json ]; then
    if [ -f $out/checkpoint.pt ]; then
      $B train merge --resume --threads 1 --out $out --quiet
    else
      rm -rf $out
      $B train merge --obs precise --config cfg-precise.yaml --seed $s --threads 1 \
        $(for kv in $SET; do printf -- '--set %s ' "$kv"; done) --out $out --quiet
    fi
  fi
  for seed in 1000 2000; do
    d=picks-$seed/$out
    [ -f $d/sweep.json ] && continue
    mkdir -p $d && cp $out/config.yaml $out/best.json $d/ && cp $out/best.pt $d/checkpoint.pt
    $B sweep $d --checkpoint checkpoint.pt --rollouts 10 --seed $seed --threads 1 > /dev/null
  done
done
