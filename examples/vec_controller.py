"""A hand-written RV controller over mtc.make_vec: 8 rings stepped together from Python.

The RV reads its precise observation [v / 15, (v_lead - v) / 15, headway / 270] and drives
towards a speed that keeps a time headway, damping the stop-and-go wave the HVs make on
their own; the table compares it with the all-HV ring and an RV that never accelerates.

    .venv/bin/python examples/vec_controller.py [--envs 8] [--threads 2] [--length 260]
"""

from __future__ import annotations

import argparse

import numpy as np

import mtc


def headway_controller(obs: np.ndarray, out: np.ndarray) -> None:
    """Writes each env's acceleration (m/s^2) into out [N, 1] from obs [N, 3]."""
    v, dv, headway = obs[:, 0] * 15.0, obs[:, 1] * 15.0, obs[:, 2] * 270.0
    # Desired speed: a 1 s time headway over a 7 m standstill distance, capped just below
    # the uniform-flow speed (4.8 m/s at 260 m) so the RV keeps room that absorbs the waves;
    # the dv term follows the leader's speed changes (values picked by a small sweep).
    target = np.clip((headway - 7.0) / 1.0, 0.0, 4.5)
    np.clip(0.4 * (target - v) + 0.6 * dv, -1.0, 1.0, out=out[:, 0])


def zero_controller(obs: np.ndarray, out: np.ndarray) -> None:
    out[:] = 0.0


def run(controller, num_envs: int, threads: int, overrides: dict, seed: int = 1000) -> np.ndarray:
    """One episode per env; returns each env's paper metric (mean speed, last 100 s)."""
    vec = mtc.make_vec("ring", num_envs=num_envs, threads=threads, obs="precise",
                       overrides=overrides)
    obs, _ = vec.reset(seed=seed)
    actions = np.zeros((num_envs, 1), np.float32)
    while True:
        controller(obs, actions)  # obs is the VecEnv's buffer itself: no copy
        obs, _, terminated, truncated, info = vec.step(actions)
        if (terminated | truncated).all():
            return info["paper_metric_value"]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--envs", type=int, default=8)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--length", type=float, default=260.0, help="ring length (m)")
    ap.add_argument("--horizon", type=int, default=3000, help="RL steps (0.1 s each)")
    args = ap.parse_args()
    base = {"network.randomize": False, "network.length_m": args.length,
            "sim.horizon_steps": args.horizon}
    rows = [("headway controller", run(headway_controller, args.envs, args.threads, base)),
            ("RV never accelerates", run(zero_controller, args.envs, args.threads, base)),
            ("all HV", run(zero_controller, args.envs, args.threads,
                           {**base, "network.all_hv": True}))]
    print(f"ring L = {args.length:g} m, {args.envs} envs, mean speed of the last 100 s (m/s)")
    for name, speeds in rows:
        print(f"  {name:22s} {speeds.mean():6.2f} +- {speeds.std():.2f}")


if __name__ == "__main__":
    main()
