#!/usr/bin/env bash
# The standstill-start pick rule of results/ring_seeds/README.md ("Selection"): every kept
# checkpoint of a run scored by 4 deterministic episodes at L = 260 m whose RV is held still
# for the warm-up's last 30 s, standstill_rule_it<NNNN>.json; prints each run's pick. Sweep
# it as run.sh sweeps its pick.
# Usage: bash results/ring_seeds/standstill_rule.sh OUT SEED...   (resumable)
set -euo pipefail
out=$1
shift
for seed in "$@"; do
  echo "seed $seed: $(bash "$(dirname "$0")/score_checkpoints.sh" "$out/s$seed" standstill_rule 4 \
    --standstill-starts 1)"
done
