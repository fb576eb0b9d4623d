"""Run every scenario/seed (2 processes at a time), write results.jsonl and print a summary.
usage: /usr/bin/python3 run_all.py"""
import json, subprocess, statistics as st, os
from concurrent.futures import ThreadPoolExecutor
HERE = os.path.dirname(os.path.abspath(__file__))
PY = "/usr/bin/python3"
SEEDS = [1, 2, 3]
jobs = [["bottleneck.py", "run", str(F), str(s)] for F in (2300, 2500) for s in SEEDS]
jobs += [["merge.py", "run", str(F), str(M), str(s)] for F, M in
         [(1100, 200), (1300, 100), (1300, 200), (1500, 200), (1500, 300)] for s in SEEDS]
jobs += [["intersection.py", "run", str(s)] for s in SEEDS]
def go(j):
    return json.loads(subprocess.check_output([PY] + j, cwd=HERE).decode().strip().splitlines()[-1])
with ThreadPoolExecutor(2) as ex:
    res = list(ex.map(go, jobs))
with open(os.path.join(HERE, "results.jsonl"), "w") as f:
    for r in res:
        f.write(json.dumps(r) + "\n")
def ms(xs): return "%.2f ± %.2f" % (st.mean(xs), st.pstdev(xs))
for F in (2300, 2500):
    rr = [r for r in res if r["scenario"] == "bottleneck" and r["F"] == F]
    print("bottleneck F=%d outflow %s per-seed %s | mean speed %s | steps/s (simStep) %s" % (
        F, ms([r["outflow_vph"] for r in rr]), [r["outflow_vph"] for r in rr],
        ms([r["mean_speed_last1000"] for r in rr]), ms([r["steps_per_s_simStep"] for r in rr])))
for F, M in [(1100, 200), (1300, 100), (1300, 200), (1500, 200), (1500, 300)]:
    rr = [r for r in res if r["scenario"] == "merge" and r["F"] == F and r["M"] == M]
    print("merge %d/%d mean speed %s per-seed %s | outflow %s" % (
        F, M, ms([r["mean_speed"] for r in rr]), ["%.3f" % r["mean_speed"] for r in rr],
        ms([r["outflow_vph"] for r in rr])))
rr = [r for r in res if r["scenario"] == "intersection"]
print("intersection mean speed %s per-seed %s" % (ms([r["mean_speed"] for r in rr]), ["%.3f" % r["mean_speed"] for r in rr]))
for r in rr:
    print("  seed %d stopped<0.1 %s ==0 %s" % (r["seed"], r["stopped_lt0.1_end"], r["stopped_eq0_end"]))
