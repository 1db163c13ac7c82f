# SPDX-License-Identifier: MIT
"""davn.open_dataset against h5py reads of the same files."""
import json
import os
import shutil
import tomllib

import h5py
import numpy as np
import pytest

import davn
from davn.dataset import DELAY_DETAILS


def datasets(index_json):
    with open(index_json) as f:
        index = json.load(f)
    return [os.path.join(os.path.dirname(index_json), d["dataset"]) for d in index["datasets"]]


def text(v):
    return v.decode() if isinstance(v, bytes) else v


def data(group):
    """A group's datasets without dimension scales (dataset-v2's copies of
    the coordinates and bare dimensions)."""
    return {n: d for n, d in group.items() if text(d.attrs.get("CLASS", b"")) != "DIMENSION_SCALE"}


def as_bool(d):
    """What a boolean dataset means in either layout."""
    return d[...] != 0 if "flag_values" in d.attrs else d[...]


@pytest.fixture(scope="module")
def path(split_sweep):
    return datasets(split_sweep)[0]


@pytest.fixture(scope="module")
def per_vehicle_path(ragged_sweep):
    return datasets(ragged_sweep)[0]


def test_every_dataset_and_attribute(path):
    ds = davn.open_dataset(path)
    with h5py.File(path) as f:
        features = [text(s) for s in f["observations"].attrs["features"]]
        assert list(ds["feature"].values) == features
        assert list(ds["feature_units"].values) == [text(s) for s in f["observations"].attrs["units"]]
        assert ds["observations"].dims == ("time", "uav", "feature")
        np.testing.assert_array_equal(ds["observations"].values, f["observations"][...])
        np.testing.assert_array_equal(ds["time"].values, f["time"][...])
        np.testing.assert_array_equal(ds["uav"].values, f["uav"][...])
        np.testing.assert_array_equal(ds["collisions"].values, f["collisions"][...])
        for name, d in data(f["details"]).items():
            assert ds[name].dims == ("time", "uav")[:d.ndim], name
            np.testing.assert_array_equal(ds[name].values, as_bool(d) if name == "queue_unstable" else d[...])
            assert ds[name].attrs["units"] == text(d.attrs["units"])
        for k, v in f.attrs.items():
            if k == "config":
                continue
            got = ds.attrs[k]
            assert (list(got) if isinstance(got, list) else got) == \
                ([text(x) for x in v] if isinstance(v, np.ndarray) else text(v)), k
        assert ds.attrs["config"] == tomllib.loads(text(f.attrs["config"]))
        assert ds.attrs["config_toml"] == text(f.attrs["config"])
        assert davn.config(ds) is ds.attrs["config"]
        assert davn.traffic(ds)["density_veh_per_km"] == f.attrs["traffic_density_veh_per_km"]
        assert davn.traffic(ds)["seed"] == f.attrs["traffic_seed"]
    assert ds["queue_unstable"].dtype == bool
    assert "per_vehicle_offset" not in ds


def test_a_feature_by_name(path):
    ds = davn.open_dataset(path)
    with h5py.File(path) as f:
        features = [text(s) for s in f["observations"].attrs["features"]]
        obs = f["observations"][...]
        vehicles = f["details/vehicles"][...]
    served = davn.variable(ds, "vehicles")
    assert served.dims == ("time", "uav")
    np.testing.assert_array_equal(served.values, obs[:, :, features.index("vehicles")])
    # The details variable of the same name, by its path.
    np.testing.assert_array_equal(davn.variable(ds, "details/vehicles").values, vehicles)
    np.testing.assert_array_equal(davn.variable(ds, "vehicles_in_range").values, ds["vehicles_in_range"].values)
    with pytest.raises(KeyError, match="no feature or variable 'speed'"):
        davn.variable(ds, "speed")
    # NaN marks exactly the UAV-steps without a served vehicle.
    delay = davn.variable(ds, "mean_delay").values
    assert np.array_equal(np.isnan(delay), served.values == 0)


def test_delays_in_microseconds(path):
    s = davn.open_dataset(path)
    us = davn.open_dataset(path, delay_unit="us")
    with h5py.File(path) as f:
        features = [text(x) for x in f["observations"].attrs["features"]]
        obs = f["observations"][...]
    k = features.index("mean_delay")
    np.testing.assert_allclose(davn.variable(us, "mean_delay").values, obs[:, :, k] * 1e6, equal_nan=True)
    # The other features keep their values.
    others = [i for i in range(len(features)) if i != k]
    np.testing.assert_array_equal(us["observations"].values[:, :, others], obs[:, :, others])
    assert us["feature_units"].values[k] == "us" and s["feature_units"].values[k] == "s"
    for name in DELAY_DETAILS:
        np.testing.assert_allclose(us[name].values, s[name].values * 1e6, equal_nan=True)
        assert us[name].attrs["units"] == "us"
    assert us["energy_move"].attrs["units"] == "J"
    np.testing.assert_allclose(davn.open_dataset(path, delay_unit="ms")["delay_state_mean"].values,
                               s["delay_state_mean"].values * 1e3, equal_nan=True)
    with pytest.raises(ValueError, match="delay_unit 'ns'"):
        davn.open_dataset(path, delay_unit="ns")


def test_per_vehicle_rows_have_their_own_dimension(per_vehicle_path):
    ds = davn.open_dataset(per_vehicle_path, delay_unit="us")
    with h5py.File(per_vehicle_path) as f:
        assert set(ds.data_vars) >= {f"per_vehicle_{n}" for n in data(f["per_vehicle"])}
        for name, d in data(f["per_vehicle"]).items():
            v = ds[f"per_vehicle_{name}"]
            assert v.dims == (("time_edge",) if name == "offset" else ("record",))
            want = d[...] * (1e6 if name == "delay" else 1)
            np.testing.assert_allclose(v.values, want, equal_nan=True)
        assert ds.sizes["record"] == f["per_vehicle/vehicle"].shape[0]
        assert ds.sizes["time_edge"] == f["time"].shape[0] + 1


def test_opening_reads_no_data(path, h5_reads):
    reads = h5_reads
    ds = davn.open_dataset(path)
    # Only the coordinates are read when opening.
    assert set(reads) <= {"/time", "/uav"}, reads
    assert not isinstance(ds["observations"].variable._data, np.ndarray)
    reads.clear()
    one = ds["observations"].isel(time=slice(0, 5)).sel(feature="z").values
    assert reads == ["/observations"] and one.shape == (5, ds.sizes["uav"])
    ds["observations"].load()
    assert isinstance(ds["observations"].variable._data, np.ndarray)


def test_other_layouts_are_refused_naming_the_file(split_sweep, tmp_path):
    with open(split_sweep) as f:
        trace = os.path.join(os.path.dirname(split_sweep), json.load(f)["datasets"][0]["trace"])
    with pytest.raises(ValueError, match=f"{trace}: layout trace-v2; davn.open_dataset reads dataset-v1"):
        davn.open_dataset(trace)
    other = tmp_path / "v9.h5"
    with h5py.File(other, "w") as f:
        f.attrs["schema_version"] = "dataset-v9"
    with pytest.raises(ValueError, match=f"{other}: layout dataset-v9"):
        davn.open_dataset(other)


def test_both_layouts_read_the_same(path, tmp_path):
    """The file davn writes, rewritten in the other layout: dataset-v1
    stores booleans as HDF5 enums; dataset-v2 as int8 with flag_values [0, 1]
    and flag_meanings, and keeps copies of /time and /uav in /details."""
    other = tmp_path / "other.h5"
    shutil.copy(path, other)
    with h5py.File(other, "r+") as f:
        v2 = text(f.attrs["schema_version"]) == "dataset-v2"
        flags = as_bool(f["details/queue_unstable"])
        attrs = {k: f["details/queue_unstable"].attrs[k] for k in ("units", "long_name")}
        del f["details/queue_unstable"]
        if v2:
            f.attrs["schema_version"] = "dataset-v1"
            del f["details/time"], f["details/uav"]
            d = f["details"].create_dataset("queue_unstable", data=flags)  # h5py's bool: an HDF5 enum
        else:
            f.attrs["schema_version"] = "dataset-v2"
            d = f["details"].create_dataset("queue_unstable", data=flags.astype(np.int8))
            d.attrs["flag_values"] = np.array([0, 1], dtype=np.int8)
            d.attrs["flag_meanings"] = "stable unstable"
            for n in ("time", "uav"):
                f["details"].create_dataset(n, data=f[n][...]).make_scale(n)
        for k, v in attrs.items():
            d.attrs[k] = v
    a, b = davn.open_dataset(path), davn.open_dataset(other)
    assert {a.attrs["schema_version"], b.attrs["schema_version"]} == {"dataset-v1", "dataset-v2"}
    assert set(a.data_vars) == set(b.data_vars)
    for name in a.data_vars:
        assert a[name].dtype == b[name].dtype and a[name].dims == b[name].dims, name
        np.testing.assert_array_equal(a[name].values, b[name].values)
    assert a["queue_unstable"].dtype == bool
    np.testing.assert_array_equal(a["queue_unstable"].values, flags)
