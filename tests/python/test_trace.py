# SPDX-License-Identifier: MIT
"""davn.open_trace (a whole trace) and davn.read_road (its road, trace-v2's
/road, D31), checked against h5py reading the same files and against what a
hand-made FCD holds."""
import os
import re

import h5py
import numpy as np
import pytest

import davn
from conftest import SOURCE, run

RELEASED_V1 = os.path.join(SOURCE, "tests/formats/released/trace-v1.h5")

# Three steps: a and b, then a and b (b changed lane), then b alone. c is
# only ever a leader, so it has a vehicle index and no type (trace-v1.md).
# Rows: time, id, x, y, angle, type, speed, lane, acceleration, leader (id, speed, gap; SUMO's "", -1, -1 for none).
SMALL_ROWS = [
    ("0.00", "a", "10.00", "2.00", "90.00", "car", "5.00", "e_0", "0.50", "b", "7.00", "12.50"),
    ("0.00", "b", "25.00", "2.00", "90.00", "ambulance@b.1", "7.00", "e_0", "0.00", "", "-1", "-1"),
    ("0.40", "a", "12.00", "2.00", "90.00", "car", "5.20", "e_0", "0.50", "c", "3.00", "4.25"),
    ("0.40", "b", "27.80", "5.20", "80.00", "ambulance@b.1", "7.00", "e_1", "0.00", "", "-1", "-1"),
    ("0.80", "b", "30.60", "5.20", "90.00", "ambulance@b.1", "7.00", "e_1", "-1.00", "", "-1", "-1"),
]
# The second collision's time is no step's, and it has no optional attributes.
SMALL_COLLISIONS = """<collisions>
    <collision time="0.40" type="collision" lane="e_0" pos="12.00" collider="a" victim="c" colliderType="car"
               victimType="car" colliderSpeed="5.20" victimSpeed="3.00"/>
    <collision time="1.00" collider="b" victim="a"/>
</collisions>
"""


def fcd(rows):
    """SUMO's FCD of the rows, pos the same as x (a straight lane from 0)."""
    out, time = ["<fcd-export>"], None
    for t, vid, x, y, angle, vtype, speed, lane, acc, leader, leader_speed, leader_gap in rows:
        if t != time:
            out += ["  </timestep>"] if time is not None else []
            out.append(f'  <timestep time="{t}">')
            time = t
        out.append(f'    <vehicle id="{vid}" x="{x}" y="{y}" angle="{angle}" type="{vtype}" speed="{speed}" '
                   f'pos="{x}" lane="{lane}" acceleration="{acc}" leaderID="{leader}" '
                   f'leaderSpeed="{leader_speed}" leaderGap="{leader_gap}"/>')
    return "\n".join(out + ["  </timestep>", "</fcd-export>", ""])


@pytest.fixture(scope="module")
def small(tmp_path_factory, davn):
    """SMALL_ROWS ingested without a network (trace-v2, the area the vehicles'
    extent), with SMALL_COLLISIONS and ambulance an emergency type."""
    d = tmp_path_factory.mktemp("small")
    (d / "fcd.xml").write_text(fcd(SMALL_ROWS))
    (d / "collisions.xml").write_text(SMALL_COLLISIONS)
    run([davn, "ingest", str(d / "fcd.xml"), "--collisions", str(d / "collisions.xml"), "--emergency-type",
         "ambulance", "-o", str(d / "small.h5")])
    return d / "small.h5"


def test_a_trace_holds_what_its_fcd_says(small):
    with davn.open_trace(small) as trace:
        assert trace.layout == "trace-v2"
        assert (trace.step_count, trace.record_count, trace.step_length) == (3, 5, 0.4)
        np.testing.assert_array_equal(trace.time, [0.0, 0.4, 0.8])
        np.testing.assert_array_equal(trace.offset, [0, 2, 4, 5])
        v = trace.vehicles
        assert (list(v.id), list(v.type), list(v.emergency)) == (["a", "b", "c"], ["car", "ambulance", ""],
                                                                 [False, True, False])
        assert list(trace.lanes) == ["e_0", "e_1"]

        s = trace.step(1)
        assert (s.index, s.time, s.start, s.stop, len(s)) == (1, 0.4, 2, 4, 2)
        np.testing.assert_array_equal(s.vehicle, [0, 1])
        np.testing.assert_array_equal(s.x, [12.0, 27.8])
        np.testing.assert_array_equal(s.y, [2.0, 5.2])
        np.testing.assert_array_equal(s.speed, [5.2, 7.0])
        np.testing.assert_array_equal(s.angle, [90.0, 80.0])
        np.testing.assert_array_equal(s.pos, [12.0, 27.8])
        np.testing.assert_array_equal(s.acceleration, [0.5, 0.0])
        np.testing.assert_array_equal(s.lane, [0, 1])
        # No leader: index -1, gap and speed NaN, never SUMO's -1 placeholders.
        np.testing.assert_array_equal(s.leader, [2, -1])
        np.testing.assert_array_equal(s.leader_gap, [4.25, np.nan])
        np.testing.assert_array_equal(s["leader_speed"], [3.0, np.nan])
        last = trace.step(-1)
        assert (last.index, last.time, list(last.vehicle), list(last.x)) == (2, 0.8, [1], [30.6])
        np.testing.assert_array_equal(trace.records.x, [10.0, 25.0, 12.0, 27.8, 30.6])
        np.testing.assert_array_equal(trace.records["vehicle"], [0, 1, 0, 1, 1])

        c = trace.collisions
        assert len(c) == 2
        np.testing.assert_array_equal(c.time, [0.4, 1.0])
        np.testing.assert_array_equal(c.step, [1, -1])
        np.testing.assert_array_equal(c.collider, [0, 1])
        np.testing.assert_array_equal(c.victim, [2, 0])
        assert (list(c.type), list(c.lane)) == (["collision", ""], ["e_0", ""])
        np.testing.assert_array_equal(c.pos, [12.0, np.nan])
        np.testing.assert_array_equal(c.collider_speed, [5.2, np.nan])
        np.testing.assert_array_equal(c.victim_speed, [3.0, np.nan])

        assert trace.road.area_source == "vehicles" and len(trace.road) == 0
        assert tuple(trace.road.area) == (10.0, 2.0, 30.6, 5.2)
        a = trace.attrs
        assert (a["schema_version"], a["fcd_file"], a["emergency_types"]) == ("trace-v2", "fcd.xml", ["ambulance"])
        assert (a["step_count"], a["record_count"], a["vehicle_count"], a["lane_count"], a["collision_count"]) == \
            (3, 5, 3, 2, 2)
        assert davn.traffic(trace) == {}  # FCD recorded elsewhere: no traffic_* attributes
        with pytest.raises(IndexError, match=re.escape(f"{small}: no step 3; the trace has 3")):
            trace.step(3)
        with pytest.raises(KeyError, match="no record column 'slope'; known: vehicle, x, y, speed, angle"):
            trace.step(0)["slope"]


def same_as_h5py(path):
    """Every value open_trace gives equals h5py's reading of the same file."""
    with h5py.File(path, "r") as f, davn.open_trace(path) as trace:
        assert trace.layout == f.attrs["schema_version"]
        assert trace.attrs.keys() == f.attrs.keys()
        for k, v in f.attrs.items():
            want = [s.decode() if isinstance(s, bytes) else s for s in v] if isinstance(v, np.ndarray) else v
            assert trace.attrs[k] == (want.decode() if isinstance(want, bytes) else want), k
        np.testing.assert_array_equal(trace.time, f["steps/time"][...])
        offset = f["steps/offset"][...]
        np.testing.assert_array_equal(trace.offset, offset)
        assert trace.step_count == len(f["steps/time"]) == f.attrs["step_count"]
        assert trace.record_count == len(f["records/x"]) == f.attrs["record_count"]
        assert trace.step_length == f.attrs["step_length"]
        assert sorted(davn.RECORD_COLUMNS) == sorted(f["records"].keys())
        for name in davn.RECORD_COLUMNS:
            column = f["records"][name]
            assert trace.records.units[name] == column.attrs["units"]
            whole = trace.records[name]
            assert whole.dtype == column.dtype
            np.testing.assert_array_equal(whole, column[...])
            for t in range(trace.step_count):
                np.testing.assert_array_equal(trace.step(t)[name], column[offset[t]:offset[t + 1]])
        assert [len(trace.step(t)) for t in range(trace.step_count)] == list(np.diff(offset))
        assert list(trace.vehicles.id) == [s.decode() for s in f["vehicles/id"][...]]
        assert list(trace.vehicles.type) == [s.decode() for s in f["vehicles/type"][...]]
        np.testing.assert_array_equal(trace.vehicles.emergency, f["vehicles/emergency"][...])
        assert len(trace.vehicles) == f.attrs["vehicle_count"]
        assert list(trace.lanes) == [s.decode() for s in f["lanes/id"][...]]
        assert len(trace.collisions) == f.attrs["collision_count"]
        for name, d in f["collisions"].items():
            want = [s.decode() for s in d[...]] if d.dtype.kind == "O" else d[...]
            np.testing.assert_array_equal(getattr(trace.collisions, name), want)
        return trace


def test_a_trace_v2_reads_as_h5py_reads_it_road_included(highway, small):
    same_as_h5py(small)
    trace = same_as_h5py(highway[0])
    assert trace.step_count == 150 and trace.record_count > 0  # 60 s of 0.4 s steps
    road = davn.read_road(highway[0])
    with davn.open_trace(highway[0]) as t:
        assert t.road.area == road.area and t.road.area_source == road.area_source == "network"
        for name in ("lane_id", "lane_edge", "lane_index", "lane_length", "lane_offset", "x", "y"):
            np.testing.assert_array_equal(getattr(t.road, name), getattr(road, name))


def test_a_trace_v1_reads_as_h5py_reads_it_without_a_road():
    trace = same_as_h5py(RELEASED_V1)
    # The released trace-v1: 8 s of the ring at density 10 (40 vehicles), every vehicle in every step.
    assert (trace.layout, trace.step_count, trace.record_count, len(trace.vehicles)) == ("trace-v1", 20, 800, 40)
    assert list(np.diff(trace.offset)) == [40] * 20
    assert davn.traffic(trace)["density_veh_per_km"] == 10.0
    with davn.open_trace(RELEASED_V1) as t:
        assert t.road is None


def test_opening_reads_the_steps_and_a_step_only_its_columns(small, h5_reads):
    with davn.open_trace(small) as trace:
        assert h5_reads == ["/steps/time", "/steps/offset"]
        del h5_reads[:]
        s = trace.step(1)
        assert h5_reads == []
        s.x
        s.speed
        assert h5_reads == ["/records/x", "/records/speed"]


def test_the_file_closes_with_the_block(small):
    with davn.open_trace(small) as trace:
        step = trace.step(0)
        vehicles = trace.vehicles
    assert list(vehicles.id) == ["a", "b", "c"]  # what was read stays
    with pytest.raises(ValueError, match=re.escape(f"{small}: the trace is closed")):
        step.x
    with pytest.raises(ValueError, match=re.escape(f"{small}: the trace is closed")):
        trace.collisions
    trace.close()  # closing again is harmless
    with h5py.File(small, "r+"):  # nothing holds the file open any more
        pass


def test_other_files_are_refused_naming_them(highway, small, tmp_path):
    dataset = str(highway[1])
    with pytest.raises(ValueError, match=re.escape(f"{dataset}: layout dataset-v2; "
                                                   "davn.open_trace reads trace-v1, trace-v2")):
        davn.open_trace(dataset)
    (tmp_path / "text.h5").write_text("not HDF5\n")
    with pytest.raises(OSError, match=re.escape(f"{tmp_path / 'text.h5'}: cannot open as HDF5")):
        davn.open_trace(tmp_path / "text.h5")
    broken = tmp_path / "broken.h5"
    broken.write_bytes(small.read_bytes())
    with h5py.File(broken, "r+") as f:
        f["steps/offset"][3] = 4  # the last entry must be N = 5
    with pytest.raises(ValueError, match=re.escape(f"{broken}: /steps/offset does not index /records/vehicle "
                                                   "(5 records) by its 3 steps")):
        davn.open_trace(broken)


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
    assert davn.read_road(RELEASED_V1) is None
    with pytest.raises(ValueError, match="layout dataset-v2; davn.read_road reads trace-v1, trace-v2"):
        davn.read_road(highway[1])
