#!/bin/bash
# Continue the REPORT's intersection image runs (q3fe, 60 iterations) to ITERS (constant lr: the
# same as training ITERS from scratch), then evaluate best.pt on development seed 1000 (10 rollouts).
#   OUT=DIR MTC=build/release/mtc bash continue.sh
B=$(realpath "${MTC:-build/release/mtc}")
cd "${OUT:-/work/exp/int90}"   # holding img-s0..2: copies of the REPORT run set's intersection-image-s0..2 (checkpoint.pt, best.pt, best.json, config.yaml, progress.csv)
ITERS=${ITERS:-90}
one() { s=$1
  [ -f img-s$s/summary.json ] || $B train intersection --resume --iterations $ITERS --threads 1 --out img-s$s --quiet
  $B eval img-s$s --checkpoint best.pt --rollouts 10 --seed 1000 --threads 1 --out img-s$s/dev1000
}
one 0 & one 1; wait; one 2
