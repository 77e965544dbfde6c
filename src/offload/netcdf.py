"""Writing and reading result datasets as netCDF, complex values included, atomically.

netCDF has no complex type: a complex variable ``v`` is stored as a real variable with a trailing
dimension ``complex`` = ("re", "im") and the attribute ``offload_complex = 1``, and restored on
reading. Files are written to a temporary name in the same folder and renamed, so a reader never sees
a half-written file and an interrupted run leaves no corrupt result behind.
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np
import xarray as xr

from offload.atomic_files import atomic_write
from offload.netcdf_metadata import add_cf_metadata

__all__ = ["decode_complex", "read_dataset", "write_dataset"]

_COMPLEX_DIM = "complex"


def _encode_complex(ds: xr.Dataset) -> xr.Dataset:
    out = ds.copy()
    for name in list(out.variables):
        var = out[name]
        if np.iscomplexobj(var.values):
            stacked = xr.concat([var.real, var.imag], dim=_COMPLEX_DIM)
            stacked = stacked.transpose(*var.dims, _COMPLEX_DIM)
            stacked.attrs = {**var.attrs, "offload_complex": 1}
            if name in out.coords:
                raise ValueError(f"complex coordinate {name!r} cannot be stored")
            out[name] = stacked
    if _COMPLEX_DIM in out.dims:
        out = out.assign_coords({_COMPLEX_DIM: ["re", "im"]})
    # netCDF attributes must be str, numbers or arrays of them
    out.attrs = {k: (str(v) if isinstance(v, (bool, type(None))) else v) for k, v in out.attrs.items()}
    return out


def decode_complex(ds: xr.Dataset, *, flagged_only: bool = True) -> xr.Dataset:
    """Restore the complex variables of ``ds`` stored with a trailing ``complex`` = ("re", "im") dimension.

    The ``complex`` coordinate is dropped.

    Parameters
    ----------
    ds : xr.Dataset
        A dataset as read from netCDF.
    flagged_only : bool, optional
        Only the variables marked ``offload_complex = 1`` (as :func:`write_dataset` writes
        them); ``False`` also restores unmarked ones, e.g. Capytaine's
        ``separate_complex_values`` files.

    Returns
    -------
    xr.Dataset
        The dataset with complex variables.
    """
    # the variables built directly, one Dataset at the end: assigning each restored variable to the
    # dataset aligns it anew (25 ms a file of the BEM cache, most of reading it)
    labels = [str(c) for c in ds[_COMPLEX_DIM].values] if _COMPLEX_DIM in ds.coords else []
    data_vars = {}
    for name, var in ds.data_vars.items():
        v = var.variable
        if _COMPLEX_DIM in v.dims and (v.attrs.get("offload_complex") == 1 or not flagged_only):
            if not {"re", "im"} <= set(labels):
                raise KeyError(f"variable {name!r}: its {_COMPLEX_DIM!r} dimension is not labelled re, im")
            value = (v.isel({_COMPLEX_DIM: labels.index("re")})
                     + 1j * v.isel({_COMPLEX_DIM: labels.index("im")}))  # lazy data stays lazy
            value.attrs = {k: a for k, a in v.attrs.items() if k != "offload_complex"}
            data_vars[name] = value
        else:
            data_vars[name] = v
    coords = {k: c.variable for k, c in ds.coords.items() if k != _COMPLEX_DIM}
    out = xr.Dataset(data_vars, coords=coords, attrs=ds.attrs)
    out.encoding = dict(ds.encoding)
    return out


def write_dataset(ds: xr.Dataset, path: str | os.PathLike) -> Path:
    """Write ``ds`` to ``path`` (netCDF4) atomically, with CF-style ``units`` / ``long_name`` added.

    Atomically: :func:`offload.atomic_files.atomic_write`; the metadata:
    :mod:`offload.netcdf_metadata`. Complex variables are stored with a trailing ``complex`` =
    ("re", "im") dimension.

    Parameters
    ----------
    ds : xr.Dataset
        The dataset.
    path : str | os.PathLike
        The netCDF file.

    Returns
    -------
    Path
        ``path``.

    Raises
    ------
    ValueError
        If a coordinate is complex (netCDF cannot store it).
    """
    encoded = add_cf_metadata(_encode_complex(ds))
    return atomic_write(path, lambda tmp: encoded.to_netcdf(tmp, engine="netcdf4"))


def read_dataset(path: str | os.PathLike) -> xr.Dataset:
    """Read a dataset written by :func:`write_dataset` (fully loaded, file closed).

    Parameters
    ----------
    path : str | os.PathLike
        The netCDF file.

    Returns
    -------
    xr.Dataset
        The dataset, complex variables restored.
    """
    with xr.open_dataset(path, engine="netcdf4") as ds:
        return decode_complex(ds.load())
