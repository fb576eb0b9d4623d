"""The module is the environment layers only: importing it maps no libtorch."""

import _mtc
import mtc


def test_module_does_not_load_libtorch():
    env = mtc.make("ring", obs="image")
    env.reset(seed=0)
    with open("/proc/self/maps") as f:
        maps = f.read()
    assert _mtc.__file__ in maps  # the check sees shared objects at all
    assert "libtorch" not in maps and "libc10" not in maps


def test_every_environment_is_registered_with_gymnasium():
    import gymnasium

    assert set(mtc.ENVIRONMENTS) == {"ring", "figure_eight", "intersection", "merge",
                                     "bottleneck"}
    for name in mtc.ENVIRONMENTS:
        env = gymnasium.make(f"mtc/{name}-v0", obs="precise")
        assert isinstance(env.unwrapped, mtc.MtcEnv) and env.unwrapped.core.env_name == name
