#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Write a trajectory file for `davn replay --trajectories` from a trace.

    /usr/bin/python3 examples/sector_policy.py TRACE.h5 OUT.csv [--uavs 4] [--height 125] [--speed-kmh 30]

A stand-in for a learned placement: at every step of the trace, UAV i
flies, at most at its speed, toward the centroid of the vehicles in the
i-th of U equal sectors around the centre of the road's area (an empty
sector: it holds), starting over the sector's middle on the circle
inscribed in the area: the ring's middle line on the ring. A trace-v1
has no road: its scenario is the ring (centre 0, 0; radius 637 m). davn
charges the move energy of whatever the file says (D28), so a policy that
jumps pays for it. Replace
`positions_at` with your model; the rest is what any policy needs: one row
per step and UAV, with the trace's own step times, UAVs numbered from 1.
The CSV is what pandas' `DataFrame.to_csv(index=False)` writes for columns
time, uav, x, y, z. Reads the trace with davn.open_trace (python/davn).
"""
import argparse
import csv
import math
import os
import sys

import numpy as np

try:
    import davn
except ImportError:  # run from a source tree without PYTHONPATH
    sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
    import davn

# The ring (data/scenarios/ring, D1), for a trace-v1: x_min, y_min, x_max, y_max.
RING_AREA = (-637.0, -637.0, 637.0, 637.0)


def positions_at(x, y, uavs, reach, previous, centre=(0.0, 0.0)):
    """UAV positions (U x 3) for one step's vehicle positions x, y, moving
    each at most `reach` metres from `previous`; sectors around `centre`."""
    angle = np.arctan2(y - centre[1], x - centre[0])
    sector = np.floor((angle % (2 * math.pi)) / (2 * math.pi / uavs)).astype(int) % uavs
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
    try:
        trace = davn.open_trace(args.trace)
    except ValueError as e:  # not a trace
        sys.exit(str(e))
    with trace:
        # A trace-v2 has its road, whose area this script takes; a trace-v1 is the ring.
        x_min, y_min, x_max, y_max = trace.road.area if trace.road is not None else RING_AREA
        step = trace.step_length
        time, offset = trace.time, trace.offset
        x_all, y_all = trace.records.x, trace.records.y  # whole columns: one read each, not one per step
    # Start over the sectors' middles, on the area's inscribed circle (the ring's middle line, 637 m).
    centre = ((x_min + x_max) / 2, (y_min + y_max) / 2)
    radius = min(x_max - x_min, y_max - y_min) / 2
    angle = (np.arange(args.uavs) + 0.5) * 2 * math.pi / args.uavs
    pos = np.column_stack([centre[0] + radius * np.cos(angle), centre[1] + radius * np.sin(angle),
                           np.full(args.uavs, args.height)])
    with open(args.out, "w", newline="") as out:
        w = csv.writer(out)
        w.writerow(["time", "uav", "x", "y", "z"])
        for t in range(len(time)):
            a, b = offset[t], offset[t + 1]
            if t > 0:
                pos = positions_at(x_all[a:b], y_all[a:b], args.uavs, args.speed_kmh / 3.6 * step, pos, centre)
            for i in range(args.uavs):
                # repr() of a float is its shortest round-trip form.
                w.writerow([repr(float(time[t])), i + 1, *(repr(float(v)) for v in pos[i])])
    print(f"{args.out}: {len(time)} steps x {args.uavs} UAVs")


if __name__ == "__main__":
    main()
