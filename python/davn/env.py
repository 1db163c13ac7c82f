# SPDX-License-Identifier: MIT
"""A Gym-style environment over a stored trace (D30, docs/ENV.md).

    env = davn.Env("out/report/traces/KEY.h5", episode_steps=750, seed=1)
    obs, info = env.reset()
    obs, reward, terminated, truncated, info = env.step(env.action_space.sample())

The traffic is the trace's; each step is the replay's kernel (the native
module davn._davn), so no SUMO runs and a step takes microseconds. The API is
Gymnasium's; when gymnasium imports, Env subclasses gymnasium.Env and the
spaces are gymnasium's, otherwise the small Box and Dict below stand in.
"""
from __future__ import annotations

import os
import tomllib

import numpy as np

from davn import _davn
from davn.trace import Area, read_road

try:  # Debian 12 does not package gymnasium
    import gymnasium as _gym
    from gymnasium import spaces as _spaces
except ImportError:
    _gym = None
    _spaces = None

FEATURES = tuple(_davn.feature_names)


class Box:
    """A box of values, as gymnasium.spaces.Box: low <= x <= high."""

    def __init__(self, low, high, shape=None, dtype=np.float64, seed=None):
        self.dtype = np.dtype(dtype)
        shape = tuple(shape) if shape is not None else np.shape(low)
        self.shape = shape
        self.low = np.broadcast_to(np.asarray(low, dtype=self.dtype), shape).copy()
        self.high = np.broadcast_to(np.asarray(high, dtype=self.dtype), shape).copy()
        self._rng = np.random.default_rng(seed)

    def seed(self, seed=None):
        self._rng = np.random.default_rng(seed)

    def sample(self):
        low = np.where(np.isfinite(self.low), self.low, -1.0)
        high = np.where(np.isfinite(self.high), self.high, 1.0)
        return self._rng.uniform(low, high).astype(self.dtype)

    def contains(self, x):
        """As gymnasium's: the shape, a dtype that casts safely to the box's,
        within the bounds; but NaN is in the box: it marks a mean over no
        served vehicle (D27)."""
        x = np.asarray(x)
        if x.shape != self.shape or not np.can_cast(x.dtype, self.dtype):
            return False
        x = x.astype(np.float64)
        return bool(np.all(((x >= self.low) & (x <= self.high)) | np.isnan(x)))

    def __repr__(self):
        return f"Box({self.low.min()}, {self.high.max()}, {self.shape}, {self.dtype})"


class Dict(dict):
    """Named spaces, as gymnasium.spaces.Dict."""

    def sample(self):
        return {k: v.sample() for k, v in self.items()}

    def seed(self, seed=None):
        for i, v in enumerate(self.values()):
            v.seed(None if seed is None else seed + i)

    def contains(self, x):
        return set(x) == set(self) and all(self[k].contains(x[k]) for k in self)


def _box(low, high, shape, dtype):
    if _spaces is not None:
        return _spaces.Box(low=low, high=high, shape=shape, dtype=dtype)
    return Box(low, high, shape, dtype)


def _velocity_sample(rng, horizontal, vertical):
    """[U, 3] commands the environment leaves as they are: (vx, vy) uniform
    over the disc of each UAV's horizontal speed, vz uniform in +-vertical.
    The box's corners lie beyond the disc and would be clipped (docs/ENV.md)."""
    u = len(horizontal)
    r = horizontal * np.sqrt(rng.random(u))  # sqrt: uniform in area, not in radius
    a = rng.uniform(0.0, 2.0 * np.pi, u)
    return np.stack([r * np.cos(a), r * np.sin(a), rng.uniform(-vertical, vertical, u)], axis=1)


class VelocityBox(Box):
    """The action space: the box of the per-axis limits, sampled in the
    speed limit's disc (_velocity_sample)."""

    def __init__(self, horizontal, vertical, seed=None):
        h, v = np.asarray(horizontal, dtype=np.float64), np.full(len(horizontal), float(vertical))
        super().__init__(np.stack([-h, -h, -v], axis=1), np.stack([h, h, v], axis=1), (len(h), 3), np.float64, seed)

    def sample(self):
        return _velocity_sample(self._rng, self.high[:, 0], self.high[:, 2])


if _spaces is not None:
    class _GymVelocityBox(_spaces.Box):
        """VelocityBox as a gymnasium.spaces.Box, drawn from its np_random."""

        def __init__(self, horizontal, vertical):
            h, v = np.asarray(horizontal, dtype=np.float64), np.full(len(horizontal), float(vertical))
            super().__init__(low=np.stack([-h, -h, -v], axis=1), high=np.stack([h, h, v], axis=1),
                             shape=(len(h), 3), dtype=np.float64)

        def sample(self, mask=None):
            if mask is not None:
                raise ValueError("the action space takes no sample mask")
            return _velocity_sample(self.np_random, self.high[:, 0], self.high[:, 2])


def _dict(spaces):
    return _spaces.Dict(spaces) if _spaces is not None else Dict(spaces)


def _toml_value(value):
    """A Python value as TOML text, for one config override."""
    if isinstance(value, (bool, np.bool_)):
        return "true" if value else "false"
    if isinstance(value, (int, float, np.integer, np.floating)):
        return repr(float(value)) if isinstance(value, (float, np.floating)) else str(int(value))
    if isinstance(value, str):
        return '"' + value.replace("\\", "\\\\").replace('"', '\\"') + '"'
    if isinstance(value, (list, tuple, np.ndarray)):
        return "[" + ", ".join(_toml_value(v) for v in value) + "]"
    raise TypeError(f"config value {value!r}: use a number, string, bool or list")


_Base = _gym.Env if _gym is not None else object


class Env(_Base):
    """UAVs moved by velocity commands over a stored trace.

    trace: a trace file (davn ingest). config: None (the report's values),
    a replay config file (TOML), or a dict of config keys to values
    ({"uav.range_m": 400}); `config_overrides` applies such a dict on top of
    a file. seed: the first reset()'s episode seed (default: the config's
    dataset seed); a reset without a seed takes the seed after the last
    reset's (davn._davn.Core.next_episode_seed, docs/ENV.md). reward: weights {"coverage": 1.0, "energy": 0.1} (D30).
    density_grid: cells per side of an optional vehicle-count grid in the
    observation, over `density_area` (x_min, y_min, x_max, y_max) in m; by
    default the trace's road area (D31), or |x|, |y| <= 700 m for a trace
    without a road (trace-v1). grid_half_width_m=w is density_area
    (-w, -w, w, w).

    Observation: {"uav": [U, 9] of the dataset's features (FEATURES, D27),
    "collisions": events beginning at the step, "density": [G, G] counts}.
    Action: [U, 3] velocity commands (vx, vy, vz) in m/s, clipped to each
    UAV's horizontal speed and the vertical speed (info["uav"]["clipped"] says
    which were). Means over zero served vehicles are NaN (D27).
    """

    metadata = {"render_modes": []}

    def __init__(self, trace, config=None, seed=None, episode_steps=750, reward=None, density_grid=0,
                 grid_half_width_m=None, config_overrides=None, density_area=None):
        for name, value in (("episode_steps", episode_steps), ("density_grid", density_grid)):
            if int(value) != value or value < (1 if name == "episode_steps" else 0):
                raise ValueError(f"{name} must be a whole number >= {1 if name == 'episode_steps' else 0}, "
                                 f"not {value!r}")
        weights = {"coverage": 1.0, "energy": 0.1}
        for key, value in (reward or {}).items():
            if key not in weights:
                raise ValueError(f"unknown reward weight {key!r}: use {sorted(weights)}")
            weights[key] = float(value)
        if grid_half_width_m is not None:
            if density_area is not None:
                raise ValueError("give density_area or grid_half_width_m, not both")
            w = float(grid_half_width_m)
            density_area = (-w, -w, w, w)
        if density_area is not None:
            density_area = tuple(float(v) for v in density_area)
            if len(density_area) != 4:
                raise ValueError(f"density_area must be (x_min, y_min, x_max, y_max), not {density_area!r}")
        path = None
        overrides = dict(config_overrides or {})
        if isinstance(config, dict):
            overrides = {**config, **overrides}
        elif config is not None:
            path = os.fspath(config)
        self._core = _davn.Core(os.fspath(trace), path, [f"{k}={_toml_value(v)}" for k, v in overrides.items()],
                                int(episode_steps), weights["coverage"], weights["energy"], int(density_grid),
                                density_area)
        self.reward_weights = weights
        self.episode_steps = int(episode_steps)
        self.trace = os.fspath(trace)
        self.features = FEATURES
        U = self._core.uavs
        self.uavs = U
        self.step_s = self._core.step_s
        self.config_text = self._core.config_text  # the effective config, normalised TOML
        self.config = tomllib.loads(self.config_text)
        self.reference_energy_j = self._core.reference_energy_j
        # The density grid's box: the one given, the road's area or the ring's square (docs/ENV.md).
        self.density_area = Area(*self._core.density_area)
        self._road = None
        h = np.asarray(self._core.max_horizontal_mps)
        v = self._core.max_vertical_mps
        z_min, z_max = self._core.z_range_m
        # Per axis; the horizontal norm is clipped too, so a corner of the box
        # is clipped, and sample() draws from the disc.
        self.action_space = _GymVelocityBox(h, v) if _spaces is not None else VelocityBox(h, v)
        low = np.full((U, len(FEATURES)), -np.inf)
        high = np.full((U, len(FEATURES)), np.inf)
        low[:, FEATURES.index("z")], high[:, FEATURES.index("z")] = z_min, z_max
        low[:, FEATURES.index("heading")], high[:, FEATURES.index("heading")] = -1, 1
        low[:, FEATURES.index("vehicles")] = 0
        # x and y stay unbounded: commands move the UAVs anywhere (D30), also
        # beyond the road's area (self.road.area), whose border edges' vehicles
        # a UAV may serve from outside it.
        spaces = {"uav": _box(low, high, (U, len(FEATURES)), np.float64),
                  "collisions": _box(0, np.iinfo(np.int32).max, (), np.int32)}
        if density_grid:
            spaces["density"] = _box(0, np.inf, (int(density_grid),) * 2, np.float64)
        self.observation_space = _dict(spaces)
        self._seed = None if seed is None else int(seed)

    @property
    def road(self):
        """The trace's road (davn.Road: lanes and area, D31), None for a
        trace-v1; read on first use."""
        if self._road is None:
            self._road = (read_road(self.trace),)
        return self._road[0]

    @property
    def trace_steps(self):
        return self._core.trace_steps

    def start_for_seed(self, seed):
        """The trace step an episode of this seed starts at."""
        return self._core.start_for_seed(int(seed))

    def reset(self, seed=None, options=None):
        """Starts an episode. options: {"start": step} to choose the step,
        {"positions": [U, 3]} to place the UAVs (else where the config's
        policy has them at that step)."""
        if _gym is not None:
            super().reset(seed=seed)  # seeds gymnasium's np_random
        if seed is not None:
            self._seed = int(seed)
        elif self._seed is None:
            self._seed = self._core.dataset_seed
        options = dict(options or {})
        unknown = set(options) - {"start", "positions"}
        if unknown:
            raise ValueError(f"unknown reset options {sorted(unknown)}: use 'start' and 'positions'")
        # Every reset takes the next seed, whether it uses it or not.
        episode_seed, self._seed = self._seed, self._core.next_episode_seed(self._seed)
        start = options.get("start")
        if start is None:
            start = self._core.start_for_seed(episode_seed)
        elif int(start) != start or start < 0:
            raise ValueError(f"options['start'] must be a step >= 0, not {start!r}")
        positions = options.get("positions")
        if positions is not None:
            positions = np.asarray(positions, dtype=np.float64)
            if positions.shape != (self.uavs, 3):
                raise ValueError(f"positions must have shape ({self.uavs}, 3), not {positions.shape}")
        return self._core.reset(int(start), positions)

    def step(self, action):
        action = np.asarray(action, dtype=np.float64)
        if action.shape != (self.uavs, 3):
            raise ValueError(f"action must have shape ({self.uavs}, 3), not {action.shape}")
        return self._core.step(action)

    def vehicle_positions(self):
        """(n, 2): x and y in m of the n vehicles on the road at the current
        step, the positions the step was evaluated with (the trace's)."""
        return self._core.vehicle_positions()

    def render(self):
        return None

    def close(self):
        pass
