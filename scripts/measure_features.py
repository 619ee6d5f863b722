#!/usr/bin/env python3
"""Measures which per-frame features separate task steps across persons
(issue 15 item 4): for each feature (cnn, fhdof, seqslam, hofmbh and
combinations through the "stack" method's block normalisation) and each
scorer, the current-step accuracy and the class-coverage F1 at the fixed
threshold 0.5, mean over every ordered pair of runs of a dataset, beside the
linear time warp and a random alignment.

    PYTHONPATH=build/python .venv/bin/python scripts/measure_features.py \
        [--out out/features] [--datasets pskus,gestures,synthetic] \
        [--markdown docs/features_table.md]

Datasets: ../shared/data/pskus (13 real runs, 156 ordered pairs),
../shared/data/gestures as a task dataset (scripts/make_gestures_dataset.py:
3 persons x 3 macro orders), and rendered synthetic tasks (kallax and
lack_side, 4 runs each, artis.generate_task). Missing shared data is skipped
with a message.

Scorers (nothing is tuned on any pair: every constant below was fixed before
the first run and is the same for all datasets and features):
  * seqslam: ARTiS's SeqSLAM matcher on the features (artis.match_sequences
    method "seqslam", its defaults: SAD, 1-D enhancement, centred search);
    off-line (the centred search looks ds/2 frames ahead).
  * filter: a training-free causal forward filter over reference frames:
    cosine similarity after centring both runs on the reference's mean,
    z-scored per observation frame, emission exp(KAPPA z); transition: advance
    0/1/2/3 frames with PROBS, or jump anywhere uniformly with JUMP; the
    reported reference frame is the filtered posterior's argmax (on-line).
  * nn: nearest-neighbour step retrieval, the reference frame of highest
    centred cosine per observation frame (no temporal model).
  * the tracker "track" (issue 11) where it is registered (not yet on main
    when this was run: then omitted).
Baselines: linear time warp (obs frame j -> ref frame round(j (m-1)/(n-1)))
and a random alignment (a uniformly random reference frame per observation
frame, seed 0).

Current-step accuracy: the fraction of labelled observation frames whose
matched reference frame carries the same action (no match = wrong).
Class-coverage F1: artis.evaluate_class_coverage(...).at_fixed.f1 (the
paper's measure at the fixed threshold 0.5).
"""
from __future__ import annotations

import argparse
import itertools
import json
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

import artis

ROOT = Path(__file__).resolve().parents[1]
SHARED = ROOT.parent / "shared" / "data"

# Forward-filter constants, fixed a priori (not tuned on any pair).
KAPPA = 2.0
PROBS = np.array([0.25, 0.35, 0.2, 0.1])  # advance 0, 1, 2, 3 frames
JUMP = 0.1  # total probability of a uniform jump

# Base features: name -> (method, options).
BASE = {
    "cnn": ("cnn", {}),
    "fhdof": ("fhdof", {}),
    "seqslam": ("seqslam", {}),
    "hofmbh": ("hofmbh", {}),
    "hofmbh-t1": ("hofmbh", {"temporal_cells": 1, "frames_per_cell": 1}),
    # HOF/MBH in the left/right hand boxes (hands module).
    "hofmbh_hands": ("hofmbh_hands", {}),
}
# Stacks (equal weights), composed from the cached blocks exactly as the
# "stack" method does (checked against it on one run below).
STACKS = {
    "cnn+hofmbh": ["cnn", "hofmbh"],
    "cnn+fhdof": ["cnn", "fhdof"],
    "fhdof+hofmbh": ["fhdof", "hofmbh"],
    "cnn+fhdof+hofmbh": ["cnn", "fhdof", "hofmbh"],
    "cnn+seqslam+fhdof+hofmbh": ["cnn", "seqslam", "fhdof", "hofmbh"],
    "hofmbh+hofmbh_hands": ["hofmbh", "hofmbh_hands"],
    "cnn+hofmbh_hands": ["cnn", "hofmbh_hands"],
}


def normalize_block(x: np.ndarray, weight: float) -> np.ndarray:
    n = np.linalg.norm(x, axis=1, keepdims=True)
    return np.where(n > 0, x * np.sqrt(weight) / np.maximum(n, 1e-30), 0.0)


def stack(blocks: list[np.ndarray]) -> np.ndarray:
    w = 1.0 / len(blocks)
    return np.hstack([normalize_block(b.astype(np.float64), w) for b in blocks]).astype(np.float32)


# ---------------------------------------------------------------- datasets


def pskus_runs():
    folder = SHARED / "pskus"
    if not folder.exists():
        print(f"skip pskus: {folder} absent", file=sys.stderr)
        return None
    return artis.load_task(str(folder))


def gestures_runs(out: Path):
    clips = SHARED / "gestures"
    if not clips.exists():
        print(f"skip gestures: {clips} absent", file=sys.stderr)
        return None
    folder = out / "datasets" / "gestures"
    if not (folder / "actions.txt").exists():
        subprocess.run([sys.executable, str(ROOT / "scripts" / "make_gestures_dataset.py"),
                        "--out", str(out / "datasets")], check=True)
    return artis.load_task(str(folder))


def synthetic_runs(out: Path, task: str, runs: int):
    folder = out / "synthetic" / task
    if not (folder / f"run{runs - 1:02d}.csv").exists():
        artis.generate_task(task=task, runs=runs, size=(320, 180), seed=7,
                            out_dir=str(out / "synthetic"), min_step_frames=40,
                            max_step_frames=80)
    return artis.load_task(str(folder))


# ---------------------------------------------------------------- scorers


def centred_cosine(ref: np.ndarray, obs: np.ndarray) -> np.ndarray:
    mu = ref.mean(axis=0, keepdims=True)
    r = ref - mu
    o = obs - mu
    r /= np.maximum(np.linalg.norm(r, axis=1, keepdims=True), 1e-12)
    o /= np.maximum(np.linalg.norm(o, axis=1, keepdims=True), 1e-12)
    return r @ o.T  # m x n


def forward_filter(sim: np.ndarray) -> np.ndarray:
    m, n = sim.shape
    z = (sim - sim.mean(axis=0, keepdims=True)) / np.maximum(sim.std(axis=0, keepdims=True), 1e-9)
    emis = np.exp(KAPPA * (z - z.max(axis=0, keepdims=True)))
    probs = PROBS / PROBS.sum() * (1.0 - JUMP)
    post = np.full(m, 1.0 / m)
    out = np.empty(n, dtype=np.int64)
    for j in range(n):
        if j > 0:
            prior = np.zeros(m)
            for k, p in enumerate(probs):
                if k == 0:
                    prior += p * post
                else:
                    prior[k:] += p * post[:-k]
                    prior[-1] += p * post[-k:].sum()  # stay at the end
            prior += JUMP / m
        else:
            prior = np.full(m, 1.0 / m)
        post = prior * emis[:, j]
        post /= post.sum()
        out[j] = int(np.argmax(post))
    return out


def matches_from_frames(ref_frames: np.ndarray) -> np.ndarray:
    n = len(ref_frames)
    mt = np.zeros((n, 4), dtype=np.float64)
    mt[:, 0] = np.arange(n)
    mt[:, 1] = ref_frames
    return mt


def score(matches: np.ndarray, ref_ids: np.ndarray, obs_ids: np.ndarray,
          ref_labels, obs_labels) -> tuple[float, float]:
    n = len(obs_ids)
    ref_of = np.full(n, -1, dtype=np.int64)
    for row in matches:
        j, i = int(row[0]), int(row[1])
        if 0 <= j < n:
            ref_of[j] = i
    labelled = obs_ids >= 0
    ok = (ref_of >= 0) & (ref_of < len(ref_ids))
    pred = np.where(ok, ref_ids[np.clip(ref_of, 0, len(ref_ids) - 1)], -2)
    acc = float(np.mean(pred[labelled] == obs_ids[labelled])) if labelled.any() else float("nan")
    cov = artis.evaluate_class_coverage(matches, ref_labels, obs_labels)
    return acc, float(cov.at_fixed.f1)


# ---------------------------------------------------------------- main


def features_of(task: dict, cache: Path, names: list[str], stride: int = 1) -> dict:
    feats = {}
    for name in names:
        method, opts = BASE[name]
        t0 = time.time()
        feats[name] = {}
        for run in task["runs"]:
            d, _ = artis.extract_features(run["video"], method, cache_dir=str(cache),
                                          stride=stride, **opts)
            feats[name][run["name"]] = d
        print(f"  {task['name']}: {name} features {time.time() - t0:.1f} s", file=sys.stderr)
    return feats


def check_stack_equals_method(task: dict, cache: Path, feats: dict, stride: int = 1) -> None:
    run = task["runs"][0]
    d, meta = artis.extract_features(run["video"], "stack", methods=["cnn", "hofmbh"],
                                     cache_dir=str(cache), stride=stride)
    mine = stack([feats["cnn"][run["name"]], feats["hofmbh"][run["name"]]])
    err = float(np.abs(d - mine).max())
    print(f"  stack method vs composed blocks on {run['name']}: max |diff| = {err:.2e}; "
          f"layout {json.dumps(meta['options']['blocks'])}", file=sys.stderr)
    assert err < 1e-4, err


def evaluate(task: dict, feats: dict, scorers: list[str], rows: dict, dataset: str,
             stride: int = 1) -> None:
    actions = task["actions"]
    runs = task["runs"]
    names = list(feats.keys())
    ids = {}
    for r in runs:
        n = feats[names[0]][r["name"]].shape[0]
        if stride == 1:
            ids[r["name"]] = artis.frame_actions(r["labels_path"], actions, n)
        else:
            full = artis.frame_actions(r["labels_path"], actions, n * stride + stride)
            ids[r["name"]] = np.ascontiguousarray(full[::stride][:n]).astype(np.int32)
            # Per-frame ids of the kept frames stand in for the segments.
            r["labels"] = ids[r["name"]]
    rng = np.random.default_rng(0)
    for ref, obs in itertools.permutations(runs, 2):
        rn, on = ref["name"], obs["name"]
        m, n = len(ids[rn]), len(ids[on])
        rl, ol = ref["labels"], obs["labels"]
        # Baselines.
        diag = np.rint(np.arange(n) * (m - 1) / max(n - 1, 1)).astype(np.int64)
        rows.setdefault((dataset, "linear time warp", "-"), []).append(
            score(matches_from_frames(diag), ids[rn], ids[on], rl, ol))
        rand = rng.integers(0, m, size=n)
        rows.setdefault((dataset, "random", "-"), []).append(
            score(matches_from_frames(rand), ids[rn], ids[on], rl, ol))
        for name in names:
            R = feats[name][rn].astype(np.float32)
            O = feats[name][on].astype(np.float32)
            if "seqslam" in scorers:
                res = artis.match_sequences(R, O, method="seqslam")
                rows.setdefault((dataset, name, "seqslam"), []).append(
                    score(res["matches"], ids[rn], ids[on], rl, ol))
            sim = None
            if "filter" in scorers or "nn" in scorers:
                sim = centred_cosine(R.astype(np.float64), O.astype(np.float64))
            if "filter" in scorers:
                rows.setdefault((dataset, name, "filter"), []).append(
                    score(matches_from_frames(forward_filter(sim)), ids[rn], ids[on], rl, ol))
            if "nn" in scorers:
                rows.setdefault((dataset, name, "nn"), []).append(
                    score(matches_from_frames(np.argmax(sim, axis=0)), ids[rn], ids[on], rl, ol))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--out", default=str(ROOT / "out" / "features"))
    ap.add_argument("--datasets", default="pskus,gestures,synthetic")
    ap.add_argument("--features", default=",".join(list(BASE) + list(STACKS)))
    ap.add_argument("--scorers", default="seqslam,filter,nn")
    ap.add_argument("--synthetic-tasks", default="kallax,lack_side")
    ap.add_argument("--synthetic-runs", type=int, default=4)
    ap.add_argument("--synthetic-stride", type=int, default=1,
                    help="every k-th frame of the synthetic runs (flow over k frames)")
    ap.add_argument("--markdown", default="")
    ap.add_argument("--json", default="")
    ap.add_argument("--merge", default="",
                    help="comma-separated --json outputs of earlier runs: print their joint "
                         "table (e.g. runs split by --features) and exit")
    args = ap.parse_args()
    if args.merge:
        summary = {}
        for f in args.merge.split(","):
            summary.update(json.loads(Path(f).read_text()))
        table = markdown_table(summary)
        print(table)
        if args.markdown:
            Path(args.markdown).write_text(table + "\n")
        return
    out = Path(args.out)
    cache = out / "cache"
    cache.mkdir(parents=True, exist_ok=True)
    wanted = args.features.split(",")
    base_needed = sorted({b for f in wanted for b in (STACKS.get(f) or [f])},
                         key=list(BASE).index)
    scorers = args.scorers.split(",")
    tasks = []
    for ds in args.datasets.split(","):
        if ds == "pskus":
            t = pskus_runs()
            if t:
                tasks.append(("pskus", t))
        elif ds == "gestures":
            t = gestures_runs(out)
            if t:
                tasks.append(("gestures", t))
        elif ds == "synthetic":
            for task in args.synthetic_tasks.split(","):
                tasks.append((f"synthetic/{task}",
                              synthetic_runs(out, task, args.synthetic_runs)))
        else:
            raise SystemExit(f"unknown dataset {ds}")
    rows: dict = {}
    checked = False
    for dataset, task in tasks:
        stride = args.synthetic_stride if dataset.startswith("synthetic") else 1
        base = features_of(task, cache, base_needed, stride)
        if not checked and "cnn" in base and "hofmbh" in base:
            check_stack_equals_method(task, cache, base, stride)
            checked = True
        feats = {}
        for f in wanted:
            if f in STACKS:
                feats[f] = {r: stack([base[b][r] for b in STACKS[f]]) for r in base[STACKS[f][0]]}
            else:
                feats[f] = base[f]
        t0 = time.time()
        evaluate(task, feats, scorers, rows, dataset, stride)
        print(f"  {dataset}: scored in {time.time() - t0:.1f} s", file=sys.stderr)

    summary = {}
    for (d, feat, sc), v in rows.items():
        summary[f"{d}|{feat}|{sc}"] = {"accuracy": float(np.nanmean([x[0] for x in v])),
                                       "f1": float(np.nanmean([x[1] for x in v])),
                                       "pairs": len(v)}
    table = markdown_table(summary)
    print(table)
    if args.markdown:
        Path(args.markdown).write_text(table + "\n")
    if args.json:
        Path(args.json).write_text(json.dumps(summary, indent=1))


def markdown_table(summary: dict) -> str:
    """One row per (feature, scorer), one column per dataset: acc / F1."""
    datasets, keys = [], []
    for k in summary:
        d, feat, sc = k.split("|")
        if d not in datasets:
            datasets.append(d)
        if (feat, sc) not in keys:
            keys.append((feat, sc))
    pairs = {d: max(v["pairs"] for k, v in summary.items() if k.split("|")[0] == d)
             for d in datasets}
    names = list(BASE) + list(STACKS)
    order = {"linear time warp": -2, "random": -1}
    keys.sort(key=lambda k: (order.get(k[0], 0), {"-": 0, "seqslam": 1, "filter": 2, "nn": 3}[k[1]],
                             names.index(k[0]) if k[0] in names else -1))
    lines = ["| feature | scorer | " + " | ".join(
        f"{d} ({pairs[d]} pairs): step acc / F1" for d in datasets) + " |",
        "|---|---|" + "---|" * len(datasets)]
    for feat, sc in keys:
        cells = []
        for d in datasets:
            v = summary.get(f"{d}|{feat}|{sc}")
            cells.append("–" if v is None else f"{v['accuracy']:.3f} / {v['f1']:.3f}")
        lines.append(f"| {feat} | {sc} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


if __name__ == "__main__":
    main()
