#!/usr/bin/env bash
# Install what is needed, build, and run the main job. Until training lands, the main job
# simulates the ring with human drivers and writes its time-space diagram.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake --preset release
cmake --build --preset release -j "$(nproc)"
out="${1:-out/ring-hv}"
build/release/mtc simulate ring --length 260 --seed 0 --out "$out"
echo "time-space diagram: $out/time_space.png"
