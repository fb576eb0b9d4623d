#!/bin/bash
# merge with network.randomize: true (the inflow pair drawn per reset from the paper's five),
# the quick budget's recipe otherwise (the resolved configs of quick3's seed-0 runs), 3 seeds.
# Resumable: a finished run (summary.json) is skipped, a started one resumed.
B=$(realpath "${MTC:-build/release/mtc}")
cd "${OUT:?set OUT to the experiment folder, holding cfg-image.yaml and cfg-precise.yaml}"
one() {  # obs seed
  local out=$1-s$2
  [ -f $out/summary.json ] && return 0
  if [ -f $out/checkpoint.pt ]; then
    $B train merge --resume --iterations 90 --threads 1 --out $out --quiet
  else
    rm -rf $out
    $B train merge --obs $1 --config cfg-$1.yaml --seed $2 --threads 1 --set network.randomize=true --out $out --quiet
  fi
}
case "$1" in
  image) one image $2 ;;
  precise) for s in 0 1 2; do one precise $s; done ;;
esac
