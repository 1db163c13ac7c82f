# SPDX-License-Identifier: MIT
"""davn score's table as an xarray.Dataset (docs/PYTHON.md): davn.score.

    scores = davn.score("out/report")              # a sweep folder, its index.json, or datasets
    scores["reward"].sortby(scores["reward"], ascending=False)
    scores.where(scores["trajectory.policy"] == "hover", drop=True)

One entry along `dataset` per dataset, in the order davn score reads them;
the metrics are data variables in SI units (docs/PLACEMENT.md), every
parameter (the run's, then every key of the effective config) a coordinate.
The scores are computed by the native module (davn._davn), exactly as `davn score
--json` computes them.
"""
import json
import os

import numpy as np
import xarray as xr

# The counts of a row, besides the metrics; units and meanings are the score's (_davn.score_fields).
_COUNTS = ("steps", "uavs", "collisions")


def _inputs(paths_or_index):
    if isinstance(paths_or_index, (str, os.PathLike)):
        paths_or_index = [paths_or_index]
    out = []
    for p in paths_or_index:
        p = os.fspath(p)
        # An index.json stands for its sweep's folder.
        out.append(os.path.dirname(p) or "." if os.path.basename(p) == "index.json" else p)
    return out


def _coordinate(values):
    """Per-dataset parameter values as one array: numbers as floats (NaN
    where a dataset lacks the key), anything else as text."""
    if all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in values if v is not None):
        return np.array([np.nan if v is None else float(v) for v in values])
    return np.array(["" if v is None else v if isinstance(v, str) else json.dumps(v) for v in values], dtype=object)


def score(paths_or_index, split=None, reward=None):
    """Scores datasets (.h5 files) and sweep folders (or their index.json)
    as an xarray.Dataset along `dataset`. split: one split of the sweeps
    ("train", "val", "test"). reward: the D30 weights {"coverage": 1.0,
    "energy": 0.1}."""
    from davn import _davn

    weights = {"coverage": 1.0, "energy": 0.1}
    for key, value in (reward or {}).items():
        if key not in weights:
            raise ValueError(f"unknown reward weight {key!r}: use {sorted(weights)}")
        weights[key] = float(value)
    rows = json.loads(_davn.score(_inputs(paths_or_index), split or "", weights["coverage"], weights["energy"]))
    fields = {key: (units, meaning) for key, units, meaning in _davn.score_fields}
    data = {}
    for key, units, description in _davn.metrics:
        values = np.array([np.nan if r[key] is None else r[key] for r in rows], dtype=np.float64)
        data[key] = xr.Variable("dataset", values, {"units": units, "long_name": description})
    for key in _COUNTS:
        units, meaning = fields[key]
        data[key] = xr.Variable("dataset", np.array([r[key] for r in rows]), {"units": units, "long_name": meaning})
    coords = {"dataset": [r["dataset"] for r in rows],
              "trace": ("dataset", np.array([r["trace"] or "" for r in rows], dtype=object)),
              "split": ("dataset", np.array([r.get("split") or "" for r in rows], dtype=object)),
              "trajectory_source": ("dataset", np.array([r["trajectory_source"] for r in rows], dtype=object)),
              "trace_content_hash": ("dataset", np.array([r["trace_content_hash"] for r in rows], dtype=object)),
              "idle_uavs": ("dataset", np.array([" ".join(map(str, r["idle_uavs"])) for r in rows], dtype=object))}
    keys = []
    for r in rows:
        keys += [k for k in r["parameters"] if k not in keys]
    for k in keys:
        coords[k] = ("dataset", _coordinate([r["parameters"].get(k) for r in rows]))
    attrs = {"reward_weight_coverage": weights["coverage"], "reward_weight_energy": weights["energy"],
             "parameters": keys}
    return xr.Dataset(data, coords=coords, attrs=attrs)
