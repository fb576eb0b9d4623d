"""mtc from Python: the paper's five environments as Gymnasium and PettingZoo environments.

    import mtc
    env = mtc.make("ring", obs="image")                    # gymnasium.Env
    vec = mtc.make_vec("ring", num_envs=64, threads=2)     # gymnasium.vector.VectorEnv
    par = mtc.parallel_env("merge")                        # pettingzoo.ParallelEnv

See docs/python.md.
"""

from __future__ import annotations

from typing import Any

import gymnasium as gym

from mtc._core import ENVIRONMENTS, ConfigError
from mtc.gym_env import MtcEnv
from mtc.parallel_env import PARALLEL_ENVIRONMENTS, MtcParallelEnv
from mtc.vector_env import MtcVectorEnv

__all__ = ["ENVIRONMENTS", "PARALLEL_ENVIRONMENTS", "ConfigError", "MtcEnv", "MtcParallelEnv",
           "MtcVectorEnv", "make", "make_vec", "parallel_env", "config_yaml"]


def make(env: str = "ring", obs: str | None = "image", config: Any = None,
         overrides: dict[str, Any] | None = None, render_mode: str | None = None) -> MtcEnv:
    """One environment. config: a YAML file (default configs/<env>.yaml); overrides: dotted
    config keys, {"reward.speed_weight": 0.2}; obs: None keeps the config's kind."""
    e = MtcEnv(env, obs=obs, config=config, overrides=overrides, render_mode=render_mode)
    e.spec = _spec(env, obs=obs, config=config, overrides=overrides, render_mode=render_mode)
    return e


def make_vec(env: str = "ring", num_envs: int = 1, threads: int = 1, obs: str | None = "image",
             config: Any = None, overrides: dict[str, Any] | None = None,
             render_mode: str | None = None, copy: bool = False) -> MtcVectorEnv:
    """num_envs environments on threads threads, zero-copy over the C++ VecEnv."""
    return MtcVectorEnv(env, num_envs=num_envs, threads=threads, obs=obs, config=config,
                        overrides=overrides, render_mode=render_mode, copy=copy)


def parallel_env(env: str = "merge", obs: str | None = "image", config: Any = None,
                 overrides: dict[str, Any] | None = None,
                 render_mode: str | None = None) -> MtcParallelEnv:
    """One agent per RV (intersection, merge, bottleneck)."""
    return MtcParallelEnv(env, obs=obs, config=config, overrides=overrides,
                          render_mode=render_mode)


def config_yaml(env: str = "ring", obs: str | None = None, config: Any = None,
                overrides: dict[str, Any] | None = None) -> str:
    """The resolved config as YAML (loads back with `mtc train --config`)."""
    from mtc import _core
    import _mtc

    core_path = "" if config is None else str(config)
    return _mtc.config_yaml(env, obs or "", core_path, _core.override_strings(overrides))


def _gym_id(env: str) -> str:
    return f"mtc/{env}-v0"


def _spec(env: str, **kwargs: Any):
    """The registered spec with this env's arguments (check_env remakes envs from it)."""
    if not isinstance(env, str) or _gym_id(env) not in gym.registry:
        return None
    import dataclasses

    spec = gym.spec(_gym_id(env))
    return dataclasses.replace(spec, kwargs={**spec.kwargs, **kwargs})


# gymnasium.make("mtc/ring-v0", obs="precise") and gymnasium.make_vec(..., num_envs=8,
# vectorization_mode="vector_entry_point") work too.
for _name in ENVIRONMENTS:
    if _gym_id(_name) not in gym.registry:
        gym.register(id=_gym_id(_name), entry_point="mtc.gym_env:MtcEnv",
                     vector_entry_point="mtc.vector_env:MtcVectorEnv", kwargs={"env": _name})
