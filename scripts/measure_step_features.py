#!/usr/bin/env python3
"""Features that separate steps across persons: stack weights, the CNN on the
hands' crop with grid pooling, an early CNN layer, temporal context
(docs/FEATURES.md, "Stack weights, hand-crop grids, b4 and temporal context").

Every descriptor is a list of blocks (name, weight), composed exactly as the
`stack` method stores its features (features/stacked_features.h): block b
becomes sqrt(w_b / W) x_b / |x_b|, the blocks concatenated (a zero block stays
zero), and the tracker runs with its **default options** on the composed
vector (no emission.blocks, as on stored `stack` features), every ordered
pair of both task datasets, scored as scripts/sweep_tracker.py does (on-line
current-step accuracy, off-line Viterbi frame accuracy, next step announced)
beside the linear time warp and random (seed 0). Then leave one dataset out:
the variant with the best on-line accuracy on one dataset is scored on the
other, both directions (over all variants, and within each family).

Blocks:
  cnn, hofmbh            the cached default-option features (--feat)
  b4avg, b4g2, b4g3      EfficientNet-Lite0's /_blocks.4/Add map (40 x 28 x 28,
                         --extra <ds>/<run>.b4.h5 "maps") pooled as
                         deep::PoolFeatureMap (average; g x g grid, cell L2)
  h1, h2, h3             `cnn_hands` with pool_grids [1, 2, 3] (--extra
                         <ds>/<run>.cnnhpyr.h5): the hand/moving-region crop's
                         global pool, 2 x 2 and 3 x 3 grids (sliced out of the
                         pyramid; each cell already L2-normalised), without
                         the method's 3 flag values
  H1, H2, H3             the same as `cnn_hands` with pool_grids [g] stores it
                         (a `stack` block): the 3 flags, then the CNN part
  dK / mK / eK           temporal context of the cnn block, causal:
                         dK = x_t - x_{t-K} (x_0 for t < K), the "motion of
                         appearance"; mK = mean of x_{t-K+1..t} (as many as
                         exist); eK = exponential mean with time constant K
  hmK                    the causal K-frame mean of hofmbh
  hofmbh3, hofmbh4       `hofmbh` on a 3 x 3 / 4 x 4 grid (--extra, extracted
                         with artis_features --feature-options
                         '{"grid_cols": G, "grid_rows": G}')

    PYTHONPATH=build/python .venv/bin/python scripts/measure_step_features.py \\
        --extract b4,cnnhpyr                      # feature files into out/stepfeat
    PYTHONPATH=build/python .venv/bin/python scripts/measure_step_features.py \\
        --out out/step_features.json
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

B4_LAYER = "/_blocks.4/Add"
B4_SHAPE = (40, 28, 28)
CNN_DIM = 1280


def l2(x):
    n = np.linalg.norm(x, axis=1, keepdims=True)
    return np.where(n > 0, x / np.maximum(n, 1e-30), 0.0)


def cell_bounds(size, g):
    return [(int(np.floor(i * size / g)), int(np.ceil((i + 1) * size / g))) for i in range(g)]


def pool(maps, g, cell_l2=True):
    """deep::PoolFeatureMap, average, one g x g grid: n x C x H x W -> n x C g^2."""
    n, c, h, w = maps.shape
    parts = []
    for r0, r1 in cell_bounds(h, g):
        for c0, c1 in cell_bounds(w, g):
            v = maps[:, :, r0:r1, c0:c1].mean(axis=(2, 3))
            parts.append(l2(v) if cell_l2 else v)
    return np.hstack(parts).astype(np.float32)


def causal_diff(x, k):
    prev = np.concatenate([np.repeat(x[:1], k, axis=0), x[:-k]], axis=0)
    return x - prev


def causal_mean(x, k):
    c = np.cumsum(np.vstack([np.zeros((1, x.shape[1])), x]), axis=0)
    t = np.arange(1, len(x) + 1)
    lo = np.maximum(t - k, 0)
    return (c[t] - c[lo]) / (t - lo)[:, None]


def causal_ema(x, k):
    a = 1.0 / k
    out = np.empty_like(x)
    m = x[0].copy()
    for t in range(len(x)):
        m = (1 - a) * m + a * x[t] if t else x[0].copy()
        out[t] = m
    return out


def sources(name, dataset):
    if name == "pskus":
        return {p.stem: str(p) for p in sorted(dataset.glob("run_*.mp4"))}
    return {r: str(dataset / f"{r}.txt") for r in sweep_tracker.load_runs(dataset)[1]}


def extract(tags, datasets, out_dir):
    import artis

    for tag in tags:
        for name, ds in datasets.items():
            (out_dir / name).mkdir(parents=True, exist_ok=True)
            for run, src in sources(name, ds).items():
                f = out_dir / name / f"{run}.{tag}.h5"
                if f.exists():
                    continue
                t = time.time()
                if tag == "b4":
                    x, _ = artis.extract_features(src, "cnn", output_layer=B4_LAYER)
                    x = x.reshape((x.shape[0],) + B4_SHAPE).astype(np.float16)
                    key = "maps"
                elif tag == "cnnhpyr":
                    x, _ = artis.extract_features(src, "cnn_hands", pool_grids=[1, 2, 3])
                    x = x.astype(np.float16)
                    key = "features"
                else:
                    raise SystemExit(f"unknown extract tag {tag}")
                tmp = pathlib.Path(str(f) + ".tmp")
                with h5py.File(tmp, "w") as h:
                    h[key] = x
                tmp.rename(f)
                print(tag, name, run, x.shape, f"{time.time() - t:.1f}s", flush=True)


class Blocks:
    """Per run: named blocks, computed on first use."""

    def __init__(self, feat, extra, name, run):
        self.feat, self.extra, self.name, self.run = feat, extra, name, run
        self.cache = {}

    def _load(self, path, key):
        with h5py.File(path, "r") as f:
            return np.asarray(f[key], dtype=np.float32)

    def get(self, b):
        if b in self.cache:
            return self.cache[b]
        if b in ("cnn", "hofmbh"):
            x = self._load(self.feat / self.name / f"{self.run}.{b}.h5", "features").astype(np.float64)
        elif b.startswith("b4"):
            maps = self._load(self.extra / self.name / f"{self.run}.b4.h5", "maps")
            x = pool(maps, 1, cell_l2=False) if b == "b4avg" else pool(maps, int(b[3:]))
            x = x.astype(np.float64)
        elif b in ("h1", "h2", "h3"):
            y = self._load(self.extra / self.name / f"{self.run}.cnnhpyr.h5", "features")[:, 3:]
            g = int(b[1])
            off = CNN_DIM * sum(k * k for k in range(1, g))
            x = y[:, off : off + CNN_DIM * g * g].astype(np.float64)
        elif b in ("H1", "H2", "H3"):
            # As the `cnn_hands` method stores it with pool_grids [g]: the 3
            # flags (left, right, crop source / 3), then the CNN part of unit
            # norm (cells of norm 1 / g).
            y = self._load(self.extra / self.name / f"{self.run}.cnnhpyr.h5", "features")
            g = int(b[1])
            off = 3 + CNN_DIM * sum(k * k for k in range(1, g))
            x = np.hstack([y[:, :3], l2(y[:, off : off + CNN_DIM * g * g])]).astype(np.float64)
        elif b.startswith("hm") and b[2:].isdigit():
            x = causal_mean(self.get("hofmbh"), int(b[2:]))
        elif b[0] in "dme" and b[1:].isdigit():
            k = int(b[1:])
            c = self.get("cnn")
            x = {"d": causal_diff, "m": causal_mean, "e": causal_ema}[b[0]](c, k)
        elif b[0] == "D" and b[1:].isdigit():  # difference of the L2-normalised cnn
            x = causal_diff(l2(self.get("cnn")), int(b[1:]))
        elif (self.extra / self.name / f"{self.run}.{b}.h5").exists():  # any other extracted method
            x = self._load(self.extra / self.name / f"{self.run}.{b}.h5", "features").astype(np.float64)
        else:
            raise KeyError(b)
        self.cache[b] = x
        return x

    def compose(self, spec):
        parts = [self.get(b) for b, _ in spec]
        n = min(len(p) for p in parts)
        wsum = sum(w for _, w in spec)
        return np.hstack([np.sqrt(w / wsum) * l2(p[:n]) for p, (_, w) in zip(parts, spec)]).astype(np.float32)


def evaluate(dataset, xs):
    import artis

    actions, runs = sweep_tracker.load_runs(dataset)
    data = {}
    for r in runs:
        labels = sweep_tracker.read_labels(dataset / f"{r}.csv")
        data[r] = (xs[r], labels, sweep_tracker.frame_actions(labels, actions, len(xs[r])))
    rng = np.random.default_rng(0)
    rows = []
    for i, j in itertools.permutations(runs, 2):
        xr, lr, ar = data[i]
        xo, _, ao = data[j]
        res = artis.track_sequence(xr, xo, lr, actions, json.dumps({"track": {}}))
        on = res["online"]
        lab = ao >= 0
        ref = res["matches"][:, 1].astype(int)
        off = np.where(ref >= 0, ar[np.clip(ref, 0, len(ar) - 1)], -1)
        n, m = len(xo), len(xr)
        lin = np.round(np.arange(n) * (m - 1) / max(n - 1, 1)).astype(int)
        rnd = rng.integers(0, m, size=n)
        trans = [t for t in range(1, n) if ao[t] >= 0 and ao[t - 1] >= 0 and ao[t] != ao[t - 1]]
        ann = [int(on["next_action_id"][t - 1] == ao[t]) for t in trans]
        rows.append(dict(online=float(np.mean(on["action_id"][lab] == ao[lab])),
                         offline=float(np.mean(off[lab] == ao[lab])),
                         linear=float(np.mean(ar[lin][lab] == ao[lab])),
                         random=float(np.mean(ar[rnd][lab] == ao[lab])),
                         next=float(np.mean(ann)) if ann else float("nan")))
    out = {k: float(np.nanmean([r[k] for r in rows])) for k in rows[0]}
    return out | {"pairs": len(rows), "online_per_pair": [r["online"] for r in rows]}


def spec_of(name):
    """'cnn:1+hofmbh:2' -> [('cnn', 1.0), ('hofmbh', 2.0)] (weight 1 when omitted)."""
    out = []
    for part in name.split("+"):
        b, _, w = part.partition(":")
        out.append((b, float(w) if w else 1.0))
    return out


DEFAULT = "cnn+hofmbh"
# family -> variants (names are block specs).
FAMILIES = {
    "stack weights": ["cnn:1+hofmbh:3", "cnn:1+hofmbh:2", "cnn:2+hofmbh:3", "cnn:3+hofmbh:2",
                      "cnn:2+hofmbh:1", "cnn:3+hofmbh:1"],
    "hand crop": ["cnn+hofmbh+h1", "cnn+hofmbh+h2", "cnn+hofmbh+h3", "cnn+hofmbh+h2:0.5",
                  "cnn+hofmbh+h3:0.5", "h2+hofmbh", "cnn+hofmbh+h1+h2"],
    # The same as `stack` blocks of the method itself (its 3 flags included).
    "hand crop (stack block)": ["cnn+hofmbh+H1", "cnn+hofmbh+H1:0.5", "cnn+hofmbh+H2:0.5",
                                "cnn+hofmbh+H3:0.5", "cnn+hofmbh+H3"],
    "b4": ["b4avg+hofmbh", "b4g2+hofmbh", "b4g3+hofmbh", "cnn+hofmbh+b4g2", "cnn+hofmbh+b4g3",
           "cnn+hofmbh+b4g3:0.5"],
    "temporal": ["cnn+hofmbh+d3", "cnn+hofmbh+d5", "cnn+hofmbh+d10", "cnn+hofmbh+d5:0.5",
                 "cnn+hofmbh+D5", "m5+hofmbh", "m10+hofmbh", "e5+hofmbh", "cnn+hofmbh+m10",
                 "cnn+hofmbh+m30", "cnn+hm10", "m10+hm10"],
    "motion grid": ["cnn+hofmbh3", "cnn+hofmbh4", "cnn+hofmbh+hofmbh4"],
}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--pskus", type=pathlib.Path, default=pathlib.Path("/work/shared/data/pskus"))
    ap.add_argument("--gestures", type=pathlib.Path, default=pathlib.Path("/work/feat/gestures_task"))
    ap.add_argument("--feat", type=pathlib.Path, default=pathlib.Path("/work/feat"),
                    help="cached cnn / hofmbh: <feat>/<dataset>/<run>.<method>.h5")
    ap.add_argument("--extra", type=pathlib.Path, default=pathlib.Path("out/stepfeat"),
                    help="extracted b4 maps / cnn_hands pyramids: <extra>/<dataset>/<run>.<tag>.h5")
    ap.add_argument("--extract", help="comma list of tags to extract first: b4, cnnhpyr")
    ap.add_argument("--datasets", default="gestures,pskus")
    ap.add_argument("--families", help="comma list of families to run (default: all)")
    ap.add_argument("--only", nargs="*", help="variant names (block specs) to run as well / instead")
    ap.add_argument("--out", type=pathlib.Path, default=pathlib.Path("out/step_features.json"))
    a = ap.parse_args()
    datasets = {"gestures": a.gestures, "pskus": a.pskus}
    datasets = {k: datasets[k] for k in a.datasets.split(",")}
    if a.extract:
        extract(a.extract.split(","), datasets, a.extra)
        return 0
    fams = FAMILIES if not a.families else {f: FAMILIES[f] for f in a.families.split(",")}
    names = [DEFAULT] + [v for f in fams.values() for v in f] + (a.only or [])
    results = json.loads(a.out.read_text()) if a.out.exists() else {}
    for name, ds in datasets.items():
        runs = sweep_tracker.load_runs(ds)[1]
        blocks = {r: Blocks(a.feat, a.extra, name, r) for r in runs}
        res = results.setdefault(name, {})
        for v in names:
            if v in res:
                continue
            t = time.time()
            try:
                xs = {r: blocks[r].compose(spec_of(v)) for r in runs}
            except (KeyError, FileNotFoundError, OSError) as e:
                print(name, v, "skipped:", e, flush=True)
                continue
            res[v] = evaluate(ds, xs)
            print(f"{name:8s} {v:28s} online {res[v]['online']:.3f} offline {res[v]['offline']:.3f} "
                  f"next {res[v]['next']:.3f} linear {res[v]['linear']:.3f} random {res[v]['random']:.3f} "
                  f"({time.time() - t:.0f} s)", flush=True)
            a.out.parent.mkdir(parents=True, exist_ok=True)
            a.out.write_text(json.dumps(results, indent=1))
    report(results)


def run_bootstrap(diff, n_runs, reps=2000, seed=0):
    """95 % interval of the mean paired difference when the runs (not the
    pairs) are resampled with replacement: pair (i, j) counts c_i c_j times."""
    pairs = list(itertools.permutations(range(n_runs), 2))
    rng = np.random.default_rng(seed)
    means = []
    for _ in range(reps):
        c = np.bincount(rng.integers(0, n_runs, n_runs), minlength=n_runs)
        w = np.array([c[i] * c[j] for i, j in pairs], dtype=float)
        if w.sum() > 0:
            means.append(float((w * diff).sum() / w.sum()))
    return np.percentile(means, [2.5, 97.5])


def n_runs_of(pairs):
    return int(round((1 + np.sqrt(1 + 4 * pairs)) / 2))


def lodo(results, pool_names):
    g, p = results.get("gestures", {}), results.get("pskus", {})
    common = [v for v in pool_names if v in g and v in p]
    lines = []
    for src, dst, sn, dn in ((g, p, "gestures", "pskus"), (p, g, "pskus", "gestures")):
        best = max(common, key=lambda v: src[v]["online"])
        d, base = dst[best], dst[DEFAULT]
        diff = np.asarray(d["online_per_pair"]) - np.asarray(base["online_per_pair"])
        lo, hi = run_bootstrap(diff, n_runs_of(len(diff)))
        lines.append(f"| {sn} ({len(src[best]['online_per_pair'])} pairs) | {best} ({src[best]['online']:.3f}) | "
                     f"{dn} | **{d['online']:.3f}** | {base['online']:.3f} | {(diff > 0).mean():.2f} / "
                     f"{(diff < 0).mean():.2f} (mean {diff.mean():+.3f}, runs resampled [{lo:+.3f}, {hi:+.3f}]) | "
                     f"{d['linear']:.3f} | {d['random']:.3f} |")
    return lines


def report(results):
    g, p = results.get("gestures", {}), results.get("pskus", {})
    if DEFAULT not in g or DEFAULT not in p:
        return
    print("| descriptor (blocks:weight) | gestures on-line | gestures off-line | pskus on-line | pskus off-line "
          "| pskus next | on-line minus default, runs resampled (95 %): gestures / pskus |")
    print("| --- | --- | --- | --- | --- | --- | --- |")
    bg, bp = np.asarray(g[DEFAULT]["online_per_pair"]), np.asarray(p[DEFAULT]["online_per_pair"])
    for v in p:
        if v not in g:
            continue
        ci = []
        for r, b in ((g, bg), (p, bp)):
            d = np.asarray(r[v]["online_per_pair"]) - b
            lo, hi = run_bootstrap(d, n_runs_of(len(d)), reps=500)
            ci.append(f"{d.mean():+.3f} [{lo:+.3f}, {hi:+.3f}]")
        print(f"| {v} | {g[v]['online']:.3f} | {g[v]['offline']:.3f} | {p[v]['online']:.3f} | "
              f"{p[v]['offline']:.3f} | {p[v]['next']:.3f} | {ci[0]} / {ci[1]} |")
    print(f"| linear time warp | {g[DEFAULT]['linear']:.3f} | {g[DEFAULT]['linear']:.3f} | "
          f"{p[DEFAULT]['linear']:.3f} | {p[DEFAULT]['linear']:.3f} | - | - |")
    print(f"| random | {g[DEFAULT]['random']:.3f} | {g[DEFAULT]['random']:.3f} | {p[DEFAULT]['random']:.3f} | "
          f"{p[DEFAULT]['random']:.3f} | - | - |")
    print()
    print("| family | chosen on | chosen there (on-line there) | scored on | on-line | default stack there "
          "| paired: pairs better / worse | linear | random |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    for fam, vs in list(FAMILIES.items()) + [("all", [v for f in FAMILIES.values() for v in f])]:
        for line in lodo(results, [DEFAULT] + vs):
            print(f"| {fam} " + line)


if __name__ == "__main__":
    sys.exit(main())
