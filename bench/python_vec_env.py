"""The Python API's speed: mtc.make_vec stepped from a Python loop against the same C++
VecEnv stepped by a C++ loop (_mtc.time_cpp_steps), side by side in one process on the
same environments, alternating runs and keeping each path's best.

    .venv/bin/python bench/python_vec_env.py            # writes bench/results/<machine>/python.csv

Each run is horizon + 1 steps, so both paths pay exactly one (next-step) auto-reset per env.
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


def measure(env, obs, num_envs, threads, repeats):
    vec = mtc.make_vec(env, num_envs=num_envs, threads=threads, obs=obs)
    vec.reset(seed=0)
    steps = vec.core.horizon_steps + 1
    actions = np.zeros((num_envs, vec.core.num_slots), np.float32)
    cpp, py = [], []
    for _ in range(repeats):
        cpp.append(_mtc.time_cpp_steps(vec.core, actions, steps))
        step = vec.step
        t0 = time.perf_counter()
        for _ in range(steps):
            step(actions)
        py.append(time.perf_counter() - t0)
    return steps, min(cpp), min(py)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--out", default=None, help="CSV path (default bench/results/<machine>/python.csv)")
    ap.add_argument("--note", default="another process may have been running on the other core")
    args = ap.parse_args()
    machine = machine_name()
    out = args.out or os.path.join(ROOT, "bench", "results", machine, "python.csv")
    rev = subprocess.run(["git", "-C", ROOT, "rev-parse", "--short", "HEAD"],
                         capture_output=True, text=True).stdout.strip() or "unknown"
    date = datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%dT%H:%M:%SZ")
    rows = ["case,num_envs,threads,steps_per_run,repeats_best_of,cpp_env_steps_per_s,"
            "python_env_steps_per_s,python_vs_cpp,python_overhead_us_per_step,machine,git_rev,"
            "date,note"]
    for case, env, obs, n, threads in CASES:
        steps, cpp_s, py_s = measure(env, obs, n, threads, args.repeats)
        cpp_rate, py_rate = n * steps / cpp_s, n * steps / py_s
        overhead_us = (py_s - cpp_s) / steps * 1e6
        rows.append(f"{case},{n},{threads},{steps},{args.repeats},{cpp_rate:.0f},{py_rate:.0f},"
                    f"{py_rate / cpp_rate:.3f},{overhead_us:.2f},{machine},{rev},{date},"
                    f"{args.note}")
        print(f"{case:20s} envs {n:3d} threads {threads}: C++ {cpp_rate:10.0f} env steps/s, "
              f"Python {py_rate:10.0f} ({py_rate / cpp_rate:6.1%}), overhead "
              f"{overhead_us:.2f} us/step", flush=True)
    os.makedirs(os.path.dirname(out), exist_ok=True)
    with open(out, "w") as f:
        f.write("\n".join(rows) + "\n")
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
