#!/usr/bin/env bash
# The command line as a user meets it: one clear error line and a non-zero exit for bad
# input, and the promised files and JSON keys for a real run.
set -uo pipefail
MTC="$1"
ROOT="$(cd "$(dirname "$0")/.." && pwd)"  # the source tree (configs/)
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
fails=0

expect_error() {  # expect_error <pattern> <args...>
  local pattern="$1"; shift
  local out rc
  out=$("$MTC" "$@" 2>&1 >/dev/null); rc=$?
  if [[ $rc -eq 0 ]]; then echo "FAIL: mtc $* exited 0"; fails=$((fails+1)); return; fi
  if [[ $(printf '%s\n' "$out" | wc -l) -ne 1 ]]; then
    echo "FAIL: mtc $* printed more than one error line:"; printf '%s\n' "$out"; fails=$((fails+1)); return
  fi
  if ! grep -qE -- "$pattern" <<<"$out"; then
    echo "FAIL: mtc $*: '$out' does not match '$pattern'"; fails=$((fails+1)); return
  fi
  echo "ok: mtc $* -> $out"
}

digest() { sed -n 's/.*"weights_digest": "\([0-9a-f]*\)".*/\1/p' "$1/summary.json"; }

expect_error "unknown environment 'rnig' \(did you mean 'ring'\?\)" simulate rnig --out "$TMP/x"
expect_error "--radius does not apply to ring" simulate ring --radius 20 --out "$TMP/x"
expect_error "--length does not apply to merge" simulate merge --length 230 --out "$TMP/x"
expect_error "length" simulate ring --length abc --out "$TMP/x"
expect_error "length" simulate ring --length -5 --out "$TMP/x"
expect_error "hv-noise" simulate ring --hv-noise -1 --out "$TMP/x"
expect_error "cannot hold 22 vehicles" simulate ring --length 100 --out "$TMP/x"
expect_error "steps" simulate ring --steps 0 --out "$TMP/x"
touch "$TMP/file"
expect_error "cannot write to output folder" simulate ring --out "$TMP/file/sub"
expect_error "--bogus" simulate ring --bogus

# A short real run: JSON keys, emission columns, time-space files.
if ! "$MTC" simulate ring --steps 1200 --seed 3 --out "$TMP/run" --json >"$TMP/out.json"; then
  echo "FAIL: simulate ring did not succeed"; fails=$((fails+1))
else
  for key in mean_speed_last_100s speed_std_last_100s min_speed_last_100s collisions steps_per_second vehicle_steps_per_second; do
    if ! grep -q "\"$key\"" "$TMP/out.json"; then echo "FAIL: JSON lacks $key"; fails=$((fails+1)); fi
  done
  if grep -q '"vehicle_steps_per_second": 0.0' "$TMP/out.json"; then echo "FAIL: vehicle_steps_per_second is 0"; fails=$((fails+1)); fi
  header=$(head -1 "$TMP/run/emission.csv")
  if [[ "$header" != "time,id,x,y,speed,headway,leader_id,edge_id,lane_number,relative_position" ]]; then
    echo "FAIL: emission header '$header'"; fails=$((fails+1))
  fi
  rows=$(($(wc -l <"$TMP/run/emission.csv") - 1))
  if [[ $rows -ne $((1201 * 22)) ]]; then echo "FAIL: emission has $rows rows"; fails=$((fails+1)); fi
  for f in summary.json time_space.csv time_space.gp; do
    [[ -s "$TMP/run/$f" ]] || { echo "FAIL: $f missing"; fails=$((fails+1)); }
  done
  if command -v gnuplot >/dev/null && [[ ! -s "$TMP/run/time_space.png" ]]; then
    echo "FAIL: gnuplot present but time_space.png missing"; fails=$((fails+1))
  fi
  echo "ok: simulate ring wrote its files"
fi

# Every environment runs and reports its paper metric.
for env in figure_eight intersection merge bottleneck; do
  if ! "$MTC" simulate $env --no-emission --out "$TMP/$env" --json >"$TMP/$env.json"; then
    echo "FAIL: simulate $env"; fails=$((fails+1)); continue
  fi
  grep -q '"paper_metric_value"' "$TMP/$env.json" || { echo "FAIL: $env lacks paper_metric_value"; fails=$((fails+1)); }
  grep -q '"collisions": 0' "$TMP/$env.json" || { echo "FAIL: $env had collisions"; fails=$((fails+1)); }
  if command -v gnuplot >/dev/null && [[ ! -s "$TMP/$env/time_space.png" ]]; then
    echo "FAIL: $env time_space.png missing"; fails=$((fails+1))
  fi
done
grep -q '"stopped_east_west_approaches"' "$TMP/intersection.json" || { echo "FAIL: intersection lacks its queue"; fails=$((fails+1)); }

# RL environment frames and config errors.
if "$MTC" render merge --frames 3 --out "$TMP/frames" >/dev/null; then
  for f in obs_00000.png obs_00002.png episode.gif overview.png; do
    [[ -s "$TMP/frames/$f" ]] || { echo "FAIL: render --frames did not write $f"; fails=$((fails+1)); }
  done
else
  echo "FAIL: render --frames"; fails=$((fails+1))
fi
# The same pictures from SUMO (issue 7), when this binary has the SUMO backend.
if "$MTC" render ring --help | grep -q sumo; then
  SUMO_HOME=${SUMO_HOME:-/usr/share/sumo} "$MTC" render bottleneck --network --engine sumo --steps 200 --out "$TMP/sumo-net.png" >/dev/null 2>&1 \
    && [[ -s "$TMP/sumo-net.png" ]] || { echo "FAIL: render --network --engine sumo"; fails=$((fails+1)); }
  SUMO_HOME=${SUMO_HOME:-/usr/share/sumo} "$MTC" render ring --frames 2 --engine sumo --out "$TMP/sumo-frames" >/dev/null 2>&1 \
    && [[ -s "$TMP/sumo-frames/obs_00001.png" ]] || { echo "FAIL: render --frames --engine sumo"; fails=$((fails+1)); }
  # Training on SUMO: one env, no evaluations during training; the run remembers its engine.
  ST=(--obs precise --profile fast --set sim.horizon_steps=40 --set sim.warmup_steps=10 --set train.minibatch=16 --quiet)
  expect_error "one simulation per process: use --envs 1 --set train.eval_every=0" train ring "${ST[@]}" --engine sumo --out "$TMP/st0"
  if SUMO_HOME=${SUMO_HOME:-/usr/share/sumo} "$MTC" train ring "${ST[@]}" --engine sumo --envs 1 --set train.eval_every=0 --iterations 1 --out "$TMP/st" >/dev/null 2>&1; then
    grep -q '"engine": "sumo"' "$TMP/st/summary.json" || { echo "FAIL: summary.json does not name the sumo engine"; fails=$((fails+1)); }
    SUMO_HOME=${SUMO_HOME:-/usr/share/sumo} "$MTC" train ring "${ST[@]}" --engine sumo --envs 1 --set train.eval_every=0 --iterations 1 --out "$TMP/st2" >/dev/null 2>&1
    "$MTC" train ring "${ST[@]}" --envs 1 --set train.eval_every=0 --iterations 1 --out "$TMP/stn" >/dev/null 2>&1
    [[ -n "$(digest "$TMP/st")" && "$(digest "$TMP/st")" == "$(digest "$TMP/st2")" ]] || { echo "FAIL: SUMO training is not deterministic"; fails=$((fails+1)); }
    [[ "$(digest "$TMP/st")" != "$(digest "$TMP/stn")" ]] || { echo "FAIL: SUMO and native training gave the same weights"; fails=$((fails+1)); }
    expect_error "this run trains on the sumo engine, not native" train ring --resume --engine native --iterations 2 --out "$TMP/st" --quiet
  else
    echo "FAIL: train --engine sumo"; fails=$((fails+1))
  fi
fi
printf 'env: ring\nsim:\n  dt_s: 0.1\n  horizon: 10\n' > "$TMP/bad.yaml"
expect_error "bad.yaml:4:3: unknown key 'sim.horizon' \(did you mean 'sim.horizon_steps'\?\)" render ring --frames 1 --config "$TMP/bad.yaml" --out "$TMP/f2"
expect_error "is for ring, not merge" render merge --frames 1 --config "$TMP/bad.yaml" --out "$TMP/f3"
expect_error "unknown key 'reward.speed_wieght'" render ring --frames 1 --set reward.speed_wieght=1 --out "$TMP/f4"
# Issue 15: bad numbers refused at the edge; nothing is written for them.
expect_error "iterations" train ring --iterations 0 --out "$TMP/n0"
expect_error "iterations" train ring --iterations -3 --out "$TMP/n0"
expect_error "envs" train ring --envs 0 --out "$TMP/n0"
expect_error "seed" train ring --seed -1 --out "$TMP/n0"
expect_error "a seed is an integer from 0 to 9223372036854775807, not '-1'" simulate ring --seed -1 --out "$TMP/n0"
expect_error "a seed is an integer" render ring --frames 1 --seed -3 --out "$TMP/n0"
expect_error "the value contains a control character" train merge --set $'sim.dt_s=0.1\nnetwork:\n  inflow_vph: 0' --out "$TMP/n0"
expect_error "contradicts --seed 1" train ring --seed 1 --set train.seed=3 --out "$TMP/n0"
[[ ! -e "$TMP/n0" ]] || { echo "FAIL: a refused command wrote $TMP/n0"; fails=$((fails+1)); }
# Config files from other editors: CRLF, a byte-order mark, a quoted env key.
printf 'env: ring\r\nsim:\r\n  horizon_steps: 100\r\n' >"$TMP/crlf.yaml"
printf '\xef\xbb\xbf"env": "ring"\n' >"$TMP/bom.yaml"
for c in crlf bom; do
  "$MTC" render ring --frames 1 --config "$TMP/$c.yaml" --out "$TMP/$c" >/dev/null 2>&1 || { echo "FAIL: $c config"; fails=$((fails+1)); }
done
# render: scenario flags and --steps honoured by --frames; --set refused by --network.
"$MTC" render ring --frames 1 --out "$TMP/rf0" >/dev/null
"$MTC" render ring --frames 1 --length 240 --out "$TMP/rf1" >/dev/null
"$MTC" render ring --frames 1 --steps 100 --out "$TMP/rf2" >/dev/null
"$MTC" render ring --frames 1 --steps 100 --hv-noise 0 --out "$TMP/rf3" >/dev/null
cmp -s "$TMP/rf0/overview.png" "$TMP/rf1/overview.png" && { echo "FAIL: render --frames ignored --length"; fails=$((fails+1)); }
cmp -s "$TMP/rf0/obs_00000.png" "$TMP/rf2/obs_00000.png" && { echo "FAIL: render --frames ignored --steps"; fails=$((fails+1)); }
cmp -s "$TMP/rf2/overview.png" "$TMP/rf3/overview.png" && { echo "FAIL: render --frames ignored --hv-noise"; fails=$((fails+1)); }
expect_error "--length does not apply to merge" render merge --frames 1 --length 230 --out "$TMP/rf4"
# render --network reads the config too (one config path for every command).
"$MTC" render ring --network --out "$TMP/net0.png" >/dev/null
"$MTC" render ring --network --set network.length_m=230 --out "$TMP/net1.png" >/dev/null
cmp -s "$TMP/net0.png" "$TMP/net1.png" && { echo "FAIL: render --network ignored --set network.length_m"; fails=$((fails+1)); }
expect_error "not both" render ring --network --frames 2 --out "$TMP/rf5"
# bench: a --filter typo writes nothing; a filtered run keeps the rows it did not measure.
"$MTC" bench --filter '^ring_step$' --min-time 0.01 --repetitions 1 --results-dir "$TMP/bench" >/dev/null 2>&1
csv=$(ls "$TMP"/bench/*/ring.csv 2>/dev/null | head -1)
if [[ -s "$csv" ]] && grep -q '^ring_step,' "$csv"; then
  cp "$csv" "$TMP/ring.csv.before"
  expect_error "--filter 'nosuchcase' matched no case \(nothing written\)" bench --filter nosuchcase --results-dir "$TMP/bench"
  cmp -s "$csv" "$TMP/ring.csv.before" || { echo "FAIL: bench --filter typo changed ring.csv"; fails=$((fails+1)); }
else
  echo "FAIL: bench --filter ring_step wrote no ring_step row"; fails=$((fails+1))
fi
"$MTC" envs | grep -q "configs/bottleneck.yaml" || { echo "FAIL: envs does not list config files"; fails=$((fails+1)); }

# Training: errors, run-folder files, and SIGKILL half-way + --resume ending with exactly the
# weights of an uninterrupted run (and of a run on another thread count).
TINY=(--obs precise --profile fast --set sim.horizon_steps=60 --set sim.warmup_steps=20 --set train.minibatch=32 --quiet)
expect_error "unknown key 'train.gama' \(did you mean 'train.gamma'\?\)" train ring "${TINY[@]}" --set train.gama=1 --out "$TMP/t0"
expect_error "needs image observations" train ring "${TINY[@]}" --set train.model=cnn --out "$TMP/t0"
expect_error "not a run folder" train ring --resume --out "$TMP/file" --quiet
if "$MTC" train ring "${TINY[@]}" --iterations 3 --seed 4 --out "$TMP/full" >/dev/null; then
  for f in config.yaml progress.csv checkpoint.pt summary.json; do
    [[ -s "$TMP/full/$f" ]] || { echo "FAIL: train did not write $f"; fails=$((fails+1)); }
  done
  ls "$TMP/full"/events.out.tfevents.* >/dev/null 2>&1 || { echo "FAIL: no TensorBoard event file"; fails=$((fails+1)); }
  [[ $(wc -l <"$TMP/full/progress.csv") -eq 4 ]] || { echo "FAIL: progress.csv should hold a header and 3 rows"; fails=$((fails+1)); }
  expect_error "already holds a run" train ring "${TINY[@]}" --iterations 3 --seed 4 --out "$TMP/full"
  ( MTC_TEST_KILL_AT_ITERATION=2 "$MTC" train ring "${TINY[@]}" --iterations 3 --seed 4 --out "$TMP/killed" >/dev/null 2>&1 ) 2>/dev/null
  [[ ! -e "$TMP/killed/summary.json" ]] || { echo "FAIL: the killed run finished"; fails=$((fails+1)); }
  "$MTC" train ring --resume --iterations 3 --out "$TMP/killed" --quiet >/dev/null
  "$MTC" train ring "${TINY[@]}" --iterations 3 --seed 4 --threads 2 --out "$TMP/threads2" >/dev/null
  "$MTC" train ring "${TINY[@]}" --iterations 3 --seed 5 --out "$TMP/seed5" >/dev/null
  d_full=$(digest "$TMP/full"); d_killed=$(digest "$TMP/killed"); d_t2=$(digest "$TMP/threads2"); d_s5=$(digest "$TMP/seed5")
  [[ -n "$d_full" && "$d_full" == "$d_killed" ]] || { echo "FAIL: killed+resumed weights $d_killed != uninterrupted $d_full"; fails=$((fails+1)); }
  [[ "$d_full" == "$d_t2" ]] || { echo "FAIL: 2 threads gave weights $d_t2 != $d_full"; fails=$((fails+1)); }
  [[ "$d_full" != "$d_s5" ]] || { echo "FAIL: another seed gave the same weights"; fails=$((fails+1)); }
  [[ $(cut -d, -f1-11 "$TMP/full/progress.csv") == $(cut -d, -f1-11 "$TMP/killed/progress.csv") ]] || { echo "FAIL: resumed progress.csv differs"; fails=$((fails+1)); }
  # Runs record the revision the binary was built from (wherever they start).
  src_rev=$(git -C "$(dirname "$0")/.." rev-parse --short HEAD 2>/dev/null)
  if [[ -n "$src_rev" ]] && ! grep -q "\"git_rev\": \"$src_rev" "$TMP/full/summary.json"; then
    echo "FAIL: summary.json does not record the build's revision $src_rev"; fails=$((fails+1))
  fi
  # The selected policy: best.pt (fast profile: evaluated every 2 iterations) by name.
  if "$MTC" eval "$TMP/full" --checkpoint best.pt --rollouts 1 >/dev/null 2>&1; then
    grep -q '"file": "best.pt"' "$TMP/full/eval.json" || { echo "FAIL: eval.json does not name best.pt"; fails=$((fails+1)); }
    grep -q "\"iteration\": $(sed -n 's/.*"iteration": \([0-9]*\).*/\1/p' "$TMP/full/best.json")," "$TMP/full/eval.json" \
      || { echo "FAIL: eval --checkpoint best.pt did not load best.json's iteration"; fails=$((fails+1)); }
  else
    echo "FAIL: eval --checkpoint best.pt"; fails=$((fails+1))
  fi
  echo "ok: train kill/resume, threads and seeds (weights $d_full)"
else
  echo "FAIL: train ring did not succeed"; fails=$((fails+1))
fi

# train.select_by: the same weights evaluated by the merge's in-network mean speed and by the
# speed with the waiting vehicles at 0; the latter is lower (vehicles wait to enter at
# iteration 1), and best.json says which one ranked.
for m in paper mean_speed_with_backlog; do
  "$MTC" train merge --obs precise --profile fast --iterations 1 --set train.eval_every=1 \
    --set train.select_by=$m --seed 3 --threads 2 --quiet --out "$TMP/sel-$m" >/dev/null
done
e_paper=$(cut -d, -f12 "$TMP/sel-paper/progress.csv" | tail -1)
e_back=$(cut -d, -f12 "$TMP/sel-mean_speed_with_backlog/progress.csv" | tail -1)
if python3 -c "import sys; sys.exit(not 0 < $e_back < $e_paper)" &&
   grep -q '"selected_by": "mean_speed_with_backlog"' "$TMP/sel-mean_speed_with_backlog/best.json" &&
   grep -q '"selected_by": "mean_speed"' "$TMP/sel-paper/best.json"; then
  echo "ok: select_by ranks merge by the backlog-inclusive speed ($e_back < $e_paper)"
else
  echo "FAIL: select_by: eval $e_back (with backlog) vs $e_paper (paper), best.json:"; cat "$TMP"/sel-*/best.json
  fails=$((fails+1))
fi

# train.eval_randomize: the evaluation's rings drawn as training draws them (another metric,
# the same training); train.keep_eval_checkpoints: each evaluated iteration's checkpoint kept
# and evaluable by name.
EV=(train ring --obs precise --profile fast --iterations 2 --set sim.horizon_steps=200
    --set sim.warmup_steps=100 --set train.eval_every=1 --set train.eval_envs=3 --seed 2
    --threads 2 --quiet)
"$MTC" "${EV[@]}" --out "$TMP/ev-fixed" >/dev/null
"$MTC" "${EV[@]}" --set train.eval_randomize=true --set train.keep_eval_checkpoints=true \
  --out "$TMP/ev-rand" >/dev/null
[[ $(cut -d, -f1-11 "$TMP/ev-fixed/progress.csv") == $(cut -d, -f1-11 "$TMP/ev-rand/progress.csv") ]] \
  || { echo "FAIL: eval_randomize changed the training"; fails=$((fails+1)); }
[[ $(cut -d, -f12 "$TMP/ev-fixed/progress.csv") != $(cut -d, -f12 "$TMP/ev-rand/progress.csv") ]] \
  || { echo "FAIL: eval_randomize did not change the evaluation"; fails=$((fails+1)); }
[[ ! -e "$TMP/ev-fixed/checkpoints" && -s "$TMP/ev-rand/checkpoints/it0001.pt" ]] \
  || { echo "FAIL: keep_eval_checkpoints did not keep exactly when asked"; fails=$((fails+1)); }
cmp -s "$TMP/ev-rand/checkpoints/it0002.pt" "$TMP/ev-rand/checkpoint.pt" \
  || { echo "FAIL: the kept checkpoint of the last iteration is not checkpoint.pt"; fails=$((fails+1)); }
"$MTC" eval "$TMP/ev-rand" --checkpoint checkpoints/it0001.pt --rollouts 1 >/dev/null 2>&1 \
  && grep -q '"iteration": 1,' "$TMP/ev-rand/eval.json" \
  || { echo "FAIL: eval --checkpoint checkpoints/it0001.pt"; fails=$((fails+1)); }
expect_error "is not checkpoint.pt, best.pt or checkpoints/it<NNNN>.pt" eval "$TMP/ev-rand" --checkpoint ../best.pt
# train.eval_standstill_share: the evaluation's episodes start with the RV held still (the same
# training, another evaluation); mtc eval --standstill-starts does it after training.
"$MTC" "${EV[@]}" --set train.eval_standstill_share=1 --set train.standstill_start_s=5 \
  --out "$TMP/ev-stop" >/dev/null
[[ $(cut -d, -f1-11 "$TMP/ev-fixed/progress.csv") == $(cut -d, -f1-11 "$TMP/ev-stop/progress.csv") ]] \
  || { echo "FAIL: eval_standstill_share changed the training"; fails=$((fails+1)); }
[[ $(cut -d, -f12 "$TMP/ev-fixed/progress.csv") != $(cut -d, -f12 "$TMP/ev-stop/progress.csv") ]] \
  || { echo "FAIL: eval_standstill_share did not change the evaluation"; fails=$((fails+1)); }
ss_metric() { "$MTC" eval "$TMP/ev-fixed" --rollouts 2 --seed 5 "$@" --json 2>/dev/null | grep '"metric_mean"'; }
moving=$(ss_metric); stopped=$(ss_metric --standstill-starts 1)
[[ -n $moving && -n $stopped && $moving != "$stopped" ]] && grep -q '"standstill_starts": 1.0' "$TMP/ev-fixed/eval.json" \
  || { echo "FAIL: eval --standstill-starts 1 ($stopped) vs none ($moving)"; fails=$((fails+1)); }
expect_error "standstill-starts" eval "$TMP/ev-fixed" --standstill-starts 1.5

# Same seed, same result; another seed, another result.
# simulate, baseline and bench read configs/<env>.yaml (or --config) and --set like train and eval:
# the config's horizon and noise reach them, and the default config gives the defaults' run.
sed 's/^  horizon_steps: 3000/  horizon_steps: 1000/' "$ROOT/configs/ring.yaml" >"$TMP/ring-h1000.yaml"
grep -q '"steps": 4000' <("$MTC" simulate ring --config "$TMP/ring-h1000.yaml" --no-emission --out "$TMP/ch" --json) \
  || { echo "FAIL: simulate --config ignored the config's horizon"; fails=$((fails+1)); }
grep -q '"steps": 6000' <("$MTC" simulate ring --no-emission --out "$TMP/cd" --json) \
  || { echo "FAIL: simulate's default is not configs/ring.yaml's warm-up + horizon"; fails=$((fails+1)); }
hs0=$("$MTC" simulate ring --steps 400 --no-emission --out "$TMP/cs0" --json | grep state_hash)
hs1=$("$MTC" simulate ring --steps 400 --set sim.hv_noise=0 --no-emission --out "$TMP/cs1" --json | grep state_hash)
[[ "$hs0" != "$hs1" ]] || { echo "FAIL: simulate ignored --set sim.hv_noise"; fails=$((fails+1)); }
"$MTC" baseline figure_eight --seeds 1 --out "$TMP/bl0" >/dev/null 2>&1
"$MTC" baseline figure_eight --seeds 1 --set sim.hv_noise=0 --out "$TMP/bl1" >/dev/null 2>&1
cmp -s "$TMP/bl0/baseline.csv" "$TMP/bl1/baseline.csv" && { echo "FAIL: baseline ignored --set sim.hv_noise"; fails=$((fails+1)); }
expect_error "--config is for one environment" baseline all --config "$ROOT/configs/ring.yaml" --out "$TMP/bl2"
h1=$("$MTC" simulate ring --steps 800 --seed 5 --no-emission --out "$TMP/a" --json | grep state_hash)
h2=$("$MTC" simulate ring --steps 800 --seed 5 --no-emission --out "$TMP/b" --json | grep state_hash)
h3=$("$MTC" simulate ring --steps 800 --seed 6 --no-emission --out "$TMP/c" --json | grep state_hash)
[[ "$h1" == "$h2" ]] || { echo "FAIL: same seed gave $h1 vs $h2"; fails=$((fails+1)); }
[[ "$h1" != "$h3" ]] || { echo "FAIL: different seeds gave the same hash"; fails=$((fails+1)); }

# mtc eval / sweep: clear errors for bad run folders; a tiny run evaluates twice to the same
# eval.json numbers and sweeps the ring's seven densities.
expect_error "run folder '.*' does not exist" eval "$TMP/no-such-run"
mkdir -p "$TMP/empty-run"
expect_error "not a run folder" eval "$TMP/empty-run"
if "$MTC" train ring --obs precise --profile fast --iterations 1 --set sim.horizon_steps=200 \
     --set sim.warmup_steps=100 --out "$TMP/tiny" --quiet >/dev/null; then
  cp "$TMP/tiny/config.yaml" "$TMP/empty-run/config.yaml"
  expect_error "has no checkpoint.pt" eval "$TMP/empty-run"
  expect_error "has no best.pt \(best.pt needs train.eval_every > 0" eval "$TMP/tiny" --checkpoint best.pt
  "$MTC" eval "$TMP/tiny" --rollouts 3 --threads 2 >/dev/null 2>&1 && cp "$TMP/tiny/eval.json" "$TMP/e1.json"
  "$MTC" eval "$TMP/tiny" --rollouts 3 --threads 1 >/dev/null 2>&1 && cp "$TMP/tiny/eval.json" "$TMP/e2.json"
  if ! cmp -s "$TMP/e1.json" "$TMP/e2.json"; then echo "FAIL: eval.json differs between runs"; fails=$((fails+1)); fi
  grep -q '"metric_mean"' "$TMP/e1.json" || { echo "FAIL: eval.json lacks metric_mean"; fails=$((fails+1)); }
  # --out: an evaluation at another setting goes elsewhere and leaves the run's eval.json.
  "$MTC" eval "$TMP/tiny" --rollouts 1 --set network.length_m=240 --out "$TMP/elsewhere" >/dev/null 2>&1
  cmp -s "$TMP/tiny/eval.json" "$TMP/e2.json" || { echo "FAIL: eval --out changed the run's eval.json"; fails=$((fails+1)); }
  grep -Eq '"ring_length_m": 240(\.0)?,' "$TMP/elsewhere/eval.json" || { echo "FAIL: eval --out did not write its eval.json there"; fails=$((fails+1)); }
  if "$MTC" sweep "$TMP/tiny" --rollouts 1 >/dev/null 2>&1; then
    rows=$(($(wc -l <"$TMP/tiny/sweep.csv") - 1))
    [[ $rows -eq 7 ]] || { echo "FAIL: ring sweep has $rows rows"; fails=$((fails+1)); }
  else
    echo "FAIL: mtc sweep failed"; fails=$((fails+1))
  fi
  echo "ok: eval is deterministic, sweep wrote its rows"
else
  echo "FAIL: tiny training run failed"; fails=$((fails+1))
fi

# mtc reproduce end to end on the ring (tiny episodes, two training seeds): REPORT.md with
# per-seed columns and the CI, the learning-curve figure, the SUMO transfer column when SUMO
# is built in; a rerun with --stochastic redoes the evaluations (sampled actions) but not the
# training.
R=(reproduce --envs ring --seeds 2 --iterations 1 --rollouts 1 --threads 2 --out "$TMP/repro"
   --set sim.horizon_steps=60 --set sim.warmup_steps=20 --set train.minibatch=32
   --set train.sgd_iters=1 --set train.eval_every=1 --set train.eval_envs=1)
TR=(--transfer --transfer-rollouts 1)
if SUMO_HOME=${SUMO_HOME:-/usr/share/sumo} "$MTC" "${R[@]}" "${TR[@]}" >"$TMP/repro.log" 2>&1; then
  for f in REPORT.md figures/ring_grid.png figures/ring_learning.png figures/ring_learning.csv \
           figures/ring_learning.gp runs/ring-image-s0/sweep.json runs/ring-image-s1/sweep.json \
           runs/ring-precise-s1/eval.json; do
    [[ -s "$TMP/repro/$f" ]] || { echo "FAIL: reproduce did not write $f"; fails=$((fails+1)); }
  done
  grep -q '^  seed: 1\b' "$TMP/repro/runs/ring-image-s1/config.yaml" \
    || { echo "FAIL: ring-image-s1 was not trained with train.seed 1"; fails=$((fails+1)); }
  grep -q "policy mean actions" "$TMP/repro/REPORT.md" || { echo "FAIL: REPORT.md lacks its protocol"; fails=$((fails+1)); }
  grep -q "| seed 0 | seed 1 | mean | 95 % CI |" "$TMP/repro/REPORT.md" || { echo "FAIL: REPORT.md lacks per-seed columns"; fails=$((fails+1)); }
  grep -Eq "\| [0-9.]+ \[[0-9.-]+, [0-9.-]+\] \|" "$TMP/repro/REPORT.md" || { echo "FAIL: REPORT.md lacks a mean [CI] cell"; fails=$((fails+1)); }
  grep -q "figures/ring_learning.png" "$TMP/repro/REPORT.md" || { echo "FAIL: REPORT.md lacks the learning curve"; fails=$((fails+1)); }
  grep -q "1000000007" "$TMP/repro/runs/ring-precise-s0/eval.json" || { echo "FAIL: eval.json lacks the evaluation seed base"; fails=$((fails+1)); }
  if grep -q "SUMO transfer skipped" "$TMP/repro.log"; then
    grep -q "SUMO transfer skipped" "$TMP/repro/REPORT.md" || { echo "FAIL: REPORT.md does not say the transfer was skipped"; fails=$((fails+1)); }
  else
    [[ -s "$TMP/repro/runs/ring-image-s1/eval_sumo.json" ]] || { echo "FAIL: reproduce --transfer did not write eval_sumo.json"; fails=$((fails+1)); }
    grep -q "native engine and SUMO" "$TMP/repro/REPORT.md" || { echo "FAIL: REPORT.md lacks the transfer table"; fails=$((fails+1)); }
  fi
  cp "$TMP/repro/runs/ring-precise-s1/summary.json" "$TMP/summary-before.json"
  if "$MTC" "${R[@]}" --stochastic >/dev/null 2>&1; then
    grep -q '"stochastic": true' "$TMP/repro/runs/ring-precise-s1/eval.json" || { echo "FAIL: reproduce --stochastic kept the old evaluation"; fails=$((fails+1)); }
    cmp -s "$TMP/summary-before.json" "$TMP/repro/runs/ring-precise-s1/summary.json" || { echo "FAIL: reproduce --stochastic retrained"; fails=$((fails+1)); }
    grep -q "sampled policy actions" "$TMP/repro/REPORT.md" || { echo "FAIL: REPORT.md does not say sampled actions"; fails=$((fails+1)); }
    # --report-only: the same REPORT.md (but for its date and command) and figures from the
    # files alone; nothing trained or evaluated, not even a missing all-HV evaluation.
    body() { grep -v -e '^- command:' -e '^- date' "$1"; }
    body "$TMP/repro/REPORT.md" >"$TMP/report-before.md"
    runs_before=$(cd "$TMP/repro/runs" && find . -type f -exec sha256sum {} + | sort)
    rm "$TMP/repro/figures/ring_grid.png" "$TMP/repro/figures/ring_eval_all_hv.json"
    "$MTC" "${R[@]}" --stochastic --report-only >"$TMP/report-only.log" 2>&1 \
      || { echo "FAIL: reproduce --report-only"; cat "$TMP/report-only.log"; fails=$((fails+1)); }
    cmp -s <(body "$TMP/repro/REPORT.md") "$TMP/report-before.md" \
      || { echo "FAIL: --report-only wrote another REPORT.md"; fails=$((fails+1)); }
    [[ $(cd "$TMP/repro/runs" && find . -type f -exec sha256sum {} + | sort) == "$runs_before" ]] \
      || { echo "FAIL: --report-only changed a run folder"; fails=$((fails+1)); }
    [[ -s "$TMP/repro/figures/ring_grid.png" && ! -e "$TMP/repro/figures/ring_eval_all_hv.json" ]] \
      || { echo "FAIL: --report-only did not redraw the grid or evaluated all-HV"; fails=$((fails+1)); }
    grep -q "report-only evaluates nothing: the figures lack the all-HV evaluation" "$TMP/report-only.log" \
      || { echo "FAIL: --report-only did not say the all-HV evaluation is missing"; fails=$((fails+1)); }
    ! grep -qE "\] (train|evaluate) " "$TMP/report-only.log" \
      || { echo "FAIL: --report-only ran a training or evaluation stage"; fails=$((fails+1)); }
    # A run folder trained under another config is refused, not skipped or resumed.
    expect_error "runs/ring-precise-s0 was trained with train.lr = 0.0002, but the budget and recipe now give 0.001" \
      "${R[@]}" --set train.lr=0.001
    # ... and refused before any other run trains or evaluates, when it is the last folder.
    cfg1=$TMP/repro/runs/ring-precise-s1/config.yaml
    cp "$cfg1" "$TMP/cfg1.yaml"
    sed -i 's/^  clip: .*/  clip: 0.25/' "$cfg1"
    ! "$MTC" "${R[@]}" >"$TMP/stale.log" 2>&1 && grep -q "ring-precise-s1 was trained with train.clip = 0.25" "$TMP/stale.log" \
      && ! grep -qE "\] (train|evaluate) " "$TMP/stale.log" \
      || { echo "FAIL: reproduce did not refuse the stale last folder before the other runs"; cat "$TMP/stale.log"; fails=$((fails+1)); }
    cp "$TMP/cfg1.yaml" "$cfg1"
    echo "ok: reproduce --seeds 2 wrote REPORT.md (per seed, CI, learning curve); --stochastic re-evaluated without retraining"
  else
    echo "FAIL: reproduce --stochastic"; fails=$((fails+1))
  fi
else
  echo "FAIL: reproduce"; tail -20 "$TMP/repro.log"; fails=$((fails+1))
fi
expect_error "budget" reproduce --budget huge --out "$TMP/repro-bad"

if [[ $fails -ne 0 ]]; then echo "$fails CLI check(s) failed"; exit 1; fi
echo "all CLI checks passed"
