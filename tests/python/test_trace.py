# SPDX-License-Identifier: MIT
"""davn.read_road: a trace's road (trace-v2's /road, D31) with h5py."""
import os

import h5py
import numpy as np
import pytest

import davn
from conftest import SOURCE


def test_the_road_is_the_files_columns_and_area(highway):
    trace = highway[0]
    road = davn.read_road(trace)
    with h5py.File(trace, "r") as f:
        g = f["road"]
        assert list(road.lane_id) == [s.decode() for s in g["lane_id"][...]]
        assert list(road.lane_edge) == [s.decode() for s in g["lane_edge"][...]]
        np.testing.assert_array_equal(road.lane_length, g["lane_length"][...])
        np.testing.assert_array_equal(road.lane_index, g["lane_index"][...])
        offset, x, y = g["lane_offset"][...], g["x"][...], g["y"][...]
    assert road.area == davn.Area(0.0, 0.0, 2000.0, 120.0)
    assert (road.area.width, road.area.height, road.area.centre) == (2000.0, 120.0, (1000.0, 60.0))
    assert road.area_source == "network"
    lines = road.polylines()
    assert len(lines) == len(road) == len(offset) - 1 > 0
    for r, xy in enumerate(lines):
        assert xy.shape == (offset[r + 1] - offset[r], 2) and len(xy) >= 2
        np.testing.assert_array_equal(xy, np.column_stack([x[offset[r]:offset[r + 1]], y[offset[r]:offset[r + 1]]]))
    np.testing.assert_array_equal(np.concatenate(lines), np.column_stack([x, y]))


def test_a_trace_v1_has_no_road_and_other_files_are_refused(highway):
    assert davn.read_road(os.path.join(SOURCE, "tests/formats/released/trace-v1.h5")) is None
    with pytest.raises(ValueError, match="layout dataset-v2; davn.read_road reads trace-v1, trace-v2"):
        davn.read_road(highway[1])
