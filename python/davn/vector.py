# SPDX-License-Identifier: MIT
"""N environments stepped together on C++ threads (docs/ENV.md).

    envs = davn.VectorEnv("out/report/traces/KEY.h5", num_envs=8)
    obs, info = envs.reset(seed=1)          # environment i: seed 1 + i
    obs, rewards, terminated, truncated, info = envs.step(actions)   # actions [8, U, 3]

Gymnasium's vector API (next-step autoreset, as Gymnasium 1.x), and
EnvPool's asynchronous form: send(actions, env_ids) starts the steps and
returns at once; recv() waits for them and returns their results with
info["env_id"]. Each environment gives exactly what a lone davn.Env reset
with its seed and given the same actions gives, whatever the thread count.
"""
from __future__ import annotations

import os

import numpy as np

from davn import _davn
from davn import env as _env


try:  # Debian 12 does not package gymnasium
    from gymnasium.vector import VectorEnv as _Base
except ImportError:
    _Base = object


def _autoreset_mode():
    try:
        from gymnasium.vector import AutoresetMode
        return AutoresetMode.NEXT_STEP
    except ImportError:  # Debian 12 does not package gymnasium
        return "NextStep"


class _Batched:
    """Space `space` stacked n times, as gymnasium.vector.utils.batch_space,
    whose sample() stacks n samples of the single space (the action space
    samples each UAV's speed disc)."""

    def __init__(self, space, n):
        self.single, self.n = space, n
        self.shape = (n,) + tuple(space.shape)
        self.dtype = space.dtype
        self.low = np.broadcast_to(space.low, self.shape)
        self.high = np.broadcast_to(space.high, self.shape)

    def sample(self):
        return np.stack([self.single.sample() for _ in range(self.n)])

    def seed(self, seed=None):
        self.single.seed(seed)

    def contains(self, x):
        x = np.asarray(x)
        return x.shape == self.shape and all(self.single.contains(row) for row in x)

    def __repr__(self):
        return f"Batched({self.single!r}, {self.n})"


def _batch_space(space, n):
    if _Base is not object:  # gymnasium's own (its batched Box samples the box)
        from gymnasium.vector.utils import batch_space
        return batch_space(space, n)
    if hasattr(space, "low"):
        return _Batched(space, n)
    return _env._dict({k: _batch_space(v, n) for k, v in space.items()})


class VectorEnv(_Base):
    """num_envs davn.Env over one trace, or over several (environment i on
    traces[i % len(traces)]), stepped on num_threads C++ threads (default:
    the machine's cores) with the GIL released: step() and reset() on the
    caller's thread and num_threads - 1 others; send()'s work on those others
    alone, leaving the caller's thread to the learner (with num_threads=1,
    send() steps before it returns).

    The other keywords are davn.Env's (config, episode_steps, reward,
    density_grid, ...), the same for every environment. seed: environment i's
    first seed is seed + i (default: the config's dataset seed + i); after
    reset(seed=s), environment i's k-th reset uses s + i + k.

    copy: return copies of the batch buffers (default), or the buffers
    themselves, which the next call overwrites.
    """

    metadata = {"autoreset_mode": _autoreset_mode(), "render_modes": []}

    def __init__(self, traces, num_envs=1, num_threads=None, seed=None, copy=True, **env_kwargs):
        if isinstance(traces, (str, os.PathLike)):
            traces = [traces]
        traces = [os.fspath(t) for t in traces]
        if not traces:
            raise ValueError("VectorEnv needs at least one trace")
        if int(num_envs) != num_envs or num_envs < 1:
            raise ValueError(f"num_envs must be a whole number >= 1, not {num_envs!r}")
        if num_threads is not None and (int(num_threads) != num_threads or num_threads < 1):
            raise ValueError(f"num_threads must be a whole number >= 1, not {num_threads!r}")
        # One prototype per distinct trace: its copies share the trace's side.
        self._prototypes = {}
        for t in traces:
            if t not in self._prototypes:
                self._prototypes[t] = _env.Env(t, **env_kwargs)
        first = self._prototypes[traces[0]]
        first_seed = first._core.dataset_seed if seed is None else int(seed)
        cores = [self._prototypes[traces[i % len(traces)]]._core for i in range(int(num_envs))]
        self._core = _davn.VectorCore(cores, int(num_envs), 0 if num_threads is None else int(num_threads), first_seed)
        self._copy = bool(copy)
        self.num_envs = int(num_envs)
        self.num_threads = self._core.num_threads
        self.traces = [traces[i % len(traces)] for i in range(self.num_envs)]
        self.uavs = first.uavs
        self.features = first.features
        self.single_observation_space = first.observation_space
        self.single_action_space = first.action_space
        self.observation_space = _batch_space(first.observation_space, self.num_envs)
        self.action_space = _batch_space(first.action_space, self.num_envs)
        self._all = np.arange(self.num_envs, dtype=np.int64)
        self._closed = False

    def _results(self, ids=None):
        return self._core.results(self._copy, ids)

    def _check_open(self):
        if self._closed:
            raise RuntimeError("the VectorEnv is closed")

    def reset(self, seed=None, options=None):
        """Resets every environment (or those of options["reset_mask"]):
        environment i with seed + i, or its next seed. options: "start" (one
        step for all, or one per environment), "positions" [num_envs, U, 3],
        "reset_mask" [num_envs] of bool."""
        self._check_open()
        options = dict(options or {})
        unknown = set(options) - {"start", "positions", "reset_mask"}
        if unknown:
            raise ValueError(f"unknown reset options {sorted(unknown)}: use 'start', 'positions' and 'reset_mask'")
        if seed is not None and not isinstance(seed, (int, np.integer)):
            raise ValueError(f"seed must be one whole number (environment i gets seed + i), not {seed!r}")
        mask = options.get("reset_mask")
        if mask is not None:
            mask = np.asarray(mask, dtype=bool)
            if mask.shape != (self.num_envs,):
                raise ValueError(f"reset_mask must have shape ({self.num_envs},), not {mask.shape}")
            mask = mask.astype(np.uint8)
        starts = options.get("start")
        if starts is not None:
            starts = np.broadcast_to(np.asarray(starts), (self.num_envs,))
            if not np.all(starts == np.floor(starts)) or np.any(starts < 0):
                raise ValueError(f"options['start'] must be steps >= 0, not {options['start']!r}")
            starts = starts.astype(np.int64)
        positions = options.get("positions")
        if positions is not None:
            positions = np.asarray(positions, dtype=np.float64)
            if positions.shape != (self.num_envs, self.uavs, 3):
                raise ValueError(f"positions must have shape ({self.num_envs}, {self.uavs}, 3), not {positions.shape}")
        self._core.reset(None if seed is None else int(seed), mask, starts, positions)
        obs, _, _, _, info = self._results()
        return obs, info

    def _actions(self, actions, n):
        actions = np.asarray(actions, dtype=np.float64)
        if actions.shape != (n, self.uavs, 3):
            raise ValueError(f"actions must have shape ({n}, {self.uavs}, 3), not {actions.shape}")
        return actions

    def step(self, actions):
        """Steps every environment; one whose episode ended at the last step
        is reset instead (next-step autoreset: its action is ignored, reward 0)."""
        self._check_open()
        self._core.step(self._actions(actions, self.num_envs))
        return self._results()

    def send(self, actions, env_ids=None):
        """Starts stepping environments env_ids (default: all) by `actions`
        [len(env_ids), U, 3] and returns at once."""
        self._check_open()
        ids = self._all if env_ids is None else np.asarray(env_ids, dtype=np.int64).reshape(-1)
        self._core.send(self._actions(actions, len(ids)), ids)

    def recv(self):
        """Waits for what send() started and returns its environments'
        results, in the order sent, with info["env_id"]."""
        self._check_open()
        ids = self._core.recv()
        obs, reward, terminated, truncated, info = self._results(ids)
        info["env_id"] = ids
        info["_env_id"] = np.ones(len(ids), dtype=bool)
        return obs, reward, terminated, truncated, info

    def close(self):
        if not self._closed:
            self._core = None
            self._closed = True

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def __repr__(self):
        return f"VectorEnv({self.num_envs} environments on {self.num_threads} threads)"
