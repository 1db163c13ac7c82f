# SPDX-License-Identifier: MIT
"""The examples run on a small sweep and print what they say they do."""
import importlib.util
import os
import re
import subprocess

import h5py
import numpy as np

import davn
from conftest import PYTHON, SOURCE, davn_binary, run

EXAMPLES = os.path.join(SOURCE, "examples")


def example(name, *args, cwd=None):
    return subprocess.run([PYTHON, os.path.join(EXAMPLES, name), *map(str, args)], cwd=cwd,
                          capture_output=True, text=True)


def test_train_baseline_scores_the_test_seeds(split_sweep):
    r = example("train_baseline.py", split_sweep)
    assert r.returncode == 0, r.stderr
    assert "target mean_delay [us]" in r.stdout
    assert "train split 'train': 2 datasets" in r.stdout and "test split 'test': 2 datasets" in r.stdout
    model = re.search(r"ridge regression\s+RMSE\s+(\S+) us\s+R2\s+(\S+)", r.stdout)
    base = re.search(r"train mean\s+\S+\s+RMSE\s+(\S+) us\s+R2\s+(\S+)", r.stdout)
    assert model and base, r.stdout
    # The served count explains much of the delay: the model beats the mean.
    assert float(model.group(1)) < float(base.group(1))
    assert float(model.group(2)) > float(base.group(2))


def test_train_baseline_needs_a_split(ragged_sweep):
    r = example("train_baseline.py", ragged_sweep)
    assert r.returncode == 2
    assert "the sweep declares no [split]" in r.stderr


def test_plot_dataset_writes_into_the_current_folder(split_sweep, tmp_path):
    ds = davn.open_sweep(split_sweep)
    path, trace = ds["path"].values[0], os.path.join(os.path.dirname(split_sweep), str(ds["trace"].values[0]))
    before = sorted(os.listdir(os.path.dirname(path)))
    r = example("plot_dataset.py", path, "--trace", trace, "--step", 20, cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    stem = os.path.basename(path)[:-3]
    assert r.stdout.split() == [f"{stem}-scenario.png", f"{stem}-features.png"]
    for f in r.stdout.split():
        assert os.path.getsize(tmp_path / f) > 10000
    assert sorted(os.listdir(os.path.dirname(path))) == before  # nothing beside the datasets
    r = example("plot_dataset.py", path, "--out", tmp_path / "p", "--smooth", 0)
    assert r.returncode == 0, r.stderr
    assert os.path.exists(tmp_path / "p-features.png")


def plot_module():
    spec = importlib.util.spec_from_file_location("plot_dataset", os.path.join(EXAMPLES, "plot_dataset.py"))
    plot = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(plot)
    return plot


def test_plot_title_names_the_traffic(split_sweep):
    plot = plot_module()
    ds = davn.open_dataset(davn.open_sweep(split_sweep)["path"].values[1])
    assert plot.title(ds) == "ring: 50 veh/km, traffic seed 1, policy hover"
    v = np.array([1.0, -1.0, np.nan, 1.0, 1.0])
    np.testing.assert_allclose(plot.rolling_mean(v, 2), [1.0, 0.0, -1.0, 1.0, 1.0])


def test_load_dataset(split_sweep):
    path = davn.open_sweep(split_sweep)["path"].values[0]
    r = example("load_dataset.py", path)
    assert r.returncode == 0, r.stderr
    assert "150 steps of 0.4 s, 4 UAVs, 9 features" in r.stdout
    assert "traffic: 50 veh/km, seed 1" in r.stdout


def test_plot_dataset_draws_a_highways_road(highway, tmp_path):
    trace, dataset = highway
    r = example("plot_dataset.py", dataset, "--trace", trace, "--step", 10, "--out", tmp_path / "hw")
    assert r.returncode == 0, r.stderr
    for name in ("hw-scenario.png", "hw-features.png"):
        assert (tmp_path / name).read_bytes()[:4] == b"\x89PNG" and os.path.getsize(tmp_path / name) > 10000
    r = example("plot_dataset.py", dataset, "--out", tmp_path / "alone")  # the dataset alone: UAVs, no road
    assert r.returncode == 0, r.stderr
    assert (tmp_path / "alone-scenario.png").read_bytes()[:4] == b"\x89PNG"

    import argparse
    import matplotlib.pyplot as plt
    from matplotlib.collections import LineCollection

    plot = plot_module()
    ds = davn.open_dataset(dataset)
    road = davn.read_road(trace)
    assert plot.title(ds) == "highway: scale 1, traffic seed 1, policy hover"
    fig, ax = plot.scenario_figure(ds, argparse.Namespace(trace=str(trace), step=10))
    (x0, x1), (y0, y1) = ax.get_xlim(), ax.get_ylim()
    assert x0 <= road.area.x_min and road.area.x_max <= x1 and y0 <= road.area.y_min and road.area.y_max <= y1
    lanes = [c for c in ax.collections if isinstance(c, LineCollection)]
    assert len(lanes) == 1 and len(lanes[0].get_paths()) == len(road)
    plt.close(fig)
    # Hover: no ellipse drawn, though the config holds the defaults' (D4).
    cfg = davn.config(ds)
    assert "semi_axis_a_m" in cfg["trajectory"] and plot.ellipse(cfg, 0) is None


def test_sector_policy_flies_over_a_highway(highway, tmp_path):
    trace = highway[0]
    r = example("sector_policy.py", trace, tmp_path / "sector.csv", "--uavs", 2)
    assert r.returncode == 0, r.stderr
    with h5py.File(trace, "r") as f:
        steps = f.attrs["step_count"]
    assert r.stdout == f"{tmp_path / 'sector.csv'}: {steps} steps x 2 UAVs\n"
    rows = np.loadtxt(tmp_path / "sector.csv", delimiter=",", skiprows=1)
    # They start on the circle inscribed in the area (2000 m x 120 m), around its centre.
    np.testing.assert_allclose(np.hypot(rows[:2, 2] - 1000.0, rows[:2, 3] - 60.0), 60.0)
    run([davn_binary(), "replay", str(trace), "--trajectories", str(tmp_path / "sector.csv"), "-o",
         str(tmp_path / "sector.h5"), "-q"])
    assert davn.open_dataset(tmp_path / "sector.h5").sizes["uav"] == 2


def test_load_dataset_names_any_scenarios_demand(highway):
    r = example("load_dataset.py", highway[1])
    assert r.returncode == 0, r.stderr
    assert "traffic: scale 1, seed 1, scenario highway" in r.stdout
