"""mtc environments as single ``gymnasium.Env`` instances (``mtc.make``)."""

from __future__ import annotations

from typing import Any

import gymnasium as gym
import numpy as np

from mtc import _core


class MtcEnv(gym.Env):
    """One mtc environment. Observations are copies (they stay valid after the next step);
    use ``mtc.make_vec`` for the zero-copy batched path.

    ``terminated``: an RV crashed (or an action was not finite); ``truncated``: the horizon.
    At the end of an episode ``info`` holds the paper's metric (``paper_metric``,
    ``paper_metric_value``), the return, the length and every episode metric (``metrics``).
    """

    metadata = {"render_modes": ["rgb_array"], "render_fps": 10}

    def __init__(self, env: str = "ring", obs: str | None = "image", config: Any = None,
                 overrides: dict[str, Any] | None = None, render_mode: str | None = None):
        if render_mode not in (None, "rgb_array"):
            raise ValueError(f"render_mode must be None or 'rgb_array', got {render_mode!r}")
        self._core = _core.new_core(env, obs, config, overrides)
        self.observation_space = _core.observation_space(self._core)
        self.action_space = _core.action_space(self._core)
        self.render_mode = render_mode
        self.metadata = {"render_modes": ["rgb_array"], "render_fps": _core.render_fps(self._core)}
        self._obs = self._core.observations  # (1, ...) view of the core's buffer
        self._seeded = False
        self._needs_reset = True

    @property
    def core(self):
        """The C++ core (one VecEnv of one environment)."""
        return self._core

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None):
        episode = _core.episode_option(options)
        if seed is not None:
            seed = _core.check_seed(seed)
        super().reset(seed=seed)
        _core.reseed(self._core, seed, self._seeded, self.np_random)
        self._seeded = True
        if episode is not None:
            self._core.set_next_episode(episode)
        self._core.reset()
        self._needs_reset = False
        return self._obs[0].copy(), {}

    def step(self, action):
        if self._needs_reset:
            raise gym.error.ResetNeeded("the episode is over (or never started): call reset()")
        self._core.step(action)
        terminated = bool(self._core.terminated[0])
        truncated = bool(self._core.truncated[0])
        info: dict[str, Any] = {}
        if terminated or truncated:
            self._needs_reset = True
            finished = self._core.take_finished()
            info = {k: v for k, v in finished[-1].items() if k != "env"}
        return self._obs[0].copy(), float(self._core.rewards[0]), terminated, truncated, info

    def render(self):
        if self.render_mode is None:
            gym.logger.warn("render() without a render_mode: make the env with "
                            "render_mode='rgb_array'")
            return None
        return self._core.render(0)

    def close(self):
        pass
