# SPDX-License-Identifier: MIT
"""xarray's engine "davn": xarray.open_dataset(path, engine="davn") is
davn.open_dataset(path) (docs/PYTHON.md). xarray finds it through the
entry point in the package's dist-info (python/pyproject.toml)."""
import os
from pathlib import Path

import h5py
from xarray.backends import BackendEntrypoint

from davn.dataset import LAYOUTS, open_dataset, text


def _docs():
    """docs/PYTHON.md of the sources (the build tree's files link there) or
    of the install (PREFIX/share/doc/davn), as a file URL; "" without it."""
    up = Path(__file__).resolve().parents  # [2]: the sources; [4]: PREFIX of PREFIX/lib/python3.X/dist-packages
    for docs in [up[2] / "docs"] + ([up[4] / "share/doc/davn/docs"] if len(up) > 4 else []):
        if (docs / "PYTHON.md").is_file():
            return (docs / "PYTHON.md").as_uri()
    return ""


class DavnBackendEntrypoint(BackendEntrypoint):
    description = "davn datasets (HDF5, layouts " + ", ".join(LAYOUTS) + ") through davn.open_dataset"
    url = _docs()
    open_dataset_parameters = ("filename_or_obj", "drop_variables", "delay_unit")

    def open_dataset(self, filename_or_obj, *, drop_variables=None, delay_unit="s"):
        """davn.open_dataset's Dataset, lazily read; xarray.open_dataset adds
        its own cache (its `cache` argument), so davn's is left out.
        delay_unit: "s", "ms" or "us" (docs/PYTHON.md)."""
        try:
            path = os.fspath(filename_or_obj)
        except TypeError:
            raise TypeError(f"engine 'davn' opens a dataset file by its path, not a "
                            f"{type(filename_or_obj).__name__}") from None
        ds = open_dataset(path, delay_unit=delay_unit, cache=False)
        if drop_variables is not None:
            # As xarray's own engines: names the file does not have are no error.
            ds = ds.drop_vars([drop_variables] if isinstance(drop_variables, str) else list(drop_variables),
                              errors="ignore")
        return ds

    def guess_can_open(self, filename_or_obj):
        """True for an HDF5 file whose schema_version is a davn dataset's
        layout; a davn trace or any other HDF5 file is not one."""
        try:
            path = os.fspath(filename_or_obj)
            if not h5py.is_hdf5(path):
                return False
            with h5py.File(path, "r") as f:
                return text(f.attrs.get("schema_version", "")) in LAYOUTS
        except (TypeError, OSError):
            return False
