"""Decentralised control: a ``pettingzoo.ParallelEnv`` with one agent per RV (``mtc.parallel_env``).

The paper trains one central policy over every RV slot; here each RV in a slot is an agent
named as FLOW and SUMO name the vehicle (``rl_7``), acting with its own scalar action and
observing its own view. Agents appear when an RV takes a slot and leave (terminated) when
it leaves the network; all agents end together at a crash (terminated) or the horizon
(truncated). The reward is the environment's, shared by every agent that acted. Steps
while no RV holds a slot (the merge starts empty) take no actions, so reset() and step()
simulate them inside until an RV arrives or the episode ends; their rewards go to no agent.
"""

from __future__ import annotations

from typing import Any

import gymnasium as gym
import numpy as np
from pettingzoo import ParallelEnv

from mtc import _core

# Environments whose RVs come and go (ring and figure eight have one RV for good).
PARALLEL_ENVIRONMENTS = ("intersection", "merge", "bottleneck")


class MtcParallelEnv(ParallelEnv):
    metadata = {"name": "mtc", "render_modes": ["rgb_array"], "is_parallelizable": True}

    def __init__(self, env: str = "merge", obs: str | None = "image", config: Any = None,
                 overrides: dict[str, Any] | None = None, render_mode: str | None = None):
        if env not in PARALLEL_ENVIRONMENTS:
            raise ValueError(f"parallel_env is for {list(PARALLEL_ENVIRONMENTS)}, got {env!r} "
                             "(use mtc.make for environments with one RV)")
        if render_mode not in (None, "rgb_array"):
            raise ValueError(f"render_mode must be None or 'rgb_array', got {render_mode!r}")
        overrides = dict(overrides or {})
        # The intersection's image is one fixed junction view; decentralised agents see
        # their own RV-centred view unless the config asks for the shared one.
        if env == "intersection" and obs in (None, "image"):
            overrides.setdefault("observation.camera.fixed", False)
        self._core = _core.new_core(env, obs, config, overrides)
        self.render_mode = render_mode
        self.metadata = {"name": f"mtc_{env}", "render_modes": ["rgb_array"],
                         "is_parallelizable": True, "render_fps": _core.render_fps(self._core)}
        self.possible_agents = self._core.possible_agents()
        self.agents: list[str] = []
        self._obs = self._core.observations[0]
        self._slot_dim = self._agent_obs_layout()
        full = _core.observation_space(self._core)
        if self._slot_dim == 0:
            self._obs_space = full  # a shared view or a vector of the whole network
        elif self._core.image:
            self._obs_space = gym.spaces.Box(0, 255, (self._slot_dim, 84, 84), np.uint8)
        else:
            d = self._slot_dim
            self._obs_space = gym.spaces.Box(full.low[:d], full.high[:d], dtype=np.float32)
        self._act_space = _core.action_space(self._core, 1)
        self._actions = np.zeros((1, self._core.num_slots), np.float32)
        self._slot_of: dict[str, int] = {}
        self._seeded = False
        self._np_random = None

    def _agent_obs_layout(self) -> int:
        """Channels (image) or floats (vector) each slot owns; 0: every agent sees it all."""
        if self._core.image:
            return 0 if self._core.camera_fixed else self._core.history_frames
        return self._core.slot_vector_dim

    def observation_space(self, agent):
        return self._obs_space

    def action_space(self, agent):
        return self._act_space

    def _observe(self, slot: int | None) -> np.ndarray:
        if slot is None:  # the RV left: its slot's view is black (as an empty slot's)
            return np.zeros(self._obs_space.shape, self._obs_space.dtype)
        if self._slot_dim == 0:
            return self._obs.copy()
        return self._obs[slot * self._slot_dim:(slot + 1) * self._slot_dim].copy()

    def _read_slots(self) -> None:
        names = self._core.slot_agents(0)
        self._slot_of = {name: k for k, name in enumerate(names) if name}
        self.agents = [name for name in names if name]

    def _skip_to_agents(self) -> None:
        """Steps with no RV in a slot until one arrives or the episode ends."""
        self._actions[:] = 0.0  # ignored: no slot holds an RV
        while not self.agents:
            self._core.step(self._actions)
            if self._core.terminated[0] or self._core.truncated[0]:
                self._core.take_finished()
                self._slot_of = {}
                return
            self._read_slots()

    def reset(self, seed: int | None = None, options: dict[str, Any] | None = None):
        episode = _core.episode_option(options)
        if seed is not None:
            self._core.reseed(_core.check_seed(seed))
            self._np_random, _ = gym.utils.seeding.np_random(seed)
        elif not self._seeded:
            self._np_random, _ = gym.utils.seeding.np_random(None)
            self._core.reseed(int(self._np_random.integers(0, 2**63)))
        self._seeded = True
        if episode is not None:
            self._core.set_next_episode(episode)
        self._core.reset()
        self._read_slots()
        self._skip_to_agents()
        return ({a: self._observe(self._slot_of[a]) for a in self.agents},
                {a: {} for a in self.agents})

    def step(self, actions: dict[str, Any]):
        if not self.agents:
            raise gym.error.ResetNeeded("no agents are left in this episode: call reset()")
        if not isinstance(actions, dict):
            raise TypeError("actions must be a dict {agent: action}")
        unknown = set(actions) - set(self.agents)
        if unknown:
            raise ValueError(f"actions for agents not in the environment: {sorted(unknown)}")
        missing = [a for a in self.agents if a not in actions]
        if missing:
            raise ValueError(f"every live agent needs an action; missing {missing}")
        self._actions[:] = 0.0
        for agent, action in actions.items():
            a = np.asarray(action, dtype=np.float32).reshape(-1)
            if a.size != 1:
                raise ValueError(f"{agent}: an action is one number, got shape {np.shape(action)}")
            self._actions[0, self._slot_of[agent]] = a[0]
        self._core.step(self._actions)
        reward = float(self._core.rewards[0])
        terminated = bool(self._core.terminated[0])
        truncated = bool(self._core.truncated[0])
        before = self.agents
        ended = terminated or truncated
        if ended:
            final = self._core.take_finished()[-1]
            names = self._core.slot_agents(0)
            slot_of = {name: k for k, name in enumerate(names) if name}
            self.agents, self._slot_of = [], {}
        else:
            self._read_slots()
            slot_of = dict(self._slot_of)  # who held which slot right after the step
            self._skip_to_agents()
        obs, rewards, terms, truncs, infos = {}, {}, {}, {}, {}
        for agent in before:
            obs[agent] = self._observe(slot_of.get(agent))
            rewards[agent] = reward
            left = agent not in slot_of
            terms[agent] = terminated or (left and not truncated)
            truncs[agent] = truncated and not terms[agent]
            infos[agent] = {"episode": final} if ended else {}
        for agent in self.agents:
            if agent not in obs:  # an RV that took a slot during this step
                obs[agent] = self._observe(self._slot_of[agent])
                rewards[agent] = 0.0
                terms[agent] = truncs[agent] = False
                infos[agent] = {}
        return obs, rewards, terms, truncs, infos

    def render(self):
        if self.render_mode is None:
            gym.logger.warn("render() without a render_mode: parallel_env(..., "
                            "render_mode='rgb_array')")
            return None
        return self._core.render(0)

    def close(self):
        pass
