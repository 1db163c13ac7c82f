# SPDX-License-Identifier: MIT
"""Lazily indexed arrays over HDF5 datasets, for xarray.

Nothing is read when an array is made: indexing one opens its file, reads
the selected part and closes the file, so a Dataset over many files holds
no open handle. A selection reads its bounding box when that is at most
four times its size, else only what it selects.
"""
import h5py
import numpy as np
from xarray.backends import BackendArray
from xarray.core import indexing

# h5py takes one index list per read (xarray's "outer, one vector" support).
_SUPPORT = indexing.IndexingSupport.OUTER_1VECTOR


def read_h5(dset, key):
    """dset[key] for a key of ints, positive-step slices and at most one
    increasing index array, the array read as its bounding slice when that
    is dense (h5py's point selection is slow)."""
    h5key, post = [], []
    for axis, k in enumerate(key):
        if isinstance(k, np.ndarray):
            if k.size == 0:
                h5key.append(slice(0, 0))
                post.append(None)
                continue
            lo, hi = int(k.min()), int(k.max()) + 1
            if hi - lo <= 4 * k.size:
                h5key.append(slice(lo, hi))
                post.append(k - lo)
            else:
                h5key.append(np.asarray(k))
                post.append(None)
        else:
            h5key.append(k)
            post.append(None if not isinstance(k, slice) else slice(None))
    out = dset[tuple(h5key)]
    # Apply the in-memory part axis by axis (ints dropped their axis).
    axis = 0
    for k, p in zip(key, post):
        if isinstance(k, (int, np.integer)):
            continue
        if isinstance(p, np.ndarray):
            out = np.take(out, p, axis=axis)
        axis += 1
    return np.asarray(out)


class H5Array(BackendArray):
    """One dataset of one HDF5 file, read on indexing.

    `to_bool` turns stored 0/1 flags into booleans; `scale` multiplies the
    values (a number, or one per entry of the last axis); `dtype` is what
    the values are cast to (e.g. float64 where a sweep pads with NaN)."""

    def __init__(self, path, name, shape, dtype, to_bool=False, scale=None):
        self.path = str(path)
        self.name = name
        self.shape = tuple(int(s) for s in shape)
        self.dtype = np.dtype(dtype)
        self.to_bool = to_bool
        self.scale = scale

    def __getitem__(self, key):
        return indexing.explicit_indexing_adapter(key, self.shape, _SUPPORT, self._raw)

    def _raw(self, key):
        with h5py.File(self.path, "r") as f:
            out = read_h5(f[self.name], key)
        return self.finish(out, key)

    def finish(self, out, key):
        if self.to_bool:
            out = out != 0
        if self.scale is not None:
            scale = np.asarray(self.scale, dtype=np.float64)
            if scale.ndim == 1:
                scale = scale[key[-1]]  # along the last axis, as selected
            out = out * scale
        return out.astype(self.dtype, copy=False)


class StackedArray(BackendArray):
    """Arrays of several files stacked along a new first axis, each padded
    with `fill` along its first axis (time) up to the longest."""

    def __init__(self, parts, dtype, fill):
        self.parts = parts
        longest = max(p.shape[0] for p in parts)
        self.shape = (len(parts), longest) + parts[0].shape[1:]
        self.dtype = np.dtype(dtype)
        self.fill = fill

    def __getitem__(self, key):
        return indexing.explicit_indexing_adapter(key, self.shape, _SUPPORT, self._raw)

    def _raw(self, key):
        which, t, rest = key[0], key[1], tuple(key[2:])
        chosen = np.arange(self.shape[0])[which]
        steps = np.arange(self.shape[1])[t]
        outs = [self._one(self.parts[int(i)], t, steps, rest) for i in np.atleast_1d(chosen)]
        if np.ndim(chosen) == 0:
            return outs[0]
        return np.stack(outs) if outs else np.empty((0,) + np.shape(steps) + self._rest_shape(rest), self.dtype)

    def _rest_shape(self, rest):
        shape = []
        for k, n in zip(rest, self.shape[2:]):
            if isinstance(k, slice):
                shape.append(len(range(*k.indices(n))))
            elif isinstance(k, np.ndarray):
                shape.append(k.size)
        return tuple(shape)

    def _one(self, part, t, steps, rest):
        length = part.shape[0]
        if np.all(np.asarray(steps) < length):
            return part._raw((t,) + rest)
        out = np.full(np.shape(steps) + self._rest_shape(rest), self.fill, dtype=self.dtype)
        if np.ndim(steps) == 0:
            return out  # one step beyond this file's end
        inside = steps < length
        if inside.any():
            kept = steps[inside]
            if isinstance(t, slice):  # a slice's steps stay a slice (one index array per read)
                kept = slice(int(kept[0]), int(kept[-1]) + 1, t.step or 1)
            out[inside] = part._raw((kept,) + rest)
        return out
