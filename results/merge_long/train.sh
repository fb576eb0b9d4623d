#!/bin/bash
# merge/precise trained ITERS iterations (the quick budget trains 90) with the quick budget's
# recipe otherwise (cfg-precise.yaml = quick3's seed-0 resolved config), every evaluated
# iteration's checkpoint kept. Resumable: a finished run (summary.json) is skipped, a started
# one resumed.   OUT=DIR ITERS=900 bash train.sh SEED...
# TAG=rand SET="network.randomize=true" trains into precise-rand-i<ITERS>-s<SEED> with those
# --set overrides (space-separated key=value) on top.
B=$(realpath "${MTC:-build/release/mtc}")
ITERS=${ITERS:-900}
cd "${OUT:?set OUT to the experiment folder, holding cfg-precise.yaml}"
for s in "$@"; do
  out=precise${TAG:+-$TAG}-i$ITERS-s$s
  [ -f $out/summary.json ] && continue
  if [ -f $out/checkpoint.pt ]; then
    $B train merge --resume --iterations $ITERS --threads 1 --out $out --quiet
  else
    rm -rf $out
    $B train merge --obs precise --config cfg-precise.yaml --seed $s --threads 1 \
      --set train.iterations=$ITERS --set train.keep_eval_checkpoints=true \
      $(for kv in $SET; do printf -- '--set %s ' "$kv"; done) --out $out --quiet
  fi
done
