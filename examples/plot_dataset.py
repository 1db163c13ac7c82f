#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Plot a davn dataset: the scenario at one step and each UAV's features over time.

    /usr/bin/python3 examples/plot_dataset.py DATASET.h5 [--trace TRACE.h5] [--step 100]
        [--smooth 30] [--out PREFIX]

Writes PREFIX-scenario.png (the UAVs' positions and coverage circles,
their ellipses where the dataset's policy is the report's, and, with
--trace, the road's lanes over its area and the vehicles coloured by kind
and by serving UAV) and PREFIX-features.png (time series of the nine
features per UAV; heading and mean_energy, which change sign or spike
every step, as a rolling mean over --smooth seconds). Any scenario's
dataset plots; without --trace, or with a trace-v1 (no road), the plot
shows what the dataset and the vehicles say. PREFIX defaults to the
dataset's name in the current folder: nothing is written beside the
datasets. Reads the files with davn.open_dataset and davn.open_trace
(python/davn).
"""
import argparse
import os
import sys

import matplotlib

matplotlib.use("Agg")  # files only; no display needed
import matplotlib.pyplot as plt
import numpy as np

try:
    import davn
except ImportError:  # run from a source tree without PYTHONPATH
    sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
    import davn

# Features that flip or spike from step to step: drawn raw over an hour
# they fill the panel; their rolling mean shows the trend.
SMOOTHED = ("heading", "mean_energy")

UAV_COLOURS = ["tab:blue", "tab:orange", "tab:green", "tab:purple", "tab:brown", "tab:pink"]


def ellipse(cfg, i):
    """UAV i's ellipse (D4), or None when the UAVs flew no ellipse: another
    policy, or a trajectory file (whose config has no ellipses). A dataset
    of the report's policy has its ellipses in its config: replay refuses
    the policy where the scenario defines none (D31)."""
    t = cfg["trajectory"]
    keys = ("center_x_m", "center_y_m", "semi_axis_a_m", "semi_axis_b_m")
    if t.get("policy", "report") != "report" or not all(k in t for k in keys):
        return None
    phi = np.linspace(0, 2 * np.pi, 400)
    a, b = t["semi_axis_a_m"][i], t["semi_axis_b_m"][i]
    rot = np.radians(t.get("rotation_deg", [0.0] * (i + 1))[i])
    x, y = a * np.cos(phi), b * np.sin(phi)
    return (t["center_x_m"][i] + np.cos(rot) * x - np.sin(rot) * y,
            t["center_y_m"][i] + np.sin(rot) * x + np.cos(rot) * y)


def trace_step(trace, step):
    """Vehicle x, y, kind and trace-wide index range at one step of an open trace."""
    s, v = trace.step(step), trace.vehicles
    kind = ["emergency" if v.emergency[i] else ("aggressive" if v.type[i] == "aggressive" else "ordinary")
            for i in s.vehicle]
    return s.x, s.y, kind, s.start, s.stop


def demand(t):
    """The traffic's demand parameter as text: density, scale or rate (docs/SCENARIOS.md)."""
    if "density_veh_per_km" in t:
        return f"{t['density_veh_per_km']:g} veh/km"
    if "rate_veh_per_h" in t:
        return f"{t['rate_veh_per_h']:g} veh/h"
    if "scale" in t:
        return f"scale {t['scale']:g}"
    return "demand not recorded"


def title(ds):
    """The dataset's scenario, traffic and trajectories, for plot titles."""
    t = davn.traffic(ds)
    where = f"{demand(t)}, traffic seed {t['seed']}" if t else "FCD recorded elsewhere"
    if t and "scenario_name" in t:
        where = f"{t['scenario_name']}: {where}"
    return f"{where}, {ds.attrs['trajectory_source']}"


def limits(points, area):
    """Axes limits around the road's area (when known) and the given
    points, with a margin of 5% of the larger side."""
    xs, ys = [p[0] for p in points], [p[1] for p in points]
    if area is not None:
        xs += [area.x_min, area.x_max]
        ys += [area.y_min, area.y_max]
    lo_x, hi_x, lo_y, hi_y = min(xs), max(xs), min(ys), max(ys)
    pad = 0.05 * max(hi_x - lo_x, hi_y - lo_y, 1.0)
    return (lo_x - pad, hi_x + pad), (lo_y - pad, hi_y + pad)


def scenario_figure(ds, args):
    """The scenario at args.step: (figure, axes)."""
    from matplotlib.collections import LineCollection
    cfg = davn.config(ds)
    step = args.step
    road = vehicles = None
    if args.trace:
        with davn.open_trace(args.trace) as trace:
            road, vehicles = trace.road, trace_step(trace, step)
    fig, ax = plt.subplots(figsize=(8, 8))
    if road is not None and len(road):
        ax.add_collection(LineCollection(road.polylines(), colors="0.6", linewidths=0.6, zorder=1))
    obs = ds["observations"].isel(time=step)
    uavs = ds["uav"].values
    seen = []  # what the axes must show beside the area: positions and ellipses
    for i in range(len(uavs)):
        c = UAV_COLOURS[i % len(UAV_COLOURS)]
        orbit = ellipse(cfg, i)
        if orbit is not None:
            ax.plot(*orbit, color=c, lw=0.8, ls="--")
            seen += list(zip(*orbit))
        x, y, served = (float(obs.isel(uav=i).sel(feature=n)) for n in ("x", "y", "vehicles"))
        ax.add_patch(plt.Circle((x, y), cfg["uav"]["range_m"], color=c, alpha=0.07))
        ax.plot(x, y, marker="^", ms=12, color=c, label=f"UAV {uavs[i]}: {int(served)} served")
        seen.append((x, y))
    if vehicles is not None:
        x, y, kind, lo, hi = vehicles
        styles = {"ordinary": ("0.3", 10), "aggressive": ("gold", 18), "emergency": ("red", 30)}
        if "per_vehicle_serving_uav" in ds:
            serving = ds["per_vehicle_serving_uav"][lo:hi].values
            edge = [UAV_COLOURS[s % len(UAV_COLOURS)] if s >= 0 else "none" for s in serving]
        else:
            edge = ["none"] * len(x)
        for k, (colour, size) in styles.items():
            sel = [j for j, kk in enumerate(kind) if kk == k]
            ax.scatter(np.asarray(x)[sel], np.asarray(y)[sel], s=size, c=colour,
                       edgecolors=[edge[j] for j in sel], linewidths=0.8, label=f"{k} ({len(sel)})", zorder=3)
        seen += list(zip(x, y))
    area = road.area if road is not None else None
    if area is not None or seen:
        xlim, ylim = limits(seen, area)
        ax.set_xlim(*xlim)
        ax.set_ylim(*ylim)
        # A figure of about the area's shape: a long highway is not drawn in a square.
        shape = (ylim[1] - ylim[0]) / (xlim[1] - xlim[0])
        fig.set_size_inches(11, min(9.0, max(3.2, 8.5 * shape + 1.6)))
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_title(f"{title(ds)}\nstep {step}, t = {float(ds['time'][step]):.1f} s", fontsize=10)
    ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=8)
    fig.tight_layout()
    return fig, ax


def plot_scenario(ds, args, path):
    fig, _ = scenario_figure(ds, args)
    fig.savefig(path, dpi=110, bbox_inches="tight")  # the legend beside the axes included
    plt.close(fig)


def rolling_mean(values, steps):
    """Mean over the last `steps` steps (fewer at the start), NaN ignored."""
    ok = np.isfinite(values)
    total = np.cumsum(np.where(ok, values, 0.0))
    count = np.cumsum(ok)
    total[steps:] = total[steps:] - total[:-steps]
    count[steps:] = count[steps:] - count[:-steps]
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.where(count > 0, total / np.maximum(count, 1), np.nan)


def plot_features(ds, path, smooth_s):
    fig, axes = plt.subplots(3, 3, figsize=(14, 9), sharex=True)
    t = ds["time"].values
    obs = ds["observations"].values  # one read of the whole variable
    steps = max(1, int(round(smooth_s / float(ds.attrs["step_length"]))))
    uavs = ds["uav"].values
    for k, ax in enumerate(axes.flat):
        name, unit = str(ds["feature"].values[k]), str(ds["feature_units"].values[k])
        smoothed = name in SMOOTHED and steps > 1
        for i in range(len(uavs)):
            v = obs[:, i, k]
            ax.plot(t, rolling_mean(v, steps) if smoothed else v, lw=0.7,
                    color=UAV_COLOURS[i % len(UAV_COLOURS)], label=f"UAV {uavs[i]}")
        ax.set_title(f"{name} [{unit}]" + (f", mean over {smooth_s:g} s" if smoothed else ""), fontsize=10)
    for ax in axes[-1]:
        ax.set_xlabel("time [s]")
    axes[0, 0].legend(fontsize=7)
    fig.suptitle(title(ds), fontsize=11)
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("dataset")
    p.add_argument("--trace", help="the trace the dataset was replayed from, to draw its road and vehicles")
    p.add_argument("--step", type=int, default=0)
    p.add_argument("--smooth", type=float, default=30.0,
                   help="seconds of the rolling mean of heading and mean_energy (0: raw)")
    p.add_argument("--out", default=None,
                   help="output prefix (default: the dataset's name, in the current folder)")
    args = p.parse_args()
    ds = davn.open_dataset(args.dataset, delay_unit="us")  # delays of ~3e-5 s read better in us
    if not 0 <= args.step < ds.sizes["time"]:
        p.error(f"--step must be in 0..{ds.sizes['time'] - 1}")
    prefix = args.out or os.path.splitext(os.path.basename(args.dataset))[0]
    plot_scenario(ds, args, prefix + "-scenario.png")
    plot_features(ds, prefix + "-features.png", args.smooth)
    print(prefix + "-scenario.png")
    print(prefix + "-features.png")
    return 0


if __name__ == "__main__":
    sys.exit(main())
