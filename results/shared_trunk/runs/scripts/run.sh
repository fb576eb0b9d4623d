#!/usr/bin/env bash
# The best.pt selection study (results/selection/README.md): ring image policies trained as
# `mtc reproduce --budget quick` trains them (fast profile, /work/exp/sh/scripts/ring-image.yaml,
# 12 iterations), with the in-training evaluation over 6 randomised rings (L ~ U{220..270})
# and every evaluated checkpoint kept. Each kept checkpoint is then scored under the old
# rule (2 deterministic episodes at L = 260, the fast profile's eval_envs) and the selected
# checkpoints of both rules are swept over the paper's 7 densities (10 rollouts each,
# reproduce's evaluation seed base, never used in training or selection).
# Usage: bash results/selection/run.sh OUT SEED...   (resumable: finished steps are skipped)
# EXTRA_SET="key=value ..." adds --set overrides to the training (the ablations). The recipe
# has had the speedometer and the standstill starts since results/speedometer: the runs of
# this study and of results/std_ceiling, accel_penalty and reward_scale are reproduced with
# EXTRA_SET="observation.speedometer_mps=0 train.standstill_start_share=0 ..." on top.
set -euo pipefail
mtc=${MTC:-build/release/mtc}
out=$1
shift
for seed in "$@"; do
  dir=$out/s$seed
  if [[ ! -s $dir/summary.json ]]; then
    resume=()
    [[ -s $dir/config.yaml ]] && resume=(--resume)
    $mtc train ring --obs image --profile fast --config /work/exp/sh/scripts/ring-image.yaml \
      --iterations 12 --seed "$seed" --threads 1 --quiet --out "$dir" "${resume[@]}" \
      --set train.eval_randomize=true --set train.eval_envs=6 \
      --set train.keep_eval_checkpoints=true $(for kv in ${EXTRA_SET:-}; do echo --set "$kv"; done)
  fi
  # the old rule: 2 deterministic episodes at L = 260 (seeds apart from the sweep's)
  for ck in "$dir"/checkpoints/it*.pt; do
    name=$(basename "$ck" .pt)
    f=$dir/old_rule_$name.json
    if [[ ! -s $f ]]; then
      $mtc eval "$dir" --checkpoint "checkpoints/$name.pt" --rollouts 2 \
        --seed 1000003 --threads 1 --json > "$f.tmp"
      mv "$f.tmp" "$f"
    fi
  done
done

# The sweep of each rule's pick (the old rule's: its best score, the earliest on a tie, as
# training's best.pt; the new rule's: best.json). Each sweep as sweep_it<NNNN>.json/.csv.
for seed in "$@"; do
  dir=$out/s$seed
  old=$(python3 "$(dirname "$0")/old_rule_pick.py" "$dir")
  new=$(python3 -c 'import json,sys; print("it%04d" % json.load(open(sys.argv[1]))["iteration"])' "$dir/best.json")
  for name in $(printf '%s\n' "$old" "$new" | sort -u); do
    [[ -s $dir/sweep_$name.json ]] && continue
    $mtc sweep "$dir" --checkpoint "checkpoints/$name.pt" --rollouts 10 --seed 1000000007 \
      --threads 1 > /dev/null
    mv "$dir/sweep.csv" "$dir/sweep_$name.csv"
    mv "$dir/sweep.json" "$dir/sweep_$name.json"
  done
  echo "seed $seed: old rule $old, new rule $new"
done
