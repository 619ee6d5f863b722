#!/usr/bin/env python3
"""Hand blocks beside the step tracker's default stack, leave one dataset out
(docs/HANDS.md, "Hand blocks in the tracker's stack (session 8)").

The tracker (method "track", default options) on every ordered pair of both
task datasets (scripts/sweep_tracker.py's scoring: on-line current step,
off-line Viterbi frame accuracy, next step announced, % right at
confidence >= 0.9), for the default stack cnn + hofmbh and that stack with a
third block -- `hofmbh_hands` (defaults) or `cnn_hands` without its three
flag values (descriptor_flags false, file suffix cnn_hands_noflags) -- at
block weight 0.5 or 1 (the blocks composed as the `stack` method stores
them), each also with emission.whiten 0.05 (target "all", the default) and
with whiten 0.05 target "segments".

Leave one dataset out (the rule fixed before the run): the candidates are
the default, the four hand variants, and the best of the four on the
choosing dataset with whiten 0.05; the candidate with the best on-line
accuracy on one dataset is scored on the other, both directions, beside the
default, linear time warp and random, with the paired difference against
the default (mean +- standard error over the pairs -- pairs share runs, so
this error is an underestimate -- and a 95 % interval with the runs
resampled). Then the hand block's own share: within each emission overlay
(none, whiten 0.05, whiten 0.05 segments) the same rule over the default
stack and the four hand variants, against the default stack with the same
overlay.

    PYTHONPATH=build/python .venv/bin/python scripts/lodo_hand_blocks.py \\
        --feat /work/feat --out out/lodo_hand_blocks.json
    # another family, e.g. the flag-free crop on a 2 x 2 grid:
    ... --hands cnn+hofmbh+cnn_hands_noflags_g2:0.5 cnn+hofmbh+cnn_hands_noflags_g2:1
"""

from __future__ import annotations

import argparse
import json
import pathlib
import sys

import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import sweep_tracker  # noqa: E402
from measure_step_features import run_bootstrap  # noqa: E402

DEFAULT = "cnn:1+hofmbh:1"
HANDS = ["cnn+hofmbh+hofmbh_hands:0.5", "cnn+hofmbh+hofmbh_hands:1",
         "cnn+hofmbh+cnn_hands_noflags:0.5", "cnn+hofmbh+cnn_hands_noflags:1"]
WHITEN = {"emission": {"whiten": 0.05, "whiten_target": "all"}}
# Emission overlays: none (whitening off, the tracker's default when these
# figures were taken; since session 8 the default whitens the segment
# evidence, 0.03), whiten 0.05 target "all" and whiten 0.05 with target
# "segments" (docs/TRACKER.md's option chosen both ways in session 7),
# suffixes of the variant names. Explicit, so the figures reproduce.
OVERLAYS = {"": {"emission": {"whiten": 0.0}}, " whiten 0.05": WHITEN,
            " whiten 0.05 segments": {"emission": {"whiten": 0.05, "whiten_target": "segments"}}}


def summary(r):
    m = r["mean"]
    return dict(online=m["online"], offline=m["offline"], next=m["next_announced"],
                right_hi=r["accuracy_conf_ge_0_9"], share_hi=r["frames_conf_ge_0_9"], ece=r["ece"],
                linear=m["linear"], random=m["random"], next_linear=m["next_linear"],
                next_random=m["next_random"], pairs=r["pairs"],
                online_per_pair=[row["online"] for row in r["rows"]])


def paired(a, b, n_runs):
    d = np.asarray(a["online_per_pair"]) - np.asarray(b["online_per_pair"])
    lo, hi = run_bootstrap(d, n_runs)
    return dict(mean=float(d.mean()), se=float(d.std(ddof=1) / np.sqrt(len(d))),
                better=int((d > 0).sum()), worse=int((d < 0).sum()), runs_lo=float(lo), runs_hi=float(hi))


def name(desc, whiten):
    return desc + (" whiten 0.05" if whiten else "")


def print_lodo(res, src, dst, cands, base_name):
    """Best on-line candidate on `src`, scored on `dst` against `base_name`."""
    chosen = max(cands, key=lambda k: res[src][k]["online"])
    s, b = res[dst][chosen], res[dst][base_name]
    p = paired(s, b, res[dst]["_n_runs"])
    print(f"| {src} ({res[src][chosen]['pairs']} pairs) | {chosen} ({res[src][chosen]['online']:.4f}) | {dst} | "
          f"**{s['online']:.4f}** | {s['offline']:.3f} | {s['next']:.3f} | {s['right_hi']:.3f} "
          f"({100 * s['share_hi']:.1f} %) | {base_name}: {b['online']:.4f} | {p['mean']:+.4f} +- {p['se']:.4f} "
          f"({p['better']} / {p['worse']}); [{p['runs_lo']:+.4f}, {p['runs_hi']:+.4f}] | "
          f"{s['linear']:.3f} | {s['random']:.3f} |")
    return dict(chosen_on=src, scored_on=dst, candidates=cands, chosen=chosen, base=base_name,
                there=res[src][chosen]["online"], scored=s["online"], base_scored=b["online"], paired=p)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--feat", type=pathlib.Path, default=pathlib.Path("/work/feat"))
    ap.add_argument("--pskus", type=pathlib.Path, default=pathlib.Path("/work/shared/data/pskus"))
    ap.add_argument("--gestures", type=pathlib.Path, default=pathlib.Path("/work/feat/datasets/gestures"))
    ap.add_argument("--out", type=pathlib.Path, required=True)
    ap.add_argument("--hands", nargs="+", default=HANDS,
                    help="the hand variants (descriptors with block weights); default: the four above")
    a = ap.parse_args()
    HANDS[:] = a.hands
    datasets = {"gestures": a.gestures, "pskus": a.pskus}
    res = {}
    for ds, path in datasets.items():
        cache = {}
        res[ds] = {}
        n_runs = len(sweep_tracker.load_runs(path)[1])
        for desc in [DEFAULT] + HANDS:
            for suffix, ov in OVERLAYS.items():
                r = sweep_tracker.evaluate(path, a.feat / ds, desc, ov, cache)
                res[ds][desc + suffix] = summary(r)
                s = res[ds][desc + suffix]
                print(f"{ds:9s} {desc + suffix:54s} on-line {s['online']:.4f} off-line {s['offline']:.3f} "
                      f"next {s['next']:.3f} right@0.9 {s['right_hi']:.3f} ({100 * s['share_hi']:.1f} %)",
                      flush=True)
        base = res[ds][DEFAULT]
        for k, v in res[ds].items():
            v["vs_default"] = paired(v, base, n_runs)
        res[ds]["_n_runs"] = n_runs

    print("\n| variant | gestures on-line | off-line | next | right at conf >= 0.9 (share) | gestures on-line "
          "minus default (+- s.e.; better / worse pairs) | pskus on-line | off-line | next | right at conf >= 0.9 "
          "(share) | pskus on-line minus default (+- s.e.; better / worse) |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    for k in res["gestures"]:
        if k.startswith("_"):
            continue
        cells = []
        for ds in ("gestures", "pskus"):
            s = res[ds][k]
            p = s["vs_default"]
            cells += [f"{s['online']:.4f}", f"{s['offline']:.3f}", f"{s['next']:.3f}",
                      f"{s['right_hi']:.3f} ({100 * s['share_hi']:.1f} %)",
                      f"{p['mean']:+.4f} +- {p['se']:.4f} ({p['better']} / {p['worse']})"]
        print(f"| {k} | " + " | ".join(cells) + " |")
    g0, p0 = res["gestures"][DEFAULT], res["pskus"][DEFAULT]
    print(f"| linear time warp | {g0['linear']:.3f} | | {g0['next_linear']:.3f} | | | {p0['linear']:.3f} | | "
          f"{p0['next_linear']:.3f} | | |")
    print(f"| random | {g0['random']:.3f} | | {g0['next_random']:.3f} | | | {p0['random']:.3f} | | "
          f"{p0['next_random']:.3f} | | |")

    print("\n| chosen on | chosen (on-line there) | scored on | on-line | off-line | next | right at conf >= 0.9 "
          "(share) | default there | minus default: mean +- s.e. (better / worse pairs); runs resampled 95 % | "
          "linear | random |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    lodo = []
    for src, dst in (("gestures", "pskus"), ("pskus", "gestures")):
        best_hand = max(HANDS, key=lambda k: res[src][k]["online"])
        cands = [DEFAULT] + HANDS + [name(best_hand, True)]
        chosen = max(cands, key=lambda k: res[src][k]["online"])
        s, b = res[dst][chosen], res[dst][DEFAULT]
        p = s["vs_default"]
        lodo.append(dict(chosen_on=src, scored_on=dst, candidates=cands, chosen=chosen,
                         there=res[src][chosen]["online"], scored=s["online"], default=b["online"], paired=p))
        print(f"| {src} ({res[src][chosen]['pairs']} pairs) | {chosen} ({res[src][chosen]['online']:.4f}) | {dst} | "
              f"**{s['online']:.4f}** | {s['offline']:.3f} | {s['next']:.3f} | {s['right_hi']:.3f} "
              f"({100 * s['share_hi']:.1f} %) | {b['online']:.4f} | {p['mean']:+.4f} +- {p['se']:.4f} "
              f"({p['better']} / {p['worse']}); [{p['runs_lo']:+.4f}, {p['runs_hi']:+.4f}] | "
              f"{s['linear']:.3f} | {s['random']:.3f} |")
    res["lodo"] = lodo

    # The hand block's own share: within each emission overlay, the
    # candidates are the default stack and the four hand variants with that
    # overlay, scored against the default stack with the same overlay.
    print("\n| chosen on | chosen (on-line there) | scored on | on-line | off-line | next | right at conf >= 0.9 "
          "(share) | same overlay, default stack there | minus it: mean +- s.e. (better / worse pairs); runs "
          "resampled 95 % | linear | random |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    res["lodo_per_overlay"] = []
    res["same_overlay"] = {}
    for suffix in OVERLAYS:
        for src, dst in (("gestures", "pskus"), ("pskus", "gestures")):
            cands = [d + suffix for d in [DEFAULT] + HANDS]
            res["lodo_per_overlay"].append(print_lodo(res, src, dst, cands, DEFAULT + suffix))

    # Every hand variant against the default stack with the same overlay.
    print("\n| hand variant, overlay | gestures: on-line minus default stack with the same overlay, mean +- s.e. "
          "(better / worse); runs resampled 95 % | pskus: the same |")
    print("| --- | --- | --- |")
    for suffix in OVERLAYS:
        for d in HANDS:
            cells = []
            for ds in ("gestures", "pskus"):
                p = paired(res[ds][d + suffix], res[ds][DEFAULT + suffix], res[ds]["_n_runs"])
                res["same_overlay"].setdefault(d + suffix, {})[ds] = p
                cells.append(f"{p['mean']:+.4f} +- {p['se']:.4f} ({p['better']} / {p['worse']}); "
                             f"[{p['runs_lo']:+.4f}, {p['runs_hi']:+.4f}]")
            print(f"| {d}{suffix or ' (no whitening)'} | " + " | ".join(cells) + " |")
    a.out.parent.mkdir(parents=True, exist_ok=True)
    a.out.write_text(json.dumps(res, indent=1))


if __name__ == "__main__":
    main()
