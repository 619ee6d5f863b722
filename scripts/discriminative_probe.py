#!/usr/bin/env python3
"""One-shot discriminative maps fitted on the reference and its labels alone.

The tracker's emission is the cosine of an observation frame with every
reference frame. This probe measures whether a linear map fitted on the
reference run alone (its frames and its segment labels: what the tracker has
at run time) and applied to both runs separates the steps across persons
better:

* ``whiten``: within-class shrinkage whitening, x -> S_w(g)^(-1/2) x with
  S_w(g) = (1 - g) S_w + g tr(S_w)/d I (S_w: the scatter of the reference's
  labelled frames around their segment's action mean; g = 1 is the
  identity): directions along which a step's own frames vary are damped;
* ``lda``: the same whitening followed by the projection onto the C - 1
  discriminant directions of the reference (the between-class scatter's
  eigenvectors in the whitened space), appended to the descriptor as a
  block of weight ``w`` beside the unchanged descriptor.

Two measurements per variant, every ordered pair (reference i, observation
j):

1. frame level, no model: the action of the observation frame's most similar
   reference frame (cosine after per-block L2 normalisation and centring each
   run on its own mean) and of the most similar action mean;
2. the tracker (scripts/sweep_tracker.py's evaluate, on-line current-step
   accuracy, next step announced) on the mapped descriptors, beside linear
   and random.

    PYTHONPATH=build/python .venv/bin/python scripts/discriminative_probe.py \
        --dataset /work/shared/data/pskus --features /work/feat/pskus \
        --variants identity whiten:0.5 lda:0.5:1 --out out/probe_pskus.json
"""

from __future__ import annotations

import argparse
import itertools
import json
import pathlib
import sys

import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import sweep_tracker  # noqa: E402


def block_normalise(x, blocks):
    out, s = [], 0
    for b in blocks:
        v = x[:, s : s + b]
        out.append(v / np.maximum(np.linalg.norm(v, axis=1, keepdims=True), 1e-12))
        s += b
    return np.hstack(out)


def ref_actions(labels, actions, n):
    return sweep_tracker.frame_actions(labels, actions, n)


class Map:
    """x -> the map fitted on (xr, its per-frame actions); kind identity,
    whiten (g) or lda (g, w)."""

    def __init__(self, kind, xr, ar, g=1.0, w=1.0, rank=256):
        self.kind, self.w = kind, w
        self.mu = xr.mean(axis=0)
        lab = ar >= 0
        x = xr[lab] - self.mu
        a = ar[lab]
        classes = sorted(set(a.tolist()))
        means = np.stack([x[a == c].mean(axis=0) for c in classes])
        within = x - means[np.searchsorted(classes, a)]
        d = x.shape[1]
        # S_w = within^T within / N: its eigenvectors from the thin SVD.
        _, s, vt = np.linalg.svd(within / np.sqrt(len(within)), full_matrices=False)
        r = min(rank, len(s))
        lam, self.u = s[:r] ** 2, vt[:r].T  # d x r
        tr = float((s**2).sum())
        self.c = 1.0 / np.sqrt(g * tr / d) if g > 0 else 0.0
        self.dvec = 1.0 / np.sqrt((1 - g) * lam + g * tr / d)  # r
        self.lda = None
        if kind == "lda":
            mw = self.apply_whiten(means + self.mu)
            mc = mw - mw.mean(axis=0)
            _, _, vt2 = np.linalg.svd(mc, full_matrices=False)
            self.lda = vt2[: len(classes) - 1].T  # whitened d x (C - 1)

    def apply_whiten(self, x):
        x = x - self.mu
        p = x @ self.u  # n x r
        return self.c * x + (p * (self.dvec - self.c)) @ self.u.T

    def __call__(self, x):
        if self.kind == "identity":
            return x
        y = self.apply_whiten(x)
        if self.kind == "whiten":
            return y
        z = y @ self.lda
        z /= np.maximum(np.linalg.norm(z, axis=1, keepdims=True), 1e-12)
        xn = x / np.maximum(np.linalg.norm(x, axis=1, keepdims=True), 1e-12)
        return np.hstack([xn, self.w * z])


def parse_variant(v):
    parts = v.split(":")
    kind = parts[0]
    g = float(parts[1]) if len(parts) > 1 else 1.0
    w = float(parts[2]) if len(parts) > 2 else 1.0
    return kind, g, w


def make_transform(kind, g, w):
    cache = {}

    def transform(xr, blocks, lr, actions, xo):
        key = (id(xr),)
        xrn = block_normalise(xr, blocks)
        if key not in cache:
            cache[key] = Map(kind, xrn, ref_actions(lr, actions, len(xr)), g, w)
        mp = cache[key]
        if kind == "identity":
            return xr, xo, blocks
        yr, yo = mp(xrn), mp(block_normalise(xo, blocks))
        return yr.astype(np.float32), yo.astype(np.float32), [yr.shape[1]]

    return transform


def frame_level(dataset, feat_dir, descriptor, kind, g, w):
    actions, runs = sweep_tracker.load_runs(dataset)
    data = {}
    for r in runs:
        x, blocks = sweep_tracker.features(feat_dir, r, descriptor)
        lab = sweep_tracker.read_labels(dataset / f"{r}.csv")
        data[r] = (block_normalise(x, blocks), sweep_tracker.frame_actions(lab, actions, len(x)))
    nn, ncm = [], []
    for i, j in itertools.permutations(runs, 2):
        xr, ar = data[i]
        xo, ao = data[j]
        mp = Map(kind, xr, ar, g, w)
        yr, yo = mp(xr), mp(xo)
        yr = yr - yr.mean(axis=0)
        yo = yo - yo.mean(axis=0)
        yr /= np.maximum(np.linalg.norm(yr, axis=1, keepdims=True), 1e-12)
        yo /= np.maximum(np.linalg.norm(yo, axis=1, keepdims=True), 1e-12)
        lab = ao >= 0
        s = yo @ yr.T
        best = ar[np.argmax(np.where(ar[None, :] >= 0, s, -np.inf), axis=1)]
        nn.append(float(np.mean(best[lab] == ao[lab])))
        classes = sorted(set(ar[ar >= 0].tolist()))
        means = np.stack([yr[ar == c].mean(axis=0) for c in classes])
        means /= np.maximum(np.linalg.norm(means, axis=1, keepdims=True), 1e-12)
        pick = np.asarray(classes)[np.argmax(yo @ means.T, axis=1)]
        ncm.append(float(np.mean(pick[lab] == ao[lab])))
    return float(np.mean(nn)), float(np.mean(ncm))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--dataset", required=True, type=pathlib.Path)
    ap.add_argument("--features", required=True, type=pathlib.Path)
    ap.add_argument("--descriptor", default="cnn+hofmbh")
    ap.add_argument("--variants", nargs="+", default=["identity"])
    ap.add_argument("--frame-only", action="store_true", help="the frame-level measurement only")
    ap.add_argument("--overlay", default="{}", help="JSON overlay of the 'track' options")
    ap.add_argument("--out", required=True, type=pathlib.Path)
    a = ap.parse_args()
    results = []
    cache = {}
    for v in a.variants:
        kind, g, w = parse_variant(v)
        nn, ncm = frame_level(a.dataset, a.features, a.descriptor, kind, g, w)
        row = dict(variant=v, frame_nn=nn, frame_ncm=ncm)
        if not a.frame_only:
            r = sweep_tracker.evaluate(a.dataset, a.features, a.descriptor, json.loads(a.overlay), cache,
                                       transform=make_transform(kind, g, w))
            row.update(r["mean"])
        results.append(row)
        print(json.dumps(row), flush=True)
    a.out.parent.mkdir(parents=True, exist_ok=True)
    a.out.write_text(json.dumps(results, indent=1))


if __name__ == "__main__":
    sys.exit(main())
