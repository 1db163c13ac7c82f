# SPDX-License-Identifier: MIT
"""The package as Python sees it: davn._davn inside it, the build tree laid
out as installed, the dist-info made from python/pyproject.toml, and
xarray's engine "davn" found through its entry point."""
import importlib.metadata
import importlib.util
import json
import os
import subprocess
import tomllib

import h5py
import numpy as np
import pytest
import xarray as xr

import davn
from conftest import PYTHON, SOURCE
from davn import _davn
from davn.xarray_backend import DavnBackendEntrypoint

PYPROJECT = os.path.join(SOURCE, "python", "pyproject.toml")
PACKAGE = os.path.dirname(davn.__file__)  # the build tree's python/davn


def cmake_version():
    # ctest passes project()'s version; without it the test cannot check anything.
    version = os.environ.get("DAVN_VERSION")
    if not version:
        raise RuntimeError("DAVN_VERSION must be davn's version (CMake's project()); ctest sets it")
    return version


@pytest.fixture(scope="module")
def files(split_sweep):
    """A dataset and its trace from the split sweep."""
    with open(split_sweep) as f:
        entry = json.load(f)["datasets"][0]
    root = os.path.dirname(split_sweep)
    return os.path.join(root, entry["dataset"]), os.path.join(root, entry["trace"])


def test_the_native_module_is_inside_the_package():
    assert _davn.__name__ == "davn._davn"
    assert _davn.Core.__module__ == "davn._davn"
    assert os.path.dirname(_davn.__file__) == PACKAGE
    assert importlib.util.find_spec("_davn") is None, "a top-level _davn is importable"
    assert os.path.dirname(PACKAGE) in os.environ["PYTHONPATH"].split(os.pathsep)


def test_the_build_tree_links_each_source_file():
    # A real folder, so the module is not written into the sources; a link
    # per file, so an edit needs no rebuild.
    assert not os.path.islink(PACKAGE)
    sources = sorted(f for f in os.listdir(os.path.join(SOURCE, "python", "davn")) if f.endswith(".py"))
    links = sorted(f for f in os.listdir(PACKAGE) if f.endswith(".py"))
    assert links == sources
    for f in links:
        assert os.path.realpath(os.path.join(PACKAGE, f)) == os.path.join(SOURCE, "python", "davn", f)
    assert not [f for f in os.listdir(os.path.join(SOURCE, "python", "davn")) if f.endswith(".so")]


def test_the_metadata_is_pyprojects_at_davns_version():
    with open(PYPROJECT, "rb") as f:
        project = tomllib.load(f)["project"]
    dist = importlib.metadata.distribution("davn")
    assert dist.version == project["version"] == cmake_version()
    assert str(dist.locate_file("davn/__init__.py")) == davn.__file__
    assert dist.metadata["Summary"] == project["description"]
    assert dist.requires == ["numpy", "h5py", "xarray", 'torch; extra == "torch"']
    assert dist.metadata.get_all("Provides-Extra") == ["torch"]
    (point,) = [e for e in dist.entry_points if e.group == "xarray.backends"]
    assert (point.name, point.value) == ("davn", "davn.xarray_backend:DavnBackendEntrypoint")
    assert point.load() is DavnBackendEntrypoint


def test_dist_info_refuses_another_version_and_leaves_nothing(tmp_path):
    script = os.path.join(SOURCE, "python", "dist_info.py")
    out = tmp_path / "davn-9.9.9.dist-info"
    r = subprocess.run([PYTHON, script, PYPROJECT, "9.9.9", str(out)], capture_output=True, text=True)
    assert r.returncode == 1
    assert f"{PYPROJECT}: version '{cmake_version()}', but CMakeLists.txt's project() says '9.9.9'" in r.stderr
    assert os.listdir(tmp_path) == []
    # The right version makes what the build tree has.
    out = tmp_path / f"davn-{cmake_version()}.dist-info"
    subprocess.run([PYTHON, script, PYPROJECT, cmake_version(), str(out)], check=True)
    built = os.path.join(os.path.dirname(PACKAGE), out.name)
    for name in ("METADATA", "entry_points.txt"):
        assert (out / name).read_text() == open(os.path.join(built, name)).read()
    assert sorted(os.listdir(tmp_path)) == [out.name]


def test_xarray_opens_a_dataset_with_engine_davn(files):
    path, _ = files
    ds = xr.open_dataset(path, engine="davn")
    want = davn.open_dataset(path)
    xr.testing.assert_identical(ds.load(), want.load())
    assert ds.attrs["config"] == want.attrs["config"]
    assert ds.encoding["source"] == path
    us = xr.open_dataset(path, engine="davn", delay_unit="us")
    xr.testing.assert_identical(us.load(), davn.open_dataset(path, delay_unit="us").load())
    assert us.attrs["delay_unit"] == "us" and not us.identical(ds)
    dropped = xr.open_dataset(path, engine="davn", drop_variables=["collisions", "no_such_variable"])
    assert "collisions" not in dropped and "observations" in dropped


def test_a_fresh_python_elsewhere_finds_the_engine(files, tmp_path):
    # Only the entry point tells xarray of davn: the script never imports it.
    path, _ = files
    script = ("import sys, xarray\n"
              "ds = xarray.open_dataset(sys.argv[1], engine='davn')\n"
              "print(ds.sizes['uav'], ds['observations'].shape[0], sys.modules['davn'].__file__)\n")
    env = {**os.environ, "PYTHONPATH": os.path.dirname(PACKAGE)}
    r = subprocess.run([PYTHON, "-W", "error::RuntimeWarning", "-c", script, path], cwd=tmp_path, env=env,
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    uavs, steps, module = r.stdout.split()
    with h5py.File(path, "r") as f:
        assert (int(uavs), int(steps)) == (f["uav"].shape[0], f["time"].shape[0])
    assert module == davn.__file__


def test_the_engine_describes_itself():
    engine = xr.backends.list_engines()["davn"]
    assert isinstance(engine, DavnBackendEntrypoint)
    assert engine.open_dataset_parameters == ("filename_or_obj", "drop_variables", "delay_unit")
    assert "dataset-v1, dataset-v2" in engine.description
    # The build tree's files link to the sources: their docs.
    assert engine.url == "file://" + os.path.join(SOURCE, "docs", "PYTHON.md")


def test_the_engine_claims_davn_datasets_only(files, tmp_path):
    path, trace = files
    engine = DavnBackendEntrypoint()
    assert engine.guess_can_open(path)
    assert engine.guess_can_open(os.fsencode(path))
    assert not engine.guess_can_open(trace)  # HDF5, a davn trace
    plain = tmp_path / "plain.h5"
    with h5py.File(plain, "w") as f:
        f["x"] = np.arange(3)
    assert not engine.guess_can_open(plain)
    other = tmp_path / "other.h5"
    other.write_bytes(b"not HDF5")
    assert not engine.guess_can_open(other)
    assert not engine.guess_can_open(tmp_path / "missing.h5")
    with open(path, "rb") as f:
        assert not engine.guess_can_open(f)


def test_the_engine_refuses_naming_the_file(files):
    _, trace = files
    with pytest.raises(ValueError, match=f"{trace}: layout trace-v2; davn.open_dataset reads dataset-v1"):
        xr.open_dataset(trace, engine="davn")
    with open(files[0], "rb") as f, pytest.raises(TypeError, match="engine 'davn' opens a dataset file by its path"):
        xr.open_dataset(f, engine="davn")
    with pytest.raises(FileNotFoundError, match="missing.h5"):
        xr.open_dataset(files[0] + ".missing.h5", engine="davn")
