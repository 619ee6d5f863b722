#!/usr/bin/env python3
"""Reliability diagrams of the step tracker's on-line confidence (docs/TRACKER.md).

For each dataset (every ordered pair, cached features, scripts/sweep_tracker.py's
scoring) and each confidence mode: accuracy of the current action per
confidence bin, the share of frames per bin, and the ECE, beside the
diagonal (perfect calibration).

    PYTHONPATH=build/python .venv/bin/python scripts/plot_reliability.py \\
        --data gestures out/gest6 /work/wt-tune/out/feat/gestures \\
        --data pskus ../shared/data/pskus /work/wt-tune/out/feat/pskus \\
        --out docs/tracker_reliability.png
"""

from __future__ import annotations

import argparse
import json
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import sweep_tracker  # noqa: E402

MODES = {"posterior (old default)": {"confidence": "posterior"},
         "posterior x agreement (default)": {"confidence": "agreement"}}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--data", nargs=3, action="append", required=True, metavar=("NAME", "DATASET", "FEATURES"))
    ap.add_argument("--descriptor", default="cnn+hofmbh")
    ap.add_argument("--out", required=True, type=pathlib.Path)
    a = ap.parse_args()
    fig, axes = plt.subplots(1, len(a.data), figsize=(5.5 * len(a.data), 5), squeeze=False)
    summary = {}
    for ax, (name, ds, feat) in zip(axes[0], a.data):
        cache = {}
        ax.plot([0, 1], [0, 1], color="0.6", lw=1, ls="--", label="perfect calibration")
        for (label, ov), colour in zip(MODES.items(), ("tab:red", "tab:blue")):
            r = sweep_tracker.evaluate(pathlib.Path(ds), pathlib.Path(feat), a.descriptor, ov, cache)
            t = [b for b in r["reliability"] if b["frames"] > 0]
            total = sum(b["frames"] for b in t)
            x = np.array([b["mean_confidence"] for b in t])
            y = np.array([b["accuracy"] for b in t])
            s = np.array([b["frames"] for b in t]) / total
            ax.plot(x, y, "o-", color=colour,
                    label=f"{label}: ECE {r['ece']:.3f}, >=0.9: {r['frames_conf_ge_0_9']:.0%} of frames, "
                          f"{r['accuracy_conf_ge_0_9']:.0%} right")
            ax.scatter(x, y, s=2000 * s, color=colour, alpha=0.25)
            summary[f"{name}/{label}"] = dict(ece=r["ece"], frames_ge_0_9=r["frames_conf_ge_0_9"],
                                             right_ge_0_9=r["accuracy_conf_ge_0_9"], reliability=t)
        ax.set_title(f"{name}: {r['pairs']} ordered pairs, on-line acc. {r['mean']['online']:.2f}")
        ax.set_xlabel("reported confidence (bin mean; disc area = share of frames)")
        ax.set_ylabel("current action right (fraction)")
        ax.set_xlim(0, 1)
        ax.set_ylim(0, 1.02)
        ax.legend(fontsize=7, loc="lower right")
        ax.grid(alpha=0.3)
    fig.tight_layout()
    a.out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(a.out, dpi=90)
    print(json.dumps({k: {kk: v[kk] for kk in ("ece", "frames_ge_0_9", "right_ge_0_9")} for k, v in summary.items()},
                     indent=1))


if __name__ == "__main__":
    sys.exit(main())
