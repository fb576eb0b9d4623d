#!/usr/bin/env bash
# Independent runs and evaluations spread over the ranks of a job (docs/distributed.md,
# rl/work_queue.h): `mtc sweep --nproc 2` writes the files of one process, byte for byte;
# `mtc reproduce --nproc 2` trains each run once, on one rank, and gives the runs, sweeps and
# REPORT.md of one process; a rank killed mid-training fails the job naming it and a rerun
# ends with the uninterrupted results; a rank of a launcher-started job that dies is named
# by the others through its stopped heartbeat.
set -uo pipefail
MTC="$1"
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
fails=0
fail() { echo "FAIL: $*"; fails=$((fails+1)); }

# Everything of a reproduce folder that must not depend on the process count: the runs'
# weights and step counts, eval.json and sweep.json (but the run folder's own path), the
# sweeps' CSVs, REPORT.md (but its command and date lines and the runs' training times).
fingerprint() {
  local d="$1"
  (cd "$d" && for f in $(find runs -name summary.json | sort); do
     echo "$f"; grep -E '"(weights_digest|env_steps|iterations)"' "$f"; done
   cd "$d" && for f in $(find runs -name 'eval.json' -o -name 'sweep.json' | sort); do
     echo "$f"; grep -v '"run":' "$f"; done
   cd "$d" && for f in $(find runs -name sweep.csv | sort); do echo "$f"; cat "$f"; done
   grep -vE '^- (command|date)' "$d/REPORT.md" |
     awk -F'|' -v OFS='|' '/^\| [a-z_]+-(image|precise|position)-s[0-9]+ \|/ {$6 = " - "} {print}')
}

# A tiny ring run to sweep.
TINY=(--set sim.horizon_steps=60 --set sim.warmup_steps=20 --set train.minibatch=32
      --set train.sgd_iters=1)
"$MTC" train ring --obs precise --profile fast --iterations 1 "${TINY[@]}" --threads 1 --quiet \
  --out "$TMP/run" >/dev/null || fail "tiny training"
cp -r "$TMP/run" "$TMP/run2"
"$MTC" sweep "$TMP/run" --rollouts 2 >/dev/null 2>&1 || fail "sweep, one process"
"$MTC" sweep "$TMP/run2" --rollouts 2 --nproc 2 >/dev/null 2>"$TMP/sweep2.log" || fail "sweep --nproc 2"
if cmp -s "$TMP/run/sweep.csv" "$TMP/run2/sweep.csv" &&
   cmp -s <(grep -v '"run":' "$TMP/run/sweep.json") <(grep -v '"run":' "$TMP/run2/sweep.json"); then
  grep -q "rank 1: sweep" "$TMP/sweep2.log" || fail "rank 1 evaluated no setting of the sweep"
  echo "ok: sweep --nproc 2 wrote one process's sweep.csv and sweep.json"
else
  fail "sweep --nproc 2 differs from one process"; diff "$TMP/run/sweep.csv" "$TMP/run2/sweep.csv"
fi

# reproduce: the ring's three observations x 2 seeds, tiny, with recipes (--recipes) whose
# image runs distil from the precise run of their seed (train.teacher_obs): the precise jobs
# come first, and a rank whose teacher another rank still trains waits for it.
mkdir "$TMP/recipes"
cp "$(dirname "$0")/../configs/recipes/"ring-{precise,position}.yaml "$TMP/recipes/"
printf 'env: ring\ntrain:\n  teacher_obs: precise\n  critic_obs: precise\n' >"$TMP/recipes/ring-image.yaml"
R=(reproduce --envs ring --seeds 2 --iterations 2 --rollouts 1 --threads 1 "${TINY[@]}"
   --set train.eval_every=1 --set train.eval_envs=1 --no-transfer --recipes "$TMP/recipes")
"$MTC" "${R[@]}" --out "$TMP/one" >/dev/null 2>&1 || fail "reproduce, one process"
"$MTC" "${R[@]}" --out "$TMP/two" --nproc 2 >/dev/null 2>"$TMP/two.log" || fail "reproduce --nproc 2"
if cmp -s <(fingerprint "$TMP/one") <(fingerprint "$TMP/two"); then
  trained=$(grep -c "] train ring" "$TMP/two.log")
  by_rank1=$(grep -c "rank 1: .* train ring" "$TMP/two.log")
  [[ $trained -eq 6 ]] || fail "reproduce --nproc 2 announced $trained trainings for 6 runs"
  [[ $by_rank1 -ge 1 && $by_rank1 -le 5 ]] || fail "rank 1 trained $by_rank1 of the 6 runs"
  grep -q "teacher_run: $TMP/two/runs/ring-precise-s1\b" "$TMP/two/runs/ring-image-s1/config.yaml" \
    || fail "ring-image-s1 does not name ring-precise-s1 as its teacher"
  echo "ok: reproduce --nproc 2 = one process (6 runs, $by_rank1 trained by rank 1, image distilled)"
else
  fail "reproduce --nproc 2 differs from one process"
  diff <(fingerprint "$TMP/one") <(fingerprint "$TMP/two") | head -20
fi

# Rank 1 killed half-way through the second iteration of the first run it trains: the job
# fails naming rank 1; rerunning the command continues and ends with one process's results.
out=$(MTC_TEST_RANK=1 MTC_TEST_KILL_AT_ITERATION=2 "$MTC" "${R[@]}" --out "$TMP/killed" \
      --nproc 2 2>&1 >/dev/null); rc=$?
if [[ $rc -ne 0 ]] && grep -qE "rank 1 .*(killed|signal|SIGKILL)" <<<"$out"; then
  echo "ok: killed rank -> $(grep -E 'rank 1 ' <<<"$out" | head -1)"
else
  fail "reproduce with rank 1 killed: exit $rc, '$(tail -3 <<<"$out")'"
fi
"$MTC" "${R[@]}" --out "$TMP/killed" --nproc 2 >/dev/null 2>&1 || fail "reproduce rerun after the kill"
if cmp -s <(fingerprint "$TMP/one") <(fingerprint "$TMP/killed"); then
  echo "ok: the rerun after the kill ended with one process's results"
else
  fail "the rerun after the kill differs from one process"
  diff <(fingerprint "$TMP/one") <(fingerprint "$TMP/killed") | head -20
fi

# A job started by another launcher (RANK / WORLD_SIZE and a FileStore, no mtc launcher to
# watch it): rank 1 dies in its first training; rank 0 names it once its heartbeat has been
# still for --dist-timeout (10 s: the rendezvous waits as long for a rank slow to start).
store="$TMP/store"
start=$(date +%s)
RANK=0 WORLD_SIZE=2 MTC_STORE_FILE="$store" "$MTC" "${R[@]}" --out "$TMP/ext" --dist-timeout 10 \
  >/dev/null 2>"$TMP/ext0.log" &
p0=$!
MTC_TEST_RANK=1 MTC_TEST_KILL_AT_ITERATION=1 RANK=1 WORLD_SIZE=2 MTC_STORE_FILE="$store" \
  "$MTC" "${R[@]}" --out "$TMP/ext" --dist-timeout 10 >/dev/null 2>&1 &
p1=$!
wait $p1
wait $p0; rc=$?
took=$(( $(date +%s) - start ))
if [[ $rc -ne 0 ]] && grep -q "rank 1 stopped its heartbeat" "$TMP/ext0.log" && [[ $took -lt 60 ]]; then
  echo "ok: dead rank of a launcher's job -> $(grep -m1 'heartbeat' "$TMP/ext0.log") (${took} s)"
else
  fail "rank 0 after rank 1 died: exit $rc after ${took} s, '$(tail -2 "$TMP/ext0.log")'"
fi

[[ $fails -eq 0 ]] && echo "all distributed job checks passed"
exit $((fails > 0))
