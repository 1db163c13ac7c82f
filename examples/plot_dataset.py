#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Plot a davn dataset: the scenario at one step and each UAV's features over time.

    /usr/bin/python3 examples/plot_dataset.py DATASET.h5 [--trace TRACE.h5] [--step 100] [--out PREFIX]

Writes PREFIX-scenario.png (ring, UAV ellipses and positions, coverage, and,
with --trace, the vehicles coloured by kind and by serving UAV) and
PREFIX-features.png (time series of the nine features per UAV).
"""
import argparse
import os
import sys

import matplotlib

matplotlib.use("Agg")  # files only; no display needed
import matplotlib.pyplot as plt
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from load_dataset import load, text  # noqa: E402

UAV_COLOURS = ["tab:blue", "tab:orange", "tab:green", "tab:purple", "tab:brown", "tab:pink"]


def ellipse(cfg, i):
    t = cfg["trajectory"]
    phi = np.linspace(0, 2 * np.pi, 400)
    a, b = t["semi_axis_a_m"][i], t["semi_axis_b_m"][i]
    rot = np.radians(t["rotation_deg"][i])
    x, y = a * np.cos(phi), b * np.sin(phi)
    return (t["center_x_m"][i] + np.cos(rot) * x - np.sin(rot) * y,
            t["center_y_m"][i] + np.sin(rot) * x + np.cos(rot) * y)


def trace_step(path, step):
    """Vehicle x, y, kind and trace-wide index at one step of a trace file."""
    import h5py
    with h5py.File(path, "r") as f:
        lo, hi = f["steps/offset"][step], f["steps/offset"][step + 1]
        vehicle = f["records/vehicle"][lo:hi]
        types = [text(s) for s in f["vehicles/type"][...]]
        emergency = f["vehicles/emergency"][...]
        kind = ["emergency" if emergency[v] else ("aggressive" if types[v] == "aggressive" else "ordinary")
                for v in vehicle]
        return f["records/x"][lo:hi], f["records/y"][lo:hi], kind, lo, hi


# The road of data/scenarios/ring (D1): the middle of the carriageway.
RING_RADIUS_M = 637.0


def plot_scenario(d, args, path):
    cfg = d["config"]
    step = args.step
    fig, ax = plt.subplots(figsize=(8, 8))
    r = RING_RADIUS_M
    phi = np.linspace(0, 2 * np.pi, 600)
    for offset in (-5.0, 5.0):  # the carriageway's edges, 3 lanes of about 3.2 m
        ax.plot((r + offset) * np.cos(phi), (r + offset) * np.sin(phi), color="0.6", lw=0.8)
    obs = d["observations"][step]
    fx, fy, fv = (d["features"].index(n) for n in ("x", "y", "vehicles"))
    for i in range(obs.shape[0]):
        c = UAV_COLOURS[i % len(UAV_COLOURS)]
        ex, ey = ellipse(cfg, i)
        ax.plot(ex, ey, color=c, lw=0.8, ls="--")
        ax.add_patch(plt.Circle((obs[i, fx], obs[i, fy]), cfg["uav"]["range_m"], color=c, alpha=0.07))
        ax.plot(obs[i, fx], obs[i, fy], marker="^", ms=12, color=c,
                label=f"UAV {d['uav'][i]}: {int(obs[i, fv])} served")
    if args.trace:
        x, y, kind, lo, hi = trace_step(args.trace, step)
        styles = {"ordinary": ("0.3", 10), "aggressive": ("gold", 18), "emergency": ("red", 30)}
        if "per_vehicle" in d:
            serving = d["per_vehicle"]["serving_uav"][lo:hi]
            edge = [UAV_COLOURS[s % len(UAV_COLOURS)] if s >= 0 else "none" for s in serving]
        else:
            edge = ["none"] * len(x)
        for k, (colour, size) in styles.items():
            sel = [j for j, kk in enumerate(kind) if kk == k]
            ax.scatter(np.asarray(x)[sel], np.asarray(y)[sel], s=size, c=colour,
                       edgecolors=[edge[j] for j in sel], linewidths=0.8, label=f"{k} ({len(sel)})", zorder=3)
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_title(f"step {step}, t = {d['time'][step]:.1f} s")
    ax.legend(loc="upper right", fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def plot_features(d, path):
    fig, axes = plt.subplots(3, 3, figsize=(14, 9), sharex=True)
    t = d["time"]
    for k, ax in enumerate(axes.flat):
        for i in range(d["observations"].shape[1]):
            ax.plot(t, d["observations"][:, i, k], lw=0.7, color=UAV_COLOURS[i % len(UAV_COLOURS)],
                    label=f"UAV {d['uav'][i]}")
        ax.set_title(f"{d['features'][k]} [{d['units'][k]}]", fontsize=10)
    for ax in axes[-1]:
        ax.set_xlabel("time [s]")
    axes[0, 0].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("dataset")
    p.add_argument("--trace", help="the trace the dataset was replayed from, to draw the vehicles")
    p.add_argument("--step", type=int, default=0)
    p.add_argument("--out", default=None, help="output prefix (default: the dataset's name)")
    args = p.parse_args()
    d = load(args.dataset)
    if not 0 <= args.step < len(d["time"]):
        p.error(f"--step must be in 0..{len(d['time']) - 1}")
    prefix = args.out or os.path.splitext(args.dataset)[0]
    plot_scenario(d, args, prefix + "-scenario.png")
    plot_features(d, prefix + "-features.png")
    print(prefix + "-scenario.png")
    print(prefix + "-features.png")
    return 0


if __name__ == "__main__":
    sys.exit(main())
