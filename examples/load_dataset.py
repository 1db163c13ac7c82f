#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Load a davn dataset (layout dataset-v1 or dataset-v2) with h5py and numpy alone.

    /usr/bin/python3 examples/load_dataset.py out/report/datasets/KEY.h5

Prints what the file holds and a per-UAV summary of each feature, and shows
the two things every consumer needs: the feature axis is named by the
`features` attribute, and means over zero served vehicles are NaN (mask on
vehicles == 0).

This is the layout read by hand, to show it. The davn package
(python/davn, PYTHONPATH=python) reads the same as an xarray.Dataset,
lazily, and whole sweeps at once:

    import davn
    ds = davn.open_dataset(path, delay_unit="us")
    ds["observations"].sel(feature="mean_delay")
"""
import sys
import tomllib

import h5py
import numpy as np


def text(value):
    return value.decode() if isinstance(value, bytes) else str(value)


LAYOUTS = ("dataset-v1", "dataset-v2")


def values(dset):
    """A dataset's values; dataset-v2's flags (int8 with flag_values [0, 1])
    as booleans, as dataset-v1's HDF5 enums read."""
    flags = dset.attrs.get("flag_values")
    if flags is not None and list(np.asarray(flags).ravel()) == [0, 1]:
        return dset[...] != 0
    return dset[...]


def data(group):
    """The data of a group by name, without dataset-v2's dimension scales
    (copies of /time and /uav, and the bare dimensions of /per_vehicle)."""
    return {name: values(d) for name, d in group.items() if text(d.attrs.get("CLASS", b"")) != "DIMENSION_SCALE"}


def load(path):
    """Returns a dict of numpy arrays and metadata from one dataset file."""
    with h5py.File(path, "r") as f:
        version = text(f.attrs["schema_version"]) if "schema_version" in f.attrs else "unknown"
        if version not in LAYOUTS:
            raise ValueError(f"{path}: layout {version}, this loader reads {' and '.join(LAYOUTS)}")
        obs = f["observations"]
        out = {
            "time": f["time"][...],                              # [T] s
            "uav": f["uav"][...],                                # [U] UAV numbers 1..U
            "observations": obs[...],                            # [T, U, F]
            "features": [text(s) for s in obs.attrs["features"]],
            "units": [text(s) for s in obs.attrs["units"]],
            "collisions": f["collisions"][...],                  # [T] events beginning at t
            "details": data(f["details"]),
            "config": tomllib.loads(text(f.attrs["config"])),   # every parameter used
            "seed": int(f.attrs["seed"]),
            "trace_content_hash": text(f.attrs["trace_content_hash"]),
            # The traffic run the trace came from (absent for FCD recorded elsewhere).
            "traffic": {k[len("traffic_"):]: (text(v) if isinstance(v, (bytes, str)) else v.item())
                        for k, v in f.attrs.items() if k.startswith("traffic_")},
        }
        if "per_vehicle" in f:
            out["per_vehicle"] = data(f["per_vehicle"])
    return out


def feature(data, name):
    """One feature as a [T, U] array."""
    return data["observations"][:, :, data["features"].index(name)]


def main(argv):
    if len(argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    d = load(argv[1])
    T, U, F = d["observations"].shape
    print(f"{argv[1]}: {T} steps of {d['config']['scenario']['step_s']} s, {U} UAVs, {F} features")
    if d["traffic"]:
        t = d["traffic"]
        # One demand parameter per scenario: density (the ring), scale or rate (docs/SCENARIOS.md).
        demand = (f"{t['density_veh_per_km']:g} veh/km" if "density_veh_per_km" in t else
                  f"{t['rate_veh_per_h']:g} veh/h" if "rate_veh_per_h" in t else
                  f"scale {t['scale']:g}" if "scale" in t else "demand not recorded")
        kinds = (f", {t['aggressive_share']:g} aggressive, {t['emergency_share']:g} emergency"
                 if "aggressive_share" in t else "")  # demand by scale brings its own vehicle types
        where = f", scenario {t['scenario_name']}" if "scenario_name" in t else ""
        print(f"traffic: {demand}, seed {t['seed']}{kinds}{where}")
    print(f"seed {d['seed']}, trace {d['trace_content_hash'][:16]}, "
          f"{int(d['collisions'].sum())} collision events")
    served = feature(d, "vehicles")
    print(f"vehicles per step: {int(d['details']['vehicles'].min())}..{int(d['details']['vehicles'].max())}, "
          f"uncovered on average {d['details']['uncovered_vehicles'].mean():.1f}")
    print(f"{'feature':<20} {'unit':<5} " + " ".join(f"{'UAV ' + str(u):>12}" for u in d["uav"]))
    for i, (name, unit) in enumerate(zip(d["features"], d["units"])):
        with np.errstate(invalid="ignore"):
            values = d["observations"][:, :, i]
            counts = np.sum(~np.isnan(values), axis=0)
            means = np.where(counts > 0, np.nansum(values, axis=0) / np.maximum(counts, 1), np.nan)
        print(f"{name:<20} {unit:<5} " + " ".join(f"{m:12.5g}" for m in means))
    # Means over no served vehicle are NaN by design: mask them, do not zero them.
    delay = feature(d, "mean_delay")
    assert np.array_equal(np.isnan(delay), served == 0), "NaN must mark exactly the steps with no vehicle"
    print(f"steps x UAVs with no served vehicle (mean_delay NaN): {int((served == 0).sum())} of {T * U}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
