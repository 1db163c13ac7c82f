#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Fit a ridge regression on one sweep's training seeds and score it on its test seeds.

    /usr/bin/python3 examples/train_baseline.py out/split/index.json [--target mean_delay]
        [--features vehicles,z,vehicles_in_range] [--train train] [--test test] [--ridge 1.0]

The sweep needs a [split] of its traffic seeds (data/configs/split-sweep.toml
has one): the model learns from the datasets of the --train split and is
scored on those of the --test split, whose traffic it never saw. One row is
one UAV at one step; rows whose target or a feature is NaN (a mean over no
served vehicle) are left out, never zeroed. Delays are in microseconds
(davn.open_sweep(..., delay_unit="us")): in seconds they are about 3e-5.
Prints RMSE and R2 of the model beside those of predicting the training mean.
"""
import argparse
import os
import sys

import numpy as np

try:
    import davn
except ImportError:  # run from a source tree without PYTHONPATH
    sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "python"))
    import davn


def rows(ds, features, target):
    """Design matrix and target over every (dataset, step, UAV) with finite values."""
    def column(name):
        v = davn.variable(ds, name)
        return v.broadcast_like(ds["observations"].isel(feature=0, drop=True)).transpose(
            "dataset", "time", "uav").values.astype(np.float64).ravel()

    x = np.column_stack([column(n) for n in features])
    y = column(target)
    keep = np.isfinite(y) & np.isfinite(x).all(axis=1)
    return x[keep], y[keep]


def scores(y, prediction):
    rmse = float(np.sqrt(np.mean((y - prediction) ** 2)))
    r2 = 1.0 - float(np.sum((y - prediction) ** 2)) / float(np.sum((y - y.mean()) ** 2))
    return rmse, r2


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("index", help="a sweep's index.json (or its output folder)")
    p.add_argument("--target", default="mean_delay")
    p.add_argument("--features", default="vehicles,z,vehicles_in_range",
                   help="comma-separated names: observation features, details variables, sweep parameters")
    p.add_argument("--train", default="train", help="split to fit on")
    p.add_argument("--test", default="test", help="split to score on")
    p.add_argument("--ridge", type=float, default=1.0, help="L2 penalty on the standardised weights")
    args = p.parse_args()
    features = [f for f in args.features.split(",") if f]
    try:
        train = davn.open_sweep(args.index, split=args.train, delay_unit="us")
        test = davn.open_sweep(args.index, split=args.test, delay_unit="us")
        x, y = rows(train, features, args.target)
        xt, yt = rows(test, features, args.target)
    except (ValueError, KeyError) as e:
        print(f"train_baseline: {e}", file=sys.stderr)
        return 2
    if len(y) == 0 or len(yt) == 0:
        print("train_baseline: no rows with finite values to fit or to score", file=sys.stderr)
        return 1

    # Ridge on standardised features (the intercept unpenalised): closed form.
    mean, std = x.mean(axis=0), x.std(axis=0)
    std[std == 0] = 1.0
    z = (x - mean) / std
    w = np.linalg.solve(z.T @ z + args.ridge * np.eye(z.shape[1]), z.T @ (y - y.mean()))
    predict = lambda a: (a - mean) / std @ w + y.mean()  # noqa: E731

    target = davn.variable(train, args.target)
    unit = str(train["feature_units"].sel(feature=args.target).values) if args.target in train["feature"].values \
        else str(target.attrs.get("units", ""))
    print(f"target {args.target} [{unit}]; features {', '.join(features)}")
    print(f"train split '{args.train}': {train.sizes['dataset']} datasets, {len(y)} rows; "
          f"test split '{args.test}': {test.sizes['dataset']} datasets, {len(yt)} rows")
    rmse, r2 = scores(yt, predict(xt))
    base_rmse, base_r2 = scores(yt, np.full_like(yt, y.mean()))
    print(f"ridge regression    RMSE {rmse:10.4g} {unit}  R2 {r2:7.3f}")
    print(f"train mean {y.mean():8.4g}  RMSE {base_rmse:10.4g} {unit}  R2 {base_r2:7.3f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
