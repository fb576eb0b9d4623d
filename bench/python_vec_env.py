"""The Python API's speed: mtc.make_vec stepped from a Python loop against the same C++
VecEnv stepped by a C++ loop (_mtc.time_cpp_steps), side by side in one process on the
same environments.

    .venv/bin/python bench/python_vec_env.py            # writes bench/results/<machine>/python.csv

Runs of --chunk steps alternate between the two paths (the order swapped every round, so
drift in the machine's load hits both alike) for --rounds rounds; the ratio and the
overhead are the medians over rounds of the pairs, the rates each path's best run. The
horizon is set beyond the run, so no auto-reset falls into either path: this compares
steady-state steps (resets cost both paths the same C++ time and would only bring the
ratio closer to 1).
"""

from __future__ import annotations

import argparse
import datetime
import os
import re
import subprocess
import sys
import time

import numpy as np

import _mtc
import mtc

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CASES = [  # (case, env, obs, num_envs, threads)
    ("ring/image", "ring", "image", 64, 2),
    ("ring/image/1thread", "ring", "image", 64, 1),
    ("ring/precise", "ring", "precise", 64, 2),
    ("ring/precise/1env", "ring", "precise", 1, 1),
]


def machine_name() -> str:
    """As mtc bench names it (io/machine.cpp): the CPU model slug and the core count."""
    model = "unknown-cpu"
    with open("/proc/cpuinfo") as f:
        for line in f:
            if line.startswith("model name"):
                model = line.split(":", 1)[1]
                break
    slug = re.sub(r"[^a-z0-9]+", "-", model.lower()).strip("-")
    return f"{slug}-{os.cpu_count()}cpu"


def measure(env, obs, num_envs, threads, rounds, steps):
    vec = mtc.make_vec(env, num_envs=num_envs, threads=threads, obs=obs,
                       overrides={"sim.horizon_steps": 10_000_000})
    vec.reset(seed=0)
    actions = np.zeros((num_envs, vec.core.num_slots), np.float32)

    def python_run():
        step = vec.step
        t0 = time.perf_counter()
        for _ in range(steps):
            step(actions)
        return time.perf_counter() - t0

    def cpp_run():
        return _mtc.time_cpp_steps(vec.core, actions, steps)

    python_run(), cpp_run()  # warm caches and threads
    cpp, py = [], []
    for r in range(rounds):
        if r % 2:
            py.append(python_run()), cpp.append(cpp_run())
        else:
            cpp.append(cpp_run()), py.append(python_run())
    ratio = float(np.median(np.array(cpp) / np.array(py)))
    overhead_us = float(np.median((np.array(py) - np.array(cpp)) / steps * 1e6))
    return min(cpp), min(py), ratio, overhead_us


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rounds", type=int, default=60)
    ap.add_argument("--chunk", type=int, default=300, help="steps per run")
    ap.add_argument("--out", default=None, help="CSV path (default bench/results/<machine>/python.csv)")
    ap.add_argument("--note", default="another process may have been running on the other core")
    args = ap.parse_args()
    machine = machine_name()
    out = args.out or os.path.join(ROOT, "bench", "results", machine, "python.csv")
    rev = subprocess.run(["git", "-C", ROOT, "rev-parse", "--short", "HEAD"],
                         capture_output=True, text=True).stdout.strip() or "unknown"
    date = datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%dT%H:%M:%SZ")
    rows = ["case,num_envs,threads,steps_per_run,rounds,cpp_env_steps_per_s_best,"
            "python_env_steps_per_s_best,python_vs_cpp_median,python_overhead_us_per_step_median,"
            "machine,git_rev,date,note"]
    steps = args.chunk
    for case, env, obs, n, threads in CASES:
        cpp_s, py_s, ratio, overhead_us = measure(env, obs, n, threads, args.rounds, steps)
        cpp_rate, py_rate = n * steps / cpp_s, n * steps / py_s
        rows.append(f"{case},{n},{threads},{steps},{args.rounds},{cpp_rate:.0f},{py_rate:.0f},"
                    f"{ratio:.3f},{overhead_us:.2f},{machine},{rev},{date},{args.note}")
        print(f"{case:20s} envs {n:3d} threads {threads}: C++ {cpp_rate:10.0f} env steps/s, "
              f"Python {py_rate:10.0f} (median ratio {ratio:6.1%}), overhead "
              f"{overhead_us:.2f} us/step", flush=True)
    os.makedirs(os.path.dirname(out), exist_ok=True)
    with open(out, "w") as f:
        f.write("\n".join(rows) + "\n")
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
