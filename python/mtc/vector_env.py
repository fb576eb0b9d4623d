"""mtc environments as a ``gymnasium.vector.VectorEnv`` over the C++ VecEnv (``mtc.make_vec``).

The observation, reward, terminated and truncated arrays a step returns are NumPy views of
the VecEnv's buffers: the same arrays every step, overwritten in place by the next step
(``copy=True`` returns copies instead). The C++ step runs with the GIL released.
"""

from __future__ import annotations

from typing import Any

import gymnasium as gym
import numpy as np
from gymnasium.vector import AutoresetMode
from gymnasium.vector.utils import batch_space

from mtc import _core

# Per-episode values that step()'s info carries for the envs whose episode just ended, with
# Gymnasium's "_key" masks.
_INFO_KEYS = ("episode_return", "length", "paper_metric_value", "terminated",
              "nonfinite_actions")
_METRIC_KEYS = ("mean_speed_mps", "outflow_vph", "collisions", "inserted", "arrivals",
                "backlog")


class MtcVectorEnv(gym.vector.VectorEnv):
    """``num_envs`` mtc environments stepped on ``threads`` threads (results do not depend
    on either: env i is the same whatever the batch). Next-step autoreset (Gymnasium 1.x):
    the step that ends an episode returns its final observation; the env's next step
    ignores its action and returns the new episode's first observation, reward 0."""

    def __init__(self, env: str = "ring", num_envs: int = 1, threads: int = 1,
                 obs: str | None = "image", config: Any = None,
                 overrides: dict[str, Any] | None = None, render_mode: str | None = None,
                 copy: bool = False):
        if render_mode not in (None, "rgb_array"):
            raise ValueError(f"render_mode must be None or 'rgb_array', got {render_mode!r}")
        self._core = _core.new_core(env, obs, config, overrides, num_envs, threads)
        self.num_envs = self._core.num_envs
        self.single_observation_space = _core.observation_space(self._core)
        self.single_action_space = _core.action_space(self._core)
        self.observation_space = batch_space(self.single_observation_space, self.num_envs)
        self.action_space = batch_space(self.single_action_space, self.num_envs)
        self.render_mode = render_mode
        self.metadata = {"autoreset_mode": AutoresetMode.NEXT_STEP,
                         "render_modes": ["rgb_array"],
                         "render_fps": _core.render_fps(self._core)}
        self._copy = bool(copy)
        self._obs = self._core.observations
        self._rewards = self._core.rewards
        self._terminated = self._core.terminated.view(np.bool_)
        self._truncated = self._core.truncated.view(np.bool_)
        self._seeded = False
        self._started = False

    @property
    def core(self):
        return self._core

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None):
        """seed: one int (env i gets a stream derived from it and i) or None."""
        if seed is not None and not isinstance(seed, (int, np.integer)):
            raise TypeError("make_vec environments take one int seed (each env derives its "
                            "own stream from it and its index), not a list")
        episode = _core.episode_option(options)
        if seed is not None:
            seed = _core.check_seed(seed)
        super().reset(seed=seed)
        _core.reseed(self._core, seed, self._seeded, self.np_random)
        self._seeded = True
        if episode is not None:
            self._core.set_next_episode(episode)
        self._core.reset()
        self._started = True
        return (self._obs.copy() if self._copy else self._obs), {}

    def step(self, actions):
        if not self._started:
            raise gym.error.ResetNeeded("call reset() before step()")
        self._core.step(actions)
        info: dict[str, Any] = {}
        if self._terminated.any() or self._truncated.any():
            info = self._episode_info(self._core.take_finished())
        if self._copy:
            return (self._obs.copy(), self._rewards.copy(), self._terminated.copy(),
                    self._truncated.copy(), info)
        return self._obs, self._rewards, self._terminated, self._truncated, info

    def _episode_info(self, finished: list[dict[str, Any]]) -> dict[str, Any]:
        n = self.num_envs
        info: dict[str, Any] = {}
        mask = np.zeros(n, np.bool_)
        for f in finished:
            mask[f["env"]] = True
        values = {k: np.zeros(n) for k in _INFO_KEYS + _METRIC_KEYS}
        for f in finished:
            for k in _INFO_KEYS:
                values[k][f["env"]] = f[k]
            for k in _METRIC_KEYS:
                values[k][f["env"]] = f["metrics"][k]
        for k, v in values.items():
            info[k] = v
            info["_" + k] = mask.copy()
        info["paper_metric"] = self._core.paper_metric
        return info

    def render(self):
        if self.render_mode is None:
            gym.logger.warn("render() without a render_mode: make_vec(..., render_mode='rgb_array')")
            return None
        return tuple(self._core.render(i) for i in range(self.num_envs))

    def close_extras(self, **kwargs):
        pass
