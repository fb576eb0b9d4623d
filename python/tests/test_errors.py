"""Bad arguments raise clear Python exceptions (never a crash of the interpreter)."""

import gymnasium as gym
import numpy as np
import pytest

import mtc


def test_unknown_environment_names_the_known_ones():
    with pytest.raises(ValueError, match="merge"):
        mtc.make("merg")
    with pytest.raises(TypeError):
        mtc.make(3)


def test_unknown_override_key_suggests_the_right_one():
    with pytest.raises(mtc.ConfigError, match="did you mean 'reward.speed_weight'"):
        mtc.make("ring", overrides={"reward.speed_weigth": 0.2})


def test_override_out_of_range_and_wrong_type():
    with pytest.raises(mtc.ConfigError, match=r"overrides sim.horizon_steps=0:.*range"):
        mtc.make("ring", overrides={"sim.horizon_steps": 0})
    with pytest.raises(mtc.ConfigError):
        mtc.make("ring", overrides={"network.randomize": 3.5})
    with pytest.raises(TypeError):
        mtc.make("ring", overrides={"sim.dt_s": object()})
    with pytest.raises(ValueError):
        mtc.make("ring", overrides={"sim.dt_s": "1\nenv: merge"})
    with pytest.raises(TypeError):
        mtc.make("ring", overrides=["sim.dt_s=1"])
    assert issubclass(mtc.ConfigError, ValueError)


def test_bad_observation_kind():
    with pytest.raises(mtc.ConfigError, match="position"):
        mtc.make("merge", obs="position")
    with pytest.raises(mtc.ConfigError):
        mtc.make("ring", obs="pixels")


def test_config_file_errors_carry_file_line_column(tmp_yaml):
    path = tmp_yaml("env: ring\nsim:\n  horizon_steps: -4\n")
    with pytest.raises(mtc.ConfigError, match=rf"{path}:3:"):
        mtc.make("ring", config=path)
    with pytest.raises(mtc.ConfigError, match="is for ring, not merge"):
        mtc.make("merge", config=path)
    with pytest.raises(mtc.ConfigError, match="cannot read"):
        mtc.make("ring", config=path.parent / "missing.yaml")


def test_bad_actions_seeds_and_counts():
    env = mtc.make("merge", obs="precise")
    with pytest.raises(gym.error.ResetNeeded):
        env.step(np.zeros(5, np.float32))
    env.reset(seed=0)
    with pytest.raises(ValueError, match="5"):
        env.step(np.zeros(4, np.float32))
    with pytest.raises(ValueError):
        env.step("fast")
    with pytest.raises(ValueError):
        env.reset(seed=-1)
    with pytest.raises(TypeError):
        env.reset(seed=1.5)
    with pytest.warns(UserWarning, match="'episodes'.*ignored"):
        env.reset(options={"episodes": 2})
    with pytest.raises(ValueError, match="episode"):
        env.reset(options={"episode": -2})
    env.step(np.zeros(5))  # float64 actions are converted
    with pytest.raises(ValueError):
        mtc.make_vec("ring", num_envs=0)
    with pytest.raises(TypeError):
        mtc.make_vec("ring", num_envs=2.0)
    with pytest.raises(ValueError):
        mtc.make_vec("ring", threads=0)
    with pytest.raises(ValueError):
        mtc.make("ring", render_mode="human")
    vec = mtc.make_vec("ring", num_envs=2, obs="precise")
    with pytest.raises(gym.error.ResetNeeded):
        vec.step(np.zeros((2, 1), np.float32))
    vec.reset(seed=0)
    with pytest.raises(ValueError, match="2 x 1"):
        vec.step(np.zeros((3, 1), np.float32))
    with pytest.raises(TypeError):
        vec.reset(seed=[1, 2])
    with pytest.raises(IndexError):
        vec.core.render(5)


def test_parallel_env_errors():
    with pytest.raises(ValueError, match="merge"):
        mtc.parallel_env("ring")
    par = mtc.parallel_env("merge", obs="precise")
    with pytest.raises(gym.error.ResetNeeded):
        par.step({})
    par.reset(seed=0)
    agents = list(par.agents)
    with pytest.raises(ValueError, match="missing"):
        par.step({})
    with pytest.raises(ValueError, match="not in the environment"):
        par.step({**{a: 0.0 for a in agents}, "rl_999999": 0.0})
    with pytest.raises(ValueError, match="one number"):
        par.step({a: [0.0, 1.0] for a in agents})
