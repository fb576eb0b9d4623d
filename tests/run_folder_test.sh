#!/usr/bin/env bash
# A run folder as a small database with one writer (issue 15, docs/reliability.md):
#  - a kill at every rename and at every write of a training run (strace's fault injection
#    at the real system calls), then a resume, ends with the uninterrupted run's weights,
#    best.pt, best.json and progress.csv;
#  - a second writer is refused with the holder's pid;
#  - a refused resume (contradicting flags, another run's or a damaged checkpoint, an edited
#    config.yaml) is one line and changes no byte on disk;
#  - a full disk is one line naming the file, and leaves no .tmp behind.
set -uo pipefail
MTC="$1"
TMP=$(mktemp -d)
trap 'kill $(jobs -p) 2>/dev/null; rm -rf "$TMP"' EXIT
fails=0
fail() { echo "FAIL: $*"; fails=$((fails+1)); }

expect_error() {  # expect_error <pattern> <args...>: non-zero exit, one line matching pattern
  local pattern="$1"; shift
  local out rc
  out=$("$MTC" "$@" 2>&1 >/dev/null); rc=$?
  if [[ $rc -eq 0 ]]; then fail "mtc $* exited 0"; return; fi
  if [[ $(printf '%s\n' "$out" | wc -l) -ne 1 ]]; then fail "mtc $* printed more than one line: $out"; return; fi
  if ! grep -qE -- "$pattern" <<<"$out"; then fail "mtc $*: '$out' does not match '$pattern'"; return; fi
  echo "ok: mtc $* -> $out"
}

digest() { sed -n 's/.*"weights_digest": "\([0-9a-f]*\)".*/\1/p' "$1/summary.json"; }
# A checkpoint's header (line 2, JSON) field, e.g. header_field best.pt iteration.
header_field() { sed -n 2p "$1" | sed -n "s/.*\"$2\":\"\{0,1\}\([^,\"}]*\).*/\1/p"; }
best_iteration() { sed -n 's/.*"iteration": \([0-9]*\).*/\1/p' "$1/best.json"; }
snapshot() { (cd "$1" && find . -type f | sort | xargs sha256sum); }

BASE=(--obs precise --profile fast --set sim.horizon_steps=60 --set sim.warmup_steps=20
      --set train.minibatch=32 --set train.eval_every=1 --seed 4 --quiet)
TINY=("${BASE[@]}" --iterations 2)
"$MTC" train ring "${TINY[@]}" --out "$TMP/ref" >/dev/null || { echo "FAIL: reference run"; exit 1; }
ref_digest=$(digest "$TMP/ref")
ref_best=$(best_iteration "$TMP/ref")
ref_best_weights=$(header_field "$TMP/ref/best.pt" weights_digest)
[[ "$(header_field "$TMP/ref/best.pt" iteration)" == "$ref_best" ]] || fail "best.pt is not best.json's iteration"

# Is the folder what the uninterrupted run left? (after a kill and a resume)
check_like_ref() {  # check_like_ref <dir> <what>
  local d="$1" what="$2"
  [[ "$(digest "$d")" == "$ref_digest" ]] || { fail "$what: weights $(digest "$d") != $ref_digest"; return; }
  [[ "$(best_iteration "$d")" == "$ref_best" ]] || { fail "$what: best.json iteration $(best_iteration "$d") != $ref_best"; return; }
  [[ "$(header_field "$d/best.pt" weights_digest)" == "$ref_best_weights" ]] || { fail "$what: best.pt holds other weights"; return; }
  [[ "$(cut -d, -f1-11 "$d/progress.csv")" == "$(cut -d, -f1-11 "$TMP/ref/progress.csv")" ]] || { fail "$what: progress.csv differs"; return; }
  [[ -z "$(find "$d" -name '*.tmp')" ]] || { fail "$what: left $(find "$d" -name '*.tmp')"; return; }
  [[ ! -e "$d/train.pid" ]] || { fail "$what: left train.pid"; return; }
}

# Kill at the n-th call of a system call, then continue as scripts/run.sh does (resume if
# there is a checkpoint, else start again); returns 10 once n is past the last call.
kill_and_resume() {  # kill_and_resume <syscall> <n>
  local d="$TMP/kill-$1-$2"
  if ( strace -f -qq -o /dev/null -e trace="$1" -e inject="$1":signal=SIGKILL:when="$2" \
         "$MTC" train ring "${TINY[@]}" --out "$d" >/dev/null 2>&1 ) 2>/dev/null; then
    rm -rf "$d"; return 10
  fi
  if [[ -e "$d/checkpoint.pt" ]]; then
    "$MTC" train ring --resume --out "$d" --quiet >/dev/null 2>"$d.err" || { cat "$d.err"; fail "resume after killing $1 #$2"; return; }
  else
    "$MTC" train ring "${TINY[@]}" --out "$d" >/dev/null 2>"$d.err" || { cat "$d.err"; fail "restart after killing $1 #$2"; return; }
  fi
  check_like_ref "$d" "killed at $1 #$2"
  rm -rf "$d"
}
for call in rename write; do
  n=1
  while [[ $n -lt 200 ]]; do
    kill_and_resume "$call" "$n"
    [[ $? -eq 10 ]] && break
    n=$((n+1))
  done
  [[ $n -gt 3 && $n -lt 200 ]] || fail "the kill loop over $call stopped after $n calls"
  echo "ok: killed at each of $((n-1)) ${call} calls, resumed: weights, best.pt, best.json, progress.csv as uninterrupted"
done

# One writer: a second train into a folder in use is refused with the holder's pid.
"$MTC" train ring "${BASE[@]}" --iterations 200 --out "$TMP/busy" >/dev/null 2>&1 &
holder=$!
for _ in $(seq 100); do [[ -s "$TMP/busy/train.pid" ]] && break; sleep 0.1; done
expect_error "'.*busy' is in use by another mtc process \(pid $holder\)" train ring "${TINY[@]}" --out "$TMP/busy"
expect_error "in use by another mtc process \(pid $holder\)" train ring --resume --out "$TMP/busy" --quiet
kill "$holder"; wait "$holder" 2>/dev/null

# A refused resume changes nothing on disk.
cp -r "$TMP/ref" "$TMP/r"
before=$(snapshot "$TMP/r")
expect_error "this run trains ring, not merge" train merge --resume --out "$TMP/r" --quiet
expect_error "--obs image contradicts the run: observation.kind is precise" train ring --resume --obs image --out "$TMP/r" --quiet
expect_error "--seed 9 contradicts the run: train.seed is 4" train ring --resume --seed 9 --out "$TMP/r" --quiet
expect_error "--profile paper contradicts the run" train ring --resume --profile paper --out "$TMP/r" --quiet
expect_error "--set train.lr=0.5 contradicts the run: train.lr is 0.0002" train ring --resume --set train.lr=0.5 --out "$TMP/r" --quiet
expect_error "has done 2 iterations, more than the 1 asked" train ring --resume --iterations 1 --out "$TMP/r" --quiet
[[ "$(snapshot "$TMP/r")" == "$before" ]] || fail "a refused resume changed the run folder"
# Another run's checkpoint, a flipped byte, an edited config.yaml: refused before loading.
"$MTC" train ring "${BASE[@]}" --set train.mlp_hidden=64 --iterations 1 --out "$TMP/small" >/dev/null
cp "$TMP/r/checkpoint.pt" "$TMP/good.pt"
cp "$TMP/small/checkpoint.pt" "$TMP/r/checkpoint.pt"
before=$(snapshot "$TMP/r")
expect_error "checkpoint '.*checkpoint.pt' holds a mlp \(.*64-64 tanh.*\), this run builds a mlp \(.*256-256" train ring --resume --out "$TMP/r" --quiet
expect_error "holds a mlp" eval "$TMP/r" --rollouts 1
[[ "$(snapshot "$TMP/r")" == "$before" ]] || fail "a refused resume (another run's checkpoint) changed the run folder"
cp "$TMP/good.pt" "$TMP/r/checkpoint.pt"
printf '\x55' | dd of="$TMP/r/checkpoint.pt" bs=1 seek=20000 conv=notrunc status=none
before=$(snapshot "$TMP/r")
expect_error "checkpoint '.*checkpoint.pt' is damaged \(checksum" train ring --resume --iterations 3 --out "$TMP/r" --quiet
expect_error "is damaged \(checksum" eval "$TMP/r" --rollouts 1
[[ "$(snapshot "$TMP/r")" == "$before" ]] || fail "a refused resume (checkpoint) changed the run folder"
cp "$TMP/good.pt" "$TMP/r/checkpoint.pt"
cp "$TMP/r/config.yaml" "$TMP/config.good"
sed -i 's/^  mlp_hidden: 256/  mlp_hidden: 128/' "$TMP/r/config.yaml"
before=$(snapshot "$TMP/r")
expect_error "holds a mlp \(.*256-256.*\), this run builds a mlp \(.*128-128" train ring --resume --iterations 3 --out "$TMP/r" --quiet
[[ "$(snapshot "$TMP/r")" == "$before" ]] || fail "a refused resume (edited config) changed the run folder"
sed -i 's/^  gamma: .*/  gamma: 0.5/' "$TMP/r/config.yaml"; sed -i 's/^  mlp_hidden: 128/  mlp_hidden: 256/' "$TMP/r/config.yaml"
before=$(snapshot "$TMP/r")
expect_error "was trained with train.gamma: 0.999, this run has train.gamma: 0.5" eval "$TMP/r" --rollouts 1
[[ "$(snapshot "$TMP/r")" == "$before" ]] || fail "a refused eval changed the run folder"
sed -n '/^train:/q;p' "$TMP/config.good" >"$TMP/r/config.yaml"  # no train: section
expect_error "was trained with train.profile: fast, this run has train.profile: paper" train ring --resume --out "$TMP/r" --quiet
cp "$TMP/config.good" "$TMP/r/config.yaml"

# Garbage in progress.csv and a damaged best.json are repaired on resume, with a warning.
echo "garbage,,," >>"$TMP/r/progress.csv"
echo "{oops" >"$TMP/r/best.json"
if "$MTC" train ring --resume --iterations 3 --out "$TMP/r" --quiet >/dev/null 2>"$TMP/r.err"; then
  grep -q "progress.csv: dropped 1 line(s)" "$TMP/r.err" || fail "no warning about the dropped progress.csv line"
  [[ $(grep -c garbage "$TMP/r/progress.csv") -eq 0 && $(wc -l <"$TMP/r/progress.csv") -eq 4 ]] || fail "progress.csv kept garbage"
  grep -q "^    iterations: 3\|^  iterations: 3" "$TMP/r/config.yaml" || fail "config.yaml does not record --iterations 3"
  b=$(best_iteration "$TMP/r")
  [[ -n "$b" && "$(header_field "$TMP/r/best.pt" iteration)" == "$b" ]] || fail "best.json was not rebuilt from best.pt"
  echo "ok: resume repaired progress.csv and best.json, recorded --iterations 3"
else
  cat "$TMP/r.err"; fail "resume with garbage in progress.csv"
fi

# A full disk: one line naming the file, the old checkpoint intact, no .tmp left behind.
cp -r "$TMP/ref" "$TMP/full"
old=$(sha256sum <"$TMP/full/checkpoint.pt")
out=$(strace -f -qq -o /dev/null -P "$TMP/full/checkpoint.pt.tmp" -e trace=write -e inject=write:error=ENOSPC \
      "$MTC" train ring --resume --iterations 3 --out "$TMP/full" --quiet 2>&1 >/dev/null)
if [[ $? -ne 0 && $(printf '%s\n' "$out" | wc -l) -eq 1 ]] && grep -q "cannot write checkpoint '.*checkpoint.pt': No space left on device" <<<"$out"; then
  echo "ok: full disk -> $out"
else
  fail "full disk: '$out'"
fi
[[ "$(sha256sum <"$TMP/full/checkpoint.pt")" == "$old" ]] || fail "full disk damaged checkpoint.pt"
[[ -z "$(find "$TMP/full" -name '*.tmp')" ]] || fail "full disk left $(find "$TMP/full" -name '*.tmp')"
"$MTC" train ring --resume --iterations 3 --out "$TMP/full" --quiet >/dev/null || fail "resume after the full disk"

if [[ $fails -ne 0 ]]; then echo "$fails run-folder check(s) failed"; exit 1; fi
echo "all run-folder checks passed"
