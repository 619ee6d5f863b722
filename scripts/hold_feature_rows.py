#!/usr/bin/env python3
"""Write the feature file a frame stride would have given, from a full one.

CnnFeatureOptions::frame_stride = k runs the network on frames 0, k, 2k, ...
of a sequence and holds the last computed descriptor on the frames between:
row t of the strided features is row t - (t mod k) of the full ones. This
script writes exactly that from cached per-frame features (HDF5 files written
by artis_features), so that the quality of a stride can be measured without
recomputing the CNN (docs/TRACKER.md, "Speed"):

    python scripts/hold_feature_rows.py --stride 2 \\
        --inputs out/feat/pskus/*.cnn.h5 --suffix cnn_s2 --out-dir out/sim/pskus

writes out/sim/pskus/<run>.cnn_s2.h5 (dataset "features", the input's
attributes, plus "frame_stride").
"""

from __future__ import annotations

import argparse
import pathlib
import sys

import h5py
import numpy as np


def hold_rows(x: np.ndarray, stride: int) -> np.ndarray:
    """Row t -> row t - (t mod stride)."""
    t = np.arange(x.shape[0])
    return x[t - t % stride]


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--stride", type=int, required=True)
    ap.add_argument("--inputs", nargs="+", required=True, type=pathlib.Path)
    ap.add_argument("--suffix", required=True, help="method part of the output names, e.g. cnn_s2")
    ap.add_argument("--out-dir", required=True, type=pathlib.Path)
    a = ap.parse_args()
    if a.stride < 1:
        ap.error(f"--stride must be >= 1, got {a.stride}")
    a.out_dir.mkdir(parents=True, exist_ok=True)
    for path in a.inputs:
        run = path.name.split(".")[0]
        with h5py.File(path, "r") as f:
            ds = f["features"]
            x = np.asarray(ds, dtype=np.float32)
            attrs = dict(ds.attrs)
        out = a.out_dir / f"{run}.{a.suffix}.h5"
        with h5py.File(out, "w") as f:
            d = f.create_dataset("features", data=hold_rows(x, a.stride))
            for k, v in attrs.items():
                d.attrs[k] = v
            d.attrs["frame_stride"] = a.stride
        print(out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
