#!/usr/bin/env python3
"""The numbers of results/speedometer/README.md's traced rollouts, from the time_space.csv
that `mtc eval ... --time-space` writes (time, position, speed of every vehicle, is_rv):
the RV's stops in the RL period (its speed falling below 0.1 m/s from above 1 m/s), with its
gap to the leader then and how long it stood; the RV's top speed in the RL period; when the
whole ring first stood still (every vehicle below 0.1 m/s) and whether it stayed so.
Usage: python3 results/speedometer/trace.py TIME_SPACE_CSV RING_LENGTH_M [RL_START_S]
RING_LENGTH_M is the network length, L + 0.4 m of junction lanes (docs/dynamics.md).
"""
import collections
import csv
import sys

path, loop = sys.argv[1], float(sys.argv[2])
rl_start = float(sys.argv[3]) if len(sys.argv) > 3 else 300.0
by_time = collections.defaultdict(list)
for r in csv.DictReader(open(path)):
    by_time[float(r["time_s"])].append(r)

moving, stop_at, top, ring_stopped_at = False, None, 0.0, None
for t in sorted(by_time):
    vs = by_time[t]
    rv = next(r for r in vs if r["is_rv"] == "1")
    v, p = float(rv["speed_mps"]), float(rv["position_m"])
    gap = min((float(r["position_m"]) - p) % loop for r in vs if r is not rv)
    all_still = all(float(r["speed_mps"]) < 0.1 for r in vs)
    if t < rl_start:
        moving = v > 1.0
        continue
    top = max(top, v)
    if moving and v < 0.1:
        stop_at = t
        print(f"stop at t = {t:.1f} s, gap ahead {gap:.1f} m")
        moving = False
    elif not moving and v > 1.0:
        if stop_at is not None:
            print(f"  moving (> 1 m/s) again at t = {t:.1f} s, gap ahead {gap:.1f} m")
        moving, stop_at = True, None
    if all_still and ring_stopped_at is None:
        ring_stopped_at = t
    elif not all_still:
        ring_stopped_at = None
last = sorted(by_time)[-1]
if stop_at is not None:
    vs = by_time[last]
    rv = next(r for r in vs if r["is_rv"] == "1")
    gap = min((float(r["position_m"]) - float(rv["position_m"])) % loop for r in vs if r is not rv)
    print(f"  still stopped at the end (t = {last:.1f} s), gap ahead {gap:.1f} m")
print(f"RV top speed in the RL period: {top:.2f} m/s")
print(f"every vehicle below 0.1 m/s from t = {ring_stopped_at} s to the end" if ring_stopped_at
      else "the ring never stands still to the end")
