"""mtc.make_vec: zero-copy views, Gymnasium 1.x next-step autoreset, the same observations
whatever num_envs and threads, the GIL released during the C++ step."""

import threading
import time

import numpy as np
import pytest
from gymnasium.vector import AutoresetMode, VectorEnv

import _mtc
import mtc
from conftest import SHORT, run_actions


def test_is_a_vector_env_with_batched_spaces():
    vec = mtc.make_vec("merge", num_envs=3, threads=2, obs="image")
    assert isinstance(vec, VectorEnv)
    assert vec.metadata["autoreset_mode"] == AutoresetMode.NEXT_STEP
    assert vec.observation_space.shape == (3, 5, 84, 84)
    assert vec.action_space.shape == (3, 5)
    obs, info = vec.reset(seed=0)
    assert obs in vec.observation_space and info == {}
    obs, rew, term, trunc, _ = vec.step(vec.action_space.sample())
    assert obs in vec.observation_space
    assert rew.dtype == np.float32 and term.dtype == np.bool_ and trunc.dtype == np.bool_


def test_step_returns_views_of_the_same_buffers():
    vec = mtc.make_vec("ring", num_envs=4, threads=2, obs="image", overrides=SHORT)
    obs0, _ = vec.reset(seed=1)
    core_obs = vec.core.observations
    before = obs0.copy()
    out1 = vec.step(np.zeros((4, 1), np.float32))
    out2 = vec.step(np.zeros((4, 1), np.float32))
    for a, b in zip(out1[:4], out2[:4]):
        assert a is b  # the same array objects every step: nothing allocated
        assert not a.flags.owndata
    assert out1[0] is obs0 and np.shares_memory(obs0, core_obs)
    assert np.shares_memory(out1[1], vec.core.rewards)
    assert np.shares_memory(out1[2], vec.core.terminated)
    assert obs0.tobytes() != before.tobytes()  # overwritten in place by the steps
    copying = mtc.make_vec("ring", num_envs=4, obs="image", overrides=SHORT, copy=True)
    c0, _ = copying.reset(seed=1)
    c1 = copying.step(np.zeros((4, 1), np.float32))[0]
    assert not np.shares_memory(c0, c1) and c0.tobytes() == before.tobytes()


def rollout_bytes(num_envs, threads, keep, obs, env="ring", steps=70, seed=9):
    """Per env in `keep`, the bytes of every observation, reward and flag of the run."""
    vec = mtc.make_vec(env, num_envs=num_envs, threads=threads, obs=obs, overrides=SHORT)
    o, _ = vec.reset(seed=seed)
    out = {i: [o[i].tobytes()] for i in keep}
    slots = vec.core.num_slots
    for t, a in enumerate(run_actions(slots, steps, num_envs=max(keep) + 1, seed=4)):
        actions = np.zeros((num_envs, slots), np.float32)
        actions[: max(keep) + 1] = a
        o, r, te, tr, _ = vec.step(actions)
        for i in keep:
            out[i].append(o[i].tobytes() + r[i].tobytes() + te[i].tobytes() + tr[i].tobytes())
    return {i: b"".join(v) for i, v in out.items()}


@pytest.mark.parametrize("env,obs", [("ring", "image"), ("merge", "precise"),
                                     ("bottleneck", "image")])
def test_num_envs_and_threads_do_not_change_observations(env, obs):
    steps = 70 if env != "bottleneck" else 35
    base = rollout_bytes(2, 1, [0, 1], obs, env, steps)
    assert base == rollout_bytes(5, 2, [0, 1], obs, env, steps)
    assert base == rollout_bytes(3, 3, [0, 1], obs, env, steps)
    assert base[0] != base[1]  # each env has its own stream
    assert base != rollout_bytes(2, 1, [0, 1], obs, env, steps, seed=10)


def test_next_step_autoreset():
    vec = mtc.make_vec("ring", num_envs=2, threads=2, obs="precise", overrides=SHORT)
    single = mtc.make("ring", obs="precise", overrides=SHORT)
    vec.reset(seed=4)
    single.reset(seed=4)
    zeros = np.zeros((2, 1), np.float32)
    for t in range(1, 31):
        obs, rew, term, trunc, info = vec.step(zeros)
        s_obs, s_rew, _, s_trunc, s_info = single.step(zeros[0])
        assert obs[0].tobytes() == s_obs.tobytes() and rew[0] == s_rew
    assert trunc.all() and not term.any() and s_trunc
    assert info["_episode_return"].all() and info["paper_metric"] == "mean_speed"
    assert info["paper_metric_value"][0] == s_info["paper_metric_value"]
    assert info["length"][0] == 30
    final = obs[0].copy()
    # The next step resets (its actions ignored): the next episode's first observation.
    obs, rew, term, trunc, info = vec.step(np.full((2, 1), 7.0, np.float32))
    first, _ = single.reset()
    assert obs[0].tobytes() == first.tobytes() != final.tobytes()
    assert not rew.any() and not term.any() and not trunc.any() and info == {}
    obs, *_ = vec.step(zeros)
    assert obs[0].tobytes() == single.step(zeros[0])[0].tobytes()


def test_gil_is_released_during_the_cpp_step():
    vec = mtc.make_vec("bottleneck", num_envs=4, threads=1, obs="image")
    vec.reset(seed=0)
    actions = np.full((4, vec.core.num_slots), 10.0, np.float32)
    elapsed = {}

    def run():
        # Enough steps to outlast the main thread's 50 ticks on any machine; the claim is
        # the tick count while the worker runs, never a duration.
        elapsed["s"] = _mtc.time_cpp_steps(vec.core, actions, 3000)

    worker = threading.Thread(target=run)
    worker.start()
    time.sleep(0.02)
    ticks = 0
    while worker.is_alive():  # would not run while the worker held the GIL
        ticks += 1
        if ticks == 50:
            # Meanwhile a second step on the same core is refused, not run twice at once.
            with pytest.raises(RuntimeError, match="another thread"):
                vec.step(actions)
    worker.join()
    assert elapsed["s"] > 0 and ticks > 1000


def test_render_gives_one_picture_per_env():
    vec = mtc.make_vec("ring", num_envs=2, obs="image", render_mode="rgb_array")
    vec.reset(seed=0)
    frames = vec.render()
    assert len(frames) == 2 and frames[0].shape[2] == 3
    assert frames[0].tobytes() != frames[1].tobytes()


def test_gymnasium_make_vec_uses_the_vector_entry_point():
    import gymnasium

    vec = gymnasium.make_vec("mtc/ring-v0", num_envs=3, vectorization_mode="vector_entry_point",
                             obs="precise")
    assert isinstance(vec.unwrapped, mtc.MtcVectorEnv) and vec.num_envs == 3


def test_steps_allocate_no_arrays():
    import tracemalloc

    def peak_bytes(copy):
        vec = mtc.make_vec("ring", num_envs=64, threads=2, obs="image", overrides=SHORT,
                           copy=copy)
        vec.reset(seed=0)
        actions = np.zeros((64, 1), np.float32)
        vec.step(actions)
        tracemalloc.start()
        for _ in range(25):  # steps inside the episodes (their ends build the info dict)
            vec.step(actions)
        peak = tracemalloc.get_traced_memory()[1]
        tracemalloc.stop()
        return peak

    one_observation = 64 * 84 * 84
    assert peak_bytes(copy=False) < 8 * 1024  # measured: 1.5 KB (tuples, the info dict)
    assert peak_bytes(copy=True) > one_observation  # the measurement sees array copies
