# SPDX-License-Identifier: MIT
"""One dataset file (layouts dataset-v1 and dataset-v2) as an xarray.Dataset."""
import os
import tomllib

import h5py
import numpy as np
import xarray as xr
from xarray.core import indexing

from davn._arrays import H5Array

LAYOUTS = ("dataset-v1", "dataset-v2")

# Request delays and queue sojourns, stored in seconds (docs/DATASET.md):
# mean_delay is about 3e-5 s, small enough to stall tree learners and
# float32 training, so readers may ask for ms or us. Risky and blocking
# times are episode lengths of seconds and keep their unit.
DELAY_UNITS = {"s": 1.0, "ms": 1e3, "us": 1e6}
DELAY_FEATURES = ("mean_delay",)
DELAY_DETAILS = ("delay_safety_mean", "delay_state_mean", "queue_sojourn_safety", "queue_sojourn_state")
DELAY_PER_VEHICLE = ("delay",)

# HDF5 dimension-scale bookkeeping and per-dataset digests are about the
# stored bytes, not the values a reader sees.
_INTERNAL_ATTRS = {"CLASS", "NAME", "REFERENCE_LIST", "DIMENSION_LIST", "DIMENSION_LABELS", "_Netcdf4Dimid",
                   "_Netcdf4Coordinates"}


def text(value):
    return value.decode() if isinstance(value, bytes) else str(value)


def attr_value(v):
    """An HDF5 attribute as a plain Python value (str, bool, int, float or list)."""
    if isinstance(v, bytes):
        return v.decode()
    if isinstance(v, np.ndarray):
        return [attr_value(x) for x in v.tolist()] if v.ndim else attr_value(v[()])
    if isinstance(v, np.generic):
        return v.item()
    return v


def layout_of(f, path, layouts=LAYOUTS, reader="davn.open_dataset"):
    """The file's layout name, one of `layouts`; ValueError naming the file
    and what `reader` reads for any other."""
    version = text(f.attrs["schema_version"]) if "schema_version" in f.attrs else None
    if version not in layouts:
        raise ValueError(f"{path}: layout {version or 'unknown (no schema_version attribute)'}; "
                         f"{reader} reads {', '.join(layouts)}")
    return version


def delay_factor(delay_unit):
    if delay_unit not in DELAY_UNITS:
        raise ValueError(f"delay_unit {delay_unit!r}: use one of {', '.join(DELAY_UNITS)}")
    return DELAY_UNITS[delay_unit]


def _flags(dset):
    """True when the dataset stores booleans as two flags 0 and 1
    (dataset-v2: int8 with flag_values [0, 1] and flag_meanings such as
    "stable unstable"; True is the second meaning, as the name says)."""
    if dset.dtype == np.bool_ or dset.dtype.kind not in "iu" or "flag_values" not in dset.attrs:
        return False
    return list(np.asarray(dset.attrs["flag_values"]).ravel()) == [0, 1]


def _is_scale(dset):
    """A dimension scale: a coordinate (or a bare netCDF dimension), not data."""
    return text(dset.attrs.get("CLASS", b"")) == "DIMENSION_SCALE"


def _var_attrs(dset, changed):
    out = {}
    # Names first: the dimension-scale references are slow to read.
    for k in dset.attrs.keys():
        if k in _INTERNAL_ATTRS or (changed and k == "sha256"):
            continue
        out[k] = attr_value(dset.attrs[k])
    return out


def _dims(dset, defaults):
    """The dataset's dimension names: its HDF5 labels where set, else ours."""
    # H5DS keeps labels in this attribute; h5py's dims API is much slower.
    labels = [attr_value(x) for x in dset.attrs["DIMENSION_LABELS"]] if "DIMENSION_LABELS" in dset.attrs else []
    return tuple((labels[i] if i < len(labels) and labels[i] else d) for i, d in enumerate(defaults))


class Item:
    """What a reader needs of one stored array, read from metadata only."""

    def __init__(self, name, dims, shape, dtype, attrs, to_bool=False, scale=None):
        self.name, self.dims, self.shape = name, dims, shape
        self.dtype, self.attrs, self.to_bool, self.scale = dtype, attrs, to_bool, scale

    def array(self, path, dtype=None):
        return H5Array(path, self.name, self.shape, dtype or self.dtype, self.to_bool, self.scale)


def describe(f, path, delay_unit="s"):
    """The file's coordinates (read), arrays (described, not read) and root
    attributes. Shared by open_dataset and open_sweep."""
    layout_of(f, path)
    factor = delay_factor(delay_unit)
    time = f["time"][...]
    uav = f["uav"][...]
    obs = f["observations"]
    features = [text(s) for s in obs.attrs["features"]]
    units = [text(s) for s in obs.attrs["units"]]
    items = {}

    def item(name, group_path, defaults, scale=None, units_to=None):
        d = f[group_path]
        to_bool = _flags(d)
        dtype = np.dtype(np.bool_) if to_bool or d.dtype == np.bool_ else d.dtype
        attrs = _var_attrs(d, to_bool or scale is not None)
        if units_to is not None:
            attrs["units"] = units_to
        items[name] = Item(group_path, _dims(d, defaults), d.shape, dtype, attrs, to_bool, scale)

    scale = None
    if factor != 1.0:
        scale = np.array([factor if n in DELAY_FEATURES else 1.0 for n in features])
        units = [delay_unit if n in DELAY_FEATURES else u for n, u in zip(features, units)]
    item("observations", "observations", ("time", "uav", "feature"), scale)
    items["observations"].attrs["units"] = units
    items["observations"].attrs["features"] = features
    item("collisions", "collisions", ("time",))
    for name, d in f["details"].items():
        if not isinstance(d, h5py.Dataset) or _is_scale(d):
            continue  # dataset-v2's copies of the coordinates
        delay = name in DELAY_DETAILS and factor != 1.0
        item(name, f"details/{name}", ("time", "uav")[:d.ndim], factor if delay else None,
             delay_unit if delay else None)
    if "per_vehicle" in f:
        for name, d in f["per_vehicle"].items():
            if not isinstance(d, h5py.Dataset) or _is_scale(d):
                continue  # dataset-v2's dimensions record and time_edge, and its time
            delay = name in DELAY_PER_VEHICLE and factor != 1.0
            default = ("time_edge",) if name == "offset" else ("record",)
            item(f"per_vehicle_{name}", f"per_vehicle/{name}", default, factor if delay else None,
                 delay_unit if delay else None)
    root = {k: attr_value(f.attrs[k]) for k in f.attrs.keys() if k not in _INTERNAL_ATTRS}
    coord_attrs = {n: _var_attrs(f[n], False) for n in ("time", "uav", "feature") if n in f}
    return {"time": time, "uav": uav, "features": features, "units": units, "items": items, "attrs": root,
            "coord_attrs": coord_attrs}


def lazy(array, cache=True):
    """A backend array as xarray wraps its own: read on indexing, and with
    `cache` kept in memory once a whole variable is loaded."""
    data = indexing.LazilyIndexedArray(array)
    return indexing.MemoryCachedArray(indexing.CopyOnWriteArray(data)) if cache else data


def open_dataset(path, delay_unit="s", cache=True):
    """One dataset file as an xarray.Dataset, read lazily.

    Variables: `observations` (time, uav, feature), `collisions` (time),
    every /details dataset under its own name, and with --per-vehicle the
    /per_vehicle datasets as `per_vehicle_NAME` along `record`
    (`per_vehicle_offset` along `time_edge`). Coordinates `time`, `uav`,
    `feature` and `feature_units`. Booleans are bool in both layouts.
    Root attributes are attributes; `config` is the effective config as a
    dict and `config_toml` its stored text. `delay_unit` ("s", "ms" or
    "us") scales request delays and queue sojourns (`DELAY_FEATURES`,
    `DELAY_DETAILS`, per-vehicle `delay`) and their `units`.
    """
    path = os.fspath(path)
    with h5py.File(path, "r") as f:
        d = describe(f, path, delay_unit)
    coords = {
        "time": ("time", d["time"], d["coord_attrs"].get("time", {})),
        "uav": ("uav", d["uav"], d["coord_attrs"].get("uav", {})),
        "feature": ("feature", np.array(d["features"], dtype=object), d["coord_attrs"].get("feature", {})),
        "feature_units": ("feature", np.array(d["units"], dtype=object)),
    }
    data_vars = {name: xr.Variable(it.dims, lazy(it.array(path), cache), it.attrs) for name, it in d["items"].items()}
    attrs = dict(d["attrs"])
    attrs["config_toml"] = attrs.get("config", "")
    attrs["config"] = tomllib.loads(attrs["config_toml"])
    attrs["delay_unit"] = delay_unit
    attrs["source"] = os.path.abspath(path)
    return xr.Dataset(data_vars, coords, attrs)


def config(ds):
    """The effective config of an opened dataset as a dict, or of each
    dataset of an opened sweep as a list of dicts (one for a single one)."""
    if isinstance(ds.attrs.get("config"), dict):
        return ds.attrs["config"]
    values = ds["config"].values
    if values.ndim == 0:
        return tomllib.loads(str(values))
    return [tomllib.loads(str(v)) for v in values]


def traffic(ds):
    """The traffic run's parameters (`traffic_*` root attributes) without
    the prefix; empty for a trace of FCD recorded elsewhere."""
    return {k[len("traffic_"):]: v for k, v in ds.attrs.items() if k.startswith("traffic_")}


def variable(ds, name):
    """A variable by name: an observation feature (`vehicles`,
    `mean_delay`, ...), else a variable or coordinate of `ds`. A /details
    variable whose name is also a feature (`vehicles`) is `details/vehicles`."""
    if name.startswith("details/"):
        return ds[name[len("details/"):]]
    if "feature" in ds.coords and name in ds["feature"].values:
        return ds["observations"].sel(feature=name).drop_vars(["feature", "feature_units"])
    if name in ds.variables:
        return ds[name]
    known = sorted(list(ds["feature"].values) + [str(v) for v in ds.data_vars])
    raise KeyError(f"no feature or variable {name!r}; known: {', '.join(known)}")
