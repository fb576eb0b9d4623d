"""Stable-Baselines3 PPO on mtc's ring (needs stable-baselines3, which is not part of mtc's
set-up or CI: `.venv/bin/pip install stable-baselines3`).

    .venv/bin/python examples/sb3_ring_ppo.py --obs precise --steps 200000
    .venv/bin/python examples/sb3_ring_ppo.py --obs image --steps 400000   # CnnPolicy on 84x84

SB3 drives single gymnasium.Env instances through its own DummyVecEnv; mtc.make gives it
one per rollout environment. After training, the mean-action policy is evaluated on the
paper's L = 260 m ring with an evaluation seed never used in training.
"""

from __future__ import annotations

import argparse
import sys

import numpy as np

import mtc


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--obs", choices=["precise", "image"], default="precise")
    ap.add_argument("--steps", type=int, default=200_000, help="training env steps")
    ap.add_argument("--envs", type=int, default=4)
    ap.add_argument("--seed", type=int, default=0)
    args = ap.parse_args()
    try:
        from stable_baselines3 import PPO
        from stable_baselines3.common.env_util import make_vec_env
    except ImportError:
        print("this example needs stable-baselines3: .venv/bin/pip install stable-baselines3",
              file=sys.stderr)
        return 1

    # Training: L ~ U{220..270} per reset, the paper's reward (configs/ring.yaml).
    venv = make_vec_env(lambda: mtc.make("ring", obs=args.obs), n_envs=args.envs,
                        seed=args.seed)
    policy = "CnnPolicy" if args.obs == "image" else "MlpPolicy"
    model = PPO(policy, venv, n_steps=3000, batch_size=500, n_epochs=10, gamma=0.99,
                learning_rate=3e-4, seed=args.seed, verbose=1)
    model.learn(total_timesteps=args.steps)

    env = mtc.make("ring", obs=args.obs, overrides={"network.randomize": False,
                                                    "network.length_m": 260.0})
    speeds = []
    for episode in range(3):
        obs, _ = env.reset(seed=1000) if episode == 0 else env.reset()
        done = False
        while not done:
            action, _ = model.predict(obs, deterministic=True)
            obs, _, terminated, truncated, info = env.step(action)
            done = terminated or truncated
        speeds.append(info["paper_metric_value"])
    print(f"ring L = 260 m, mean speed of the last 100 s: {np.mean(speeds):.2f} m/s "
          f"over {len(speeds)} episodes (all-HV: about 3.3)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
