# SPDX-License-Identifier: MIT
"""The road of a trace (trace-v2's /road, D31), read with h5py.

    road = davn.read_road("out/report/traces/KEY.h5")   # None for a trace-v1
    road.area                    # Area(x_min, y_min, x_max, y_max), m
    road.area_source             # "network" or "vehicles"
    for xy in road.polylines():  # each lane's shape, an (n, 2) array, m
        ...

A Road holds /road's columns as the file stores them (lane_offset is CSR
into x and y, as /steps/offset is into the records), so a later reader of
whole traces can hand out the same object.
"""
import os
from dataclasses import dataclass

import h5py
import numpy as np

from davn.dataset import layout_of, text

TRACE_LAYOUTS = ("trace-v1", "trace-v2")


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


def trace_layout(f, path):
    """The layout of an open trace file; ValueError naming the file for any other."""
    return layout_of(f, path, TRACE_LAYOUTS, "davn.read_road")


def _strings(dset):
    return np.array(dset.asstr()[...], dtype=object)


def road_of(f, path):
    """The Road of an open trace file (h5py.File), None for a trace-v1."""
    if trace_layout(f, path) == "trace-v1":
        return None
    g = f["road"]
    area = g["area"]
    offset = g["lane_offset"][...]
    if len(offset) != len(g["lane_id"]) + 1 or offset[0] != 0 or offset[-1] != len(g["x"]) or \
            np.any(np.diff(offset.astype(np.int64)) < 0):
        raise ValueError(f"{path}: /road/lane_offset does not index /road/x ({len(g['x'])} points) "
                         f"by its {len(g['lane_id'])} lanes")
    return Road(lane_id=_strings(g["lane_id"]), lane_edge=_strings(g["lane_edge"]),
                lane_index=g["lane_index"][...], lane_length=g["lane_length"][...],
                lane_offset=offset, x=g["x"][...], y=g["y"][...],
                area=Area(*(float(v) for v in area[...])), area_source=text(area.attrs["source"]))


def read_road(trace):
    """The road of a trace file (layout trace-v2): its lanes and area, D31.
    None for a trace-v1, which has no road; ValueError naming the file for
    a file of another layout."""
    path = os.fspath(trace)
    with h5py.File(path, "r") as f:
        return road_of(f, path)
