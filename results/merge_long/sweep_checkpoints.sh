#!/bin/bash
# Sweep every STEP-th kept checkpoint of a merge run over the paper's grid (mean actions, 10
# rollouts, evaluation seed SEED), each in its own folder sel/<run>-it<NNNN>/ (a sweep writes
# into its run folder). Skips checkpoints already swept.
#   OUT=DIR SEED=1000 STEP=10 bash sweep_checkpoints.sh RUN...
# ITS="14 90" sweeps those iterations instead of every STEP-th (the judge seed's picks).
B=$(realpath "${MTC:-build/release/mtc}")
SEED=${SEED:-1000}
STEP=${STEP:-10}
cd "${OUT:?set OUT to the experiment folder}"
for run in "$@"; do
  for ck in $run/checkpoints/it*.pt; do
    it=$(basename $ck .pt); n=$((10#${it#it}))
    if [ -n "$ITS" ]; then [[ " $ITS " == *" $n "* ]] || continue
    else [ $((n % STEP)) -eq 0 ] || continue; fi
    d=sel-$SEED/$run-$it
    [ -f $d/sweep.json ] && continue
    mkdir -p $d && cp $run/config.yaml $d/ && cp $ck $d/checkpoint.pt
    $B sweep $d --checkpoint checkpoint.pt --rollouts 10 --seed $SEED --threads 1 > /dev/null
  done
done
