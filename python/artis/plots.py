"""Plotting helpers (matplotlib, Agg canvas; no pyplot state is touched).

* :func:`plot_matches` -- matches over the class-coverage ground-truth areas,
  like the paper's Fig. 3: left panel the within-class areas (TP
  candidates), right panel the between-class areas (FP candidates),
  optionally over the difference / similarity matrix.
* :func:`plot_pr_curve` -- precision over recall for several methods.
* :func:`plot_similarity` -- a matrix as a heat map, optionally with matches.

Every function writes a PNG of exactly ``figsize * dpi`` pixels atomically
(a temporary file renamed onto ``path``) and returns ``path``. Axes: x =
observation frame, y = reference frame, frame 0 at the bottom left. Labels
are given as for :func:`artis.evaluate_class_coverage`: per-frame action ids
(-1 = unlabelled) or a sequence of ``(action, start, end)`` tuples.
"""

from __future__ import annotations

import os
from typing import Any, Mapping, Sequence

import numpy as np

__all__ = ["plot_matches", "plot_pr_curve", "plot_similarity"]

WITHIN_COLOR = "#3caa5a"
BETWEEN_COLOR = "#dc4646"
MATCH_COLOR = "#00288c"


def _figure(figsize, dpi):
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    fig = Figure(figsize=figsize, dpi=dpi)
    FigureCanvasAgg(fig)
    return fig


def _save(fig, path, dpi) -> str:
    path = os.fspath(path)
    folder = os.path.dirname(os.path.abspath(path))
    if not os.path.isdir(folder):
        raise OSError(f"Cannot write {path}: folder {folder} does not exist")
    tmp = os.path.join(folder, f".{os.path.basename(path)}.tmp.{os.getpid()}")
    try:
        fig.savefig(tmp, format="png", dpi=dpi)
        os.replace(tmp, path)
    finally:
        if os.path.exists(tmp):
            os.remove(tmp)
    return path


def _match_points(matches) -> np.ndarray:
    """(N, 2) int array [obs_frame, ref_frame] without kNoMatch rows."""
    if matches is None:
        return np.zeros((0, 2), dtype=np.int64)
    m = np.asarray(matches, dtype=np.float64)
    if m.size == 0:
        return np.zeros((0, 2), dtype=np.int64)
    if m.ndim != 2 or not 2 <= m.shape[1] <= 4:
        raise ValueError("matches must be an (N, 2..4) array [obs_frame, ref_frame, score, ratio]")
    pts = m[:, :2].astype(np.int64)
    return pts[pts[:, 1] >= 0]


def _label_extent(labels) -> int:
    """One past the last labelled frame."""
    if isinstance(labels, np.ndarray) or (
        isinstance(labels, Sequence) and len(labels) > 0 and isinstance(labels[0], (int, np.integer))
    ):
        ids = np.asarray(labels)
        labelled = np.nonzero(ids >= 0)[0]
        return int(labelled[-1]) + 1 if labelled.size else 0
    return max((int(seg[2]) + 1 for seg in labels), default=0)


def _heat_map(ax, matrix, is_similarity, n_obs, n_ref, alpha=1.0):
    m = np.asarray(matrix, dtype=np.float64)
    im = ax.imshow(
        m,
        origin="lower",
        aspect="auto",
        interpolation="nearest",
        cmap="gray_r" if is_similarity else "gray",
        extent=(-0.5, n_obs - 0.5, -0.5, n_ref - 0.5),
        alpha=alpha,
    )
    return im


def plot_matches(
    matrix,
    matches,
    ref_labels,
    obs_labels,
    path,
    *,
    title: str | None = None,
    matrix_is_similarity: bool = False,
    area_mode: str = "class-union",
    panels: str = "split",
    figsize: tuple[float, float] = (12.0, 5.6),
    dpi: int = 100,
) -> str:
    """Matches over the shaded ground-truth areas (the paper's Fig. 3).

    matrix: (reference frames x observation frames) difference or similarity
    matrix drawn as a grey-level heat map (alike = dark), or None.
    matches: (N, 2..4) array [obs_frame, ref_frame, ...]; ref_frame -1 rows
    are skipped. panels: "split" (within-class left, between-class right) or
    "combined" (one panel).
    """
    from matplotlib.patches import Patch, Rectangle
    from matplotlib.lines import Line2D

    from . import _artis

    if panels not in ("split", "combined"):
        raise ValueError(f'panels = "{panels}" must be "split" or "combined"')
    pts = _match_points(matches)
    if matrix is not None:
        matrix = np.asarray(matrix)
        if matrix.ndim != 2:
            raise ValueError("matrix must be 2-D (reference frames x observation frames)")
        n_ref, n_obs = matrix.shape
        if pts.size and (pts[:, 0].max() >= n_obs or pts[:, 1].max() >= n_ref):
            raise ValueError(f"matches lie outside the {n_ref} x {n_obs} matrix")
    else:
        n_ref = max(_label_extent(ref_labels), int(pts[:, 1].max()) + 1 if pts.size else 0, 1)
        n_obs = max(_label_extent(obs_labels), int(pts[:, 0].max()) + 1 if pts.size else 0, 1)
    areas = _artis.coverage_areas(ref_labels, obs_labels, area_mode)

    fig = _figure(figsize, dpi)
    kinds = [True, False] if panels == "split" else [None]
    axes = fig.subplots(1, len(kinds), squeeze=False)[0]
    for ax, kind in zip(axes, kinds):
        if matrix is not None:
            _heat_map(ax, matrix, matrix_is_similarity, n_obs, n_ref)
        count = 0
        for area in areas:
            if kind is not None and area.within_class != kind:
                continue
            count += 1
            color = WITHIN_COLOR if area.within_class else BETWEEN_COLOR
            for ref_start, ref_end, obs_start, obs_end in area.rects:
                ax.add_patch(
                    Rectangle(
                        (obs_start - 0.5, ref_start - 0.5),
                        obs_end - obs_start + 1,
                        ref_end - ref_start + 1,
                        facecolor=color,
                        edgecolor=color,
                        alpha=0.35,
                        linewidth=1.0,
                    )
                )
        if pts.size:
            ax.scatter(pts[:, 0], pts[:, 1], s=4, c=MATCH_COLOR, marker="o", linewidths=0, zorder=3)
        ax.set_xlim(-0.5, n_obs - 0.5)
        ax.set_ylim(-0.5, n_ref - 0.5)
        ax.set_xlabel("observation frame")
        ax.set_ylabel("reference frame")
        if kind is True:
            ax.set_title(f"within-class areas: {count} (TP candidates)", fontsize=10)
        elif kind is False:
            ax.set_title(f"between-class areas: {count} (FP candidates)", fontsize=10)
        else:
            ax.set_title("ground-truth areas", fontsize=10)
    handles = [
        Patch(facecolor=WITHIN_COLOR, alpha=0.35, edgecolor=WITHIN_COLOR, label="within-class area (TP candidate)"),
        Patch(facecolor=BETWEEN_COLOR, alpha=0.35, edgecolor=BETWEEN_COLOR, label="between-class area (FP candidate)"),
        Line2D([], [], marker="o", linestyle="", color=MATCH_COLOR, markersize=4, label="match"),
    ]
    fig.legend(handles=handles, loc="lower center", ncol=3, frameon=False, fontsize=9)
    if title:
        fig.suptitle(title)
    fig.subplots_adjust(left=0.07, right=0.98, bottom=0.18, top=0.88 if title else 0.92, wspace=0.2)
    return _save(fig, path, dpi)


def _curve(result: Any):
    """(recall, precision, marker (r, p) or None, best F1 or None) of a result-like."""
    if isinstance(result, Mapping):
        recall, precision = result["recall"], result["precision"]
        marker, best = None, result.get("best_f1")
    elif hasattr(result, "sweep"):
        # Leave out thresholds without any hit (precision undefined, reported as 0).
        defined = [c for c in result.sweep if c.tp + c.fp > 0]
        recall = [c.recall for c in defined]
        precision = [c.precision for c in defined]
        fixed = getattr(result, "at_fixed", None)
        marker = (fixed.recall, fixed.precision) if fixed is not None and fixed.tp + fixed.fp > 0 else None
        best = getattr(getattr(result, "best", None), "f1", None)
    elif hasattr(result, "recall") and hasattr(result, "precision"):
        recall, precision = result.recall, result.precision
        fixed = getattr(result, "at_fixed", None)
        marker = (fixed.recall, fixed.precision) if fixed is not None else None
        best = getattr(getattr(result, "best", None), "f1", None)
    else:
        recall, precision = result
        marker, best = None, None
    recall = np.asarray(recall, dtype=np.float64).ravel()
    precision = np.asarray(precision, dtype=np.float64).ravel()
    if recall.shape != precision.shape:
        raise ValueError(f"recall ({recall.size}) and precision ({precision.size}) differ in length")
    return recall, precision, marker, best


def plot_pr_curve(
    results,
    path,
    *,
    title: str = "Precision / recall",
    figsize: tuple[float, float] = (6.0, 6.0),
    dpi: int = 100,
) -> str:
    """Precision over recall for several methods.

    results: a mapping name -> result, or a sequence of results (named
    "method 0", ...). A result is a ClassCoverageResult or CoverageSummary
    (its sweep without the thresholds that give no hit at all, where precision
    is undefined; a large marker at its fixed threshold), a mapping with
    "recall" and "precision" arrays, or a (recall, precision) pair.
    """
    if not isinstance(results, Mapping):
        results = {f"method {i}": r for i, r in enumerate(results)}
    fig = _figure(figsize, dpi)
    ax = fig.subplots()
    for i, (name, result) in enumerate(results.items()):
        recall, precision, marker, best = _curve(result)
        color = f"C{i % 10}"
        label = name if best is None else f"{name} (best F1 {best:.2f})"
        ax.plot(recall, precision, "-o", color=color, markersize=3, linewidth=1.5, label=label)
        if marker is not None:
            ax.plot([marker[0]], [marker[1]], "o", color=color, markersize=9, markeredgecolor="k")
    ax.set_xlim(-0.02, 1.02)
    ax.set_ylim(-0.02, 1.02)
    ax.set_xlabel("recall")
    ax.set_ylabel("precision")
    ax.set_title(title)
    ax.grid(True, color="0.9")
    if results:
        ax.legend(loc="lower left", fontsize=9)
    fig.subplots_adjust(left=0.13, right=0.97, bottom=0.1, top=0.93)
    return _save(fig, path, dpi)


def plot_similarity(
    matrix,
    path,
    *,
    matches=None,
    is_similarity: bool = True,
    title: str | None = None,
    figsize: tuple[float, float] = (6.0, 5.0),
    dpi: int = 100,
) -> str:
    """A (reference x observation) matrix as a heat map with a colour bar,
    optionally with matches as dots."""
    m = np.asarray(matrix, dtype=np.float64)
    if m.ndim != 2:
        raise ValueError("matrix must be 2-D (reference frames x observation frames)")
    n_ref, n_obs = m.shape
    fig = _figure(figsize, dpi)
    ax = fig.subplots()
    im = ax.imshow(
        m,
        origin="lower",
        aspect="auto",
        interpolation="nearest",
        cmap="viridis",
        extent=(-0.5, n_obs - 0.5, -0.5, n_ref - 0.5),
    )
    fig.colorbar(im, ax=ax, label="similarity" if is_similarity else "difference")
    pts = _match_points(matches)
    if pts.size:
        ax.scatter(pts[:, 0], pts[:, 1], s=4, c="w", marker="o", linewidths=0)
    ax.set_xlim(-0.5, n_obs - 0.5)
    ax.set_ylim(-0.5, n_ref - 0.5)
    ax.set_xlabel("observation frame")
    ax.set_ylabel("reference frame")
    if title:
        ax.set_title(title)
    return _save(fig, path, dpi)
