#!/usr/bin/env bash
# Install what is needed, build, and run the whole test suite (ctest prints its summary).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake --preset release
cmake --build --preset release -j "$(nproc)"
ctest --preset release -j "$(nproc)"
