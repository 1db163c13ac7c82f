# SPDX-License-Identifier: MIT
"""A whole sweep (its index.json) as one lazily read xarray.Dataset."""
import json
import os

import h5py
import numpy as np
import xarray as xr

from davn._arrays import StackedArray
from davn.dataset import describe, lazy

SPLITS = ("train", "val", "test")

# Root attributes that differ from dataset to dataset and say what it is;
# they become coordinates along `dataset`. Attributes equal across the
# sweep become the Dataset's attributes; others are left to open_dataset.
_PER_DATASET_ATTRS = ("config", "config_sha256", "content_hash", "trace_content_hash", "trajectory_source")


def read_index(index_json):
    """A sweep's index.json (or the folder holding it) as a dict, with each
    dataset's `path` made absolute."""
    index_json = os.fspath(index_json)
    if os.path.isdir(index_json):
        index_json = os.path.join(index_json, "index.json")
    with open(index_json) as f:
        index = json.load(f)
    if not isinstance(index.get("datasets"), list):
        raise ValueError(f"{index_json}: no list 'datasets'; is it a sweep's index.json?")
    base = os.path.dirname(os.path.abspath(index_json))
    for d in index["datasets"]:
        d["path"] = os.path.normpath(os.path.join(base, d["dataset"]))
    index["index_path"] = os.path.abspath(index_json)
    return index


def _split_of(index, entry):
    if "split" in entry:
        return entry["split"] or ""
    seed = entry.get("parameters", {}).get("traffic_seed")
    for name, seeds in index.get("split", {}).items():
        if seed in seeds:
            return name
    return ""


def _select(index, split):
    entries = index["datasets"]
    if split is None:
        return entries
    where = index["index_path"]
    if split not in SPLITS:
        raise ValueError(f"split {split!r}: use one of {', '.join(SPLITS)}")
    if "split" not in index:
        raise ValueError(f"{where}: the sweep declares no [split], so there is no {split!r} split")
    if split not in index["split"]:
        raise ValueError(f"{where}: the sweep's [split] has no {split!r} (it has {', '.join(index['split'])})")
    return [e for e in entries if _split_of(index, e) == split]


def _coordinate(values):
    """One parameter over the datasets as an array: numbers stay numbers,
    list values (e.g. trajectory.rotation_deg) become their JSON text."""
    if all(isinstance(v, bool) for v in values):
        return np.array(values, dtype=bool)
    if all(isinstance(v, int) and not isinstance(v, bool) for v in values):
        return np.array(values, dtype=np.int64)
    if all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in values):
        return np.array(values, dtype=np.float64)
    return np.array([v if isinstance(v, str) else json.dumps(v) for v in values], dtype=object)


def open_sweep(index_json, split=None, delay_unit="s", pad=True, cache=True):
    """Every dataset of a sweep stacked along a new first dimension
    `dataset`, read lazily: opening reads only the files' metadata and
    coordinates, never the data.

    `index_json` is a sweep's index.json or its output folder. `split`
    ("train", "val" or "test") keeps the datasets whose traffic seed the
    sweep's [split] puts there. Coordinates along `dataset`: the short key
    (`dataset`), `key`, `path`, `trace`, `run`, `split` ("" for none),
    `steps` (each dataset's length), every index parameter (density,
    traffic_seed, seed, each grid key such as trajectory.policy; list
    values as their JSON text), and the root attributes `config`,
    `config_sha256`, `content_hash`, `trace_content_hash` and
    `trajectory_source`. Root attributes equal in all datasets are attributes.

    Datasets of different lengths are padded at the end with NaN (integer
    and boolean variables then become float64) and the coordinate `valid`
    (dataset, time) marks the real steps; `pad=False` refuses them instead.
    Their step times must agree where they overlap. /per_vehicle is not
    stacked (its record counts differ): open_dataset reads it.
    """
    index = read_index(index_json)
    entries = _select(index, split)
    where = index["index_path"]
    if not entries:
        raise ValueError(f"{where}: no datasets" + (f" in split {split!r}" if split else ""))

    described = []
    for e in entries:
        with h5py.File(e["path"], "r") as f:
            described.append(describe(f, e["path"], delay_unit))
    first, first_path = described[0], entries[0]["path"]
    lengths = np.array([len(d["time"]) for d in described])
    longest = int(np.argmax(lengths))
    time = described[longest]["time"]
    for e, d in zip(entries, described):
        problem = None
        if d["features"] != first["features"]:
            problem = f"features {d['features']}, {first_path} has {first['features']}"
        elif not np.array_equal(d["uav"], first["uav"]):
            problem = f"UAVs {list(d['uav'])}, {first_path} has {list(first['uav'])}"
        elif set(d["items"]) - {n for n in d["items"] if n.startswith("per_vehicle_")} != \
                set(first["items"]) - {n for n in first["items"] if n.startswith("per_vehicle_")}:
            problem = f"other variables than {first_path}"
        elif not np.array_equal(d["time"], time[:len(d["time"])]):
            problem = f"other step times than {entries[longest]['path']}"
        if problem:
            raise ValueError(f"{where}: cannot stack {e['path']}: it has {problem}; open it with davn.open_dataset")
    padded = bool((lengths != lengths.max()).any())
    if padded and not pad:
        short = [e["path"] for e, n in zip(entries, lengths) if n != lengths.max()]
        raise ValueError(f"{where}: the datasets differ in length ({lengths.min()} to {lengths.max()} steps: "
                         f"{', '.join(short)} are shorter); pad=True pads them with NaN")

    data_vars = {}
    for name, it in first["items"].items():
        if name.startswith("per_vehicle_"):
            continue
        dtype, attrs = it.dtype, it.attrs
        if padded and dtype.kind not in "fc":
            dtype = np.dtype(np.float64)  # NaN marks the padding
            # CF flags describe 0/1 values, not floats with NaN.
            attrs = {k: v for k, v in attrs.items() if k not in ("flag_values", "flag_meanings")}
        parts = [d["items"][name].array(e["path"], dtype) for e, d in zip(entries, described)]
        stacked = StackedArray(parts, dtype, np.nan if dtype.kind in "fc" else 0)
        data_vars[name] = xr.Variable(("dataset",) + it.dims, lazy(stacked, cache), attrs)

    coords = {
        "dataset": ("dataset", np.array([os.path.splitext(os.path.basename(e["path"]))[0] for e in entries],
                                        dtype=object)),
        "time": ("time", time, first["coord_attrs"].get("time", {})),
        "uav": ("uav", first["uav"], first["coord_attrs"].get("uav", {})),
        "feature": ("feature", np.array(first["features"], dtype=object), first["coord_attrs"].get("feature", {})),
        "feature_units": ("feature", np.array(first["units"], dtype=object)),
        "steps": ("dataset", lengths),
        "valid": (("dataset", "time"), np.arange(len(time))[None, :] < lengths[:, None]),
        "split": ("dataset", np.array([_split_of(index, e) for e in entries], dtype=object)),
    }
    for k in ("key", "path", "trace", "run"):
        coords[k] = ("dataset", np.array([str(e.get(k, "")) for e in entries], dtype=object))
    names = []
    for e in entries:
        names += [n for n in e.get("parameters", {}) if n not in names]
    for n in names:
        coords[n] = ("dataset", _coordinate([e.get("parameters", {}).get(n) for e in entries]))
    for n in _PER_DATASET_ATTRS:
        if n in first["attrs"]:
            coords[n] = ("dataset", np.array([str(d["attrs"].get(n, "")) for d in described], dtype=object))

    attrs = {k: v for k, v in first["attrs"].items()
             if k not in _PER_DATASET_ATTRS and k not in coords and all(d["attrs"].get(k) == v for d in described)}
    attrs.update({"sweep": index.get("sweep", ""), "index": where, "delay_unit": delay_unit,
                  "split": json.dumps(index.get("split", {})), "selected_split": split or ""})
    return xr.Dataset(data_vars, coords, attrs)
