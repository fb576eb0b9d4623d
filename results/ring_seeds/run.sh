#!/usr/bin/env bash
# The ring's seed robustness study (results/ring_seeds/README.md): ring runs trained as
# `mtc reproduce --budget quick` trains them (fast profile, the recipe of the observation,
# reproduce's quick iterations: 12 for image, 25 for precise; one thread), every evaluated
# checkpoint kept. Each kept checkpoint is scored by reproduce's best.pt rule (2 deterministic
# episodes at L = 260), here after training on the episodes of seed base 1000003 as
# results/selection and results/speedometer did (old_rule_it<NNNN>.json), and the pick (the
# highest, the earliest on a tie) is swept over the paper's 7 ring lengths x 10 rollouts with
# mean actions on seed base BASE (default 9900000053, used by no earlier decision), written as
# TAG_it<NNNN>.csv/.json. A folder already trained (results/speedometer's runs) only gets the
# missing steps.
# Usage: OBS=image|precise [EXTRA_SET="key=value ..."] bash results/ring_seeds/run.sh OUT SEED...
# Resumable: finished steps are skipped, an interrupted training resumes.
set -euo pipefail
mtc=${MTC:-build/release/mtc}
obs=${OBS:-image}
iterations=${ITERATIONS:-$([[ $obs == image ]] && echo 12 || echo 25)}
base=${BASE:-9900000053}
tag=${TAG:-fresh99}
here=$(dirname "$0")
out=$1
shift
for seed in "$@"; do
  dir=$out/s$seed
  if [[ ! -s $dir/summary.json ]]; then
    resume=()
    [[ -s $dir/config.yaml ]] && resume=(--resume)
    $mtc train ring --obs "$obs" --profile fast --config "configs/recipes/ring-$obs.yaml" \
      --iterations "$iterations" --seed "$seed" --threads 1 --quiet --out "$dir" "${resume[@]}" \
      --set train.keep_eval_checkpoints=true $(for kv in ${EXTRA_SET:-}; do echo --set "$kv"; done)
  fi
  for ck in "$dir"/checkpoints/it*.pt; do
    name=$(basename "$ck" .pt)
    f=$dir/old_rule_$name.json
    [[ -s $f ]] && continue
    $mtc eval "$dir" --checkpoint "checkpoints/$name.pt" --rollouts 2 --seed 1000003 \
      --threads 1 --json > "$f.tmp"
    mv "$f.tmp" "$f"
  done
  name=$(python3 "$here/../selection/old_rule_pick.py" "$dir")
  if [[ ! -s $dir/${tag}_$name.json ]]; then
    $mtc sweep "$dir" --checkpoint "checkpoints/$name.pt" --rollouts 10 --seed "$base" \
      --threads 1 > /dev/null
    mv "$dir/sweep.csv" "$dir/${tag}_$name.csv"
    mv "$dir/sweep.json" "$dir/${tag}_$name.json"
  fi
  echo "seed $seed: $name"
done
