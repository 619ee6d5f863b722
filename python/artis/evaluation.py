"""One pair of runs scored by every metric, always beside the two trivial
baselines (the linear time warp and a random alignment), through the same
C++ metric code as ``artis_eval`` (see docs/EVALUATION.md)."""

from typing import Dict, Mapping, Optional, Sequence

import numpy as np

from ._artis import (
    LINEAR_BASELINE,
    RANDOM_BASELINE,
    evaluate_anticipation,
    evaluate_class_coverage,
    evaluate_frames,
    evaluate_step_accuracy,
    linear_time_warp_matches,
    random_matches,
    track_matches,
)


def _labels_with_names(labels):
    """(action, start, end) tuples for evaluate_anticipation (per-frame id
    arrays become runs of str(id), as the C++ conversion names them)."""
    if isinstance(labels, np.ndarray) or (
        isinstance(labels, (list, tuple)) and labels and not isinstance(labels[0], (list, tuple))
    ):
        ids = np.asarray(labels)
        out = []
        for f, a in enumerate(ids):
            if a < 0:
                continue
            if out and out[-1][0] == str(int(a)) and out[-1][2] == f - 1:
                out[-1] = (out[-1][0], out[-1][1], f)
            else:
                out.append((str(int(a)), f, f))
        return out
    return [(str(s[0]), int(s[1]), int(s[2])) for s in labels]


def evaluate_alignment(
    matches,
    ref_labels,
    obs_labels,
    ref_frames: int,
    obs_frames: int,
    actions: Optional[Sequence[str]] = None,
    fixed_threshold: float = 0.5,
) -> dict:
    """Every metric of one alignment: class-coverage P/R/F1 at the fixed
    threshold, frame-based P/R/F1, step accuracy (with per-class scores), and
    through the on-line action tracker the current-action accuracy and the
    next-step-announced rate. ``matches``: (N, 2..4) array."""
    m = np.asarray(matches, dtype=np.float64)
    if m.size == 0:
        m = m.reshape(0, 2)
    cc = evaluate_class_coverage(m, ref_labels, obs_labels, fixed_threshold=fixed_threshold)
    fr = evaluate_frames(m, ref_labels, obs_labels)
    st = evaluate_step_accuracy(m, ref_labels, obs_labels, fixed_threshold=fixed_threshold)
    ref_named = _labels_with_names(ref_labels)
    current, nxt = track_matches(m, obs_frames, ref_named, list(actions or []), ref_frames)
    an = evaluate_anticipation(_labels_with_names(obs_labels), current, nxt)
    return {
        "coverage_precision": cc.at_fixed.precision,
        "coverage_recall": cc.at_fixed.recall,
        "coverage_f1": cc.at_fixed.f1,
        "tp": cc.at_fixed.tp,
        "fp": cc.at_fixed.fp,
        "fn": cc.at_fixed.fn,
        "frame_precision": fr.precision,
        "frame_recall": fr.recall,
        "frame_f1": fr.f1,
        "step_accuracy": st.accuracy,
        "tracked_accuracy": an["current_accuracy"],
        "next_announced_rate": an["anticipation_rate"],
        "transitions": an["num_transitions"],
        "anticipated": an["num_anticipated"],
        "classes": {c.action: {"support": c.support, "accuracy": c.accuracy, "f1": c.f1,
                               "coverage": c.coverage, "coverage_hit": c.coverage_hit}
                    for c in st.classes},
    }


_MEAN_KEYS = (
    "coverage_precision", "coverage_recall", "coverage_f1", "frame_precision", "frame_recall",
    "frame_f1", "step_accuracy", "tracked_accuracy", "next_announced_rate",
)


def evaluate_with_baselines(
    matches_by_method: Mapping[str, np.ndarray],
    ref_labels,
    obs_labels,
    ref_frames: int,
    obs_frames: int,
    actions: Optional[Sequence[str]] = None,
    fixed_threshold: float = 0.5,
    seeds: Sequence[int] = (1, 2, 3, 4, 5),
) -> Dict[str, dict]:
    """:func:`evaluate_alignment` of every method's matches, plus the two
    baselines under the names ``artis.LINEAR_BASELINE`` ("linear") and
    ``artis.RANDOM_BASELINE`` ("random"; the mean of each figure over
    ``seeds``), at the same fixed threshold."""
    out = {name: evaluate_alignment(m, ref_labels, obs_labels, ref_frames, obs_frames, actions, fixed_threshold)
           for name, m in matches_by_method.items()}
    out[LINEAR_BASELINE] = evaluate_alignment(
        linear_time_warp_matches(ref_frames, obs_frames), ref_labels, obs_labels, ref_frames, obs_frames,
        actions, fixed_threshold)
    runs = [evaluate_alignment(random_matches(ref_frames, obs_frames, s), ref_labels, obs_labels, ref_frames,
                               obs_frames, actions, fixed_threshold) for s in seeds]
    rnd = {k: float(np.nanmean([r[k] for r in runs])) for k in _MEAN_KEYS}
    rnd["seeds"] = list(seeds)
    out[RANDOM_BASELINE] = rnd
    return out
