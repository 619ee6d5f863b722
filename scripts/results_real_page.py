#!/usr/bin/env python3
"""Writes docs/RESULTS_REAL.md from artis_eval output folders (summary.csv,
pairs.csv, classes.csv); called by scripts/evaluate_real.sh.

    results_real_page.py --out docs/RESULTS_REAL.md --seconds S --commit C \
        --methods fhdof,seqslam,tpdf NAME=OUT_DIR ...
"""

from __future__ import annotations

import argparse
import csv
import datetime
import math
import os
import pathlib
import statistics
import tempfile

BASELINES = ("linear", "random")
DESCRIPTIONS = {
    "pskus": "real hospital hand-washing, 13 runs, each a different person and order (../shared/data/pskus)",
    "gestures": "real arm gestures, 3 persons x 3 macro orders (../shared/data/gestures); note: TPDF's "
                "default window W = 30 was chosen on these clips (docs/TPDF.md), so TPDF's figures here are not "
                "held out",
    "kallax": "synthetic KALLAX assembly (artis_synth, 320x180)",
    "lack_side": "synthetic LACK side table (artis_synth, 320x180)",
}


def num(row, key):
    v = row.get(key, "")
    try:
        return float(v)
    except (TypeError, ValueError):
        return math.nan


def fmt(v, digits=2):
    return "–" if v is None or (isinstance(v, float) and math.isnan(v)) else f"{v:.{digits}f}"


def pct(v):
    return "–" if math.isnan(v) else f"{100 * v:.1f} %"


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def task_tables(name, folder, methods):
    summary = {r["method"]: r for r in read_csv(folder / "summary.csv")}
    pairs = read_csv(folder / "pairs.csv")
    classes = read_csv(folder / "classes.csv") if (folder / "classes.csv").exists() else []
    columns = [m for m in methods if m in summary] + [b for b in BASELINES if b in summary]
    n_pairs = int(summary[columns[0]]["pairs"]) if columns else 0
    mean_f1 = {}
    for m in columns:
        vals = [num(r, "f1") for r in pairs if r["method"] == m]
        vals = [v for v in vals if not math.isnan(v)]
        mean_f1[m] = (statistics.mean(vals), statistics.pstdev(vals)) if vals else (math.nan, math.nan)

    def online_or_tracked(m, online_key, tracked_key):
        if m in BASELINES:
            return fmt(num(summary[m], tracked_key)) + "¹"
        return fmt(num(summary[m], online_key))

    rows = [
        ("class-coverage F1 at the fixed threshold 0.5 (pooled TP/FP/FN)",
         lambda m: fmt(num(summary[m], "f1"))),
        ("class-coverage F1 at 0.5, mean ± sd over pairs",
         lambda m: f"{fmt(mean_f1[m][0])} ± {fmt(mean_f1[m][1])}"),
        ("frame-based F1", lambda m: fmt(num(summary[m], "frame_f1"))),
        ("frame accuracy (step of the matched reference frame)",
         lambda m: fmt(num(summary[m], "step_accuracy"))),
        ("off-line matches through the action tracker: current-step accuracy",
         lambda m: fmt(num(summary[m], "tracked_accuracy"))),
        ("off-line matches through the action tracker: next step announced before it starts",
         lambda m: fmt(num(summary[m], "next_announced_rate"))),
        ("on-line current-step accuracy",
         lambda m: online_or_tracked(m, "online_current_accuracy", "tracked_accuracy")),
        ("on-line next step announced before it starts",
         lambda m: online_or_tracked(m, "online_next_announced_rate", "next_announced_rate")),
        ("on-line: share of labelled frames with confidence ≥ 0.9",
         lambda m: "–" if m in BASELINES else pct(num(summary[m], "online_high_conf_share"))),
        ("on-line: fraction right among frames with confidence ≥ 0.9",
         lambda m: "–" if m in BASELINES else fmt(num(summary[m], "online_high_conf_accuracy"))),
        ("on-line: expected calibration error of the confidence",
         lambda m: "–" if m in BASELINES else fmt(num(summary[m], "online_ece"))),
    ]
    transitions = summary[columns[0]]["transitions"] if columns else "0"
    out = [f"## {name}", "", f"{DESCRIPTIONS.get(name, name)}; {n_pairs} ordered pairs, "
           f"{transitions} observation transitions in all.", ""]
    out.append("| " + " | ".join(["metric"] + columns) + " |")
    out.append("|---|" + "---:|" * len(columns))
    for label, f in rows:
        out.append("| " + " | ".join([label] + [f(m) for m in columns]) + " |")
    out.append("")
    if classes:
        actions = []
        for r in classes:
            if r["action"] not in actions:
                actions.append(r["action"])
        by = {(r["method"], r["action"]): r for r in classes}
        out += [f"Per class ({name}): frame accuracy / F1 of the class / within-class areas hit at 0.5 "
                "(pooled over pairs).", ""]
        out.append("| " + " | ".join(["action"] + columns) + " |")
        out.append("|---|" + "---:|" * len(columns))
        for a in actions:
            cells = []
            for m in columns:
                r = by.get((m, a))
                if r is None:
                    cells.append("")
                    continue
                cells.append(f"{fmt(num(r, 'accuracy'))} / {fmt(num(r, 'f1'))} / "
                             f"{r['coverage_hits']} of {r['coverage_areas']}")
            out.append("| " + " | ".join([a] + cells) + " |")
        out.append("")
    return out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--out", type=pathlib.Path, required=True)
    ap.add_argument("--seconds", type=int, required=True)
    ap.add_argument("--commit", required=True)
    ap.add_argument("--methods", required=True)
    ap.add_argument("--note", default="", help="a sentence about the run (e.g. the uncached time)")
    ap.add_argument("tasks", nargs="+", help="NAME=artis_eval output folder")
    a = ap.parse_args()
    methods = [m for m in a.methods.split(",") if m]
    now = datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC")
    lines = [
        "# Results on real footage, beside the trivial baselines",
        "",
        "Generated by `scripts/evaluate_real.sh` (do not edit by hand) on commit "
        f"`{a.commit}`, {now}, in {a.seconds} s on the project's shared 2-core machine "
        "(features cached across runs; a rerun with the cache takes a fraction of that)."
        + (f" {a.note}" if a.note else ""),
        "",
        "Every method `artis_eval` knows (" + ", ".join(f"`{m}`" for m in methods) + ") with its "
        "default options, on **every ordered pair** of runs of each task (one run the reference, "
        "another the observation), off-line (`artis_eval`) and on-line (`artis_eval --online`: the "
        "same pair frame by frame through `OnlineRecognizer`). Nothing is tuned on the pairs it is "
        "scored on: the class-coverage threshold is the fixed 0.5, every option is a default.",
        "",
        "Beside every method, the two trivial baselines, scored by the same metric code "
        "(`include/artis/eval/baselines.h`):",
        "",
        "* **linear**: the linear time warp, observation frame j of n → reference frame "
        "round(j (m − 1) / (n − 1)), the diagonal;",
        "* **random**: every observation frame → a uniformly drawn reference frame, counts summed over "
        "5 seeds (1..5).",
        "",
        "How to read the rows (definitions in docs/EVALUATION.md):",
        "",
        "* *frame accuracy*: labelled observation frames whose matched reference frame carries their "
        "action (unmatched = wrong);",
        "* *action tracker*: the matches go frame by frame through the on-line recognizer's "
        "action-tracking rule (`online::TrackMatches`: hysteresis 5 frames, visited segments, "
        "next = first pending step); *next step announced* = the share of observation transitions "
        "a → b at frame t for which b was the announced next step at frame t − 1;",
        "* ¹ the baselines have no on-line run: their on-line rows repeat their tracked values "
        "(random is causal; the linear warp knows the run's length in advance);",
        "* *confidence ≥ 0.9*: share of labelled frames the on-line recognizer reported with "
        "confidence ≥ 0.9, and the fraction of those whose current step was right (a calibrated "
        "confidence has ≥ 0.9 there); pooled over pairs.",
        "",
        "Targets of issue #11 for comparison: on-line current-step accuracy ≥ 0.90, next step "
        "announced ≥ 0.90, class-coverage F1 ≥ 0.90, F1 and frame accuracy ≥ 2× the linear time "
        "warp's, ≥ 90 % right at confidence ≥ 0.9.",
        "",
    ]
    for t in a.tasks:
        name, folder = t.split("=", 1)
        folder = pathlib.Path(folder)
        if not (folder / "summary.csv").exists():
            lines += [f"## {name}", "", "(not run: no summary.csv)", ""]
            continue
        lines += task_tables(name, folder, methods)
    a.out.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=a.out.parent, prefix=".results_real.")
    with os.fdopen(fd, "w") as f:
        f.write("\n".join(lines))
    os.replace(tmp, a.out)


if __name__ == "__main__":
    main()
