#!/usr/bin/env bash
# Two hosts on one machine: rank 0 and rank 1 in network namespaces of their own, joined
# by a veth pair with their own addresses (10.213.0.1 and .2), launched the way a cluster
# launcher does (RANK, WORLD_SIZE, MASTER_ADDR, MASTER_PORT, GLOO_SOCKET_IFNAME). Their
# only link is the veth pair, so the TCPStore and Gloo traffic goes over it. The weights
# must equal one process's with two threads. Needs root (CAP_NET_ADMIN); exits 77 (ctest:
# skipped) without it.
set -uo pipefail
MTC="$1"
probe="mtcp$$"
if [[ $(id -u) -ne 0 ]] || ! ip netns add "$probe" 2>/dev/null; then
  echo "skipped: creating network namespaces needs root (CAP_NET_ADMIN)"
  exit 77
fi
ip netns del "$probe"
TMP=$(mktemp -d)
A="mtca$$" B="mtcb$$" VA="mva$$" VB="mvb$$"
cleanup() { ip netns del "$A" 2>/dev/null; ip netns del "$B" 2>/dev/null; rm -rf "$TMP"; }
trap cleanup EXIT
fails=0
fail() { echo "FAIL: $*"; fails=$((fails+1)); }
digest() { sed -n 's/.*"weights_digest": "\([0-9a-f]*\)".*/\1/p' "$1/summary.json" 2>/dev/null; }

ip netns add "$A" && ip netns add "$B" || { echo "FAIL: ip netns add"; exit 1; }
ip link add "$VA" type veth peer name "$VB" || { echo "FAIL: ip link add veth"; exit 1; }
ip link set "$VA" netns "$A" && ip link set "$VB" netns "$B"
ip -n "$A" addr add 10.213.0.1/24 dev "$VA" && ip -n "$B" addr add 10.213.0.2/24 dev "$VB"
ip -n "$A" link set "$VA" up && ip -n "$B" link set "$VB" up
ip -n "$A" link set lo up && ip -n "$B" link set lo up

TINY=(--obs precise --profile fast --set sim.horizon_steps=60 --set sim.warmup_steps=20
      --set train.minibatch=32 --set train.sgd_shards=2 --set train.rollout_blocks=2 --seed 4 --quiet --iterations 2)
"$MTC" train ring "${TINY[@]}" --threads 2 --out "$TMP/one" >/dev/null || fail "1 x 2 run"

JOB=(WORLD_SIZE=2 MASTER_ADDR=10.213.0.1 MASTER_PORT=29500)
ip netns exec "$A" env "${JOB[@]}" RANK=0 GLOO_SOCKET_IFNAME="$VA" \
  "$MTC" train ring "${TINY[@]}" --dist-timeout 30 --out "$TMP/hosts" >/dev/null 2>"$TMP/rank0.err" &
r0=$!
ip netns exec "$B" env "${JOB[@]}" RANK=1 GLOO_SOCKET_IFNAME="$VB" \
  "$MTC" train ring "${TINY[@]}" --dist-timeout 30 --out "$TMP/hosts" >/dev/null 2>"$TMP/rank1.err" &
r1=$!
wait "$r0" || fail "rank 0 in $A: $(cat "$TMP/rank0.err")"
wait "$r1" || fail "rank 1 in $B: $(cat "$TMP/rank1.err")"
d_one=$(digest "$TMP/one") d_hosts=$(digest "$TMP/hosts")
[[ -n "$d_one" && "$d_one" == "$d_hosts" ]] || fail "two namespaces gave $d_hosts, 1 x 2 gave $d_one"
# The exchanges went over the veth pair: more bytes than the gathered rollouts alone.
tx=$(ip -n "$B" -s link show "$VB" | awk '/TX:/{getline; print $1}')
[[ ${tx:-0} -gt 100000 ]] || fail "rank 1 sent only ${tx:-0} bytes over $VB"
echo "ok: two namespaces over veth ($tx bytes from rank 1) gave the 1 x 2 weights $d_one"
if [[ $fails -ne 0 ]]; then echo "$fails failure(s)"; exit 1; fi
echo "distributed_netns: all passed"
