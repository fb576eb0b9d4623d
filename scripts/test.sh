#!/usr/bin/env bash
# Install what is needed, build, and run the whole test suite (ctest prints its summary; it
# includes the Python API's pytest suite).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
# The Python API's virtual environment (.venv); CMake builds the module for its interpreter.
python=$(bash scripts/python-env.sh)
cmake --preset release -DPython_EXECUTABLE="$python"
cmake --build --preset release -j "$(nproc)"
ctest --preset release -j "$(nproc)"
