#!/usr/bin/env bash
# The fresh-seed judge of results/speedometer/README.md: for each seed, the 2 x L = 260 rule's
# pick (reproduce's best.pt rule: the highest old_rule_it*.json, the earliest on a tie) of the
# recipe's run (ROOT/sel/s<seed>, results/selection/run.sh) and of the speedometer run
# (ROOT/spd/s<seed>) swept over the 7 ring lengths x 10 rollouts with mean actions, on seed
# base 9100000019, which no earlier decision used; written as fresh9_<it>.csv/.json into the
# run folder. ROOT holds the run folders with their checkpoints (not in git).
# KINDS (default "sel spd") names the folders under ROOT; BASE and TAG (default 9100000019,
# fresh9) give another seed base and file prefix: the confirmation on a second fresh base
# used BASE=9200000023 TAG=fresh92 KINDS="sel ss" (ROOT/ss: the standstill-start runs).
# Usage: bash results/speedometer/fresh_sweeps.sh ROOT SEED...   (resumable)
set -euo pipefail
mtc=${MTC:-build/release/mtc}
base=${BASE:-9100000019}
tag=${TAG:-fresh9}
root=$1
shift
for seed in "$@"; do
  for kind in ${KINDS:-sel spd}; do
    dir=$root/$kind/s$seed
    name=$(python3 "$(dirname "$0")/../selection/old_rule_pick.py" "$dir")
    [[ -s $dir/${tag}_$name.json ]] && continue
    $mtc sweep "$dir" --checkpoint "checkpoints/$name.pt" --rollouts 10 --seed "$base" \
      --threads 1 > /dev/null
    mv "$dir/sweep.csv" "$dir/${tag}_$name.csv"
    mv "$dir/sweep.json" "$dir/${tag}_$name.json"
    echo "seed $seed $kind: $name"
  done
done
