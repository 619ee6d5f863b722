#!/usr/bin/env python3
"""Step retrieval across persons with per-frame features (docs/HANDS.md).

For every ordered pair (reference run, observed run) of a task dataset
(run_<id>.mp4 + run_<id>.csv), each observed frame takes the step label of
its nearest reference frame (cosine similarity of features z-scored with the
reference run's per-dimension mean and standard deviation; no parameter is
tuned). Reported beside the linear time warp (observed frame i -> reference
frame i * (n_ref - 1) / (n_obs - 1)) and the expected accuracy of a random
reference frame. Frame accuracy = fraction of observed frames whose label is
right; mean over pairs.

  scripts/eval_hands_nn.py DATASET --out OUT [--methods hands,seqslam,cnn]

Features are extracted with build/bin/artis_features --method M (cached in
OUT/<method>/<run>.h5), or read from --precomputed DIR/<run>.<method>.h5
where that file exists (feature files of artis_features).
"""

import argparse
import csv
import subprocess
import sys
from pathlib import Path

import h5py
import numpy as np

ROOT = Path(__file__).resolve().parent.parent


def labels(csv_path, n):
    lab = np.full(n, "", dtype=object)
    with open(csv_path) as f:
        for row in csv.DictReader(f):
            lab[int(row["start"]) : int(row["end"]) + 1] = row["action"]
    return lab


def extract(video, method, out):
    if out.exists():
        return
    out.parent.mkdir(parents=True, exist_ok=True)
    cmd = [str(ROOT / "build/bin/artis_features"), str(video), "--method", method, "-o", str(out), "--no-progress"]
    subprocess.run(cmd, check=True)


def load(path):
    with h5py.File(path, "r") as f:
        return np.asarray(f["features"], dtype=np.float64)


def nn_labels(ref, obs, ref_lab):
    mu = ref.mean(0)
    sd = ref.std(0)
    sd[sd < 1e-6] = 1.0
    r = (ref - mu) / sd
    o = (obs - mu) / sd
    r /= np.maximum(np.linalg.norm(r, axis=1, keepdims=True), 1e-9)
    o /= np.maximum(np.linalg.norm(o, axis=1, keepdims=True), 1e-9)
    return ref_lab[np.argmax(o @ r.T, axis=1)]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("dataset", type=Path)
    ap.add_argument("--out", type=Path, required=True)
    ap.add_argument("--methods", default="hands,seqslam,cnn")
    ap.add_argument("--precomputed", type=Path, help="folder of <run>.<method>.h5 feature files")
    args = ap.parse_args()
    # Runs: <run>.csv labels beside a video <run>.mp4 or a clip list <run>.txt.
    runs = sorted(p.with_suffix("") for p in args.dataset.glob("*.csv"))
    source = {r.name: next(r.with_suffix(e) for e in (".mp4", ".avi", ".txt") if r.with_suffix(e).exists()) for r in runs}
    methods = args.methods.split(",")
    feats = {}
    for m in methods:
        for r in runs:
            h5 = args.out / m / (r.name + ".h5")
            pre = args.precomputed / f"{r.name}.{m}.h5" if args.precomputed else None
            if pre is not None and pre.exists():
                h5 = pre
            else:
                extract(source[r.name], m, h5)
            feats[(m, r.name)] = load(h5)
    labs = {r.name: labels(r.with_suffix(".csv"), len(feats[(methods[0], r.name)])) for r in runs}
    acc = {m: [] for m in methods + ["linear", "random"]}
    # The same, on the observed frames where the hand tracker found a hand.
    sub = {m: [] for m in methods + ["linear"]}
    for ref in runs:
        for obs in runs:
            if ref == obs:
                continue
            rl, ol = labs[ref.name], labs[obs.name]
            mask = None
            if "hands" in methods:
                h = feats[("hands", obs.name)]
                mask = (h[:, 0] + h[:, 64]) > 0
            for m in methods:
                pred = nn_labels(feats[(m, ref.name)], feats[(m, obs.name)], rl)
                acc[m].append(float(np.mean(pred == ol)))
                if mask is not None and mask.any():
                    sub[m].append(float(np.mean(pred[mask] == ol[mask])))
            idx = np.round(np.arange(len(ol)) * (len(rl) - 1) / max(len(ol) - 1, 1)).astype(int)
            acc["linear"].append(float(np.mean(rl[idx] == ol)))
            if mask is not None and mask.any():
                sub["linear"].append(float(np.mean(rl[idx][mask] == ol[mask])))
            acc["random"].append(float(sum(np.mean(rl == a) * np.mean(ol == a) for a in set(ol))))
    n = len(acc["linear"])
    if "hands" in methods:
        rates = [float(np.mean((feats[("hands", r.name)][:, 0] + feats[("hands", r.name)][:, 64]) > 0)) for r in runs]
        two = [float(np.mean(feats[("hands", r.name)][:, 128] > 0)) for r in runs]
        print(f"frames with >= 1 hand: mean {np.mean(rates):.3f} (runs {min(rates):.2f}-{max(rates):.2f}); "
              f"with 2 hands: mean {np.mean(two):.3f}")
    print(f"{args.dataset.name}: {len(runs)} runs, {n} ordered pairs; frame accuracy, mean (std) over pairs")
    for k, v in acc.items():
        label = f"nearest neighbour, {k} features" if k in methods else {"linear": "linear time warp", "random": "random reference frame (expected)"}[k]
        print(f"| {label} | {np.mean(v):.3f} ({np.std(v):.3f}) |")
    if "hands" in methods:
        print("only the observed frames with a hand found:")
        for k, v in sub.items():
            label = f"nearest neighbour, {k} features" if k in methods else "linear time warp"
            print(f"| {label} | {np.mean(v):.3f} ({np.std(v):.3f}) |")
    with open(args.out / "nn_accuracy.csv", "w") as f:
        f.write("method,mean,std,pairs\n")
        for k, v in acc.items():
            f.write(f"{k},{np.mean(v):.4f},{np.std(v):.4f},{n}\n")


if __name__ == "__main__":
    sys.exit(main())
