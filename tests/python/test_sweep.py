# SPDX-License-Identifier: MIT
"""davn.open_sweep: stacking, parameters, splits, laziness and padding,
against index.json and h5py reads of the same files."""
import json
import os
import shutil
import tomllib

import h5py
import numpy as np
import pytest

import davn


def index_of(index_json):
    with open(index_json) as f:
        return json.load(f)


def features_of(path):
    with h5py.File(path) as f:
        return [x.decode() if isinstance(x, bytes) else x for x in f["observations"].attrs["features"]]


def test_every_dataset_stacked_with_its_parameters(split_sweep):
    index = index_of(split_sweep)
    ds = davn.open_sweep(split_sweep)
    entries = index["datasets"]
    assert ds.sizes["dataset"] == len(entries) == 6
    assert ds["observations"].dims == ("dataset", "time", "uav", "feature")
    base = os.path.dirname(split_sweep)
    for i, e in enumerate(entries):
        path = os.path.normpath(os.path.join(base, e["dataset"]))
        assert ds["path"].values[i] == path
        assert ds["key"].values[i] == e["key"]
        assert ds["dataset"].values[i] == os.path.basename(path)[:-3]
        for k, v in e["parameters"].items():
            assert ds[k].values[i] == v, k
        assert ds["split"].values[i] == e["split"]
        with h5py.File(path) as f:
            np.testing.assert_array_equal(ds["observations"].isel(dataset=i).values, f["observations"][...])
            flags = f["details/queue_unstable"]
            np.testing.assert_array_equal(ds["queue_unstable"].isel(dataset=i).values,
                                          flags[...] != 0 if "flag_values" in flags.attrs else flags[...])
            np.testing.assert_array_equal(ds["collisions"].isel(dataset=i).values, f["collisions"][...])
            assert tomllib.loads(ds["config"].values[i]) == tomllib.loads(f.attrs["config"])
            assert ds["steps"].values[i] == f["time"].shape[0]
    assert ds["density"].dtype.kind in "if" and set(ds["density"].values) == {50}
    assert list(ds["traffic_seed"].values) == [1, 1, 2, 2, 3, 3]
    assert list(ds["trajectory.policy"].values) == ["report", "hover"] * 3
    assert davn.config(ds.isel(dataset=1))["trajectory"]["policy"] == "hover"
    assert ds.attrs["sweep"] == "split" and ds.attrs["schema_version"] in davn.LAYOUTS
    assert json.loads(ds.attrs["split"]) == index["split"] == {"train": [1], "val": [2], "test": [3]}
    # A sub-selection reads what it selects.
    k = features_of(ds["path"].values[4]).index("vehicles")
    with h5py.File(ds["path"].values[4]) as f:
        want = f["observations"][3:9, :, k]
    np.testing.assert_array_equal(
        davn.variable(ds, "vehicles").isel(dataset=[1, 4], time=slice(3, 9)).values[1], want)


def test_a_split_selects_its_traffic_seeds(split_sweep):
    index = index_of(split_sweep)
    seen = set()
    for name in ("train", "val", "test"):
        ds = davn.open_sweep(split_sweep, split=name)
        want = [e["key"] for e in index["datasets"] if e["parameters"]["traffic_seed"] in index["split"][name]]
        assert list(ds["key"].values) == want and want
        assert set(ds["traffic_seed"].values) == set(index["split"][name])
        assert set(ds["split"].values) == {name}
        assert ds.attrs["selected_split"] == name
        seen |= set(want)
    assert len(seen) == len(index["datasets"])
    with pytest.raises(ValueError, match="split 'training': use one of train, val, test"):
        davn.open_sweep(split_sweep, split="training")


def test_a_sweep_without_a_split_refuses_one(split_sweep, tmp_path):
    index = index_of(split_sweep)
    del index["split"]
    for d in index["datasets"]:
        del d["split"]
        d["dataset"] = os.path.join(os.path.dirname(split_sweep), d["dataset"])
    other = tmp_path / "index.json"
    other.write_text(json.dumps(index))
    assert davn.open_sweep(other).sizes["dataset"] == 6
    with pytest.raises(ValueError, match=f"{other}: the sweep declares no \\[split\\]"):
        davn.open_sweep(other, split="train")


def test_opening_reads_no_data(split_sweep, h5_reads):
    reads, real = h5_reads, h5_reads.real
    ds = davn.open_sweep(split_sweep, delay_unit="us")
    assert set(reads) <= {"/time", "/uav"}, reads  # the coordinates only
    for v in ds.data_vars.values():
        assert not isinstance(v.variable._data, np.ndarray)
    reads.clear()
    delay = davn.variable(ds, "mean_delay").isel(dataset=slice(0, 2)).values
    assert reads == ["/observations", "/observations"]
    with h5py.File(ds["path"].values[1]) as f:
        k = features_of(ds["path"].values[1]).index("mean_delay")
        np.testing.assert_allclose(delay[1], real(f["observations"], (slice(None), slice(None), k)) * 1e6)
    assert ds["feature_units"].sel(feature="mean_delay") == "us"


def test_datasets_of_different_lengths_are_padded(ragged_sweep):
    ds = davn.open_sweep(ragged_sweep)
    index = index_of(ragged_sweep)
    assert [e["parameters"]["duration_s"] for e in index["datasets"]] == [20, 40]
    assert list(ds["steps"].values) == [50, 100] and ds.sizes["time"] == 100
    assert "per_vehicle_offset" not in ds  # record counts differ: open_dataset reads them
    with h5py.File(ds["path"].values[0]) as f:
        short_obs, short_collisions = f["observations"][...], f["collisions"][...]
    obs = ds["observations"].values
    np.testing.assert_array_equal(obs[0, :50], short_obs)
    assert np.isnan(obs[0, 50:]).all()
    # Integers become float64 to hold the padding.
    assert ds["collisions"].dtype == np.float64
    np.testing.assert_array_equal(ds["collisions"].values[0, :50], short_collisions)
    assert np.isnan(ds["collisions"].values[0, 50:]).all()
    assert ds["valid"].values.sum(axis=1).tolist() == [50, 100]
    # Indexing across the boundary, and wholly inside the padding.
    np.testing.assert_array_equal(ds["observations"].isel(dataset=0, time=slice(45, 55)).values[:5], short_obs[45:50])
    assert np.isnan(ds["observations"].isel(dataset=0, time=80).values).all()
    assert np.isnan(ds["observations"].isel(time=[10, 70]).values[0, 1]).all()
    with pytest.raises(ValueError, match="the datasets differ in length \\(50 to 100 steps"):
        davn.open_sweep(ragged_sweep, pad=False)


def test_mismatched_datasets_are_refused(split_sweep, tmp_path):
    """A dataset whose step times differ is refused, naming it."""
    index = index_of(split_sweep)
    base = os.path.dirname(split_sweep)
    odd = tmp_path / "odd.h5"
    shutil.copy(os.path.join(base, index["datasets"][1]["dataset"]), odd)
    with h5py.File(odd, "r+") as f:
        f["time"][...] = f["time"][...] + 1.0
    for d in index["datasets"]:
        d["dataset"] = os.path.join(base, d["dataset"])
    index["datasets"][1]["dataset"] = str(odd)
    (tmp_path / "index.json").write_text(json.dumps(index))
    with pytest.raises(ValueError, match=f"cannot stack {odd}: it has other step times"):
        davn.open_sweep(tmp_path / "index.json")


def test_list_valued_grid_parameters_become_their_json_text(split_sweep, tmp_path):
    # The quick sweep's grid is over trajectory.rotation_deg, a list per dataset.
    index = index_of(split_sweep)
    base = os.path.dirname(split_sweep)
    for k, d in enumerate(index["datasets"]):
        d["dataset"] = os.path.join(base, d["dataset"])
        d["parameters"]["trajectory.rotation_deg"] = [0.0, 90.0 * (k % 2), 0.0, 90.0 * (k % 2)]
    (tmp_path / "index.json").write_text(json.dumps(index))
    ds = davn.open_sweep(tmp_path / "index.json")
    values = list(ds["trajectory.rotation_deg"].values)
    assert values[:2] == ["[0.0, 0.0, 0.0, 0.0]", "[0.0, 90.0, 0.0, 90.0]"]
    assert json.loads(values[3]) == index["datasets"][3]["parameters"]["trajectory.rotation_deg"]
    sel = ds.where(ds["trajectory.rotation_deg"] == "[0.0, 90.0, 0.0, 90.0]", drop=True)
    assert sel.sizes["dataset"] == 3
