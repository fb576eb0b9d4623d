#!/usr/bin/env bash
# run_fuzzer.sh <fuzzer binary> <seconds> <seed folder>...
# What ctest runs for each libFuzzer target (tests/CMakeLists.txt): first every committed
# input of the seed folders (the regression cases), then fuzzing from them for <seconds>
# (MTC_FUZZ_SECONDS overrides, e.g. 600 to fuzz longer locally) into a scratch corpus, so the
# committed corpus never changes behind one's back. A crash, a sanitizer report or a broken
# property fails the test and leaves the input as crash-* in the current folder (ctest's:
# build/<preset>/tests), to be fixed and then added to tests/fuzz/corpus/<target>/.
set -euo pipefail
fuzzer="$1"
seconds="${MTC_FUZZ_SECONDS:-$2}"
shift 2
name=$(basename "$fuzzer")
dict="$(dirname "$0")/${name%_fuzz}.dict"
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
mkdir "$scratch/corpus"
artifacts="$PWD/$name-"  # e.g. config_fuzz-crash-<sha1>
log="$scratch/log"
# ASan's leak check stays on (the parsers hold no global state worth leaking); UBSan's
# findings abort (-fno-sanitize-recover), so either stops the run with the input kept.
# In the test suite the run is a fixed sequence of a fixed length (-seed=1, -runs) so that a
# CI failure is a property of the code, reproducible here, not of the draw or of the
# machine's speed; MTC_FUZZ_SECONDS (fuzzing longer by hand) draws a fresh sequence each
# time and runs for that long.
seed_flag=(-seed=1 "-runs=${MTC_FUZZ_RUNS:-1500}")
if [[ -n "${MTC_FUZZ_SECONDS:-}" ]]; then seed_flag=(); fi
status=0
"$fuzzer" "${seed_flag[@]}" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
  -artifact_prefix="$artifacts" -dict="$dict" "$scratch/corpus" "$@" >"$log" 2>&1 || status=$?
runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log")
if ((status != 0)); then
  tail -n 60 "$log"
  echo "FAIL: $name exited $status; $(grep -E '^artifact_prefix|Test unit written' "$log" || true)"
  exit 1
fi
grep -E '^INFO: +[0-9]+ files found' "$log" || true
if [[ -z "$runs" || "$runs" -lt 100 ]]; then
  tail -n 20 "$log"
  echo "FAIL: $name ran only '${runs}' inputs in ${seconds} s"
  exit 1
fi
echo "ok: $name ran $runs inputs in ${seconds} s, no crash, no sanitizer report"
