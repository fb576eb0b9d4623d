"""Shared helpers: short episodes keep the suite to about a minute."""

import numpy as np
import pytest

# Warm-up and horizon small enough that tests see several episodes end.
SHORT = {"sim.warmup_steps": 20, "sim.horizon_steps": 30}


def observation_kinds(env):
    return ["image", "precise", "position"] if env == "ring" else ["image", "precise"]


def run_actions(num_slots, steps, num_envs=None, seed=0):
    """A fixed action sequence (the same for every caller that asks with the same shape)."""
    rng = np.random.default_rng(seed)
    shape = (steps, num_slots) if num_envs is None else (steps, num_envs, num_slots)
    return rng.uniform(-1.0, 1.0, size=shape).astype(np.float32)


@pytest.fixture
def tmp_yaml(tmp_path):
    def write(text, name="cfg.yaml"):
        p = tmp_path / name
        p.write_text(text)
        return p
    return write
