"""artis.evaluate_dataset: the dataset evaluation of artis_eval from Python,
serial and on a Dask LocalCluster of 2 worker processes.

Known answers: the summary of the demo dataset (data/demo, methods fhdof and
seqslam, on-line metrics on) equals tests/apps/expected/eval_demo/summary.csv,
which artis_eval wrote before the evaluation moved into artis::pipeline; the
Dask run's summary equals the serial run's."""

import math

import numpy as np
import pytest

import artis
from artis.pipeline import table_from_csv

from conftest import ROOT

DEMO = ROOT / "data" / "demo"
EXPECTED = ROOT / "tests" / "apps" / "expected" / "eval_demo"
ARGS = dict(methods=["fhdof", "seqslam"], online=True, figures=0)


def _rows(table):
    """Rows of a DataFrame or structured array as tuples of str/float."""
    names = list(table.columns) if hasattr(table, "columns") else list(table.dtype.names)
    out = []
    for k in range(len(table)):
        row = []
        for n in names:
            v = table[n].iloc[k] if hasattr(table, "iloc") else table[n][k]
            row.append(str(v) if isinstance(v, (str, np.str_)) else float(v))
        out.append(tuple(row))
    return names, out


def _same(a, b, skip=()):
    na, ra = _rows(a)
    nb, rb = _rows(b)
    assert na == nb
    keep = [i for i, n in enumerate(na) if n not in skip]
    assert len(ra) == len(rb)
    for x, y in zip(ra, rb):
        for i in keep:
            if isinstance(x[i], float) and math.isnan(x[i]):
                assert isinstance(y[i], float) and math.isnan(y[i]), (na[i], x, y)
            else:
                assert x[i] == y[i], (na[i], x, y)


@pytest.fixture(scope="module")
def serial(tmp_path_factory):
    out = tmp_path_factory.mktemp("serial")
    summary = artis.evaluate_dataset(str(DEMO), out_dir=str(out), **ARGS)
    return out, summary


def test_serial_summary_equals_artis_eval(serial):
    out, summary = serial
    expected = table_from_csv((EXPECTED / "summary.csv").read_text())
    _same(summary, expected)
    # The same files as artis_eval, byte for byte where no timing is in them.
    for name in ("summary.csv", "classes.csv"):
        assert (out / name).read_text() == (EXPECTED / name).read_text(), name
    # Known answer (README of the fixture): seqslam F1 0.4545 on 2 pairs,
    # linear above random.
    names, rows = _rows(summary)
    by = {r[names.index("method")]: r for r in rows}
    assert by["seqslam"][names.index("f1")] == pytest.approx(0.4545, abs=1e-4)
    assert by["seqslam"][names.index("pairs")] == 2
    assert by["linear"][names.index("f1")] > by["random"][names.index("f1")]


def test_rerun_reuses_every_pair_and_numpy_without_pandas(serial):
    out, summary = serial
    again = artis.evaluate_dataset(str(DEMO), out_dir=str(out), as_pandas=False, **ARGS)
    assert isinstance(again, np.ndarray) and again.dtype.names[:3] == ("task", "method", "precision")
    assert again["pairs"].dtype == np.int64
    _same(again, summary)
    pairs = artis.evaluate_dataset(str(DEMO), out_dir=str(out), table="pairs", as_pandas=False, **ARGS)
    # 2 methods x 2 pairs, linear 2, random 2 x 5 seeds.
    assert len(pairs) == 16
    assert set(pairs["method"]) == {"fhdof", "seqslam", "linear", "random"}


def test_summary_json_records_the_run_and_reproduces_it(serial):
    """summary.json holds the version and the EvaluateOptions of the run; fed
    back, they give the same pairs (every one reused: same features, matcher
    and evaluation keys) and the same summary."""
    import json
    out, _summary = serial
    record = json.loads((out / "summary.json").read_text())
    assert record["artis_version"] == artis.library_version()
    config = record["config"]
    assert config["methods"] == ["fhdof", "seqslam"] and config["online"] is True
    assert config["figures"] == 0 and config["out_dir"] == str(out)
    assert record["pairs_total"] == 4 and len(record["summary"]) == 4
    o = artis.EvaluateOptions.from_dict(config)
    assert json.loads(o.to_json()) == config  # (to_dict: inf as a float)
    report = artis.run_evaluation(o)
    assert report.pairs_reused == report.pairs_total == 4
    assert report.summary_csv() == (EXPECTED / "summary.csv").read_text()


def test_bad_options_name_field_and_value(tmp_path):
    with pytest.raises(ValueError, match="nope"):
        artis.evaluate_dataset(str(DEMO), methods=["nope"], out_dir=str(tmp_path))
    with pytest.raises(ValueError, match="figures"):
        artis.evaluate_dataset(str(DEMO), methods=["seqslam"], out_dir=str(tmp_path), figures=-3)
    with pytest.raises(ValueError, match="table"):
        artis.evaluate_dataset(str(DEMO), out_dir=str(tmp_path), table="nope")


def test_plot_summary(serial, tmp_path):
    pytest.importorskip("matplotlib")
    import matplotlib

    matplotlib.use("Agg")
    _, summary = serial
    ax = artis.plot_summary(summary, "f1")
    assert len(ax.patches) == 4  # one task x (2 methods + 2 baselines)
    heights = sorted(p.get_height() for p in ax.patches)
    assert heights[-1] == pytest.approx(0.96, abs=1e-3)  # linear on the demo
    ax.figure.savefig(tmp_path / "summary.png")


def test_dask_local_cluster_gives_the_serial_summary(serial, tmp_path):
    try:
        from dask.distributed import Client, LocalCluster
    except ImportError:
        pytest.skip("dask[distributed] is not installed (requirements-dev.txt); skip")
    _, summary = serial
    with LocalCluster(n_workers=2, processes=True, threads_per_worker=1, dashboard_address=None) as cluster:
        with Client(cluster) as client:
            plan_out = tmp_path / "dask"
            got = artis.evaluate_dataset(str(DEMO), out_dir=str(plan_out), client=client, **ARGS)
            assert len(client.scheduler_info()["workers"]) == 2
    if hasattr(got, "attrs"):
        assert got.attrs["pairs_computed"] == 4
    _same(got, summary)
    assert (plan_out / "summary.csv").read_text() == (EXPECTED / "summary.csv").read_text()
    pairs = table_from_csv((plan_out / "pairs.csv").read_text())
    expected_pairs = table_from_csv((EXPECTED / "pairs.csv").read_text())
    _same(pairs, expected_pairs, skip=("seconds",))


def test_fixed_lag_columns_known_answer(tmp_path):
    """track.fixed_lag L > 0 with online=True: the summary gains fixed_lag and
    online_lagged_accuracy (the track row: the pooled counts of its pairs'
    JSON files; the baselines: NaN, no lag); L = 0 gives the columns of
    before, and the same values in them (the current step is the same)."""
    import json

    tiny = dict(size=(160, 90), min_step_frames=24, max_step_frames=40)
    ds = artis.generate_task(task="kallax", runs=2, seed=0, out_dir=str(tmp_path / "data"), **tiny)
    args = dict(methods=["track"], online=True, figures=0, cache_dir=str(tmp_path / "cache"),
                feature_options_json={"stack": {"methods": ["seqslam"]}}, as_pandas=False)
    out = tmp_path / "lag"
    lag = artis.evaluate_dataset(ds["dir"], out_dir=str(out), matcher_json='{"track": {"fixed_lag": 5}}', **args)
    names, rows = _rows(lag)
    by = {r[names.index("method")]: r for r in rows}
    assert set(by) == {"track", "linear", "random"}
    assert by["track"][names.index("fixed_lag")] == 5
    labelled = correct = 0
    for path in sorted((out / "kallax" / "track").glob("*.json")):
        online = json.loads(path.read_text())["online"]
        assert online["fixed_lag"] == 5
        labelled += online["lagged_labelled_frames"]
        correct += online["lagged_correct_frames"]
    assert labelled > 200
    assert by["track"][names.index("online_lagged_accuracy")] == pytest.approx(correct / labelled, abs=5e-5)
    for baseline in ("linear", "random"):
        assert math.isnan(by[baseline][names.index("fixed_lag")])
        assert math.isnan(by[baseline][names.index("online_lagged_accuracy")])
    record = json.loads((out / "summary.json").read_text())
    track = next(r for r in record["summary"] if r["method"] == "track")
    assert track["fixed_lag"] == 5
    assert next(r for r in record["summary"] if r["method"] == "linear")["fixed_lag"] is None

    none = artis.evaluate_dataset(ds["dir"], out_dir=str(tmp_path / "none"), **args)
    none_names, none_rows = _rows(none)
    assert not any("lag" in n for n in none_names)
    assert none_names == names[: len(none_names)] and len(names) - len(none_names) == 6
    for r, s in zip(rows, none_rows):
        for a, b in zip(r[: len(s)], s):
            assert (isinstance(a, float) and math.isnan(a) and math.isnan(b)) or a == b
