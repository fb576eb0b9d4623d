#!/usr/bin/env bash
# Install what is needed, build, and run the whole test suite (ctest prints its summary; it
# includes the Python API's pytest suite and a bounded run of each libFuzzer target), then the
# torch-free unit tests again under ASan + UBSan (docs/reliability.md, "Fuzzing and
# sanitizers": what runs, and why not the whole suite).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
# The Python API's virtual environment (.venv); CMake builds the module for its interpreter.
python=$(bash scripts/python-env.sh)
cmake --preset release -DPython_EXECUTABLE="$python"
cmake --build --preset release -j "$(nproc)"
ctest --preset release -j "$(nproc)"
cmake --preset debug
cmake --build --preset sanitize -j "$(nproc)"
ctest --preset sanitize -j "$(nproc)"
