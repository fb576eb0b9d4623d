"""The RV's speed and the position difference to the vehicle ahead, per 25 s of the RL period,
from a time-space CSV of `mtc eval --time-space` (results/shared_trunk/README.md, "The dense
mode").  Usage: python3 rv_trace.py TIME_SPACE.csv RING_LENGTH_M"""
import collections
import csv
import sys

path, length = sys.argv[1], float(sys.argv[2])
by_time = collections.defaultdict(dict)
for r in csv.DictReader(open(path)):
    by_time[float(r["time_s"])][int(r["vehicle"])] = (
        float(r["position_m"]), float(r["speed_mps"]), r["is_rv"] == "1")
times = sorted(by_time)
rv = next(v for v, (_, _, is_rv) in by_time[times[0]].items() if is_rv)
trace = []
for t in times:
    if t < 300:  # the warm-up
        continue
    now = by_time[t]
    p, s, _ = now[rv]
    ahead = min((q - p) % length for v, (q, _, _) in now.items() if v != rv)
    trace.append((t, s, ahead))
print("from_s,rv_speed_min,rv_speed_max,ahead_m_min,ahead_m_max")
for t0 in range(300, 600, 25):
    seg = [x for x in trace if t0 <= x[0] < t0 + 25]
    print(f"{t0},{min(x[1] for x in seg):.2f},{max(x[1] for x in seg):.2f},"
          f"{min(x[2] for x in seg):.1f},{max(x[2] for x in seg):.1f}")
