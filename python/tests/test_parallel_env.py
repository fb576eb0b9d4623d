"""mtc.parallel_env: PettingZoo's API test, and agents that come and go with the RVs."""

import warnings

import numpy as np
import pytest
from pettingzoo.test import parallel_api_test

import mtc


@pytest.mark.parametrize("env", mtc.PARALLEL_ENVIRONMENTS)
@pytest.mark.parametrize("obs", ["image", "precise"])
def test_parallel_api_test_passes(env, obs):
    par = mtc.parallel_env(env, obs=obs, overrides={"sim.horizon_steps": 150})
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        parallel_api_test(par, num_cycles=400)
    # Two warnings are expected: the API test's own reset option {"options": 1}, which mtc
    # ignores, and, at an episode's end, that not every possible agent ran: possible_agents
    # bounds the RVs an episode can insert, and some episodes insert fewer.
    expected = {"reset options ['options'] ignored; mtc knows ['episode']",
                "No agents present but not all possible_agents are terminated or truncated"}
    assert {str(w.message) for w in caught} <= expected


def test_agents_appear_and_leave_with_the_rvs():
    par = mtc.parallel_env("merge", obs="precise")
    obs, _ = par.reset(seed=2)
    seen, left, steps = set(par.agents), set(), 0
    while par.agents:
        actions = {a: par.action_space(a).sample() for a in par.agents}
        obs, rew, term, trunc, info = par.step(actions)
        steps += 1
        for a in actions:
            assert a in obs and a in rew and a in term and a in trunc
            if term[a] and not trunc[a]:
                left.add(a)
                assert a not in par.agents
                assert not obs[a].any()  # its slot is gone: a blank observation
        for a in par.agents:
            assert a not in left and obs[a] in par.observation_space(a)
        seen |= set(par.agents)
    assert 0 < steps <= 750
    assert len(seen) > 5  # more RVs drove through than the 5 slots hold
    assert left  # some reached the end of the road before the horizon
    assert seen <= set(par.possible_agents)
    assert all(a.startswith("rl_") for a in seen)


def test_each_agent_sees_its_own_slot():
    par = mtc.parallel_env("merge", obs="image")
    par.reset(seed=1)
    for _ in range(60):
        obs, *_ = par.step({a: 0.5 for a in par.agents})
        if len(par.agents) >= 2:
            break
    assert len(par.agents) >= 2
    full = par._core.observations[0]
    for k, name in enumerate(par._core.slot_agents(0)):
        if name:
            assert obs[name].shape == (1, 84, 84)
            assert obs[name].tobytes() == full[k:k + 1].tobytes()
    a, b = par.agents[:2]
    assert obs[a].tobytes() != obs[b].tobytes()


def test_intersection_agents_get_their_own_views_by_default():
    par = mtc.parallel_env("intersection", obs="image")
    assert par.observation_space(None).shape == (1, 84, 84)
    shared = mtc.parallel_env("intersection", obs="image",
                              overrides={"observation.camera.fixed": True})
    obs, _ = shared.reset(seed=0)
    views = [o.tobytes() for o in obs.values()]
    assert len(set(views)) == 1  # the one junction view, for every agent


def test_parallel_env_is_deterministic():
    def run(seed):
        par = mtc.parallel_env("bottleneck", obs="precise", overrides={"sim.horizon_steps": 60})
        obs, _ = par.reset(seed=seed)
        trace = [sorted(obs)]
        while par.agents:
            obs, rew, *_ = par.step({a: 12.0 for a in par.agents})
            trace.append([(a, obs[a].tobytes(), rew[a]) for a in sorted(obs)])
        return trace

    assert run(3) == run(3)
    assert run(3) != run(4)


def test_merge_ego_layout_gives_each_agent_nine_floats_led_by_the_papers_five():
    paper = mtc.parallel_env("merge", obs="precise")
    ego = mtc.parallel_env("merge", obs="precise",
                           overrides={"observation.precise_layout": "ego"})
    assert paper.observation_space("rl_0").shape == (5,)
    assert ego.observation_space("rl_0").shape == (9,)
    obs_p, _ = paper.reset(seed=3)
    obs_e, _ = ego.reset(seed=3)
    compared = 0
    for _ in range(200):
        assert paper.agents == ego.agents  # the observation does not change the traffic
        for a in paper.agents:
            assert obs_e[a] in ego.observation_space(a)
            np.testing.assert_array_equal(obs_e[a][:5], obs_p[a])
            compared += 1
        actions = {a: np.full(1, 0.5, np.float32) for a in paper.agents}
        obs_p, *_ = paper.step(actions)
        obs_e, *_ = ego.step(actions)
    assert compared > 100
