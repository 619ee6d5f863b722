#!/usr/bin/env python3
"""Leave-one-dataset-out choice of tracker options (docs/TRACKER.md).

Runs a grid of "track" option overlays (scripts/sweep_tracker.py's
evaluate) on two task datasets A and B; the overlay with the best on-line
current-step accuracy on A is scored on B and the reverse. Prints both
directions beside the default, the linear time warp and random.

    PYTHONPATH=build/python .venv/bin/python scripts/lodo_tracker.py \
        --a out/gest6 /work/wt-tune/out/feat/gestures \
        --b ../shared/data/pskus /work/wt-tune/out/feat/pskus \
        --grid '{"obs_mean_frames": [0, 100], "segment_pool_weight": [0, 0.8]}' \
        --out out/lodo.json

Grid keys are dotted option names under "track" (emission.obs_mean_frames
may be written without its group: keys of FrameEmissionOptions are looked up
in EMISSION_KEYS).
"""

from __future__ import annotations

import argparse
import itertools
import json
import pathlib
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import sweep_tracker  # noqa: E402

EMISSION_KEYS = {"blocks", "centre", "obs_mean_frames", "obs_mean_prior", "hub_k", "hub_exclusion",
                 "hub_weight", "zscore", "smooth_window", "beta", "none_z"}


def overlay(assign):
    ov = {}
    for k, v in assign.items():
        if k in EMISSION_KEYS:
            ov.setdefault("emission", {})[k] = v
        elif "." in k:
            g, f = k.split(".", 1)
            ov.setdefault(g, {})[f] = v
        else:
            ov[k] = v
    return ov


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--a", nargs=2, required=True, type=pathlib.Path, metavar=("DATASET", "FEATURES"))
    ap.add_argument("--b", nargs=2, required=True, type=pathlib.Path, metavar=("DATASET", "FEATURES"))
    ap.add_argument("--descriptor", default="cnn+hofmbh")
    ap.add_argument("--grid", required=True, help="JSON object: option -> list of values")
    ap.add_argument("--metric", default="online", help="mean to maximise (online, offline, next_announced)")
    ap.add_argument("--out", required=True, type=pathlib.Path)
    a = ap.parse_args()
    grid = json.loads(a.grid)
    keys = list(grid)
    combos = [dict(zip(keys, vals)) for vals in itertools.product(*(grid[k] for k in keys))]
    res = {"a": [], "b": []}
    for side, (ds, feat) in (("a", a.a), ("b", a.b)):
        cache = {}
        for c in combos:
            r = sweep_tracker.evaluate(ds, feat, a.descriptor, overlay(c), cache)
            r.pop("rows")
            r["assign"] = c
            res[side].append(r)
    name = {"a": a.a[0].name, "b": a.b[0].name}
    out = {"grid": grid, "results": res, "directions": []}
    for src, dst in (("a", "b"), ("b", "a")):
        best = max(range(len(combos)), key=lambda i: res[src][i]["mean"][a.metric])
        s, d = res[src][best], res[dst][best]
        out["directions"].append(dict(chosen_on=name[src], scored_on=name[dst], assign=combos[best],
                                      chosen=s["mean"], scored=d["mean"],
                                      scored_conf_ge_0_9=d["frames_conf_ge_0_9"],
                                      scored_right_ge_0_9=d["accuracy_conf_ge_0_9"], scored_ece=d["ece"]))
        m = d["mean"]
        print(f"chosen on {name[src]} ({s['mean'][a.metric]:.3f}): {combos[best]} -> {name[dst]}: "
              f"online {m['online']:.3f} offline {m['offline']:.3f} next {m['next_announced']:.3f} "
              f"(linear {m['next_linear']:.3f}) "
              f"linear {m['linear']:.3f} random {m['random']:.3f} conf>=0.9 {d['frames_conf_ge_0_9']:.2f} "
              f"right {d['accuracy_conf_ge_0_9']:.3f} ece {d['ece']:.3f}")
    a.out.parent.mkdir(parents=True, exist_ok=True)
    a.out.write_text(json.dumps(out, indent=1))


if __name__ == "__main__":
    sys.exit(main())
