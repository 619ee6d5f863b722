#!/usr/bin/env python3
"""Build a task dataset from ../shared/data/gestures (real clips, exact labels).

The gesture clips are PS7A<a>P<p>T<t>.avi: 3 arm gestures (A1 both arms
sideways to overhead, A2 one arm sideways, A3 both arms in front) x 3 persons
x 3 trials. A "run" of the task is one person's clips of the three gestures
played back to back in some order (a clip list `<run>.txt` that
artis.VideoSource plays as one video); its labels are the clip boundaries,
so the ground truth is exact. Each person performs the task in several macro
orders with different trials, like the paper's flat-pack runs.

    .venv/bin/python scripts/make_gestures_dataset.py --out out/datasets

writes out/datasets/gestures/{actions.txt, P1_o1.txt, P1_o1.csv, ...}. The
clips themselves are referenced by absolute path, never copied.
"""

from __future__ import annotations

import argparse
import os
import pathlib
import sys
import tempfile

ACTIONS = {
    1: "both arms sideways to overhead",
    2: "one arm sideways",
    3: "both arms in front",
}
# Macro orders (gesture numbers) and the trial used for each gesture.
ORDERS = [
    ((1, 2, 3), 1),
    ((2, 3, 1), 2),
    ((3, 1, 2), 3),
]


def atomic_write(path: pathlib.Path, text: str) -> None:
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.")
    with os.fdopen(fd, "w") as f:
        f.write(text)
    os.replace(tmp, path)


def main() -> int:
    root = pathlib.Path(__file__).resolve().parents[1]
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--clips", type=pathlib.Path, default=root.parent / "shared" / "data" / "gestures",
                    help="folder with PS7A<a>P<p>T<t>.avi (default: ../shared/data/gestures)")
    ap.add_argument("--out", type=pathlib.Path, default=root / "out" / "datasets",
                    help="dataset root; the task folder 'gestures' is made inside")
    ap.add_argument("--persons", type=int, nargs="+", default=[1, 2, 3])
    ap.add_argument("--orders", type=int, default=len(ORDERS), help="macro orders per person (1-3)")
    args = ap.parse_args()

    import artis  # noqa: E402  (the build's module; set-up puts it on the path)

    if not args.clips.is_dir():
        print(f"make_gestures_dataset: clip folder {args.clips} does not exist", file=sys.stderr)
        return 3
    task = args.out / "gestures"
    task.mkdir(parents=True, exist_ok=True)
    atomic_write(task / "actions.txt", "".join(ACTIONS[a] + "\n" for a in sorted(ACTIONS)))
    counts: dict[pathlib.Path, int] = {}
    for p in args.persons:
        for k, (order, trial) in enumerate(ORDERS[: args.orders], start=1):
            clips = [args.clips / f"PS7A{a}P{p}T{trial}.avi" for a in order]
            rows = ["action,start,end"]
            start = 0
            for a, clip in zip(order, clips):
                if clip not in counts:
                    counts[clip] = artis.VideoSource(str(clip)).frame_count
                n = counts[clip]
                rows.append(f"{ACTIONS[a]},{start},{start + n - 1}")
                start += n
            run = f"P{p}_o{k}"
            atomic_write(task / f"{run}.txt", "".join(str(c.resolve()) + "\n" for c in clips))
            atomic_write(task / f"{run}.csv", "\n".join(rows) + "\n")
            print(f"{task / run}: {len(clips)} clips, {start} frames, order {order}, trial {trial}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
