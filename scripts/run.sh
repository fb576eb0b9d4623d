#!/usr/bin/env bash
# The main job: install what is needed, build, train an RV on the ring from pixels with the
# quick budget (the fast PPO profile), evaluate it with the paper's protocol beside the
# all-HV baseline at the paper's densities, and write the figures. Progress is shown the
# whole time; an interrupted run continues where it stopped when started again.
#   bash scripts/run.sh [OUT] [ITERATIONS]     (default out/ring-image, 20 iterations)
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake --preset release
cmake --build --preset release -j "$(nproc)"
out="${1:-out/ring-image}"
iterations="${2:-20}"
threads=$(nproc)
mtc=build/release/mtc
if [[ -e "$out/checkpoint.pt" ]]; then
  $mtc train ring --resume --iterations "$iterations" --threads "$threads" --out "$out"
else
  $mtc train ring --obs image --profile fast --iterations "$iterations" --threads "$threads" --out "$out"
fi
# Fixed-length evaluation (L = 260 m): policy and all-HV baseline, with time-space diagrams.
$mtc eval "$out" --rollouts 10 --threads "$threads" --time-space
$mtc eval "$out" --rollouts 10 --threads "$threads" --time-space --all-hv
# The paper's density sweep (76..104.5 veh/km) with the baseline beside, and its figure.
$mtc sweep "$out" --rollouts 10 --threads "$threads"
echo "run folder:   $out (progress.csv, TensorBoard events, checkpoint.pt)"
echo "evaluation:   $out/eval.json, $out/eval_all_hv.json"
echo "sweep:        $out/sweep.csv"
ls "$out"/*.png 2>/dev/null | sed 's/^/figure:       /'
