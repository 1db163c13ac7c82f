#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""A dataset-v2 file read through netCDF-4 loses nothing h5py sees.

    netcdf_check.py DAVN RUN_DIR WORK_DIR

Makes a dataset with `davn ingest` and `davn replay --per-vehicle` from the
SUMO run RUN_DIR, then opens every group with netCDF4 and with xarray
(engine netcdf4, each group alone) and compares every variable (values,
dtype, dimension names) and every attribute with what h5py reads. Any
missing variable, attribute or dimension, or any difference, is listed and
the exit status is 1.
"""
import os
import subprocess
import sys

import h5py
import netCDF4
import numpy as np
import xarray as xr

# HDF5 dimension-scale bookkeeping, which netCDF turns into dimensions.
SCALE_ATTRIBUTES = {"CLASS", "NAME", "DIMENSION_LIST", "REFERENCE_LIST", "_Netcdf4Dimid", "_Netcdf4Coordinates"}
DIMENSION_ONLY = "This is a netCDF dimension but not a netCDF variable."

problems = []


def problem(where, what):
    problems.append(f"{where}: {what}")


def member(group, name):
    return f"{group.rstrip('/')}/{name}"


def text(v):
    return v.decode() if isinstance(v, bytes) else v


def dimension_only(ds):
    return text(ds.attrs.get("NAME", "")).startswith(DIMENSION_ONLY)


def normal_attr(v):
    """An attribute value as (kind, value): strings as lists of str, numbers as numpy arrays."""
    if isinstance(v, (str, bytes)):
        return "text", [text(v)]
    if isinstance(v, list):  # netCDF4's string arrays
        return "text", [text(x) for x in v]
    a = np.asarray(v)
    if a.dtype.kind in "OSU":
        return "text", [text(x) for x in a.reshape(-1)]
    return "number", a


def same_attr(a, b):
    ka, va = normal_attr(a)
    kb, vb = normal_attr(b)
    if ka != kb:
        return False
    if ka == "text":
        return va == vb
    return va.dtype == vb.dtype and va.shape == vb.shape and np.array_equal(va, vb, equal_nan=va.dtype.kind == "f")


def normal_values(v):
    a = np.asarray(v)
    if a.dtype.kind in "OS":
        return np.array([text(x) for x in a.reshape(-1)], dtype=object).reshape(a.shape)
    return a


def same_values(a, b):
    a, b = normal_values(a), normal_values(b)
    if a.shape != b.shape:
        return False
    if a.dtype == object or b.dtype == object:
        return a.dtype == b.dtype and bool(np.all(a == b))
    return a.dtype == b.dtype and np.array_equal(a, b, equal_nan=a.dtype.kind == "f")


def dtype_name(dt):
    return "string" if dt in (str, object) or np.dtype(dt).kind in "OSU" else np.dtype(dt).name


def h5_dtype(ds):
    return "string" if h5py.check_string_dtype(ds.dtype) is not None else ds.dtype.name


class Group:
    """What h5py sees in one group, as netCDF should show it."""

    def __init__(self, g):
        self.path = g.name
        self.attrs = {k: g.attrs[k] for k in g.attrs}
        self.variables = {}
        self.dimensions = {}
        for name, obj in g.items():
            if not isinstance(obj, h5py.Dataset):
                continue
            dims = []
            if h5py.h5ds.is_scale(obj.id):
                # A scale is its own axis: a coordinate variable.
                self.dimensions[name] = obj.shape[0]
                dims = [name]
                if dimension_only(obj):
                    if obj.id.get_storage_size() != 0:
                        problem(obj.name, "a dimension without values takes storage")
                    continue
            for i, d in enumerate(obj.dims if not dims else []):
                scales = [s.name for s in d.values()]
                if len(scales) != 1 or scales[0].rsplit("/", 1)[0] != g.name.rstrip("/"):
                    problem(obj.name, f"axis {i} has scales {scales}, not one of its own group")
                dims.append(scales[0].rsplit("/", 1)[1] if scales else None)
            values = obj.asstr()[...] if h5py.check_string_dtype(obj.dtype) is not None else obj[...]
            self.variables[name] = {
                "dtype": h5_dtype(obj),
                "dims": tuple(dims),
                "values": values,
                "attrs": {k: obj.attrs[k] for k in obj.attrs if k not in SCALE_ATTRIBUTES},
            }


def compare_attrs(where, want, got):
    for k, v in want.items():
        if k not in got:
            problem(where, f"attribute {k} is missing")
        elif not same_attr(v, got[k]):
            problem(where, f"attribute {k} is {got[k]!r}, h5py reads {v!r}")
    for k in got:
        if k not in want:
            problem(where, f"attribute {k} is not in the file as h5py reads it")


def check_netcdf4(path, groups):
    with netCDF4.Dataset(path) as nc:
        for g in groups:
            where = f"netCDF4 {g.path}"
            grp = nc if g.path == "/" else nc[g.path]
            compare_attrs(where, g.attrs, {k: grp.getncattr(k) for k in grp.ncattrs()})
            dims = {k: len(d) for k, d in grp.dimensions.items()}
            if dims != g.dimensions:
                problem(where, f"dimensions {dims}, expected {g.dimensions}")
            if set(grp.variables) != set(g.variables):
                problem(where, f"variables {sorted(grp.variables)}, expected {sorted(g.variables)}")
            for name, want in g.variables.items():
                if name not in grp.variables:
                    continue
                var = grp.variables[name]
                var.set_auto_maskandscale(False)
                vw = member(where, name)
                if var.dimensions != want["dims"]:
                    problem(vw, f"dimensions {var.dimensions}, expected {want['dims']}")
                if dtype_name(var.dtype) != want["dtype"]:
                    problem(vw, f"dtype {dtype_name(var.dtype)}, h5py reads {want['dtype']}")
                if not same_values(var[...], want["values"]):
                    problem(vw, "values differ from h5py's")
                compare_attrs(vw, want["attrs"], {k: var.getncattr(k) for k in var.ncattrs()})


def check_xarray(path, groups):
    for g in groups:
        where = f"xarray group={g.path}"
        with xr.open_dataset(path, engine="netcdf4", group=None if g.path == "/" else g.path) as ds:
            compare_attrs(where, g.attrs, dict(ds.attrs))
            if dict(ds.sizes) != g.dimensions:
                problem(where, f"dimensions {dict(ds.sizes)}, expected {g.dimensions}")
            for d in g.dimensions:
                if d in g.variables and d not in ds.coords:
                    problem(where, f"{d} is not a coordinate")
            if set(ds.variables) != set(g.variables):
                problem(where, f"variables {sorted(ds.variables)}, expected {sorted(g.variables)}")
            for name, want in g.variables.items():
                if name not in ds.variables:
                    continue
                var = ds.variables[name]
                vw = member(where, name)
                if var.dims != want["dims"]:
                    problem(vw, f"dimensions {var.dims}, expected {want['dims']}")
                if dtype_name(var.dtype) != want["dtype"]:
                    problem(vw, f"dtype {dtype_name(var.dtype)}, h5py reads {want['dtype']}")
                if not same_values(var.values, want["values"]):
                    problem(vw, "values differ from h5py's")
                compare_attrs(vw, want["attrs"], dict(var.attrs))


def main(argv):
    if len(argv) != 4:
        print(__doc__, file=sys.stderr)
        return 2
    davn, run, work = argv[1:]
    os.makedirs(work, exist_ok=True)
    trace = os.path.join(work, "netcdf-trace.h5")
    path = os.path.join(work, "netcdf-dataset.h5")
    for cmd in ([davn, "ingest", run, "-o", trace, "--force"],
                [davn, "replay", trace, "--per-vehicle", "-o", path, "--force", "-q"]):
        r = subprocess.run(cmd, capture_output=True, text=True)
        if r.returncode != 0:
            print(f"{' '.join(cmd)} failed ({r.returncode}):\n{r.stderr}", file=sys.stderr)
            return 1

    with h5py.File(path, "r") as f:
        if text(f.attrs["schema_version"]) != "dataset-v2":
            problem("/", f"layout {text(f.attrs['schema_version'])}, expected dataset-v2")
        groups = [Group(f)]
        f.visititems(lambda name, obj: groups.append(Group(obj)) if isinstance(obj, h5py.Group) else None)
    if [g.path for g in groups] != ["/", "/details", "/per_vehicle"]:
        problem("/", f"groups {[g.path for g in groups]}, expected /, /details and /per_vehicle")
    for g in groups:
        for name, v in g.variables.items():
            for d in v["dims"]:
                if d is None or d not in g.dimensions:
                    problem(member(g.path, name), f"axis named {d}, which is no dimension of {g.path}")
    # Every group shows the time axis with its values; /details the UAVs too.
    for g, coords in zip(groups, (["time", "uav", "feature"], ["time", "uav"], ["time"])):
        for c in coords:
            if c not in g.variables or c not in g.dimensions:
                problem(g.path, f"has no coordinate {c}")

    check_netcdf4(path, groups)
    check_xarray(path, groups)

    variables = sum(len(g.variables) for g in groups)
    attributes = sum(len(g.attrs) + sum(len(v["attrs"]) for v in g.variables.values()) for g in groups)
    if problems:
        print(f"{path}: netCDF-4 does not read what h5py reads ({len(problems)} problems):", file=sys.stderr)
        for p in problems:
            print(f"  {p}", file=sys.stderr)
        return 1
    print(f"{path}: {len(groups)} groups, {variables} variables, {attributes} attributes read alike by h5py, "
          f"netCDF4 {netCDF4.__version__} (netCDF {netCDF4.__netcdf4libversion__}) and xarray {xr.__version__}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
