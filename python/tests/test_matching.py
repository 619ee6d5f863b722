"""Tests of artis.difference_matrix, enhance_contrast, seqslam_search,
seqslam_descriptor and seqslam_baseline against numpy references."""

import math

import numpy as np
import pytest

import artis


def _naive_enhance(s, window, mode):
    m, n = s.shape
    h = window // 2
    out = np.zeros_like(s, dtype=np.float64)
    for i in range(m):
        for j in range(n):
            if mode == "reference_1d":
                c0, c1 = j, j
            elif mode == "square_causal":
                c0, c1 = max(0, j - 2 * h), j
            else:
                c0, c1 = max(0, j - h), min(n - 1, j + h)
            w = s[max(0, i - h):min(m - 1, i + h) + 1, c0:c1 + 1].astype(np.float64)
            out[i, j] = 0.0 if w.size < 2 else (s[i, j] - w.mean()) / w.std(ddof=1)
    return out


def test_difference_matrix_matches_numpy():
    rng = np.random.default_rng(0)
    r = rng.normal(size=(31, 70)).astype(np.float32)
    o = rng.normal(size=(17, 70)).astype(np.float32)
    diff = r[:, None, :].astype(np.float64) - o[None, :, :]
    ssd = artis.difference_matrix(r, o)
    assert ssd.shape == (31, 17) and ssd.dtype == np.float32
    np.testing.assert_allclose(ssd, (diff**2).sum(-1) / 70, rtol=1e-4, atol=1e-4)
    sad = artis.difference_matrix(r, o, metric="sad", normalisation="reference_count")
    np.testing.assert_allclose(sad, np.abs(diff).sum(-1) / 31, rtol=1e-5)
    raw = artis.difference_matrix(r.astype(np.float64), o, normalisation="none")
    np.testing.assert_allclose(raw, (diff**2).sum(-1), rtol=1e-4, atol=1e-3)


@pytest.mark.parametrize("gemm", ["auto", "eigen", "blas"])
def test_difference_matrix_gemm_backends_agree(gemm):
    rng = np.random.default_rng(1)
    r = rng.normal(size=(120, 300)).astype(np.float32)
    o = rng.normal(size=(90, 300)).astype(np.float32)
    expected = ((r[:, None, :].astype(np.float64) - o[None, :, :]) ** 2).sum(-1) / 300
    if gemm == "blas" and artis.blas_info() == "none":
        with pytest.raises(ValueError, match="no BLAS"):
            artis.difference_matrix(r, o, gemm=gemm)
        return
    np.testing.assert_allclose(artis.difference_matrix(r, o, gemm=gemm), expected,
                               rtol=1e-4, atol=1e-4)
    with pytest.raises(ValueError, match="GEMM backend"):
        artis.difference_matrix(r, o, gemm="mkl")


def test_difference_matrix_errors():
    with pytest.raises(ValueError, match="descriptor sizes differ"):
        artis.difference_matrix(np.zeros((3, 4), np.float32), np.zeros((3, 5), np.float32))
    bad = np.zeros((3, 4), np.float32)
    bad[1, 1] = np.nan
    with pytest.raises(ValueError, match="NaN"):
        artis.difference_matrix(bad, np.zeros((3, 4), np.float32))
    with pytest.raises(ValueError, match="metric"):
        artis.difference_matrix(bad, bad, metric="l7")


@pytest.mark.parametrize("mode", ["square", "square_causal", "reference_1d"])
@pytest.mark.parametrize("window", [2, 5, 10])
def test_enhance_contrast_matches_naive_loop(mode, window):
    rng = np.random.default_rng(window)
    s = rng.uniform(1.0, 3.0, size=(23, 19)).astype(np.float32)
    out = artis.enhance_contrast(s, mode=mode, window=window, subtract_min=False)
    np.testing.assert_allclose(out, _naive_enhance(s, window, mode), atol=1e-4)
    shifted = artis.enhance_contrast(s, mode=mode, window=window)
    assert shifted.min() == pytest.approx(0.0, abs=1e-6)


def test_seqslam_search_hand_built_matrix():
    rng = np.random.default_rng(1)
    d = rng.uniform(0.5, 1.0, size=(80, 60)).astype(np.float32)
    truth = np.arange(60) + 10
    d[truth, np.arange(60)] = 0.0
    matches = artis.seqslam_search(d)
    assert matches.shape == (60, 4)
    np.testing.assert_array_equal(matches[:, 0], np.arange(60))
    assert np.all(matches[:5, 1] == -1) and np.all(matches[55:, 1] == -1)
    assert np.all(np.isnan(matches[:5, 2]))
    np.testing.assert_array_equal(matches[5:55, 1], truth[5:55])
    np.testing.assert_array_equal(matches[5:55, 2], 0.0)
    trailing = artis.seqslam_search(d, placement="trailing")
    np.testing.assert_array_equal(trailing[10:, 1], truth[10:])
    assert np.all(trailing[:10, 1] == -1)
    with pytest.raises(ValueError, match="ds"):
        artis.seqslam_search(d, ds=9)
    with pytest.raises(ValueError, match="placement"):
        artis.seqslam_search(d, placement="ahead")


def test_seqslam_descriptor_and_baseline():
    img = np.zeros((32, 64), np.uint8)
    img[:, 4::8] = 2  # columns 4..7 of every patch are brighter
    img[:, 5::8] = 2
    img[:, 6::8] = 2
    img[:, 7::8] = 2
    d = artis.seqslam_descriptor(img)
    assert d.shape == (2048,) and d.dtype == np.float32
    assert set(np.unique(d)) == {126.0, 128.0}
    color = np.repeat(img[:, :, None], 3, axis=2)
    np.testing.assert_array_equal(artis.seqslam_descriptor(color), d)
    assert artis.seqslam_descriptor(np.full((32, 64), 9, np.uint8)).max() == 0.0
    # Baseline: a smooth synthetic run against itself gives the diagonal.
    rng = np.random.default_rng(2)
    frames = np.cumsum(rng.normal(size=(60, 2048)), axis=0).astype(np.float32)
    matches, enhanced = artis.seqslam_baseline(frames, frames)
    assert enhanced.shape == (60, 60)
    np.testing.assert_array_equal(matches[5:55, 1], np.arange(5, 55))
    assert math.isnan(matches[0, 3])
