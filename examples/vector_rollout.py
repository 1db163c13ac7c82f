#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""A PPO-style rollout loop over davn.VectorEnv (docs/ENV.md): collect T
steps of N environments into arrays, cut the returns where episodes end,
and print what a learner would get.

    PYTHONPATH=build/release/python /usr/bin/python3 examples/vector_rollout.py TRACE.h5 [--envs 8] [--updates 3]

The policy stands in for a network: a pull of each UAV back towards the
ring's centre plus Gaussian noise, from a seeded generator.
"""
import argparse
import time

import numpy as np

import davn


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("trace")
    ap.add_argument("--envs", type=int, default=8)
    ap.add_argument("--threads", type=int, default=None, help="default: the machine's cores")
    ap.add_argument("--steps", type=int, default=128, help="rollout length T")
    ap.add_argument("--updates", type=int, default=3)
    ap.add_argument("--episode-steps", type=int, default=750)
    ap.add_argument("--gamma", type=float, default=0.99)
    a = ap.parse_args()

    envs = davn.VectorEnv(a.trace, num_envs=a.envs, num_threads=a.threads, episode_steps=a.episode_steps)
    N, U, T = envs.num_envs, envs.uavs, a.steps
    rng = np.random.default_rng(0)

    def policy(obs):
        mean = -0.01 * obs["uav"][:, :, 0:3]
        return mean + rng.normal(0, 2, size=mean.shape)

    rew = np.zeros((T, N))
    done = np.zeros((T, N), bool)
    obs, info = envs.reset(seed=0)
    t0 = time.perf_counter()
    for update in range(a.updates):
        for t in range(T):
            obs, reward, terminated, truncated, info = envs.step(policy(obs))
            rew[t], done[t] = reward, terminated | truncated
        # Discounted returns, cut where an episode ended (the next step is
        # the autoreset's, reward 0).
        ret = np.zeros((T, N))
        running = np.zeros(N)
        for t in reversed(range(T)):
            running = rew[t] + a.gamma * running * ~done[t]
            ret[t] = running
        print(f"update {update}: mean reward {rew.mean():.4f}, mean return {ret.mean():.3f}, "
              f"episodes ended {int(done.sum())}")
    rate = a.updates * T * N / (time.perf_counter() - t0)
    print(f"{N} environments on {envs.num_threads} threads: {rate:.0f} steps/s")
    envs.close()


if __name__ == "__main__":
    main()
