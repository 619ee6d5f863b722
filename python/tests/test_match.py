import json
import pathlib

import numpy as np
import pytest

import artis

ROOT = pathlib.Path(__file__).resolve().parents[2]
DEMO = ROOT / "data" / "demo" / "kallax"


def segment_run(order, length=50, dim=32, seed=0):
    """Piecewise runs: segment k has its own appearance that drifts with time."""
    rng = np.random.default_rng(1234)
    base = np.abs(rng.normal(size=(4, dim)))
    drift = rng.normal(size=(4, dim))
    noise = np.random.default_rng(seed)
    rows = []
    for k in order:
        for t in range(length):
            rows.append(np.abs(base[k] + 0.8 * (t / length) * drift[k]) +
                        0.05 * np.abs(noise.normal(size=dim)))
    return np.asarray(rows, dtype=np.float32)


@pytest.mark.parametrize("method", ["fhdof", "seqslam", "tpdf"])
def test_match_arrays_self_and_swapped(method):
    ref = segment_run([0, 1, 2, 3], seed=1)
    opts = {"tpdf": {"pooling": {"window": 10}, "consistency": {"min_chain_length": 5}}}
    r = artis.match(ref, segment_run([0, 1, 2, 3], seed=2), method=method, options=opts)
    m = r["matches"]
    assert m.shape[1] == 4
    good = m[m[:, 1] >= 0]
    assert len(good) > 150
    assert np.mean(np.abs(good[:, 1] - good[:, 0]) <= 6) > 0.9
    assert r["higher_is_better"] == (method == "tpdf")
    # Observation order 0 2 1 3: frames of action 2 (obs 50..99) map to ref 100..149.
    r = artis.match(ref, segment_run([0, 2, 1, 3], seed=3), method=method, options=opts)
    m = r["matches"]
    mid = m[(m[:, 0] >= 60) & (m[:, 0] < 90) & (m[:, 1] >= 0)]
    assert len(mid) > 15
    assert np.mean((mid[:, 1] >= 100) & (mid[:, 1] < 150)) > 0.9


def test_match_options_are_checked_and_recorded():
    ref = segment_run([0, 1], seed=1)
    r = artis.match(ref, ref, method="fhdof", options='{"fhdof": {"search": {"ds": 14}}}')
    assert json.loads(r["options"])["fhdof"]["search"]["ds"] == 14
    with pytest.raises(ValueError, match="fhdof.search.dss"):
        artis.match(ref, ref, options={"fhdof": {"search": {"dss": 3}}})
    with pytest.raises(ValueError, match="descriptor sizes differ"):
        artis.match(ref, ref[:, :8])
    assert json.loads(artis.matcher_options())["tpdf"]["similarity"]["k"] == 0.5


def test_match_sources_with_cache(tmp_path):
    if not (DEMO / "run00.mp4").exists():
        pytest.skip("data/demo is absent")
    r = artis.match(str(DEMO / "run00.mp4"), str(DEMO / "run01.mp4"), method="seqslam",
                    cache_dir=str(tmp_path))
    assert len(list(tmp_path.glob("*.h5"))) == 2
    assert r["matrix"].shape == (346, 334)
    assert (r["matches"][:, 1] >= 0).sum() > 200
