# SPDX-License-Identifier: MIT
"""Fixtures: small sweeps made once per session with the davn binary in
$DAVN (ctest passes the build's); the package comes from PYTHONPATH."""
import os
import subprocess

import pytest

SOURCE = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
PYTHON = "/usr/bin/python3"


def davn_binary():
    # Never skip: a test run without the binary is a broken test run.
    path = os.environ.get("DAVN")
    if not path or not os.access(path, os.X_OK):
        raise RuntimeError(f"DAVN must name the davn binary (it is {path!r}); ctest sets it")
    return path


def run(args, cwd=None, env=None):
    if args and str(args[0]) == os.environ.get("DAVN"):
        # A sanitizer build preloads its runtimes into python3 (tests/CMakeLists.txt);
        # davn links them itself, and SUMO, which davn runs, must not get them.
        env = {k: v for k, v in (env or os.environ).items() if k != "LD_PRELOAD"}
    r = subprocess.run(args, cwd=cwd, env=env, capture_output=True, text=True)
    if r.returncode != 0:
        raise RuntimeError(f"{' '.join(map(str, args))} exited {r.returncode}:\n{r.stdout}\n{r.stderr}")
    return r


@pytest.fixture(scope="session")
def davn():
    return davn_binary()


@pytest.fixture(scope="session")
def split_sweep(tmp_path_factory, davn):
    """data/configs/split-sweep.toml: density 50, traffic seeds 1..3 (one a
    split), 60 s, policies report and hover: 6 datasets."""
    out = tmp_path_factory.mktemp("split") / "out"
    run([davn, "sweep", os.path.join(SOURCE, "data/configs/split-sweep.toml"), "-o", str(out), "-j", "2", "-q"])
    return out / "index.json"


@pytest.fixture(scope="session")
def ragged_sweep(tmp_path_factory, davn):
    """Two datasets of different lengths (20 s and 40 s of traffic), with
    per-vehicle rows."""
    d = tmp_path_factory.mktemp("ragged")
    (d / "r.toml").write_text(
        'name = "ragged"\n[traffic]\ndensities = [25]\nseeds = [4]\nduration = [20, 40]\n'
        f'[replay]\nconfig = "{SOURCE}/data/configs/report.toml"\nper_vehicle = true\n')
    run([davn, "sweep", str(d / "r.toml"), "-o", str(d / "out"), "-j", "2", "-q"])
    return d / "out" / "index.json"


@pytest.fixture(scope="session")
def highway(tmp_path_factory, davn):
    """A trace of data/scenarios/highway (trace-v2 with its road: 2 km x 120
    m, 60 s after 30 s of warm-up) and its replay with a config of policy
    hover, whose hover points are the k-means points of the road (D31).
    Returns (trace, dataset)."""
    d = tmp_path_factory.mktemp("highway")
    trace, dataset, config = d / "hw.h5", d / "hw-hover.h5", d / "hover.toml"
    run([davn, "traffic", "--scenario", os.path.join(SOURCE, "data/scenarios/highway"), "--scale", "1", "--seed", "1",
         "--duration", "60", "--warmup", "30", "-o", str(d / "run"), "--trace", str(trace)])
    config.write_text('[trajectory]\npolicy = "hover"\n')
    run([davn, "replay", str(trace), "--config", str(config), "-o", str(dataset), "-q"])
    return trace, dataset


class Reads(list):
    """The names of the HDF5 datasets read through h5py, in order; `real`
    reads without counting."""


@pytest.fixture
def h5_reads(monkeypatch):
    import h5py

    reads = Reads()
    reads.real = h5py.Dataset.__getitem__

    def counting(self, key):
        reads.append(self.name)
        return reads.real(self, key)

    monkeypatch.setattr(h5py.Dataset, "__getitem__", counting)
    return reads


def pytest_configure(config):
    # A package that does not import fails the session at once.
    import davn  # noqa: F401
