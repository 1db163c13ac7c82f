# SPDX-License-Identifier: MIT
"""davn datasets in Python: one file or a whole sweep as xarray Datasets,
lazily read through h5py, (davn.torch) windows of them for PyTorch, and
traces: a whole trace file (its records step by step, vehicles,
collisions, road and attributes) or only its road.

    import davn
    ds = davn.open_dataset("out/report/datasets/KEY.h5", delay_unit="us")
    sweep = davn.open_sweep("out/report/index.json", split="train")
    with davn.open_trace("out/report/traces/KEY.h5") as trace:
        step = trace.step(100)   # step.x, step.y, step.speed, ...
    road = davn.read_road("out/report/traces/KEY.h5")
    scores = davn.score("out/report")                 # davn score's table, an xarray.Dataset
    row = davn.benchmark.evaluate(policy, "bench/ring")  # a policy's leaderboard row
"""
from davn.dataset import DELAY_UNITS, LAYOUTS, config, open_dataset, traffic, variable
from davn.sweep import open_sweep, read_index
from davn.trace import RECORD_COLUMNS, TRACE_LAYOUTS, Area, Road, Trace, open_trace, read_road

__all__ = ["DELAY_UNITS", "LAYOUTS", "RECORD_COLUMNS", "TRACE_LAYOUTS", "Area", "Road", "Trace", "config",
           "open_dataset", "open_sweep", "open_trace", "read_index", "read_road", "traffic", "variable"]

# The environment needs the native module davn._davn (built with davn); the data
# loaders do not, so it is imported on first use.
__all__ += ["Env", "FEATURES", "VectorEnv", "benchmark", "score"]


def __getattr__(name):
    if name in ("Env", "FEATURES"):
        from davn import env

        return getattr(env, name)
    if name == "VectorEnv":
        from davn.vector import VectorEnv

        return VectorEnv
    if name == "score":
        # The function lives in davn.scoring: a submodule named `score` would
        # replace it as the package's attribute once imported.
        from davn.scoring import score

        return score
    if name == "benchmark":
        import davn.benchmark

        return davn.benchmark
    raise AttributeError(f"module 'davn' has no attribute {name!r}")
