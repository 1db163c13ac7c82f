# SPDX-License-Identifier: MIT
"""davn.torch.Windows: windows inside each dataset, values and NaN masks
against h5py reads."""
import h5py
import numpy as np
import torch
import torch.utils.data

import davn
from davn.torch import Windows


def feature(path, name, delay_factor=1.0):
    with h5py.File(path) as f:
        names = [x.decode() if isinstance(x, bytes) else x for x in f["observations"].attrs["features"]]
        v = f["observations"][:, :, names.index(name)]
    return v * delay_factor if name == "mean_delay" else v


def test_windows_values_and_masks(split_sweep):
    w = Windows.from_sweep(split_sweep, split="train", features=["vehicles", "z", "details/vehicles", "density"],
                           targets=["mean_delay"], window=10, stride=7, horizon=2, delay_unit="us", fill=-1.0)
    ds = davn.open_sweep(split_sweep, split="train")
    steps = ds["steps"].values
    assert len(w) == sum((n - 12) // 7 + 1 for n in steps)
    for i in (0, 5, len(w) - 1):
        item = w[i]
        d, s = item["dataset"], item["start"]
        assert s + 12 <= steps[d] and s % 7 == 0
        path = ds["path"].values[d]
        assert item["x"].shape == (10, ds.sizes["uav"], 4) and item["x"].dtype == torch.float32
        np.testing.assert_array_equal(item["x"][:, :, 0].numpy(), feature(path, "vehicles")[s:s + 10])
        np.testing.assert_allclose(item["x"][:, :, 1].numpy(), feature(path, "z")[s:s + 10], rtol=1e-6)
        with h5py.File(path) as f:
            vehicles = f["details/vehicles"][s:s + 10]
        np.testing.assert_array_equal(item["x"][:, :, 2].numpy(), np.repeat(vehicles[:, None], ds.sizes["uav"], 1))
        assert (item["x"][:, :, 3] == 50).all()
        assert item["x_mask"].all()
        delay = feature(path, "mean_delay", 1e6)[s + 2:s + 12]
        mask = item["y_mask"][:, :, 0].numpy()
        np.testing.assert_array_equal(mask, np.isfinite(delay))
        np.testing.assert_allclose(item["y"][:, :, 0].numpy()[mask], delay[mask], rtol=1e-6)
        assert (item["y"][:, :, 0].numpy()[~mask] == -1.0).all()
    # Some UAV-step serves no vehicle over the sweep: its mean is masked.
    assert not all(bool(w[i]["y_mask"].all()) for i in range(len(w)))


def test_windows_never_cross_datasets_or_padding(ragged_sweep):
    ds = davn.open_sweep(ragged_sweep)
    w = Windows(ds, features=["mean_energy"], window=20, stride=10)
    starts = [(w[i]["dataset"], w[i]["start"]) for i in range(len(w))]
    # 50 steps: starts 0..30; 100 steps: 0..80.
    assert starts == [(0, s) for s in range(0, 31, 10)] + [(1, s) for s in range(0, 81, 10)]
    assert all(bool(w[i]["x_mask"].all()) for i in range(len(w)))  # no padding inside a window
    batch = next(iter(torch.utils.data.DataLoader(w, batch_size=3)))
    assert batch["x"].shape == (3, 20, ds.sizes["uav"], 1)
    assert "y" not in batch


def test_windows_over_one_dataset(split_sweep):
    path = davn.open_sweep(split_sweep)["path"].values[0]
    ds = davn.open_dataset(path)
    w = Windows(ds, features=["x"], targets=["collisions"], window=ds.sizes["time"])
    assert len(w) == 1
    np.testing.assert_allclose(w[0]["x"][:, :, 0].numpy(), feature(path, "x"), rtol=1e-6)
    with h5py.File(path) as f:
        np.testing.assert_array_equal(w[0]["y"][:, 0, 0].numpy(), f["collisions"][...])
