"""Argument checks, config overrides and spaces shared by the three environment kinds.

Every check here turns bad input into a Python exception before it reaches C++; the C++
side raises its own (``mtc.ConfigError`` with ``file:line:col`` for config problems).
"""

from __future__ import annotations

import numbers
import os
import warnings
from collections.abc import Mapping
from typing import Any

import numpy as np
from gymnasium import spaces

import _mtc

ConfigError = _mtc.ConfigError
ENVIRONMENTS: tuple[str, ...] = tuple(_mtc.environments())
SEED_LIMIT = 2**64


def _format_value(key: str, value: Any) -> str:
    """One override value as the YAML scalar or flow list the config loader parses."""
    if isinstance(value, (bool, np.bool_)):
        return "true" if value else "false"
    if isinstance(value, numbers.Integral):
        return str(int(value))
    if isinstance(value, numbers.Real):
        return repr(float(value))
    if isinstance(value, str):
        if not value or any(c in value for c in "\n\r:#[]{},"):
            raise ValueError(f"overrides[{key!r}]: {value!r} is not a plain word")
        return value
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(_format_value(key, v) for v in value) + "]"
    raise TypeError(f"overrides[{key!r}]: unsupported value type {type(value).__name__}")


def override_strings(overrides: Mapping[str, Any] | None) -> list[str]:
    """{"reward.speed_weight": 0.2} -> ["reward.speed_weight=0.2"] (the CLI's --set)."""
    if overrides is None:
        return []
    if not isinstance(overrides, Mapping):
        raise TypeError("overrides must be a dict of 'dotted.key': value, e.g. "
                        "{'reward.speed_weight': 0.2}")
    out = []
    for key, value in overrides.items():
        if not isinstance(key, str) or not key or any(c in key for c in "=\n: "):
            raise ValueError(f"overrides: {key!r} is not a dotted config key")
        out.append(f"{key}={_format_value(key, value)}")
    return out


def _count(name: str, value: Any) -> int:
    if isinstance(value, bool) or not isinstance(value, numbers.Integral):
        raise TypeError(f"{name} must be an int, got {type(value).__name__}")
    if value < 1:
        raise ValueError(f"{name} must be at least 1, got {value}")
    return int(value)


def check_seed(seed: Any) -> int:
    if isinstance(seed, bool) or not isinstance(seed, numbers.Integral):
        raise TypeError(f"seed must be an int or None, got {type(seed).__name__}")
    if not 0 <= seed < SEED_LIMIT:
        raise ValueError(f"seed must be in [0, 2**64), got {seed}")
    return int(seed)


def reseed(core: _mtc.VecCore, seed: int | None, seeded: bool,
           rng: np.random.Generator) -> None:
    """An explicit seed reseeds the core; without one, the first reset draws a seed from
    Gymnasium's generator (random unless it was seeded) and later resets continue."""
    if seed is not None:
        core.reseed(seed)
    elif not seeded:
        core.reseed(int(rng.integers(0, 2**63)))


def episode_option(options: Mapping[str, Any] | None) -> int | None:
    """reset(options={"episode": k}) starts episode k of the seed's stream."""
    if options is None:
        return None
    if not isinstance(options, Mapping):
        raise TypeError("options must be a dict or None")
    unknown = set(options) - {"episode"}
    if unknown:
        # Other libraries pass options of their own (PettingZoo's API test does): warn, go on.
        warnings.warn(f"reset options {sorted(unknown)} ignored; mtc knows ['episode']",
                      stacklevel=3)
    if "episode" not in options:
        return None
    episode = options["episode"]
    if isinstance(episode, bool) or not isinstance(episode, numbers.Integral) or episode < 0:
        raise ValueError(f"options['episode'] must be a non-negative int, got {episode!r}")
    return int(episode)


def new_core(env: str, obs: str | None, config: Any, overrides: Mapping[str, Any] | None,
             num_envs: int = 1, threads: int = 1) -> _mtc.VecCore:
    if not isinstance(env, str):
        raise TypeError(f"env must be an environment name, one of {list(ENVIRONMENTS)}")
    if obs is not None and not isinstance(obs, str):
        raise TypeError("obs must be 'image', 'precise', 'position' (ring) or None")
    path = ""
    if config is not None:
        if not isinstance(config, (str, os.PathLike)):
            raise TypeError("config must be the path of a YAML config file or None")
        path = os.fspath(config)
    return _mtc.VecCore(env, obs or "", path, override_strings(overrides),
                        _count("num_envs", num_envs), _count("threads", threads), 0, True)


def observation_space(core: _mtc.VecCore) -> spaces.Box:
    """One env's observation: frames (C, 84, 84) of bytes, or the precise vector with the
    bounds its layout guarantees (env/precise_obs.h)."""
    if core.image:
        return spaces.Box(0, 255, (core.image_channels, 84, 84), np.uint8)
    low, high = core.precise_bounds()
    return spaces.Box(low, high, dtype=np.float32)


def action_space(core: _mtc.VecCore, slots: int | None = None) -> spaces.Box:
    low, high = core.action_range
    n = core.num_slots if slots is None else slots
    return spaces.Box(np.float32(low), np.float32(high), (n,), np.float32)


def render_fps(core: _mtc.VecCore) -> int:
    return max(1, round(1.0 / core.dt_s))
