#!/usr/bin/env bash
# Distributed training over loopback (docs/distributed.md): 2 ranks x 1 thread give the
# weights of 1 rank x 2 threads with the same shards, through a FileStore and a TCPStore;
# a rank killed mid-iteration stops the job with a line naming it and resumes (with another
# process count) to the uninterrupted weights; a hung rank is named within the timeout; a
# port in use, an unreachable master and too few shards are one clear line.
set -uo pipefail
MTC="$1"
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
fails=0
fail() { echo "FAIL: $*"; fails=$((fails+1)); }

digest() { sed -n 's/.*"weights_digest": "\([0-9a-f]*\)".*/\1/p' "$1/summary.json" 2>/dev/null; }

expect_error() {  # expect_error <pattern> <args...>: non-zero exit, a line matching pattern
  local pattern="$1"; shift
  local out rc
  out=$("$MTC" "$@" 2>&1 >/dev/null); rc=$?
  if [[ $rc -eq 0 ]]; then fail "mtc $* exited 0"; return; fi
  if ! grep -qE -- "$pattern" <<<"$out"; then fail "mtc $*: '$out' does not match '$pattern'"; return; fi
  echo "ok: mtc $* -> $(grep -E -- "$pattern" <<<"$out" | head -1)"
}

# The cli test's tiny ring run, with two shards and two rollout blocks so that two ranks can
# share the update and the rollouts.
BASE=(--obs precise --profile fast --set sim.horizon_steps=60 --set sim.warmup_steps=20
      --set train.minibatch=32 --set train.sgd_shards=2 --set train.rollout_blocks=2 --quiet)
TINY=("${BASE[@]}" --seed 4)

"$MTC" train ring "${TINY[@]}" --iterations 2 --threads 2 --out "$TMP/one" >/dev/null || fail "1 x 2 run"
"$MTC" train ring "${TINY[@]}" --iterations 2 --nproc 2 --store file --out "$TMP/file" >/dev/null || fail "2 x 1 FileStore run"
"$MTC" train ring "${TINY[@]}" --iterations 2 --nproc 2 --store tcp --out "$TMP/tcp" >/dev/null || fail "2 x 1 TCPStore run"
"$MTC" train ring "${BASE[@]}" --seed 5 --iterations 2 --nproc 2 --out "$TMP/seed5" >/dev/null || fail "seed 5 run"
d_one=$(digest "$TMP/one"); d_file=$(digest "$TMP/file"); d_tcp=$(digest "$TMP/tcp"); d_s5=$(digest "$TMP/seed5")
[[ -n "$d_one" && "$d_one" == "$d_file" ]] || fail "2 ranks (FileStore) gave $d_file, 1 rank x 2 threads $d_one"
[[ "$d_one" == "$d_tcp" ]] || fail "2 ranks (TCPStore) gave $d_tcp, 1 rank x 2 threads $d_one"
[[ -n "$d_s5" && "$d_s5" != "$d_one" ]] || fail "another seed gave the same weights over 2 ranks"
echo "ok: weights $d_one for 1 x 2, FileStore 2 x 1 and TCPStore 2 x 1 (seed 5: $d_s5)"
# Rank 0 alone writes the folder, and the logs are one process's (timings aside).
[[ $(cut -d, -f1-11 "$TMP/one/progress.csv") == $(cut -d, -f1-11 "$TMP/file/progress.csv") ]] || fail "progress.csv of 2 ranks differs from 1 rank's"
grep -q '"processes": 2' "$TMP/file/summary.json" || fail "summary.json does not record 2 processes"
ls "$TMP/file"/*.tmp "$TMP/file/train.pid" >/dev/null 2>&1 && fail "temporary files or train.pid left"
ls /tmp/mtc-rank-config-* >/dev/null 2>&1 && fail "a rank's temporary config was left in /tmp"

# Rank 1 killed half-way through iteration 2: the job fails naming rank 1, checkpoint.pt is
# iteration 1, and a resume with one process ends with the uninterrupted weights.
out=$(MTC_TEST_RANK=1 MTC_TEST_KILL_AT_ITERATION=2 "$MTC" train ring "${TINY[@]}" --iterations 2 \
      --nproc 2 --out "$TMP/killed" 2>&1 >/dev/null); rc=$?
[[ $rc -ne 0 ]] || fail "the job with a killed rank exited 0"
grep -qE "rank 1 of 2 .*killed by signal 9" <<<"$out" || fail "no line names the killed rank: $out"
[[ ! -e "$TMP/killed/summary.json" ]] || fail "the killed job finished"
[[ $(wc -l <"$TMP/killed/progress.csv") -eq 2 ]] || fail "progress.csv of the killed job is not iteration 1 only"
echo "ok: killed rank -> $(grep -E 'rank 1 of 2' <<<"$out" | head -1)"
"$MTC" train ring --resume --iterations 2 --threads 2 --out "$TMP/killed" --quiet >/dev/null || fail "resume after the kill"
[[ "$(digest "$TMP/killed")" == "$d_one" ]] || fail "killed + resumed weights $(digest "$TMP/killed") != $d_one"
# And resumed with 2 ranks from a one-process checkpoint, through the TCPStore.
"$MTC" train ring "${TINY[@]}" --iterations 1 --out "$TMP/half" >/dev/null || fail "1-iteration run"
"$MTC" train ring --resume --iterations 2 --nproc 2 --store tcp --out "$TMP/half" --quiet >/dev/null || fail "resume with 2 ranks"
[[ "$(digest "$TMP/half")" == "$d_one" ]] || fail "1 process then 2 ranks gave $(digest "$TMP/half") != $d_one"
echo "ok: resumed with another process count to the uninterrupted weights"

# Rank 1 hangs in iteration 1: rank 0 gives up after --dist-timeout, naming rank 1, and the
# launcher ends rank 1; the whole job is over within timeout + grace.
start=$(date +%s)
out=$(MTC_TEST_RANK=1 MTC_TEST_HANG_AT_ITERATION=1 timeout 60 "$MTC" train ring "${TINY[@]}" \
      --iterations 2 --nproc 2 --dist-timeout 3 --out "$TMP/hung" 2>&1 >/dev/null); rc=$?
took=$(($(date +%s) - start))
[[ $rc -ne 0 && $rc -ne 124 ]] || fail "the job with a hung rank exited $rc"
grep -qE "rank 0 of 2: rollout all-gather .*rank 1 \(at collective [0-9]+\) did not reach it" <<<"$out" || fail "rank 0 does not name the hung rank: $out"
grep -qE "rank 1 .*killed" <<<"$out" || fail "the launcher does not say it killed rank 1: $out"
[[ $took -lt 40 ]] || fail "the hung job took $took s"
echo "ok: hung rank -> $(grep -E 'did not reach' <<<"$out" | head -1) ($took s)"

# Clear errors instead of hangs.
expect_error "train.rollout_blocks is 1 but 2 processes split the rollouts" train ring "${TINY[@]}" --set train.rollout_blocks=1 --nproc 2 --out "$TMP/b1"
expect_error "train.sgd_shards is 1 but 2 processes share the update" train ring "${TINY[@]}" --set train.sgd_shards=1 --nproc 2 --out "$TMP/s1"
port=$(python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
python3 -c "import socket, time; s=socket.socket(); s.bind(('127.0.0.1', $port)); s.listen(); time.sleep(30)" &
holder=$!
sleep 0.5
expect_error "port is in use" train ring "${TINY[@]}" --nproc 2 --store tcp --master-port "$port" --dist-timeout 5 --out "$TMP/busy"
kill "$holder" 2>/dev/null; wait "$holder" 2>/dev/null
start=$(date +%s)
RANK=1 WORLD_SIZE=2 MASTER_ADDR=127.0.0.1 MASTER_PORT="$port" expect_error "rank 1 cannot reach the master 127.0.0.1:$port within 2 s" \
  train ring "${TINY[@]}" --dist-timeout 2 --out "$TMP/nomaster"
[[ $(($(date +%s) - start)) -lt 20 ]] || fail "an unreachable master took more than 20 s to report"
WORLD_SIZE=2 RANK=0 expect_error "needs MASTER_ADDR and MASTER_PORT" train ring "${TINY[@]}" --out "$TMP/noaddr"
WORLD_SIZE=2 RANK=7 MTC_STORE_FILE="$TMP/st" expect_error "RANK=7 is not an integer from 0 to 1" train ring "${TINY[@]}" --out "$TMP/badrank"

if [[ $fails -ne 0 ]]; then echo "$fails failure(s)"; exit 1; fi
echo "distributed: all passed"
