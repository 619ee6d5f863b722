"""Tests of the features bindings: detect_surf against OpenCV's reference
keypoints, detect_keypoints, feature_histogram."""

from pathlib import Path

import numpy as np
import pytest

import artis

SURF_DIR = Path(__file__).resolve().parents[2].parent / "shared" / "reference" / "surf"


def _load_bgr(path):
    image_mod = pytest.importorskip("PIL.Image")
    with image_mod.open(path) as im:
        rgb = np.asarray(im.convert("RGB"))
    return np.ascontiguousarray(rgb[..., ::-1])


def _reference(stem):
    text = (SURF_DIR / f"{stem}.txt").read_text().split("\n")
    rows = [list(map(float, line.split())) for line in text if line.strip()]
    return np.array(rows, dtype=np.float64).reshape(-1, 7)


@pytest.mark.parametrize(
    "image,threshold,octaves,layers",
    [
        ("blobs_640x480", 100, 4, 3),
        ("cup_f100", 400, 4, 3),
        ("gesture_A1P2T1_f40", 50, 3, 4),
        ("noise_320x240", 100, 5, 2),
    ],
)
def test_detect_surf_reproduces_opencv(image, threshold, octaves, layers):
    png = SURF_DIR / f"{image}.png"
    if not png.exists():
        pytest.skip(f"{png} is absent (../shared not available)")
    ref = _reference(f"{image}.t{threshold}.o{octaves}.l{layers}")
    kps = artis.detect_surf(
        _load_bgr(png), hessian_threshold=threshold, n_octaves=octaves, n_octave_layers=layers
    )
    assert kps.dtype == np.float64
    assert kps.shape == (ref.shape[0], 6)
    np.testing.assert_allclose(kps[:, :2], ref[:, :2], atol=1e-3, rtol=0)
    np.testing.assert_array_equal(kps[:, 2], ref[:, 2])  # size
    np.testing.assert_allclose(kps[:, 3], ref[:, 3], rtol=1e-5)  # response
    np.testing.assert_array_equal(kps[:, 4:6], ref[:, 4:6])  # octave, class_id
    assert np.all(np.diff(kps[:, 3]) <= 0)  # sorted by response, descending


def test_detect_surf_colour_equals_gray_and_blob():
    image = np.zeros((200, 240), np.uint8)
    yy, xx = np.mgrid[:200, :240]
    image[(yy - 100) ** 2 + (xx - 120) ** 2 <= 12**2] = 255
    gray = artis.detect_surf(image)
    assert gray.shape[0] >= 1
    best = gray[0]
    assert abs(best[0] - 120) <= 1.5 and abs(best[1] - 100) <= 1.5
    assert best[5] == -1  # bright blob: negative trace
    colour = artis.detect_surf(np.ascontiguousarray(np.repeat(image[..., None], 3, axis=2)))
    np.testing.assert_array_equal(colour, gray)
    assert artis.detect_surf(np.full((64, 64), 77, np.uint8)).shape == (0, 6)


def test_detect_surf_rejects_bad_input():
    with pytest.raises(ValueError, match="n_octaves"):
        artis.detect_surf(np.zeros((50, 50), np.uint8), n_octaves=0)
    with pytest.raises(ValueError, match="uint8"):
        artis.detect_surf(np.zeros((50, 50), np.float32))


def test_detect_keypoints_detectors():
    rng = np.random.default_rng(0)
    image = rng.integers(0, 256, (120, 160), dtype=np.uint8)
    for name in ("fast", "orb", "agast", "gftt", "surf"):
        kps = artis.detect_keypoints(image, detector=name, max_keypoints=100)
        assert kps.ndim == 2 and kps.shape[1] == 6, name
        assert kps.shape[0] > 0, name
    assert artis.detect_keypoints(image, detector="gftt", max_keypoints=10).shape[0] <= 10
    np.testing.assert_array_equal(
        artis.detect_keypoints(image, detector="surf"), artis.detect_surf(image)
    )
    with pytest.raises(ValueError, match="valid"):
        artis.detect_keypoints(image, detector="sift")
    if not artis.have_opencv_surf():
        with pytest.raises(ValueError):
            artis.detect_keypoints(image, detector="opencv-surf")


def test_feature_histogram_counts():
    pts = np.array([[0, 0], [9.9, 9.9], [15, 5], [39.5, 19.5], [25, 12], [-1, 3], [40, 0]])
    h = artis.feature_histogram(pts, (40, 20), grid_cols=4, grid_rows=2, patch_size=0)
    assert h.dtype == np.float32 and h.shape == (2, 4)
    np.testing.assert_array_equal(h, [[2, 1, 0, 0], [0, 0, 1, 1]])
    default = artis.feature_histogram(np.array([[15.0, 15.0, 3.0]]), (960, 540))
    assert default.shape == (36, 64) and default[1, 1] == 1 and default.sum() == 1
    with pytest.raises(ValueError, match="working_width"):
        artis.feature_histogram(pts, (40, 20), grid_cols=4, grid_rows=2)
