#!/usr/bin/env python3
"""Where the tracker's next-step announcements go wrong (docs/TRACKER.md, "Between steps").

For every ordered pair of a task dataset (cached features as for
scripts/sweep_tracker.py) and every observation transition a -> b (b's first
labelled frame t), reads the on-line tracker's outputs on frame t - 1, the
frame artis_eval's "next step announced" reads:

* announced: next action == b;
* current a / current b: the current action is still a, or already b;
* t - 1 unlabelled: the frame before b lies in a gap between two steps;
* the rule's ceiling: the after_current rule fed the TRUE current reference
  step and the TRUE done set (observation steps mapped to reference steps of
  the same action, the first not done), i.e. what a perfect tracker announces;

plus the on-line current-step accuracy (mean over pairs) and the frames
reported with confidence >= 0.9 (share of labelled frames, fraction right).

    PYTHONPATH=build/python .venv/bin/python scripts/analyse_next_step.py \\
        --dataset out/real/datasets/kallax --features out/feat/kallax \\
        --descriptor cnn+hofmbh --variants '{"off": {"announce_in_gaps": false}, "on": {}}'
"""

from __future__ import annotations

import argparse
import itertools
import json
import pathlib
import sys

import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import sweep_tracker as st  # noqa: E402

import artis  # noqa: E402


def segments(labels, actions):
    return [(actions.index(a), s, e) for a, s, e in sorted(labels, key=lambda x: x[1])]


def rule_ceiling(ref_segs, obs_segs):
    """after_current's announcement at the end of each observation step, fed
    the true current reference step and the true done set."""
    done = [False] * len(ref_segs)
    out = []
    for k, (a, _, _) in enumerate(obs_segs):
        cands = [j for j, s in enumerate(ref_segs) if s[0] == a]
        cur = None
        if cands:
            pending = [j for j in cands if not done[j]]
            cur = pending[0] if pending else cands[0]
        revisit = cur is not None and done[cur]
        if cur is not None:
            done[cur] = True
        if k + 1 == len(obs_segs):
            break
        if cur is None:
            out.append(-2)
            continue
        nxt = -1
        if not revisit:
            for d in range(1, len(ref_segs)):
                j = (cur + d) % len(ref_segs)
                if not done[j] and ref_segs[j][0] != a:
                    nxt = ref_segs[j][0]
                    break
        if nxt == -1:
            nxt = ref_segs[cur + 1][0] if cur + 1 < len(ref_segs) else -1
        out.append(nxt)
    return out


def analyse(dataset, feat, descriptor, overlay):
    actions, runs = st.load_runs(dataset)
    data = {}
    for r in runs:
        x, blocks = st.features(feat, r, descriptor)
        lab = st.read_labels(dataset / f"{r}.csv")
        data[r] = (x, blocks, lab, st.frame_actions(lab, actions, x.shape[0]))
    c = dict(n=0, announced=0, current_a=0, current_b=0, gap=0, ceiling=0)
    acc, hi, hi_ok, labelled = [], 0, 0, 0
    for i, j in itertools.permutations(runs, 2):
        xr, blocks, lr, _ = data[i]
        xo, _, lo, ao = data[j]
        track = dict(overlay)
        em = dict(track.get("emission", {}))
        if len(blocks) > 1:
            em["blocks"] = blocks
        track["emission"] = em
        on = artis.track_sequence(xr, xo, lr, actions, json.dumps({"track": track}))["online"]
        lab = ao >= 0
        acc.append(float(np.mean(on["action_id"][lab] == ao[lab])))
        sure = on["confidence"][lab] >= 0.9
        hi += int(sure.sum())
        hi_ok += int((on["action_id"][lab] == ao[lab])[sure].sum())
        labelled += int(lab.sum())
        obs = segments(lo, actions)
        ceiling = rule_ceiling(segments(lr, actions), obs)
        for k in range(len(obs) - 1):
            a, b, t = obs[k][0], obs[k + 1][0], obs[k + 1][1]
            if a == b or t < 1 or t >= len(ao):
                continue
            c["n"] += 1
            c["announced"] += int(on["next_action_id"][t - 1] == b)
            c["current_a"] += int(on["action_id"][t - 1] == a)
            c["current_b"] += int(on["action_id"][t - 1] == b)
            c["gap"] += int(ao[t - 1] < 0)
            c["ceiling"] += int(ceiling[k] == b)
    n = max(1, c["n"])
    return dict(pairs=len(acc), online=float(np.mean(acc)), transitions=c["n"],
                next_announced=c["announced"] / n, current_a=c["current_a"] / n,
                current_b=c["current_b"] / n, before_unlabelled=c["gap"] / n,
                rule_ceiling=c["ceiling"] / n, frames_conf_ge_0_9=hi / max(1, labelled),
                accuracy_conf_ge_0_9=hi_ok / max(1, hi))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--dataset", required=True, type=pathlib.Path)
    ap.add_argument("--features", required=True, type=pathlib.Path)
    ap.add_argument("--descriptor", default="cnn+hofmbh")
    ap.add_argument("--variants", default='{"default": {}}', help="JSON object name -> overlay of the 'track' options")
    a = ap.parse_args()
    for name, overlay in json.loads(a.variants).items():
        r = analyse(a.dataset, a.features, a.descriptor, overlay)
        print(f"{a.dataset.name} {name}: " + ", ".join(
            f"{k} {v:.3f}" if isinstance(v, float) else f"{k} {v}" for k, v in r.items()))
    return 0


if __name__ == "__main__":
    sys.exit(main())
