#!/usr/bin/env python3
"""Figure of the step tracker: the smoothed posterior over reference frames
(rows) for every observation frame (columns) as an image, the off-line
(Viterbi) path and the on-line filter's positions over it, and the
ground-truth "same action" areas outlined.

    PYTHONPATH=build/python .venv/bin/python scripts/plot_tracker.py \
        --dataset out/datasets/gestures --features out/feat/gestures \
        --ref P1_o1 --obs P2_o2 --descriptor cnn --out docs/tracker_posterior.png
"""

import argparse
import json
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).parent))
from sweep_tracker import features, frame_actions, load_runs, read_labels  # noqa: E402

import artis  # noqa: E402


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--dataset", required=True, type=pathlib.Path)
    ap.add_argument("--features", required=True, type=pathlib.Path)
    ap.add_argument("--ref", required=True)
    ap.add_argument("--obs", required=True)
    ap.add_argument("--descriptor", default="cnn")
    ap.add_argument("--options", default="{}")
    ap.add_argument("--out", required=True, type=pathlib.Path)
    a = ap.parse_args()
    actions, _ = load_runs(a.dataset)
    xr, blocks = features(a.features, a.ref, a.descriptor)
    xo, _ = features(a.features, a.obs, a.descriptor)
    lr = read_labels(a.dataset / f"{a.ref}.csv")
    lo = read_labels(a.dataset / f"{a.obs}.csv")
    opts = json.loads(a.options)
    if len(blocks) > 1:
        opts.setdefault("track", {}).setdefault("emission", {})["blocks"] = blocks
    r = artis.track_sequence(xr, xo, lr, actions, json.dumps(opts))
    post = r["posterior"]
    ar = frame_actions(lr, actions, xr.shape[0])
    ao = frame_actions(lo, actions, xo.shape[0])
    same = (ar[:, None] == ao[None, :]) & (ar[:, None] >= 0)
    fig, ax = plt.subplots(figsize=(8, 6), dpi=110)
    ax.imshow(np.log10(post + 1e-6), aspect="auto", origin="upper", cmap="magma",
              vmin=-6, vmax=0, interpolation="nearest")
    ax.contour(same.astype(float), levels=[0.5], colors="cyan", linewidths=0.8)
    path = r["matches"][:, 1]
    ok = path >= 0
    ax.plot(np.arange(len(path))[ok], path[ok], ".", color="lime", ms=2.5, label="off-line (Viterbi) path")
    on = r["online"]["ref_frame"]
    ok = on >= 0
    ax.plot(np.arange(len(on))[ok], on[ok], ".", color="white", ms=1.2, alpha=0.7, label="on-line filter position")
    for a_, s, e in lr:
        ax.axhline(s - 0.5, color="grey", lw=0.5)
        ax.text(-2, (s + e) / 2, a_[:18], ha="right", va="center", fontsize=6)
    acc = float(np.mean(r["online"]["action_id"][ao >= 0] == ao[ao >= 0]))
    ax.set_title(f"track ({a.descriptor}): obs {a.obs} vs ref {a.ref}; "
                 f"log10 posterior, cyan = true same-action areas\n"
                 f"on-line current-step accuracy {acc:.2f}", fontsize=9)
    ax.set_xlabel("observation frame")
    ax.set_ylabel("reference frame")
    ax.legend(loc="lower right", fontsize=7, markerscale=4)
    fig.tight_layout()
    a.out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(a.out)
    print(f"wrote {a.out} (on-line accuracy {acc:.3f})")


if __name__ == "__main__":
    main()
