#!/usr/bin/env bash
# Scores every kept checkpoint of one run folder for a pick rule: `mtc eval` with ROLLOUTS
# deterministic episodes on seed base 1000003 (training-side, as the old rule) and the extra
# eval arguments, written as DIR/PREFIX_it<NNNN>.json (finished ones skipped); then prints
# the pick (the highest, the earliest on a tie). Used by dense_rule.sh and standstill_rule.sh.
# Usage: bash results/ring_seeds/score_checkpoints.sh DIR PREFIX ROLLOUTS [EVAL ARGS...]
set -euo pipefail
mtc=${MTC:-build/release/mtc}
dir=$1 prefix=$2 rollouts=$3
shift 3
for ck in "$dir"/checkpoints/it*.pt; do
  name=$(basename "$ck" .pt)
  f=$dir/${prefix}_$name.json
  [[ -s $f ]] && continue
  $mtc eval "$dir" --checkpoint "checkpoints/$name.pt" --rollouts "$rollouts" --seed 1000003 \
    --threads 1 --json "$@" > "$f.tmp"
  mv "$f.tmp" "$f"
done
python3 "$(dirname "$0")/../selection/old_rule_pick.py" "$dir" "$prefix"
