#!/usr/bin/env python3
"""Which pooling / layer / normalisation of the CNN separates steps across persons?

Measures variants of the tracker's CNN block (docs/FEATURES.md, "Spatial
pooling of the CNN's feature map") with the step tracker at its default
options, every ordered pair of both task datasets, the CNN variant stacked
with the cached `hofmbh` block exactly as the default `stack` features
(emission.blocks = [cnn dim, 300]: each block L2-normalised, equal weight),
beside the default stack, the linear time warp and random, and chooses leave
one dataset out (best on-line current-step accuracy on one dataset, scored on
the other).

Inputs: feature maps of the embedded EfficientNet-Lite0 at named layers, N x
C x H x W per run (HDF5 dataset "maps", written by --extract with
artis.extract_features(src, "cnn", output_layer=L)), and the cached `cnn` /
`hofmbh` features of each run (<feat>/<run>.<method>.h5).

    PYTHONPATH=build/python .venv/bin/python scripts/measure_cnn_pooling.py \\
        --extract head,b10,b15,headfull --maps out/maps
    PYTHONPATH=build/python .venv/bin/python scripts/measure_cnn_pooling.py \\
        --maps out/maps --out out/pooling.json --plot docs/cnn_pooling.png

Pooling follows deep::PoolFeatureMap (include/artis/deep/feature_map_pooling.h):
cells of a g x g grid with adaptive bounds [floor(i H / g), ceil((i + 1) H / g)),
generalised mean (p = 1: average) per cell and channel, optional signed power,
optional L2 per cell, cells concatenated.
"""

from __future__ import annotations

import argparse
import itertools
import json
import pathlib
import sys
import time

import h5py
import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import sweep_tracker  # noqa: E402

LAYERS = {"head": "/_swish_1/Clip", "headfull": "/_swish_1/Clip", "b10": "/_blocks.10/Add",
          "b15": "/_blocks.15/_project_conv/Conv", "b4": "/_blocks.4/Add"}
SHAPES = {"head": (1280, 7, 7), "headfull": (1280, 7, 7), "b10": (112, 14, 14), "b15": (320, 7, 7),
          "b4": (40, 28, 28)}


GESTURE_CLIPS = pathlib.Path("/work/wt-tune/out/real/datasets/gestures")


def sources(name, dataset):
    """Video of each run: pskus run_<id>.mp4; gestures: the clip lists (.txt) of
    scripts/make_gestures_dataset.py in GESTURE_CLIPS (--gesture-clips)."""
    if name == "pskus":
        return {p.stem: str(p) for p in sorted(dataset.glob("run_*.mp4"))}
    return {r: str(GESTURE_CLIPS / f"{r}.txt") for r in sweep_tracker.load_runs(dataset)[1]}


def extract(tags, datasets, maps_dir):
    import artis

    for tag in tags:
        for name, ds in datasets.items():
            out = maps_dir / name
            out.mkdir(parents=True, exist_ok=True)
            for run, src in sources(name, ds).items():
                f = out / f"{run}.{tag}.h5"
                if f.exists():
                    continue
                t = time.time()
                kw = {"output_layer": LAYERS[tag]}
                if tag == "headfull":
                    kw["center_crop"] = False
                x, _ = artis.extract_features(src, "cnn", **kw)
                x = x.reshape((x.shape[0],) + SHAPES[tag]).astype(np.float16)
                with h5py.File(str(f) + ".tmp", "w") as h:
                    h["maps"] = x
                pathlib.Path(str(f) + ".tmp").rename(f)
                print(tag, name, run, x.shape, f"{time.time() - t:.1f}s", flush=True)


def cell_bounds(size, g):
    return [(int(np.floor(i * size / g)), int(np.ceil((i + 1) * size / g))) for i in range(g)]


def pool(maps, grids=(1,), p=1.0, power=1.0, cell_l2=False, weights=None):
    """maps: n x C x H x W float32 -> n x (C * sum g^2)."""
    n, c, h, w = maps.shape
    x = np.maximum(maps, 0.0) if p != 1.0 else maps
    parts = []
    for g in grids:
        for (r0, r1) in cell_bounds(h, g):
            for (c0, c1) in cell_bounds(w, g):
                cell = x[:, :, r0:r1, c0:c1]
                if weights is not None:
                    wc = weights[:, None, r0:r1, c0:c1]
                    v = (cell * wc).sum(axis=(2, 3)) / np.maximum(wc.sum(axis=(2, 3)), 1e-12)
                elif np.isinf(p):
                    v = cell.max(axis=(2, 3))
                elif p == 1.0:
                    v = cell.mean(axis=(2, 3))
                else:
                    v = np.power(np.power(cell, p).mean(axis=(2, 3)), 1.0 / p)
                if power != 1.0:
                    v = np.sign(v) * np.abs(v) ** power
                if cell_l2:
                    v = v / np.maximum(np.linalg.norm(v, axis=1, keepdims=True), 1e-12)
                parts.append(v)
    return np.hstack(parts).astype(np.float32)


def motion_weights(maps):
    """Per frame, per position: |F_t - F_{t-1}| over channels (the first frame: uniform)."""
    d = np.zeros(maps.shape[:1] + maps.shape[2:], dtype=np.float32)
    d[1:] = np.linalg.norm(maps[1:] - maps[:-1], axis=1)
    d[0] = 1.0
    return d + 1e-6


def l2(x):
    return x / np.maximum(np.linalg.norm(x, axis=1, keepdims=True), 1e-12)


# name -> function(maps dict of the run) -> CNN block.
def variants():
    v = {}
    v["avg (default)"] = lambda m: pool(m["head"])
    v["max"] = lambda m: pool(m["head"], p=np.inf)
    v["gem3"] = lambda m: pool(m["head"], p=3.0)
    v["avg sqrt"] = lambda m: pool(m["head"], power=0.5)
    v["grid2"] = lambda m: pool(m["head"], grids=(2,), cell_l2=True)
    v["grid3"] = lambda m: pool(m["head"], grids=(3,), cell_l2=True)
    v["pyr1+2"] = lambda m: pool(m["head"], grids=(1, 2), cell_l2=True)
    v["grid2 sqrt"] = lambda m: pool(m["head"], grids=(2,), power=0.5, cell_l2=True)
    v["grid2 gem3"] = lambda m: pool(m["head"], grids=(2,), p=3.0, cell_l2=True)
    v["grid4"] = lambda m: pool(m["head"], grids=(4,), cell_l2=True)
    v["grid2, no cell L2"] = lambda m: pool(m["head"], grids=(2,))
    v["motion-weighted"] = lambda m: pool(m["head"], weights=motion_weights(m["head"]))
    v["avg + motion-weighted"] = lambda m: np.hstack([l2(pool(m["head"])),
                                                       l2(pool(m["head"], weights=motion_weights(m["head"])))])
    for tag in ("b10", "b15", "b4", "headfull"):
        v[f"{tag} avg"] = (lambda t: lambda m: pool(m[t]))(tag)
        v[f"{tag} grid2"] = (lambda t: lambda m: pool(m[t], grids=(2,), cell_l2=True))(tag)
    v["b10 grid3"] = lambda m: pool(m["b10"], grids=(3,), cell_l2=True)
    v["b10 grid2 gem3"] = lambda m: pool(m["b10"], grids=(2,), p=3.0, cell_l2=True)
    v["avg + b10 avg"] = lambda m: np.hstack([l2(pool(m["head"])), l2(pool(m["b10"]))])
    v["grid2 + b10 grid2"] = lambda m: np.hstack([l2(pool(m["head"], grids=(2,), cell_l2=True)),
                                                   l2(pool(m["b10"], grids=(2,), cell_l2=True))])
    return v


# Reference-fitted (label-free) transforms of the CNN block: (ref, obs) -> (ref', obs').
def standardise(xr, xo):
    mu, sd = xr.mean(0), xr.std(0)
    s = sd + 0.1 * sd.mean()
    return (xr - mu) / s, (xo - mu) / s


def whiten(k, shrink):
    def f(xr, xo):
        mu = xr.mean(0)
        u, s, vt = np.linalg.svd(xr - mu, full_matrices=False)
        lam = s**2 / max(len(xr) - 1, 1)
        kk = min(k, len(lam))
        scale = 1.0 / np.sqrt(lam[:kk] + shrink * lam[:kk].mean())
        p = vt[:kk].T * scale
        return (xr - mu) @ p, (xo - mu) @ p

    return f


TRANSFORMS = {"standardise (ref)": standardise, "PCA-whiten 64 (ref)": whiten(64, 0.0),
              "PCA-whiten all, shrunk (ref)": whiten(10**6, 1.0), "PCA 64, shrunk (ref)": whiten(64, 1.0)}


def evaluate(dataset, runs_data, transform=None):
    """runs_data: run -> (cnn block, hofmbh). sweep_tracker's scoring, default options."""
    import artis

    actions, runs = sweep_tracker.load_runs(dataset)
    data = {}
    for r in runs:
        a, b = runs_data[r]
        n = min(len(a), len(b))
        labels = sweep_tracker.read_labels(dataset / f"{r}.csv")
        data[r] = (a[:n], b[:n], labels, sweep_tracker.frame_actions(labels, actions, n))
    rng = np.random.default_rng(0)
    rows = []
    for i, j in itertools.permutations(runs, 2):
        ar_, br_, lr, ar = data[i]
        ao_, bo_, lo, ao = data[j]
        if transform is not None:
            ar_, ao_ = transform(ar_.astype(np.float64), ao_.astype(np.float64))
        xr = np.hstack([ar_, br_]).astype(np.float32)
        xo = np.hstack([ao_, bo_]).astype(np.float32)
        track = {"emission": {"blocks": [ar_.shape[1], br_.shape[1]]}}
        res = artis.track_sequence(xr, xo, lr, actions, json.dumps({"track": track}))
        on = res["online"]
        lab = ao >= 0
        online = float(np.mean(on["action_id"][lab] == ao[lab]))
        ref = res["matches"][:, 1].astype(int)
        off = np.where(ref >= 0, ar[np.clip(ref, 0, len(ar) - 1)], -1)
        offline = float(np.mean(off[lab] == ao[lab]))
        n, m = len(xo), len(xr)
        lin = np.round(np.arange(n) * (m - 1) / max(n - 1, 1)).astype(int)
        rnd = rng.integers(0, m, size=n)
        trans = [t for t in range(1, n) if ao[t] >= 0 and ao[t - 1] >= 0 and ao[t] != ao[t - 1]]
        ann = [int(on["next_action_id"][t - 1] == ao[t]) for t in trans]
        rows.append(dict(online=online, offline=offline, linear=float(np.mean(ar[lin][lab] == ao[lab])),
                         random=float(np.mean(ar[rnd][lab] == ao[lab])),
                         next=float(np.mean(ann)) if ann else float("nan")))
    out = {k: float(np.nanmean([r[k] for r in rows])) for k in rows[0]}
    return out | {"pairs": len(rows), "online_per_pair": [r["online"] for r in rows]}


def load(path, key):
    with h5py.File(path, "r") as f:
        return np.asarray(f[key], dtype=np.float32)


def main():
    global GESTURE_CLIPS
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--pskus", type=pathlib.Path, default=pathlib.Path("../shared/data/pskus"))
    ap.add_argument("--gestures", type=pathlib.Path, default=pathlib.Path("out/gest6"))
    ap.add_argument("--gesture-clips", type=pathlib.Path, default=GESTURE_CLIPS,
                    help="folder of the gestures runs' clip lists (for --extract)")
    ap.add_argument("--feat", type=pathlib.Path, default=pathlib.Path("/work/wt-tune/out/feat"))
    ap.add_argument("--maps", type=pathlib.Path, default=pathlib.Path("out/maps"))
    ap.add_argument("--extract", help="comma list of layer tags to extract first (%s)" % ",".join(LAYERS))
    ap.add_argument("--only", nargs="*", help="variant names to run (default: all whose maps exist)")
    ap.add_argument("--out", type=pathlib.Path, default=pathlib.Path("out/pooling.json"))
    ap.add_argument("--plot", type=pathlib.Path, help="PNG: on-line accuracy of every variant on both datasets")
    ap.add_argument("--summary-only", action="store_true", help="print the tables of --out, run nothing")
    a = ap.parse_args()
    datasets = {"gestures": a.gestures, "pskus": a.pskus}
    GESTURE_CLIPS = a.gesture_clips
    if a.extract:
        extract(a.extract.split(","), datasets, a.maps)
        return 0
    results = {}
    if a.out.exists():
        results = json.loads(a.out.read_text())
    vs = variants()
    names = [] if a.summary_only else (a.only if a.only else list(vs) + list(TRANSFORMS))
    for name, ds in datasets.items():
        runs = sweep_tracker.load_runs(ds)[1]
        hof = {r: load(a.feat / name / f"{r}.hofmbh.h5", "features") for r in runs}
        cnn = {r: load(a.feat / name / f"{r}.cnn.h5", "features") for r in runs}
        res = results.setdefault(name, {})
        maps_cache = {}

        def maps(r):
            if r not in maps_cache:
                maps_cache[r] = {}
                for p in (a.maps / name).glob(f"{r}.*.h5"):
                    maps_cache[r][p.name[len(r) + 1 : -3]] = load(p, "maps")
            return maps_cache[r]

        if "stack (cached cnn)" not in res:
            res["stack (cached cnn)"] = evaluate(ds, {r: (cnn[r], hof[r]) for r in runs})
            print(name, "stack (cached cnn)", res["stack (cached cnn)"]["online"], flush=True)
        for v in names:
            if v in res and not a.only:
                continue
            try:
                if v in TRANSFORMS:
                    block = {r: cnn[r] for r in runs}
                    r_ = evaluate(ds, {r: (block[r], hof[r]) for r in runs}, TRANSFORMS[v])
                else:
                    block = {r: vs[v](maps(r)) for r in runs}
                    r_ = evaluate(ds, {r: (block[r], hof[r]) for r in runs})
            except KeyError as e:
                print(name, v, "skipped (no maps:", e, ")", flush=True)
                continue
            res[v] = r_
            print(name, v, {k: round(x, 3) for k, x in r_.items() if k != "online_per_pair"}, flush=True)
            a.out.write_text(json.dumps(results, indent=1))
        a.out.write_text(json.dumps(results, indent=1))
    # Leave one dataset out.
    g, p = results.get("gestures", {}), results.get("pskus", {})
    common = [v for v in g if v in p]
    for src, dst, sn, dn in ((g, p, "gestures", "pskus"), (p, g, "pskus", "gestures")):
        best = max(common, key=lambda v: src[v]["online"])
        d = dst[best]
        base = dst["stack (cached cnn)"]
        diff = np.asarray(d["online_per_pair"]) - np.asarray(base["online_per_pair"])
        print(f"chosen on {sn}: {best} ({src[best]['online']:.3f}) -> {dn}: online {d['online']:.3f} "
              f"(default stack {base['online']:.3f}, linear {d['linear']:.3f}, random {d['random']:.3f}; "
              f"paired diff {diff.mean():+.3f}, better on {(diff > 0).mean():.2f} / worse on "
              f"{(diff < 0).mean():.2f} of pairs)")
    summary(results)
    if a.plot:
        plot(results, a.plot)


def plot(results, path):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    g, p = results["gestures"], results["pskus"]
    names = [v for v in p if v in g and v not in ("stack (cached cnn)", "avg (default)")]
    fig, axes = plt.subplots(1, 2, figsize=(12, 0.3 * len(names) + 1.8), sharey=True)
    y = np.arange(len(names))
    for ax, (title, r) in zip(axes, (("gestures, 30 ordered pairs", g), ("pskus, 156 ordered pairs", p))):
        base = r["stack (cached cnn)"]
        vals = np.array([r[v]["online"] for v in names])
        d = vals - base["online"]
        colors = ["tab:green" if x > 0.0005 else ("tab:red" if x < -0.0005 else "tab:gray") for x in d]
        ax.barh(y, d, color=colors)
        ax.axvline(0, color="k", lw=1)
        for yi, x, v in zip(y, d, vals):
            ax.text(x + (0.001 if x >= 0 else -0.001), yi, f"{v:.3f}", va="center",
                    ha="left" if x >= 0 else "right", fontsize=7)
        lim = max(0.02, np.abs(d).max() * 1.35)
        ax.set_xlim(-lim, lim)
        ax.set_title(f"{title}\ndefault stack {base['online']:.3f}, linear warp {base['linear']:.3f}, "
                     f"random {base['random']:.3f}", fontsize=9)
        ax.set_xlabel("on-line current-step accuracy minus the default stack's")
        ax.grid(axis="x", alpha=0.3)
    axes[0].set_yticks(y)
    axes[0].set_yticklabels(names, fontsize=8)
    axes[0].invert_yaxis()
    fig.suptitle("CNN block variants (stacked with hofmbh, tracker defaults); label = the variant's accuracy",
                 fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=110)


def summary(results):
    """Markdown table: every variant on both datasets, paired against the default stack."""
    g, p = results.get("gestures", {}), results.get("pskus", {})
    print("| CNN block (stacked with hofmbh) | gestures on-line | pskus on-line | pskus off-line | "
          "pskus: pairs better / worse than default |")
    print("| --- | --- | --- | --- | --- |")
    bp = np.asarray(p["stack (cached cnn)"]["online_per_pair"])
    for v in p:
        if v not in g:
            continue
        d = np.asarray(p[v]["online_per_pair"]) - bp
        print(f"| {v} | {g[v]['online']:.3f} | {p[v]['online']:.3f} | {p[v]['offline']:.3f} | "
              f"{(d > 0).mean():.2f} / {(d < 0).mean():.2f} |")
    lg, lp = g["stack (cached cnn)"], p["stack (cached cnn)"]
    print(f"| linear time warp | {lg['linear']:.3f} | {lp['linear']:.3f} | {lp['linear']:.3f} | - |")
    print(f"| random | {lg['random']:.3f} | {lp['random']:.3f} | {lp['random']:.3f} | - |")


if __name__ == "__main__":
    sys.exit(main())
