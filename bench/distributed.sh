#!/usr/bin/env bash
# Distributed training on one host: the same pixel ring run as 1 process x 2 threads and as
# 2 processes x 1 thread (--nproc 2, FileStore), both with train.sgd_shards=2 so that they
# give the same weights; iteration time, samples/s and the bytes each rank received from
# collectives per iteration into bench/results/<machine>/distributed.csv.
# usage: bench/distributed.sh build/release/apps/mtc/mtc [iterations]
set -euo pipefail
MTC="$1"
ITER="${2:-3}"
ROOT=$(cd "$(dirname "$0")/.." && pwd)
MACHINE=amd-epyc-2cpu
OUT="$ROOT/bench/results/$MACHINE/distributed.csv"
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
RUN=(ring --obs image --profile fast --set sim.horizon_steps=750 --set train.sgd_shards=2 --set train.rollout_blocks=2
     --set train.eval_every=0 --seed 1 --iterations "$ITER" --quiet)
rev=$(git -C "$ROOT" rev-parse --short HEAD)$(git -C "$ROOT" diff --quiet || echo -dirty)
date=$(date -u +%Y-%m-%dT%H:%M:%SZ)

echo "case,processes,threads,iterations,s_per_iteration,rollout_s,update_s,samples_per_s,received_bytes_per_iteration,parameters,samples_per_iteration,weights_digest,load_before,machine,git_rev,date" >"$TMP/rows"
one() {  # one <case> <processes> <threads>
  local load
  load=$(cut -d' ' -f1 /proc/loadavg)
  if [[ $2 -gt 1 ]]; then
    nice -n 19 "$MTC" train "${RUN[@]}" --nproc "$2" --threads "$3" --out "$TMP/$1" >/dev/null
  else
    nice -n 19 "$MTC" train "${RUN[@]}" --threads "$3" --out "$TMP/$1" >/dev/null
  fi
  # Means over the iterations of progress.csv (rollout_s, update_s, samples_per_s columns).
  python3 - "$TMP/$1" "$1" "$2" "$3" "$load" "$MACHINE" "$rev" "$date" >>"$TMP/rows" <<'PY'
import csv, json, sys
d, case, p, t, load, machine, rev, date = sys.argv[1:]
rows = list(csv.DictReader(open(d + "/progress.csv")))
s = json.load(open(d + "/summary.json"))
n = len(rows)
ro = sum(float(r["rollout_s"]) for r in rows) / n
up = sum(float(r["update_s"]) for r in rows) / n
sps = sum(float(r["samples_per_s"]) for r in rows) / n
print(f"{case},{p},{t},{n},{ro + up:.3f},{ro:.3f},{up:.3f},{sps:.1f},"
      f"{s.get('received_bytes_per_iteration', 0):.0f},{s['parameters']},"
      f"{int(rows[0]['env_steps'])},{s['weights_digest']},{load},{machine},{rev},{date}")
PY
}
one ring_image/1x2 1 2
one ring_image/2x1 2 1
cp "$TMP/rows" "$OUT"
cat "$OUT"
