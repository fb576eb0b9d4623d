#!/usr/bin/env bash
# The single list of Debian 12 packages mtc needs. Idempotent: apt runs only when something
# is missing, so CI and repeat runs stay fast.
set -euo pipefail

PACKAGES=(
  # toolchain
  g++ cmake ninja-build pkg-config git
  # libraries (see ../shared/spec/DEPENDENCIES.md for why each)
  libcli11-dev libfmt-dev nlohmann-json3-dev libstb-dev libyaml-cpp-dev libcgif-dev
  # the trainer: libtorch, with OpenBLAS (OpenMP) under its dense layers instead of the
  # reference BLAS
  libtorch-dev libopenblas0-openmp
  # distributed training: libtorch's c10d Gloo backend needs Gloo's headers and library
  libgloo-dev
  # tests and micro-benchmarks; clang-format for the style check (the before-stop hook);
  # strace injects kills and full-disk errors at real system calls (tests/run_folder_test.sh)
  libgtest-dev libgmock-dev libbenchmark-dev clang-format strace
  # the libFuzzer targets (tests/fuzz/): clang, and compiler-rt's libFuzzer, ASan and UBSan
  clang-14 libclang-rt-14-dev
  # figures: gnuplot renders the CSV + script pairs mtc writes
  gnuplot-nox fonts-dejavu-core
  # the Python API (python/): headers and venv for Debian's python3; its PyPI packages go
  # into .venv (scripts/python-env.sh)
  python3-dev python3-venv
  # the optional SUMO backend (--engine sumo, mtc validate): libsumo, netconvert, data
  sumo
)

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if ((${#missing[@]} == 0)); then
  echo "install-deps: all ${#PACKAGES[@]} packages present"
  exit 0
fi

SUDO=""
if [[ $(id -u) -ne 0 ]]; then SUDO="sudo"; fi
echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y --no-install-recommends "${missing[@]}"
