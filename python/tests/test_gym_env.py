"""mtc.make: Gymnasium's checker on every environment and observation kind, spaces,
terminated vs truncated, the episode's metric, rendering, determinism."""

import warnings

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import mtc
from conftest import SHORT, observation_kinds, run_actions

CASES = [(e, o) for e in mtc.ENVIRONMENTS for o in observation_kinds(e)]


@pytest.mark.parametrize("env_name,obs", CASES)
def test_check_env_passes(env_name, obs):
    env = mtc.make(env_name, obs=obs, render_mode="rgb_array")
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        check_env(env)
    # The checker's warnings flag API problems too (e.g. obs dtype, render output). Its
    # advice to normalise the action range does not apply: the bounds are the config's units.
    advice = "we recommend using a symmetric and normalized space"
    assert [str(w.message) for w in caught if advice not in str(w.message)] == []


@pytest.mark.parametrize("env_name", mtc.ENVIRONMENTS)
def test_spaces_follow_the_config(env_name):
    img = mtc.make(env_name, obs="image")
    c, h, w = img.observation_space.shape
    assert (h, w) == (84, 84) and img.observation_space.dtype == np.uint8
    assert c == (1 if env_name == "intersection" else img.core.num_slots)
    lo, hi = img.core.action_range
    assert img.action_space.shape == (img.core.num_slots,)
    assert np.all(img.action_space.low == np.float32(lo))
    assert np.all(img.action_space.high == np.float32(hi))
    vec = mtc.make(env_name, obs="precise")
    space = vec.observation_space
    assert space.dtype == np.float32 and space.shape == (vec.core.vector_dim,)
    assert np.all(np.isfinite(space.low)) and np.all(np.isfinite(space.high))
    assert np.all(space.low < space.high)


def test_history_frames_multiply_the_channels():
    env = mtc.make("merge", overrides={"observation.history_frames": 2})
    assert env.observation_space.shape == (10, 84, 84)
    assert env.reset(seed=0)[0].shape == (10, 84, 84)


def test_horizon_truncates_and_reports_the_paper_metric():
    env = mtc.make("ring", obs="precise", overrides=SHORT)
    env.reset(seed=3)
    for t in range(1, 31):
        _, reward, terminated, truncated, info = env.step(np.zeros(1, np.float32))
        assert not terminated
        assert truncated == (t == 30)
        assert isinstance(reward, float)
    assert info["paper_metric"] == "mean_speed"
    assert info["length"] == 30
    assert 0.0 < info["paper_metric_value"] <= 30.0
    assert info["paper_metric_value"] == info["metrics"]["mean_speed_mps"]
    with pytest.raises(gym.error.ResetNeeded):
        env.step(np.zeros(1, np.float32))


def test_bottleneck_reports_outflow():
    env = mtc.make("bottleneck", obs="precise", overrides={"sim.horizon_steps": 40})
    env.reset(seed=1)
    action = env.action_space.high
    for _ in range(40):
        _, _, terminated, truncated, info = env.step(action)
    assert truncated and not terminated
    assert info["paper_metric"] == "outflow"
    assert info["paper_metric_value"] == info["metrics"]["outflow_vph"] > 0


def test_non_finite_action_terminates_not_truncates():
    env = mtc.make("ring", obs="precise", overrides=SHORT)
    env.reset(seed=0)
    _, reward, terminated, truncated, info = env.step(np.array([np.nan], np.float32))
    assert terminated and not truncated
    assert info["nonfinite_actions"] == 1 and info["terminated"]


def test_same_seed_same_bytes_other_seed_differs():
    def rollout(seed):
        env = mtc.make("merge", obs="image", overrides=SHORT)
        frames = [env.reset(seed=seed)[0]]
        for a in run_actions(env.core.num_slots, 40):
            obs, _, term, trunc, _ = env.step(a)
            frames.append(obs)
            if term or trunc:
                frames.append(env.reset()[0])
        return b"".join(f.tobytes() for f in frames)

    assert rollout(7) == rollout(7)
    assert rollout(7) != rollout(8)


def test_make_equals_env_zero_of_make_vec():
    single = mtc.make("ring", obs="image", overrides=SHORT)
    vec = mtc.make_vec("ring", num_envs=3, threads=2, obs="image", overrides=SHORT)
    a, _ = single.reset(seed=11)
    b, _ = vec.reset(seed=11)
    assert a.tobytes() == b[0].tobytes()
    for act in run_actions(1, 10):
        a = single.step(act)[0]
        b = vec.step(np.repeat(act[None], 3, axis=0))[0]
        assert a.tobytes() == b[0].tobytes()


def test_reset_option_episode_replays_an_episode():
    env = mtc.make("ring", obs="precise", overrides=SHORT)
    env.reset(seed=5)
    second, _ = env.reset()
    again, _ = env.reset(seed=5, options={"episode": 1})
    assert second.tobytes() == again.tobytes()


def test_render_shows_network_and_observation():
    env = mtc.make("merge", obs="image", render_mode="rgb_array")
    obs, _ = env.reset(seed=0)
    frame = env.render()
    assert frame.dtype == np.uint8 and frame.ndim == 3 and frame.shape[2] == 3
    assert frame.shape[1] > 336  # the network, then the RVs' views beside it
    assert np.all(frame[..., 0] == frame[..., 1])
    # The first view, scaled x2, sits right of the network picture.
    tile = frame[0:168:2, 344:344 + 168:2, 0]
    assert tile.tobytes() == obs[0].tobytes()
    precise = mtc.make("merge", obs="precise", render_mode="rgb_array")
    precise.reset(seed=0)
    assert precise.render().shape == (336, 336, 3)
    with pytest.warns(UserWarning, match="render_mode"):
        assert mtc.make("ring", obs="precise").render() is None


def test_config_file_and_overrides_reach_the_environment(tmp_yaml):
    path = tmp_yaml("env: ring\nsim:\n  horizon_steps: 12\n  warmup_steps: 5\n")
    env = mtc.make("ring", obs="precise", config=path)
    assert env.core.horizon_steps == 12
    env = mtc.make("ring", obs="precise", config=path, overrides={"sim.horizon_steps": 7})
    assert env.core.horizon_steps == 7
    yaml = mtc.config_yaml("ring", overrides={"reward.speed_weight": 0.2,
                                              "network.length_range_m": [230, 250]})
    assert "speed_weight: 0.2" in yaml and "[230, 250]" in yaml
