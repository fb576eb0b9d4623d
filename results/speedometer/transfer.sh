#!/usr/bin/env bash
# Goal 5 for the adopted variant: each standstill-start run's pick at the evaluation setting
# (L = 260) on mtc's engine and on SUMO 1.15 through libsumo, 10 rollouts with mean actions,
# seed base 9300000029, as transfer93_<engine>_<it>.json in the run folder; then all-HV on
# both engines with the same seeds. ROOT/ss/s<seed> holds the runs with their checkpoints.
# Usage: SUMO_HOME=/usr/share/sumo bash results/speedometer/transfer.sh ROOT SEED...
set -euo pipefail
mtc=${MTC:-build/release/mtc}
root=$1
shift
for s in "$@"; do
  dir=$root/ss/s$s
  name=$(python3 "$(dirname "$0")/../selection/old_rule_pick.py" "$dir")
  for eng in native sumo; do
    f=$dir/transfer93_${eng}_$name.json
    [[ -s $f ]] && continue
    $mtc eval "$dir" --checkpoint "checkpoints/$name.pt" --engine "$eng" --rollouts 10 \
      --seed 9300000029 --threads 1 --json > "$f.tmp"
    mv "$f.tmp" "$f"
  done
done
for eng in native sumo; do
  $mtc eval "$root/ss/s$1" --all-hv --engine "$eng" --rollouts 10 --seed 9300000029 \
    --threads 1 --json > "$root/allhv93_$eng.json"
done
