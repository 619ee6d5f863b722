#!/usr/bin/env python3
"""Hand-region descriptors as step-tracker blocks, leave one dataset out
(docs/HANDS.md, "Hand-region CNN features").

For each descriptor (a feature method or a "+"-stack of cached blocks, each
block L2-normalised with equal weights as the "stack" method does) and each of
two task datasets, over every ordered pair of runs (reference i, observation
j != i):

* nn: nearest-reference-frame action accuracy: each labelled observation
  frame takes the action of the reference frame of highest cosine similarity
  after centring both on the reference's mean (measure_features.py's
  centred_cosine; no temporal model);
* track: the step tracker with its defaults (artis.track_sequence; on-line
  current-step accuracy and off-line Viterbi frame accuracy, exactly as
  scripts/sweep_tracker.py scores them);
beside the linear time warp and a random alignment (seed 0) at the same
frames. Then the leave-one-dataset-out choice: the descriptor with the best
on-line accuracy on one dataset is scored on the other, both directions.
Also the share of frames with >= 1 and 2 hands found (descriptors whose
first values are hand-slot flags: hands, cnn_hands*).

    PYTHONPATH=build/python .venv/bin/python scripts/eval_hand_crops.py \
        --dataset pskus=../shared/data/pskus --features pskus=out/feat/pskus \
        --dataset gestures=out/datasets/gestures --features gestures=out/feat/gestures \
        --descriptors cnn cnn_hands cnn+hofmbh cnn+hofmbh+cnn_hands \
        --out out/hand_crops.json

Feature files: <features>/<run>.<method>.h5 (artis_features output).
Nothing is tuned: the tracker runs with its defaults on every descriptor.
"""

from __future__ import annotations

import argparse
import itertools
import json
import pathlib
import sys

import h5py
import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import sweep_tracker  # noqa: E402  (load_runs, read_labels, frame_actions, evaluate)


def block(x: np.ndarray, weight: float) -> np.ndarray:
    n = np.linalg.norm(x, axis=1, keepdims=True)
    return np.where(n > 0, x * np.sqrt(weight) / np.maximum(n, 1e-30), 0.0)


def stacked(feat_dir: pathlib.Path, run: str, descriptor: str) -> np.ndarray:
    parts = [np.asarray(h5py.File(feat_dir / f"{run}.{m}.h5", "r")["features"], dtype=np.float64)
             for m in descriptor.split("+")]
    n = min(p.shape[0] for p in parts)
    if len(parts) == 1:
        return parts[0]  # one method: its features as stored
    w = 1.0 / len(parts)
    return np.hstack([block(p[:n], w) for p in parts])


def centred_cosine(ref: np.ndarray, obs: np.ndarray) -> np.ndarray:
    mu = ref.mean(axis=0, keepdims=True)
    r = ref - mu
    o = obs - mu
    r /= np.maximum(np.linalg.norm(r, axis=1, keepdims=True), 1e-12)
    o /= np.maximum(np.linalg.norm(o, axis=1, keepdims=True), 1e-12)
    return r @ o.T


def nn_accuracy(dataset: pathlib.Path, feat_dir: pathlib.Path, descriptor: str) -> dict:
    actions, runs = sweep_tracker.load_runs(dataset)
    data = {}
    for r in runs:
        x = stacked(feat_dir, r, descriptor)
        labels = sweep_tracker.read_labels(dataset / f"{r}.csv")
        data[r] = (x, sweep_tracker.frame_actions(labels, actions, x.shape[0]))
    acc = []
    for i, j in itertools.permutations(runs, 2):
        xr, ar = data[i]
        xo, ao = data[j]
        best = np.argmax(centred_cosine(xr, xo), axis=0)
        lab = ao >= 0
        acc.append(float(np.mean(ar[best][lab] == ao[lab])))
    return dict(nn=float(np.mean(acc)), nn_std=float(np.std(acc)), pairs=len(acc))


def hands_found(dataset: pathlib.Path, feat_dir: pathlib.Path, method: str):
    _, runs = sweep_tracker.load_runs(dataset)
    flags = []
    for r in runs:
        x = np.asarray(h5py.File(feat_dir / f"{r}.{method}.h5", "r")["features"])
        if method == "hands":
            flags.append(np.stack([x[:, 0] > 0, x[:, 64] > 0], axis=1))
        else:
            flags.append(x[:, :2] > 0)
    k = np.concatenate(flags).sum(axis=1)
    per_run = [float(f.any(axis=1).mean()) for f in flags]
    return dict(one=float(np.mean(k >= 1)), two=float(np.mean(k == 2)),
                run_min=min(per_run), run_max=max(per_run), frames=int(len(k)))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--dataset", action="append", required=True, help="NAME=FOLDER")
    ap.add_argument("--features", action="append", required=True, help="NAME=FOLDER")
    ap.add_argument("--descriptors", nargs="+", required=True)
    ap.add_argument("--hand-methods", nargs="*", default=[])
    ap.add_argument("--out", required=True, type=pathlib.Path)
    a = ap.parse_args()
    datasets = dict(s.split("=", 1) for s in a.dataset)
    feats = dict(s.split("=", 1) for s in a.features)
    results = {}
    for name, folder in datasets.items():
        ds, fd = pathlib.Path(folder), pathlib.Path(feats[name])
        results[name] = {"descriptors": {}, "hands_found": {}}
        for m in a.hand_methods:
            h = hands_found(ds, fd, m)
            results[name]["hands_found"][m] = h
            print(f"{name:9s} {m:22s} frames with >=1 hand {h['one']:.3f} (runs {h['run_min']:.2f}-"
                  f"{h['run_max']:.2f}), with 2 {h['two']:.3f}, {h['frames']} frames", flush=True)
        cache = {}
        for d in a.descriptors:
            nn = nn_accuracy(ds, fd, d)
            # The tracker on the stacked blocks (already block-normalised, so
            # no emission.blocks: as the stored "stack" method).
            cache_key = "stacked:" + d
            for r in sweep_tracker.load_runs(ds)[1]:
                cache.setdefault(r, {})[cache_key] = (stacked(fd, r, d).astype(np.float32), [0])
            tr = sweep_tracker.evaluate(ds, fd, cache_key, {}, cache)
            row = dict(nn=nn["nn"], nn_std=nn["nn_std"], pairs=nn["pairs"], **tr["mean"],
                       frames_conf_ge_0_9=tr["frames_conf_ge_0_9"],
                       accuracy_conf_ge_0_9=tr["accuracy_conf_ge_0_9"])
            results[name]["descriptors"][d] = row
            print(f"{name:9s} {d:28s} nn {row['nn']:.3f} track on-line {row['online']:.3f} off-line "
                  f"{row['offline']:.3f} next {row['next_announced']:.3f} | linear {row['linear']:.3f} "
                  f"random {row['random']:.3f} ({row['pairs']} pairs)", flush=True)
    names = list(datasets)
    if len(names) == 2:
        lodo = []
        for pick, score in (names, names[::-1]):
            rows = results[pick]["descriptors"]
            best = max(rows, key=lambda d: rows[d]["online"])
            s = results[score]["descriptors"][best]
            lodo.append(dict(chosen_on=pick, choice=best, there=rows[best]["online"], scored_on=score,
                             online=s["online"], offline=s["offline"], nn=s["nn"],
                             linear=s["linear"], random=s["random"]))
            print(f"LODO: chosen on {pick} -> {best} ({rows[best]['online']:.3f}); on {score}: on-line "
                  f"{s['online']:.3f} off-line {s['offline']:.3f} (linear {s['linear']:.3f}, random "
                  f"{s['random']:.3f})", flush=True)
        results["lodo"] = lodo
    a.out.parent.mkdir(parents=True, exist_ok=True)
    a.out.write_text(json.dumps(results, indent=1))


if __name__ == "__main__":
    sys.exit(main())
