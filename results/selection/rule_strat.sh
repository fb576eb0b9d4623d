#!/usr/bin/env bash
# A third selection rule, scored after training: every kept checkpoint at 4 lengths spread
# over the training range (220, 235, 250, 265 m), 5 rollouts each, mean actions, its own
# evaluation seed base (3000000019): 20 episodes instead of the in-training 6 or 2.
# Output: OUT/s<seed>/rule_strat.csv (iteration,length_m,metric_mean,stalled,rollouts).
# Usage: bash results/selection/rule_strat.sh OUT SEED...   (resumable per checkpoint)
set -euo pipefail
LENGTHS="220 235 250 265" SEED_BASE=3000000019 NAME=rule_strat \
  exec bash "$(dirname "$0")/grid_all.sh" "$@"
