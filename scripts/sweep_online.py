#!/usr/bin/env python3
"""Measures the on-line recogniser's action-level options, which the paper does
not have (hysteresis_frames, visit_fraction, next_action_rule), on rendered
synthetic tasks: every ordered pair of runs, FHDOF and SeqSLAM descriptors,
current-action accuracy and anticipated transitions per setting.

    PYTHONPATH=build/python .venv/bin/python scripts/sweep_online.py \
        [--out out/sweep] [--runs 4] [--tasks kallax,lack_side]

Renders the tasks with build/bin/artis_synth if absent; features are cached.
Prints a Markdown table (means over pairs) for docs/ONLINE.md.
"""
import argparse
import itertools
import subprocess
from pathlib import Path

import numpy as np

import artis

ROOT = Path(__file__).resolve().parents[1]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--out", default=str(ROOT / "out" / "sweep"))
    ap.add_argument("--runs", type=int, default=4)
    ap.add_argument("--tasks", default="kallax,lack_side")
    ap.add_argument("--methods", default="fhdof,seqslam")
    ap.add_argument("--hysteresis", default="1,3,5,10,20")
    ap.add_argument("--visit", default="0.1,0.25,0.5")
    args = ap.parse_args()
    out = Path(args.out)
    synth = ROOT / "build" / "bin" / "artis_synth"
    hyst = [int(v) for v in args.hysteresis.split(",")]
    visit = [float(v) for v in args.visit.split(",")]
    # One option varied at a time around the defaults (5, 0.25, first_pending);
    # the current action depends on hysteresis_frames only.
    grid = [(h, 0.25, "first_pending") for h in hyst]
    grid += [(5, v, "first_pending") for v in visit if v != 0.25]
    grid += [(5, 0.25, "reference_successor")]
    rows = {}
    for task in args.tasks.split(","):
        folder = out / task
        if not (folder / f"run{args.runs - 1:02d}.csv").exists():
            subprocess.run(
                [str(synth), "--task", task, "--runs", str(args.runs), "--size", "320x180",
                 "--seed", "7", "--min-step-frames", "40", "--max-step-frames", "80",
                 "--out", str(out), "-q"],
                check=True,
            )
        actions = artis.read_actions(str(folder / "actions.txt"))
        runs = [f"run{i:02d}" for i in range(args.runs)]
        for method in args.methods.split(","):
            feats = {
                r: artis.extract_features(str(folder / f"{r}.mp4"), method,
                                          cache_dir=str(out / "cache"), progress=False)[0]
                for r in runs
            }
            for ref, obs in itertools.permutations(runs, 2):
                for h, v, rule in grid:
                    rec = artis.OnlineRecognizer(
                        feats[ref], str(folder / f"{ref}.csv"), actions, method,
                        hysteresis_frames=h, visit_fraction=v, next_action_rule=rule)
                    cur, nxt, ann = [], [], []
                    for d in feats[obs]:
                        e = rec.push(d)
                        cur.append(e["action"])
                        nxt.append(e["next_action"])
                        ann.append(bool(e["announced"]))
                    rep = artis.evaluate_anticipation(
                        str(folder / f"{obs}.csv"), cur, nxt, ann)
                    rows.setdefault((method, h, v, rule), []).append(
                        (rep["current_accuracy"], rep["num_anticipated"],
                         rep["num_transitions"]))
    print("| method | hysteresis_frames | visit_fraction | next_action_rule | "
          "current accuracy | transitions anticipated |")
    print("|---|---|---|---|---|---|")
    for (method, h, v, rule), vals in sorted(rows.items()):
        acc = np.mean([a for a, _, _ in vals])
        got = sum(n for _, n, _ in vals)
        tot = sum(t for _, _, t in vals)
        print(f"| {method} | {h} | {v} | {rule} | {acc:.3f} | {got} / {tot} "
              f"({got / max(tot, 1):.2f}) |")


if __name__ == "__main__":
    main()
