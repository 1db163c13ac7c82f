# SPDX-License-Identifier: MIT
"""The Python package as installed (install.sh) or packaged (package.sh),
run by Debian's python3 with only SITE on PYTHONPATH, from a folder outside
the sources: davn and davn._davn import from SITE, its dist-info there has
VERSION and xarray's entry point, and xarray.open_dataset(engine="davn")
and davn.Env work on a dataset and trace the installed davn made.

    check_python.py SITE VERSION DATASET TRACE
"""
import importlib.metadata
import importlib.util
import os
import sys

import numpy as np
import xarray

site, version, dataset, trace = sys.argv[1:]
# Through the entry point first, before anything imports davn.
ds = xarray.open_dataset(dataset, engine="davn")
assert ds.sizes["uav"] == 4 and ds["observations"].shape[2] == 9, ds

import davn  # noqa: E402
from davn import _davn  # noqa: E402

for m in (davn, _davn):
    assert m.__file__.startswith(os.path.join(site, "davn") + os.sep), f"{m.__name__} imported from {m.__file__}"
assert importlib.util.find_spec("_davn") is None, "a top-level _davn is importable"
dist = importlib.metadata.distribution("davn")
assert str(dist.locate_file("davn/__init__.py")) == davn.__file__, "the dist-info is not beside the package"
assert dist.version == version, f"dist-info version {dist.version}, davn's is {version}"
points = [(e.name, e.value) for e in dist.entry_points if e.group == "xarray.backends"]
assert points == [("davn", "davn.xarray_backend:DavnBackendEntrypoint")], points
xarray.testing.assert_identical(ds.load(), davn.open_dataset(dataset).load())
assert xarray.backends.list_engines()["davn"].url.endswith("/share/doc/davn/docs/PYTHON.md")

env = davn.Env(trace, episode_steps=5)
obs, info = env.reset(seed=1)
for _ in range(5):
    obs, reward, terminated, truncated, info = env.step(env.action_space.sample())
assert truncated and np.isfinite(reward)
assert env.observation_space.contains(obs)
print(f"ok: davn {dist.version} from {site}")
