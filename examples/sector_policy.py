#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Write a trajectory file for `davn replay --trajectories` from a trace.

    /usr/bin/python3 examples/sector_policy.py TRACE.h5 OUT.csv [--uavs 4] [--height 125] [--speed-kmh 30]

A stand-in for a learned placement: at every step of the trace, UAV i
flies, at most at its speed, toward the centroid of the vehicles in the
i-th of U equal sectors of the ring (an empty sector: it holds). davn
charges the move energy of whatever the file says (D28), so a policy that
jumps pays for it. Replace
`positions_at` with your model; the rest is what any policy needs: one row
per step and UAV, with the trace's own step times, UAVs numbered from 1.
The CSV is what pandas' `DataFrame.to_csv(index=False)` writes for columns
time, uav, x, y, z.
"""
import argparse
import csv
import math
import sys

import h5py
import numpy as np


def text(value):
    return value.decode() if isinstance(value, bytes) else str(value)


def positions_at(x, y, uavs, reach, previous):
    """UAV positions (U x 3) for one step's vehicle positions x, y, moving
    each at most `reach` metres from `previous`."""
    sector = np.floor((np.arctan2(y, x) % (2 * math.pi)) / (2 * math.pi / uavs)).astype(int) % uavs
    out = previous.copy()
    for i in range(uavs):
        inside = sector == i
        if inside.any():
            d = np.array([x[inside].mean(), y[inside].mean()]) - previous[i, :2]
            n = np.hypot(*d)
            out[i, :2] += d if n <= reach else d / n * reach
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("trace")
    ap.add_argument("out")
    ap.add_argument("--uavs", type=int, default=4)
    ap.add_argument("--height", type=float, default=125.0)
    ap.add_argument("--speed-kmh", type=float, default=30.0)
    args = ap.parse_args()
    with h5py.File(args.trace, "r") as f:
        # trace-v2 is trace-v1 plus the road (/road), which this script does not need.
        if text(f.attrs["schema_version"]) not in ("trace-v1", "trace-v2"):
            sys.exit(f"{args.trace}: layout {text(f.attrs['schema_version'])}, this script reads trace-v1 and trace-v2")
        step = float(f.attrs["step_length"])
        time = f["steps/time"][...]
        offset = f["steps/offset"][...]
        x_all = f["records/x"][...]
        y_all = f["records/y"][...]
    # Start over the sector centres, on the ring's middle line (637 m).
    angle = (np.arange(args.uavs) + 0.5) * 2 * math.pi / args.uavs
    pos = np.column_stack([637 * np.cos(angle), 637 * np.sin(angle), np.full(args.uavs, args.height)])
    with open(args.out, "w", newline="") as out:
        w = csv.writer(out)
        w.writerow(["time", "uav", "x", "y", "z"])
        for t in range(len(time)):
            a, b = offset[t], offset[t + 1]
            if t > 0:
                pos = positions_at(x_all[a:b], y_all[a:b], args.uavs, args.speed_kmh / 3.6 * step, pos)
            for i in range(args.uavs):
                # repr() of a float is its shortest round-trip form.
                w.writerow([repr(float(time[t])), i + 1, *(repr(float(v)) for v in pos[i])])
    print(f"{args.out}: {len(time)} steps x {args.uavs} UAVs")


if __name__ == "__main__":
    main()
