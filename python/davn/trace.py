# SPDX-License-Identifier: MIT
"""Trace files (layouts trace-v1 and trace-v2) read with h5py: the whole
trace, or only its road (trace-v2's /road, D31).

    with davn.open_trace("out/report/traces/KEY.h5") as trace:
        trace.time, trace.step_count, trace.step_length   # /steps/time (T,) s; T; s
        step = trace.step(100)       # that step's records: step.x, step.speed, ... (n,)
        trace.records.x              # a record column, all N records
        trace.vehicles.id            # (V,) str; .type, .emergency
        trace.collisions.time        # (K,) s; .step, .collider, .victim, ...
        trace.road                   # a Road, None for a trace-v1
        trace.attrs["content_hash"]  # every root attribute

    road = davn.read_road("out/report/traces/KEY.h5")   # None for a trace-v1
    road.area                    # Area(x_min, y_min, x_max, y_max), m
    road.area_source             # "network" or "vehicles"
    for xy in road.polylines():  # each lane's shape, an (n, 2) array, m
        ...

A Road holds /road's columns as the file stores them (lane_offset is CSR
into x and y, as /steps/offset is into the records); open_trace hands out
the same object as read_road.
"""
import operator
import os
from dataclasses import dataclass, fields
from functools import cached_property

import h5py
import numpy as np

from davn.dataset import attr_value, layout_of, text

TRACE_LAYOUTS = ("trace-v1", "trace-v2")

# /records of both layouts (trace-v2 added only /road), in their pages' order.
RECORD_COLUMNS = ("vehicle", "x", "y", "speed", "angle", "pos", "acceleration", "lane", "leader", "leader_gap",
                  "leader_speed")


@dataclass(frozen=True)
class Area:
    """An axis-aligned box in the network's coordinates, m (/road/area)."""

    x_min: float
    y_min: float
    x_max: float
    y_max: float

    def __iter__(self):  # tuple(area) is (x_min, y_min, x_max, y_max), as stored
        return iter((self.x_min, self.y_min, self.x_max, self.y_max))

    @property
    def width(self):
        return self.x_max - self.x_min

    @property
    def height(self):
        return self.y_max - self.y_min

    @property
    def centre(self):
        return ((self.x_min + self.x_max) / 2, (self.y_min + self.y_max) / 2)


@dataclass(frozen=True, eq=False)
class Road:
    """The network's non-internal lanes (R of them, P shape points in all)
    and the area, as trace-v2 stores them (schemas/trace-v2.md)."""

    lane_id: np.ndarray      # (R,) str
    lane_edge: np.ndarray    # (R,) str
    lane_index: np.ndarray   # (R,) int32, 0 the rightmost
    lane_length: np.ndarray  # (R,) float64, m
    lane_offset: np.ndarray  # (R + 1,) uint64: lane r owns points lane_offset[r] .. lane_offset[r + 1] - 1
    x: np.ndarray            # (P,) float64, m
    y: np.ndarray            # (P,) float64, m
    area: Area
    area_source: str         # "network", or "vehicles" for a trace made without a network (R = P = 0)

    def __len__(self):
        return len(self.lane_id)

    def shape(self, r):
        """Lane r's shape: an (n, 2) array of x, y in m, n >= 2."""
        a, b = int(self.lane_offset[r]), int(self.lane_offset[r + 1])
        return np.column_stack([self.x[a:b], self.y[a:b]])

    def polylines(self):
        """Every lane's shape, in the file's order (what matplotlib's LineCollection takes)."""
        return [self.shape(r) for r in range(len(self))]


def trace_layout(f, path, reader="davn.open_trace"):
    """The layout of an open trace file; ValueError naming the file, and what
    `reader` reads, for any other."""
    return layout_of(f, path, TRACE_LAYOUTS, reader)


def _open(path):
    # h5py's message for a file that is not HDF5 does not name it.
    try:
        return h5py.File(path, "r")
    except FileNotFoundError:
        raise
    except OSError as e:
        raise OSError(f"{path}: cannot open as HDF5: {e}") from e


def _strings(dset):
    return np.array(dset.asstr()[...], dtype=object)


def _check_offsets(path, name, offset, owners, items):
    """A CSR column: one entry per owner and one more, from 0 to the item
    count, never decreasing; ValueError naming the file otherwise. `owners`
    is (count, what), `items` (dataset, count, what): (T, "steps") and
    ("/records/vehicle", N, "records") for /steps/offset."""
    (count, whose), (target, total, what) = owners, items
    if len(offset) != count + 1 or offset[0] != 0 or offset[-1] != total or \
            np.any(np.diff(offset.astype(np.int64)) < 0):
        raise ValueError(f"{path}: {name} does not index {target} ({total} {what}) by its {count} {whose}")


def road_of(f, path, reader="davn.read_road"):
    """The Road of an open trace file (h5py.File), None for a trace-v1."""
    if trace_layout(f, path, reader) == "trace-v1":
        return None
    g = f["road"]
    area = g["area"]
    offset = g["lane_offset"][...]
    _check_offsets(path, "/road/lane_offset", offset, (len(g["lane_id"]), "lanes"), ("/road/x", len(g["x"]), "points"))
    return Road(lane_id=_strings(g["lane_id"]), lane_edge=_strings(g["lane_edge"]),
                lane_index=g["lane_index"][...], lane_length=g["lane_length"][...],
                lane_offset=offset, x=g["x"][...], y=g["y"][...],
                area=Area(*(float(v) for v in area[...])), area_source=text(area.attrs["source"]))


def read_road(trace):
    """The road of a trace file (layout trace-v2): its lanes and area, D31.
    None for a trace-v1, which has no road; ValueError naming the file for
    a file of another layout."""
    path = os.fspath(trace)
    with _open(path) as f:
        return road_of(f, path)


@dataclass(frozen=True, eq=False)
class Vehicles:
    """/vehicles: V vehicles, numbered in order of first appearance in the FCD."""

    id: np.ndarray         # (V,) str, SUMO's vehicle id
    type: np.ndarray       # (V,) str, the base type (before a bluelight rename's '@'); "" when never given
    emergency: np.ndarray  # (V,) bool, the type is one of the root attribute emergency_types

    def __len__(self):
        return len(self.id)


@dataclass(frozen=True, eq=False)
class Collisions:
    """/collisions: K rows of SUMO's collision output, as written."""

    time: np.ndarray            # (K,) float64, s
    step: np.ndarray            # (K,) int32, the step with that time, -1 if none
    collider: np.ndarray        # (K,) int32, index into vehicles
    victim: np.ndarray          # (K,) int32, index into vehicles
    type: np.ndarray            # (K,) str
    lane: np.ndarray            # (K,) str, SUMO lane id
    pos: np.ndarray             # (K,) float64, m; NaN when absent
    collider_speed: np.ndarray  # (K,) float64, m/s; NaN when absent
    victim_speed: np.ndarray    # (K,) float64, m/s; NaN when absent

    def __len__(self):
        return len(self.time)


class Records:
    """Records start .. stop - 1 of a trace. Each column (RECORD_COLUMNS) is
    read from the file when asked for, as `records.x` or `records["x"]`, and
    again at every access: keep the array. `units` gives each column's."""

    columns = RECORD_COLUMNS

    def __init__(self, trace, start, stop):
        self._trace, self.start, self.stop = trace, start, stop

    def __len__(self):
        return self.stop - self.start

    def __getitem__(self, name):
        if name not in RECORD_COLUMNS:
            raise KeyError(f"no record column {name!r}; known: {', '.join(RECORD_COLUMNS)}")
        return self._trace._read(f"records/{name}", self.start, self.stop)

    def __getattr__(self, name):
        if name in RECORD_COLUMNS:  # only columns: copy and pickle probe other names
            return self[name]
        raise AttributeError(f"{type(self).__name__!r} object has no attribute {name!r}")

    @property
    def units(self):
        return self._trace._units

    def arrays(self, names=RECORD_COLUMNS):
        """The named columns (default all) as a dict of arrays, e.g. for pandas.DataFrame."""
        return {n: self[n] for n in names}


class Step(Records):
    """The records of step `index`, at `time` s: records start .. stop - 1 (/steps/offset)."""

    def __init__(self, trace, index, time, start, stop):
        super().__init__(trace, start, stop)
        self.index, self.time = index, time


class Trace:
    """A trace file, open for reading until close() (or a with block's end).

    Read at opening: `attrs` (every root attribute), `time` (/steps/time,
    s), `offset` (/steps/offset, CSR into the records) and the record
    columns' units. `vehicles`, `lanes`, `collisions` and `road` are read
    on first use and kept; record columns (`records`, `step(t)`) are read
    when asked for, only the part selected."""

    def __init__(self, path):
        self.path = os.fspath(path)
        self._file = _open(self.path)
        try:
            self.layout = trace_layout(self._file, self.path)
            self.attrs = {k: attr_value(v) for k, v in self._file.attrs.items()}
            self.time = self._dataset("steps/time")[...]
            self.offset = self._dataset("steps/offset")[...]
            columns = {n: self._dataset(f"records/{n}") for n in RECORD_COLUMNS}
            n = columns["vehicle"].shape[0]
            _check_offsets(self.path, "/steps/offset", self.offset, (len(self.time), "steps"),
                           ("/records/vehicle", n, "records"))
            for name, d in columns.items():
                if d.shape != (n,):
                    raise ValueError(f"{self.path}: /records/{name} has shape {d.shape}, /records/vehicle ({n},)")
            self._units = {name: text(d.attrs.get("units", "")) for name, d in columns.items()}
        except BaseException:
            self._file.close()
            raise

    def _open_file(self):
        if not self._file:  # h5py's error for a closed file names no file
            raise ValueError(f"{self.path}: the trace is closed")
        return self._file

    def _dataset(self, name):
        if name not in self._open_file():
            raise ValueError(f"{self.path}: no dataset /{name}, which layout {self.layout} has")
        return self._file[name]

    def _read(self, name, start=None, stop=None):
        d = self._dataset(name)
        try:
            return d[start:stop]
        except OSError as e:  # a failed chunk checksum: h5py's message names no file
            raise OSError(f"{self.path}: cannot read /{name}: {e}") from e

    def close(self):
        self._file.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def __repr__(self):
        return f"<davn.Trace {self.path}: {self.layout}, {self.step_count} steps, {self.record_count} records>"

    @property
    def step_count(self):
        return len(self.time)

    @property
    def record_count(self):
        return int(self.offset[-1])

    @property
    def step_length(self):
        """The root attribute step_length, s: the first two steps' difference."""
        return self.attrs["step_length"]

    @property
    def records(self):
        """Every record (N), in step order: Records over the whole columns."""
        return Records(self, 0, self.record_count)

    def step(self, t):
        """Step t's records (negative t counts from the end), a Step."""
        t = operator.index(t)
        if not -self.step_count <= t < self.step_count:
            raise IndexError(f"{self.path}: no step {t}; the trace has {self.step_count}")
        t %= self.step_count
        return Step(self, t, float(self.time[t]), int(self.offset[t]), int(self.offset[t + 1]))

    @cached_property
    def vehicles(self):
        return Vehicles(id=_strings(self._dataset("vehicles/id")), type=_strings(self._dataset("vehicles/type")),
                        emergency=self._read("vehicles/emergency").astype(bool))

    @cached_property
    def lanes(self):
        """/lanes/id: the L lanes the records name (records' `lane` indexes them), str."""
        return _strings(self._dataset("lanes/id"))

    @cached_property
    def collisions(self):
        return Collisions(**{c.name: _strings(self._dataset(f"collisions/{c.name}")) if c.name in ("type", "lane")
                             else self._read(f"collisions/{c.name}") for c in fields(Collisions)})

    @cached_property
    def road(self):
        """The Road (trace-v2), None for a trace-v1; what read_road gives."""
        return road_of(self._open_file(), self.path, "davn.open_trace")


def open_trace(path):
    """A trace file (layout trace-v1 or trace-v2) as a Trace, open until
    closed: use it in a with block. ValueError naming the file for a file of
    another layout."""
    return Trace(path)
