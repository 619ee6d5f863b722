#!/usr/bin/env python3
"""Writes the HDF5 seed corpus of the feature_file fuzz target
(corpus/feature_file/): small valid feature and matrix files in the layout of
io/feature_file.h and io/matrix_file.h, and slightly broken variants (wrong
type, rank, missing attribute, NaN, frame_count mismatch, truncated). The
files written by ARTiS's own writer (chunked, deflate) come from
`artis_features` (see docs/TESTING.md). Run with the project's venv (h5py)."""
import os
import sys

import h5py
import numpy as np

out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(
    os.path.dirname(__file__), "corpus", "feature_file")
os.makedirs(out, exist_ok=True)
S = h5py.string_dtype("utf-8")


def features(name, data, skip=(), frame_count=None, int_fc_as_str=False):
    with h5py.File(os.path.join(out, name), "w", libver="earliest") as f:
        d = f.create_dataset("features", data=data)
        attrs = {"method": "fhdof", "options": "{}", "source": "x.mp4",
                 "artis_version": "0.0.1", "extra": "{}"}
        for k, v in attrs.items():
            if k not in skip:
                d.attrs.create(k, v, dtype=S)
        n = data.shape[0] if frame_count is None else frame_count
        if "frame_count" not in skip:
            if int_fc_as_str:
                d.attrs.create("frame_count", str(n), dtype=S)
            else:
                d.attrs.create("frame_count", n, dtype=np.int64)
        d.attrs.create("fps", 25.0, dtype=np.float64)
        for k, v in (("frame_width", 64), ("frame_height", 48),
                     ("grid_cols", 2), ("grid_rows", 2)):
            d.attrs.create(k, v, dtype=np.int64)


x = np.arange(12, dtype=np.float32).reshape(3, 4) / 4
features("valid.h5", x)
features("empty_rows.h5", np.zeros((0, 4), np.float32))
features("float64.h5", x.astype(np.float64))
features("rank3.h5", x.reshape(3, 2, 2))
features("no_method.h5", x, skip=("method",))
features("frame_count_string.h5", x, int_fc_as_str=True)
features("frame_count_mismatch.h5", x, frame_count=7)
y = x.copy()
y[1, 2] = np.nan
features("nan.h5", y)
with h5py.File(os.path.join(out, "matrix.h5"), "w", libver="earliest") as f:
    m = f.create_dataset("matrix", data=np.array([[1, -np.inf], [0.5, 2]], np.float32))
    m.attrs.create("attributes", '{"method":"fhdof"}', dtype=S)
    m.attrs.create("artis_version", "0.0.1", dtype=S)
with open(os.path.join(out, "valid.h5"), "rb") as f:
    full = f.read()
with open(os.path.join(out, "truncated.h5"), "wb") as f:
    f.write(full[: len(full) // 2])
with open(os.path.join(out, "not_hdf5.h5"), "wb") as f:
    f.write(b"this is not HDF5\n")
