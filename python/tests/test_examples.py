"""The examples run: the hand-written controller over make_vec beats the all-HV ring; the
SB3 script at least compiles and explains itself when SB3 is missing."""

import importlib.util
import os
import py_compile
import subprocess
import sys

import pytest

ROOT = os.environ.get("MTC_SOURCE_DIR",
                      os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))
EXAMPLES = os.path.join(ROOT, "examples")


def load(name):
    spec = importlib.util.spec_from_file_location(name, os.path.join(EXAMPLES, name + ".py"))
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_headway_controller_damps_the_wave():
    vc = load("vec_controller")
    base = {"network.randomize": False, "network.length_m": 260.0}
    controlled = vc.run(vc.headway_controller, 4, 2, base).mean()
    all_hv = vc.run(vc.zero_controller, 4, 2, {**base, "network.all_hv": True}).mean()
    assert controlled > all_hv + 0.5  # measured 4.47 vs 3.32 m/s


def test_sb3_example_compiles_and_reports_a_missing_sb3():
    path = os.path.join(EXAMPLES, "sb3_ring_ppo.py")
    py_compile.compile(path, doraise=True)
    if importlib.util.find_spec("stable_baselines3") is not None:
        pytest.skip("stable-baselines3 is installed: the example would train")
    r = subprocess.run([sys.executable, path, "--steps", "10"], capture_output=True, text=True,
                       timeout=120)
    assert r.returncode == 1 and "pip install stable-baselines3" in r.stderr
