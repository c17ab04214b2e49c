"""One episode of gaitsim.gym.GaitEnv under a random policy (excitations uniform in the
valid range): how long the model stays up, the reward collected, and the episode's J.

    python examples/python/random_policy.py [SEED]
"""
import os
import sys

import numpy as np

from gaitsim.gym import GaitEnv

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
seed = int(sys.argv[1]) if len(sys.argv) > 1 else 0
env = GaitEnv(os.path.join(ROOT, "scenarios", "smoke.yaml"), init_noise=1.0)
env.action_space.seed(seed)
obs, info = env.reset(seed=seed)
total, steps = 0.0, 0
while True:
    obs, reward, terminated, truncated, info = env.step(env.action_space.sample())
    total += reward
    steps += 1
    if terminated or truncated:
        break
ep = info["episode"]
print(f"{'fell' if terminated else 'reached the end'} after {steps} control steps ({ep['duration_s']:.3f} s), "
      f"reward {total:.2f}, episode J {ep['objective']['J']:.2f}")
print("last observation:", dict(zip(env.obs_names[:3], np.round(obs[:3], 4))))
