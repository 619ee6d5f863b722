#!/usr/bin/env python3
"""Figure of the tracker's current and next step around the gaps between steps
(docs/TRACKER.md, "Between steps"): for one ordered pair, the observation's
labelled steps (white = unlabelled frames between steps), then the on-line
current step and the announced next step with `announce_in_gaps` off and on.
A tick above a "next" row marks each transition a -> b whose frame before b
announced b (artis_eval's "next step announced before it starts").

    PYTHONPATH=build/python .venv/bin/python scripts/plot_between_steps.py \\
        --dataset out/real/datasets/kallax --features out/feat/kallax \\
        --ref run00 --obs run02 --out docs/tracker_between_steps.png
"""

import argparse
import json
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
from matplotlib.colors import ListedColormap

sys.path.insert(0, str(pathlib.Path(__file__).parent))
from sweep_tracker import features, frame_actions, load_runs, read_labels  # noqa: E402

import artis  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--dataset", required=True, type=pathlib.Path)
    ap.add_argument("--features", required=True, type=pathlib.Path)
    ap.add_argument("--ref", required=True)
    ap.add_argument("--obs", required=True)
    ap.add_argument("--descriptor", default="cnn+hofmbh")
    ap.add_argument("--out", required=True, type=pathlib.Path)
    a = ap.parse_args()
    actions, _ = load_runs(a.dataset)
    xr, blocks = features(a.features, a.ref, a.descriptor)
    xo, _ = features(a.features, a.obs, a.descriptor)
    lr = read_labels(a.dataset / f"{a.ref}.csv")
    lo = read_labels(a.dataset / f"{a.obs}.csv")
    truth = frame_actions(lo, actions, xo.shape[0])
    segs = sorted(lo, key=lambda s: s[1])
    trans = [(actions.index(segs[k + 1][0]), segs[k + 1][1]) for k in range(len(segs) - 1)
             if segs[k + 1][0] != segs[k][0]]
    rows, labels, ticks = [truth], ["observation's steps"], []
    for on in (False, True):
        em = {"blocks": blocks} if len(blocks) > 1 else {}
        opts = {"track": {"announce_in_gaps": on, "emission": em}}
        est = artis.track_sequence(xr, xo, lr, actions, json.dumps(opts))["online"]
        cur, nxt = est["action_id"], est["next_action_id"]
        lab = truth >= 0
        acc = float(np.mean(cur[lab] == truth[lab]))
        hit = [(t, nxt[t - 1] == b) for b, t in trans]
        name = "on" if on else "off"
        rows += [cur, nxt]
        labels += [f"current, rule {name} (accuracy {acc:.2f})",
                   f"next, rule {name} ({sum(h for _, h in hit)} of {len(hit)} announced)"]
        ticks.append((len(rows) - 1, hit))
    n_act = len(actions)
    cmap = ListedColormap(["white"] + [plt.get_cmap("tab10")(i) for i in range(n_act)])
    img = np.vstack([np.asarray(r) + 1 for r in rows])
    fig, ax = plt.subplots(figsize=(12, 3.6))
    ax.imshow(img, aspect="auto", interpolation="nearest", cmap=cmap, vmin=0, vmax=n_act)
    for _, t in trans:
        ax.axvline(t - 0.5, color="black", lw=0.6, ls=":")
    for row, hit in ticks:
        for t, ok in hit:
            ax.plot(t - 1, row - 0.5, marker="v", ms=6, color="green" if ok else "red",
                    markeredgecolor="black", markeredgewidth=0.4)
    ax.set_yticks(range(len(rows)))
    ax.set_yticklabels(labels, fontsize=8)
    ax.set_xlabel(f"observation frame ({a.obs}; reference {a.ref}); dotted: a step starts; "
                  "triangle on the frame before: green = the next step was announced, red = not")
    handles = [plt.Rectangle((0, 0), 1, 1, color=cmap(i + 1)) for i in range(n_act)]
    handles.append(plt.Rectangle((0, 0), 1, 1, facecolor="white", edgecolor="grey"))
    ax.legend(handles, actions + ["unlabelled / none"], fontsize=7, ncol=4, loc="upper center",
              bbox_to_anchor=(0.5, -0.28), frameon=False)
    ax.set_title(f"{a.dataset.name}: current and next step with announce_in_gaps off and on", fontsize=10)
    fig.tight_layout()
    fig.savefig(a.out, dpi=110)
    print(f"wrote {a.out}")


if __name__ == "__main__":
    sys.exit(main())
