#!/usr/bin/env bash
# The main job: install what is needed, build, train an RV on the ring from pixels with the
# quick budget (the fast profile), evaluate it with the paper's protocol beside the all-HV
# baseline at the paper's densities, and write the figures. The ring/image recipe distils a
# precise-state policy into the pixel policy, so a precise run (the teacher, OUT-teacher) is
# trained first, as `mtc reproduce` does. Progress is shown the whole time; an interrupted
# run continues where it stopped when started again.
#   bash scripts/run.sh [OUT] [ITERATIONS]     (default out/ring-image, 12 iterations)
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
# The Python API's virtual environment (.venv); CMake builds the module for its interpreter.
python=$(bash scripts/python-env.sh)
cmake --preset release -DPython_EXECUTABLE="$python"
cmake --build --preset release -j "$(nproc)"
out="${1:-out/ring-image}"
iterations="${2:-12}"
threads=$(nproc)
mtc=build/release/mtc
# The teacher: the ring/precise recipe with reproduce's quick iterations (25).
teacher="${out%/}-teacher"
if [[ -e "$teacher/checkpoint.pt" ]]; then
  $mtc train ring --resume --iterations 25 --threads "$threads" --out "$teacher"
else
  $mtc train ring --obs precise --profile fast --config configs/recipes/ring-precise.yaml \
    --iterations 25 --threads "$threads" --out "$teacher"
fi
if [[ -e "$out/checkpoint.pt" ]]; then
  $mtc train ring --resume --iterations "$iterations" --threads "$threads" --out "$out"
else
  # The ring/image recipe (configs/recipes/ring-image.yaml: two frames 0.5 s apart, the RV's
  # speed in its view's corner, standstill starts, distillation from the teacher on
  # near-deterministic rollouts, the paper's reward), fp32 (bf16 pays only with AVX512-BF16
  # and is emulated, far slower, without it: docs/training.md).
  $mtc train ring --obs image --profile fast --config configs/recipes/ring-image.yaml \
    --set train.teacher_run="$teacher" --iterations "$iterations" --threads "$threads" --out "$out"
fi
# The selected policy: best.pt, the best of the deterministic evaluations during training.
ckpt=checkpoint.pt
[[ -e "$out/best.pt" ]] && ckpt=best.pt
# Fixed-length evaluation (L = 260 m): policy and all-HV baseline, with time-space diagrams.
# Mean (deterministic) actions, the issue's protocol; evaluation seed 1000 (never used in training).
$mtc eval "$out" --checkpoint "$ckpt" --rollouts 10 --seed 1000 --threads "$threads" --time-space
$mtc eval "$out" --rollouts 10 --seed 1000 --threads "$threads" --time-space --all-hv
# The paper's density sweep (76..104.5 veh/km) with the baseline beside, and its figure.
$mtc sweep "$out" --checkpoint "$ckpt" --rollouts 10 --seed 1000 --threads "$threads"
echo "run folder:   $out (progress.csv, TensorBoard events, checkpoint.pt, best.pt)"
echo "teacher:      $teacher (the precise-state run distilled into $out)"
echo "evaluation:   $out/eval.json, $out/eval_all_hv.json"
echo "sweep:        $out/sweep.csv"
ls "$out"/*.png 2>/dev/null | sed 's/^/figure:       /'
