#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Episodes of davn.Env with a random and a greedy policy.

    PYTHONPATH=build/release/python /usr/bin/python3 examples/random_agent.py TRACE.h5 [--episodes 3]

Prints each policy's mean return over the same seeded episodes and the
environment's steps per second. The greedy policy flies each UAV toward the
centroid of the vehicles no UAV serves (as the replay's greedy policy does,
D29), from the environment's own UAV positions and env.vehicle_positions().
"""
import argparse
import time

import numpy as np

import davn


def random_policy(env, rng):
    def act(obs, info):
        return rng.uniform(env.action_space.low, env.action_space.high)
    return act


def greedy_policy(env, range_m):
    speeds = env.action_space.high[:, 0]

    def act(obs, info):
        uav_xy = obs["uav"][:, :2]
        vehicles_xy = env.vehicle_positions()
        d = np.linalg.norm(vehicles_xy[:, None, :] - uav_xy[None, :, :], axis=2)
        unserved = vehicles_xy[(d > range_m).all(axis=1)]
        action = np.zeros((env.uavs, 3))
        if len(unserved):
            to = unserved.mean(axis=0) - uav_xy
            dist = np.linalg.norm(to, axis=1, keepdims=True)
            # At most the UAV's speed, and never past the target in one step.
            speed = np.minimum(speeds[:, None], dist / env.step_s)
            action[:, :2] = np.divide(to, dist, out=np.zeros_like(to), where=dist > 0) * speed
        return action
    return act


def run(env, policy, seeds):
    returns, steps = [], 0
    start = time.perf_counter()
    for seed in seeds:
        obs, info = env.reset(seed=seed)
        total, truncated = 0.0, False
        while not truncated:
            obs, reward, terminated, truncated, info = env.step(policy(obs, info))
            total += reward
            steps += 1
        returns.append(total)
    return np.array(returns), steps / (time.perf_counter() - start)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("trace", help="a trace file (davn ingest; a sweep's traces/)")
    ap.add_argument("--episodes", type=int, default=3)
    ap.add_argument("--episode-steps", type=int, default=100)
    ap.add_argument("--seed", type=int, default=1)
    args = ap.parse_args()

    env = davn.Env(args.trace, episode_steps=args.episode_steps)
    seeds = range(args.seed, args.seed + args.episodes)
    range_m = env.config["uav"]["range_m"]
    print(f"{args.trace}: {env.trace_steps} steps, {env.uavs} UAVs, episodes of {args.episode_steps} steps")
    for name, policy in (("random", random_policy(env, np.random.default_rng(args.seed))),
                         ("greedy", greedy_policy(env, range_m))):
        returns, rate = run(env, policy, seeds)
        print(f"{name:>6}: mean return {returns.mean():9.3f} (min {returns.min():.3f}, max {returns.max():.3f}) "
              f"over {len(returns)} episodes, {rate:8.0f} steps/s")


if __name__ == "__main__":
    main()
