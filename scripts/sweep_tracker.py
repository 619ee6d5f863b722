#!/usr/bin/env python3
"""Measure the step tracker (method "track") on real task datasets.

For every ordered pair (reference i, observation j, i != j) of a task
dataset, runs artis.track_sequence on cached per-frame features (HDF5 files
written by artis_features, <feat_dir>/<run>.<method>.h5) and scores:

* on-line current-step accuracy: the causal filter's current action vs the
  observation's label, over labelled frames;
* off-line frame accuracy: the action of the reference frame on the
  off-line (Viterbi) path vs the observation's label;
beside a linear time warp (obs frame j -> ref frame j (m-1)/(n-1)) and a
random alignment (uniform reference frame per observation frame, seed 0).

Descriptors: one feature method or a concatenation "cnn+fhdof" (each block
L2-normalised by the tracker, emission.blocks); with block weights
("cnn+hofmbh+hofmbh_hands:0.5", 1 where omitted) the blocks are composed as
the `stack` method stores them and the tracker gets no emission.blocks. A
"method" is the file suffix: <feat_dir>/<run>.<method>.h5. Variants of the emission are
given as JSON overlays of the matcher options' "track" group.

    PYTHONPATH=build/python .venv/bin/python scripts/sweep_tracker.py \
        --dataset ../shared/data/pskus --features out/feat/pskus \
        --descriptors cnn fhdof cnn+fhdof --out out/sweep_pskus.json

Writes one JSON with per-variant means and a reliability table (confidence
bins vs accuracy of the on-line current action); with `fixed_lag` in the
overlay also the lagged step's accuracy and the calibration of its
`lagged_confidence` (lagged_ece, lagged_frames_conf_ge_0_9,
lagged_accuracy_conf_ge_0_9, lagged_reliability).
"""

from __future__ import annotations

import argparse
import csv
import itertools
import json
import pathlib
import sys

import h5py
import numpy as np

import artis


def read_labels(path):
    with open(path) as f:
        return [(r["action"], int(r["start"]), int(r["end"])) for r in csv.DictReader(f)]


def frame_actions(labels, actions, n):
    out = np.full(n, -1, dtype=int)
    for a, s, e in labels:
        out[s : min(e, n - 1) + 1] = actions.index(a)
    return out


def load_runs(dataset: pathlib.Path):
    actions = [l.strip() for l in open(dataset / "actions.txt") if l.strip() and not l.startswith("#")]
    runs = sorted(p.stem for p in dataset.glob("*.csv") if not p.name.endswith(".align.csv"))
    return actions, runs


def block_spec(descriptor):
    """'cnn+hofmbh+cnn_hands_noflags:0.5' -> [('cnn', None), ('hofmbh', None),
    ('cnn_hands_noflags', 0.5)] (None: no weight given)."""
    out = []
    for part in descriptor.split("+"):
        name, _, w = part.partition(":")
        out.append((name, float(w) if w else None))
    return out


def features(feat_dir, run, descriptor):
    """The descriptor of one run and its block sizes for emission.blocks.

    Without weights the blocks are concatenated as stored and the tracker
    L2-normalises each (emission.blocks). With a weight on any block
    ("cnn+hofmbh+hofmbh_hands:0.5"; weight 1 where omitted) the blocks are
    composed as the `stack` method stores them (features/stacked_features.h):
    block b becomes sqrt(w_b / W) x_b / |x_b| (a zero block stays zero), and
    no emission.blocks are given (as on stored `stack` features)."""
    spec = block_spec(descriptor)
    blocks, parts = [], []
    for method, _ in spec:
        x = np.asarray(h5py.File(feat_dir / f"{run}.{method}.h5", "r")["features"], dtype=np.float32)
        parts.append(x)
        blocks.append(x.shape[1])
    n = min(p.shape[0] for p in parts)
    if all(w is None for _, w in spec):
        return np.hstack([p[:n] for p in parts]), blocks
    ws = [1.0 if w is None else w for _, w in spec]
    wsum = sum(ws)
    out = []
    for p, w in zip(parts, ws):
        p = p[:n].astype(np.float64)
        norm = np.linalg.norm(p, axis=1, keepdims=True)
        out.append(np.sqrt(w / wsum) * np.where(norm > 0, p / np.maximum(norm, 1e-30), 0.0))
    return np.hstack(out).astype(np.float32), []


def successor_actions(labels, actions, m):
    """Per reference frame: the action of the next reference segment whose
    action differs (-1 after the last): what a linear time warp announces."""
    out = np.full(m, -1, dtype=int)
    segs = sorted(labels, key=lambda s: s[1])
    for k, (a, s, e) in enumerate(segs):
        nxt = next((actions.index(b) for b, _, _ in segs[k + 1:] if b != a), -1)
        out[s : min(e, m - 1) + 1] = nxt
    return out


def reliability(conf, ok, bins=10):
    edges = np.linspace(0, 1, bins + 1)
    table = []
    for b in range(bins):
        sel = (conf >= edges[b]) & ((conf < edges[b + 1]) | (b == bins - 1))
        table.append(dict(lo=float(edges[b]), hi=float(edges[b + 1]), frames=int(sel.sum()),
                          accuracy=float(ok[sel].mean()) if sel.any() else float("nan"),
                          mean_confidence=float(conf[sel].mean()) if sel.any() else float("nan")))
    ece = float(sum(t["frames"] * abs(t["accuracy"] - t["mean_confidence"]) for t in table if t["frames"]) / len(conf))
    hi = conf >= 0.9
    return table, ece, float(hi.mean()), float(ok[hi].mean()) if hi.any() else float("nan")


def evaluate(dataset, feat_dir, descriptor, overlay, cache, bins=10, keep_frames=False, transform=None):
    actions, runs = load_runs(dataset)
    data = {}
    for r in runs:
        if r not in cache:
            cache[r] = {}
        if descriptor not in cache[r]:
            cache[r][descriptor] = features(feat_dir, r, descriptor)
        x, blocks = cache[r][descriptor]
        labels = read_labels(dataset / f"{r}.csv")
        data[r] = (x, blocks, labels, frame_actions(labels, actions, x.shape[0]))
    rng = np.random.default_rng(0)
    rows = []
    conf_all, ok_all = [], []
    lag_conf_all, lag_ok_all = [], []
    frames = []
    for i, j in itertools.permutations(runs, 2):
        xr, blocks, lr, ar = data[i]
        xo, _, lo, ao = data[j]
        if transform is not None:
            # An experiment's map of both runs fitted on the reference and its
            # labels alone (scripts/discriminative_probe.py).
            xr, xo, blocks = transform(xr, blocks, lr, actions, xo)
        track = dict(overlay)
        em = dict(track.get("emission", {}))
        if len(blocks) > 1:
            em["blocks"] = blocks
        track["emission"] = em
        res = artis.track_sequence(xr, xo, lr, actions, json.dumps({"track": track}))
        on = res["online"]
        lab = ao >= 0
        cur = on["action_id"]
        online_acc = float(np.mean(cur[lab] == ao[lab]))
        m = res["matches"]
        ref = m[:, 1].astype(int)
        off = np.where(ref >= 0, ar[np.clip(ref, 0, len(ar) - 1)], -1)
        offline_acc = float(np.mean(off[lab] == ao[lab]))
        n, mm = xo.shape[0], xr.shape[0]
        lin = np.round(np.arange(n) * (mm - 1) / max(n - 1, 1)).astype(int)
        linear_acc = float(np.mean(ar[lin][lab] == ao[lab]))
        rnd = rng.integers(0, mm, size=n)
        random_acc = float(np.mean(ar[rnd][lab] == ao[lab]))
        # Next action announced on the frame before each transition; the
        # linear warp announces the reference successor of its frame's
        # segment, random a uniform action (seed 0).
        trans = [t for t in range(1, n) if ao[t] >= 0 and ao[t - 1] >= 0 and ao[t] != ao[t - 1]]
        ann = [int(on["next_action_id"][t - 1] == ao[t]) for t in trans]
        succ = successor_actions(lr, actions, mm)
        ann_lin = [int(succ[lin[t - 1]] == ao[t]) for t in trans]
        ann_rnd = [int(rng.integers(0, len(actions)) == ao[t]) for t in trans]
        nanmean = lambda v: float(np.mean(v)) if v else float("nan")  # noqa: E731
        row = dict(ref=i, obs=j, online=online_acc, offline=offline_acc, linear=linear_acc,
                   random=random_acc, next_announced=nanmean(ann), next_linear=nanmean(ann_lin),
                   next_random=nanmean(ann_rnd), transitions=len(trans), announced=int(sum(ann)))
        lag = int(track.get("fixed_lag", 0))
        if lag > 0 and "lagged_action_id" in on:
            # Fixed-lag output: the estimate of frame t - lag reported at
            # frame t; scored on the frames that get one (all but the last
            # `lag`), beside the causal filter on the same frames.
            f = np.arange(n - lag)
            sel = lab[f]
            row["lagged"] = float(np.mean(on["lagged_action_id"][f + lag][sel] == ao[f][sel]))
            row["online_same_frames"] = float(np.mean(cur[f][sel] == ao[f][sel]))
            if "lagged_confidence" in on:
                lag_conf_all.append(np.asarray(on["lagged_confidence"])[f + lag][sel])
                lag_ok_all.append(on["lagged_action_id"][f + lag][sel] == ao[f][sel])
        rows.append(row)
        if keep_frames:
            frames.append(dict(ref=i, obs=j, truth=ao, online={k: np.asarray(v) for k, v in on.items()},
                               trans=trans))
        conf_all.append(on["confidence"][lab])
        ok_all.append(cur[lab] == ao[lab])
    conf = np.concatenate(conf_all)
    ok = np.concatenate(ok_all)
    table, ece, frac_hi, right_hi = reliability(conf, ok, bins)
    keys = ["online", "offline", "linear", "random", "next_announced", "next_linear", "next_random"]
    keys += [k for k in ("lagged", "online_same_frames") if k in rows[0]]
    mean = {k: float(np.nanmean([r[k] for r in rows])) for k in keys}
    # Pooled over transitions (every transition counts once).
    mean["next_pooled"] = float(sum(r["announced"] for r in rows) / max(1, sum(r["transitions"] for r in rows)))
    out = dict(descriptor=descriptor, overlay=overlay, pairs=len(rows), mean=mean, ece=ece,
               frames_conf_ge_0_9=frac_hi, accuracy_conf_ge_0_9=right_hi, reliability=table, rows=rows)
    if lag_conf_all:
        # The lagged step's calibration (lagged_confidence, the value to act
        # on), pooled over the frames that get a lagged estimate.
        lt, le, lf, lr = reliability(np.concatenate(lag_conf_all), np.concatenate(lag_ok_all), bins)
        out.update(lagged_ece=le, lagged_frames_conf_ge_0_9=lf, lagged_accuracy_conf_ge_0_9=lr,
                   lagged_reliability=lt)
    if keep_frames:
        out["frames"] = frames
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--dataset", required=True, type=pathlib.Path)
    ap.add_argument("--features", required=True, type=pathlib.Path)
    ap.add_argument("--descriptors", nargs="+", default=["cnn"])
    ap.add_argument("--variants", default="{\"default\": {}}",
                    help="JSON object name -> overlay of the 'track' options")
    ap.add_argument("--out", required=True, type=pathlib.Path)
    a = ap.parse_args()
    variants = json.loads(a.variants)
    cache = {}
    results = []
    for d in a.descriptors:
        for name, ov in variants.items():
            r = evaluate(a.dataset, a.features, d, ov, cache)
            r["variant"] = name
            results.append(r)
            mm = r["mean"]
            print(f"{d:20s} {name:24s} online {mm['online']:.3f} offline {mm['offline']:.3f} "
                  f"next {mm['next_announced']:.3f} (linear {mm['next_linear']:.3f}, random {mm['next_random']:.3f}) linear {mm['linear']:.3f} random {mm['random']:.3f} "
                  f"ece {r['ece']:.3f} conf>=0.9: {r['frames_conf_ge_0_9']:.2f} of frames, "
                  f"{r['accuracy_conf_ge_0_9']:.3f} right"
                  + (f"; lagged {mm['lagged']:.3f}, lagged_confidence>=0.9: {r['lagged_frames_conf_ge_0_9']:.2f} of frames, "
                     f"{r['lagged_accuracy_conf_ge_0_9']:.3f} right" if "lagged_ece" in r else ""), flush=True)
    a.out.parent.mkdir(parents=True, exist_ok=True)
    a.out.write_text(json.dumps(results, indent=1))


if __name__ == "__main__":
    sys.exit(main())
