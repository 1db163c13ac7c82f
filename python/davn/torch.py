# SPDX-License-Identifier: MIT
"""Windows of a davn dataset or sweep for PyTorch (needs torch).

    from davn.torch import Windows
    train = Windows.from_sweep("out/s/index.json", split="train", features=["vehicles", "z"],
                               targets=["mean_delay"], window=32, stride=16, delay_unit="us")
    item = train[0]   # x [window, uav, features], x_mask, y, y_mask, dataset, start

Each window lies inside one dataset's real steps: none crosses from one
dataset into the next or into a sweep's padding. NaN and infinite values
(means over zero served vehicles, unstable queues' sojourns) are replaced
by `fill` in x and y; the masks are True where the value was finite.
"""
import numpy as np
import torch
import torch.utils.data

from davn.dataset import variable
from davn.sweep import open_sweep


def _stack(ds, names):
    """The named variables as one float array [dataset, time, uav, name],
    read into memory; variables without a UAV axis repeat along it."""
    out = []
    for name in names:
        v = variable(ds, name)
        if "dataset" not in v.dims:
            v = v.expand_dims(dataset=ds.sizes.get("dataset", 1))
        if "uav" not in v.dims:
            v = v.expand_dims(uav=ds.sizes["uav"])
        if "time" not in v.dims:
            v = v.expand_dims(time=ds.sizes["time"])
        out.append(np.asarray(v.transpose("dataset", "time", "uav").values, dtype=np.float64))
    return np.stack(out, axis=-1)


class Windows(torch.utils.data.Dataset):
    """Windows of `window` steps every `stride` steps over each dataset of
    `ds` (a davn.open_sweep or davn.open_dataset result).

    `features` and `targets` are names as davn.variable takes them:
    observation features (`vehicles`, `mean_delay`), details variables
    (`vehicles_in_range`, `details/vehicles`) and per-dataset coordinates
    (`density`). Targets are taken `horizon` steps after the features.
    The chosen variables are read into memory once, here.
    """

    def __init__(self, ds, features, targets=(), window=32, stride=None, horizon=0, fill=0.0,
                 dtype=torch.float32):
        if window < 1 or (stride is not None and stride < 1) or horizon < 0:
            raise ValueError("window and stride must be >= 1, horizon >= 0")
        self.features, self.targets = list(features), list(targets)
        self.window, self.stride, self.horizon = window, stride or window, horizon
        self.fill, self.dtype = fill, dtype
        self.x = _stack(ds, self.features)
        self.y = _stack(ds, self.targets) if self.targets else None
        steps = ds["steps"].values if "steps" in ds.coords else np.array([ds.sizes["time"]])
        self.names = [str(n) for n in ds["dataset"].values] if "dataset" in ds.coords else [ds.attrs.get("source", "")]
        span = window + horizon
        # (dataset, start) of every window, dataset by dataset.
        self.index = [(d, s) for d, n in enumerate(steps) for s in range(0, int(n) - span + 1, self.stride)]

    def __len__(self):
        return len(self.index)

    def _tensors(self, a):
        mask = np.isfinite(a)
        return torch.as_tensor(np.where(mask, a, self.fill), dtype=self.dtype), torch.as_tensor(mask)

    def __getitem__(self, i):
        d, s = self.index[i]
        x, x_mask = self._tensors(self.x[d, s:s + self.window])
        item = {"x": x, "x_mask": x_mask, "dataset": d, "start": s}
        if self.y is not None:
            t = s + self.horizon
            item["y"], item["y_mask"] = self._tensors(self.y[d, t:t + self.window])
        return item

    @classmethod
    def from_sweep(cls, index_json, split=None, delay_unit="s", **kwargs):
        """Windows over a sweep's datasets, or over those of one split."""
        return cls(open_sweep(index_json, split=split, delay_unit=delay_unit), **kwargs)
