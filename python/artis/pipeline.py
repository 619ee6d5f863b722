"""The dataset evaluation of ``artis_eval`` from Python: one call into the
C++ pipeline (``artis::pipeline``, include/artis/pipeline/*.h) per task, run
in this process or mapped onto a Dask cluster, and the tables as a
``pandas.DataFrame`` (pandas is optional: without it, numpy structured
arrays).

The evaluation is a plan of independent tasks: one feature extraction per
run and method, one match per pair of runs and method, and a reduce step
(baselines, summaries, tables, figures). ``evaluate_dataset(...,
client=dask.distributed.Client(...))`` submits the extractions, then the
pairs, to the cluster's workers (each a call into the library on a worker,
which must see the same dataset and output folder, e.g. a shared file
system) and reduces their results here with the same library code as the
serial run, so the summary is the same.
"""

import csv
import io
import json
import tempfile
from typing import Any, Dict, Mapping, Optional, Sequence

import numpy as np

from . import _artis

try:  # pandas is optional.
    import pandas as _pd
except ImportError:  # pragma: no cover - exercised where pandas is absent
    _pd = None

_TABLES = ("summary", "pairs", "classes")
# The feature methods whose options feature_options_json may set (the
# EvaluateOptions groups features.<method>; "stack": the track matcher's).
_FEATURE_OPTIONS = ("seqslam", "cnn", "hofmbh", "hands", "stack")


def _options(settings: Mapping[str, Any]) -> "_artis.EvaluateOptions":
    """EvaluateOptions from the plain nested dict of EvaluateOptions.to_dict()
    (plain, so that it pickles to Dask workers)."""
    return _artis.EvaluateOptions.from_dict(dict(settings))


def _run_extraction(settings: Mapping[str, Any], task: str) -> None:
    _artis.run_extraction_task(task, _options(settings))


def _run_pair(settings: Mapping[str, Any], task: str):
    return _artis.run_pair_task(task, _options(settings))


def _convert(values):
    """A CSV column as int64, float64 (empty = NaN) or str."""
    try:
        if all(v != "" for v in values):
            return np.array([int(v) for v in values], dtype=np.int64)
    except ValueError:
        pass
    try:
        return np.array([float(v) if v != "" else np.nan for v in values], dtype=np.float64)
    except ValueError:
        return np.array(values, dtype=str)


def table_from_csv(text: str, as_pandas: Optional[bool] = None):
    """A CSV table (as the evaluation writes it) as a pandas.DataFrame, or a
    numpy structured array when pandas is absent or ``as_pandas`` is False.
    Columns are int64, float64 (an empty field is NaN) or str."""
    rows = list(csv.reader(io.StringIO(text)))
    header, body = rows[0], rows[1:]
    columns = {name: _convert([r[i] for r in body]) for i, name in enumerate(header)}
    if as_pandas is None:
        as_pandas = _pd is not None
    if as_pandas:
        if _pd is None:
            raise ImportError("as_pandas=True needs pandas")
        return _pd.DataFrame(columns)
    dtype = [(name, col.dtype) for name, col in columns.items()]
    out = np.empty(len(body), dtype=dtype)
    for name, col in columns.items():
        out[name] = col
    return out


def evaluate_dataset(
    path: str,
    methods: Sequence[str] = ("fhdof", "tpdf", "seqslam"),
    out_dir: Optional[str] = None,
    *,
    pairs: Optional[str] = None,
    cache_dir: Optional[str] = None,
    figures: Optional[int] = None,
    online: Optional[bool] = None,
    fixed_threshold: Optional[float] = None,
    random_seeds: Optional[int] = None,
    frame_tolerance: Optional[int] = None,
    matcher_json: Optional[str] = None,
    feature_options_json: Optional[Mapping[str, str]] = None,
    progress: bool = False,
    client: Any = None,
    table: str = "summary",
    as_pandas: Optional[bool] = None,
):
    """Evaluates matchers on a dataset of task folders as ``artis_eval``
    does (same files under ``out_dir``, same numbers) and returns one of its
    tables: ``table="summary"`` (summary.csv: one row per task and method or
    baseline), ``"pairs"`` (pairs.csv) or ``"classes"`` (classes.csv), as a
    pandas.DataFrame (numpy structured array without pandas).

    Options left at None keep artis_eval's defaults (EvaluateOptions).
    ``feature_options_json``: per feature method (seqslam, cnn, hofmbh,
    hands, stack) its options as JSON text or a dict, e.g. ``{"stack":
    {"methods": ["seqslam"]}}`` for the track matcher. With ``online=True``
    and ``matcher_json='{"track": {"fixed_lag": L}}'``, L > 0, the summary
    and pairs tables gain the track method's fixed-lag columns
    (``fixed_lag``, ``online_lagged_accuracy``, ...; docs/EVALUATION.md,
    "Fixed lag"); without a lag they are absent.
    ``out_dir`` None: a new temporary folder. ``client``: a
    ``dask.distributed.Client``; the extraction and pair tasks then run on
    its workers. The report (counts, out_dir) is in ``result.attrs`` for a
    DataFrame.
    """
    if table not in _TABLES:
        raise ValueError(f"table must be one of {_TABLES}, got {table!r}")
    if out_dir is None:
        out_dir = tempfile.mkdtemp(prefix="artis_eval_")
    settings: Dict[str, Any] = {
        "dataset": str(path),
        "methods": list(methods),
        "out_dir": str(out_dir),
        "progress": bool(progress),
    }
    # The keyword arguments by their place in EvaluateOptions (its fields:
    # EvaluateOptions.fields(); docs/OPTIONS.md).
    given = {
        "pairs": pairs,
        "cache_dir": cache_dir,
        "figures": figures,
        "online": online,
        "coverage.fixed_threshold": fixed_threshold,
        "random_baseline.seeds": random_seeds,
        "frames.frame_tolerance": frame_tolerance,
    }
    settings.update({k: v for k, v in given.items() if v is not None})
    if matcher_json is not None:
        settings["matcher"] = json.loads(matcher_json)
    for method, text in (feature_options_json or {}).items():
        if method not in _FEATURE_OPTIONS:
            raise ValueError(
                f"feature_options_json: '{method}' takes no options here ({', '.join(_FEATURE_OPTIONS)}; "
                "FHDOF: features.fhdof of EvaluateOptions)")
        settings[f"features.{method}"] = json.loads(text) if isinstance(text, str) else dict(text)
    options = _options(settings)
    ok, why = options.check()
    if not ok:
        raise ValueError(f"EvaluateOptions: {why}")
    settings = options.to_dict()  # every field, plain: pickles to workers
    if client is None:
        report = _artis.run_evaluation(options)
    else:
        plan = _artis.plan_evaluation(options)
        extractions = client.map(
            _run_extraction, [settings] * len(plan.extraction_tasks), plan.extraction_tasks, pure=False
        )
        client.gather(extractions)
        futures = client.map(_run_pair, [settings] * len(plan.pair_tasks), plan.pair_tasks, pure=False)
        results = client.gather(futures)
        report = _artis.reduce_evaluation(plan, results, options)
    text = {"summary": report.summary_csv, "pairs": report.pairs_csv, "classes": report.classes_csv}[table]()
    result = table_from_csv(text, as_pandas)
    if _pd is not None and isinstance(result, _pd.DataFrame):
        result.attrs.update(
            out_dir=str(out_dir),
            tasks=report.tasks,
            pairs_total=report.pairs_total,
            pairs_computed=report.pairs_computed,
            pairs_reused=report.pairs_reused,
        )
    return result


def plot_summary(summary, metric: str = "f1", ax=None):
    """Bar chart of one column of an evaluate_dataset summary (DataFrame or
    structured array) per task and method, baselines hatched; returns the
    matplotlib Axes."""
    import matplotlib.pyplot as plt

    if ax is None:
        _, ax = plt.subplots(figsize=(7, 3.5))
    tasks = list(dict.fromkeys(str(t) for t in np.asarray(summary["task"])))
    methods = list(dict.fromkeys(str(m) for m in np.asarray(summary["method"])))
    width = 0.8 / max(1, len(methods))
    task_col = np.asarray(summary["task"]).astype(str)
    method_col = np.asarray(summary["method"]).astype(str)
    values = np.asarray(summary[metric], dtype=float)
    baseline = np.asarray(summary["baseline"]).astype(bool)
    for k, m in enumerate(methods):
        ys = []
        for t in tasks:
            sel = (task_col == t) & (method_col == m)
            ys.append(values[sel][0] if sel.any() else np.nan)
        is_baseline = bool(baseline[method_col == m].any())
        ax.bar(
            np.arange(len(tasks)) + (k - (len(methods) - 1) / 2) * width,
            ys,
            width,
            label=m,
            hatch="//" if is_baseline else None,
            edgecolor="black" if is_baseline else None,
        )
    ax.set_xticks(np.arange(len(tasks)))
    ax.set_xticklabels(tasks)
    ax.set_ylim(0, 1.2)  # room for the legend above the bars
    ax.set_yticks(np.linspace(0, 1, 6))
    ax.set_ylabel(metric)
    ax.legend(fontsize="small", ncol=min(len(methods), 5), loc="upper center")
    return ax
