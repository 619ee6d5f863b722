"""extract_features / FeatureExtractor / load_features / save_features."""

import json

import h5py
import numpy as np
import pytest

import artis

# Small, fast settings for a 160x96 synthetic video: FAST keypoints (any
# density works), native working sizes, a 16x8 grid of 10x12 px cells
# (patch_size=0: grid and working size set freely).
SMALL = dict(detector="fast", fast_threshold=20, grid_cols=16, grid_rows=8,
             working_width=160, working_height=96, patch_size=0, flow_width=0)


def _noise(shape, seed):
    rng = np.random.default_rng(seed)
    a = rng.integers(0, 256, size=shape).astype(np.float64)
    # 3x3 box blur keeps FAST corners everywhere but makes the flow well posed.
    p = np.pad(a, 1, mode="edge")
    b = sum(p[i:i + shape[0], j:j + shape[1]] for i in range(3) for j in range(3)) / 9.0
    b = (b - b.min()) / (b.max() - b.min()) * 255.0
    return b.astype(np.uint8)


@pytest.fixture
def square_video(tmp_path):
    """A folder of PGM frames: a textured square moving right on a static
    textured background."""
    bg = _noise((96, 160), 1)
    sq = _noise((32, 32), 2)
    folder = tmp_path / "frames"
    folder.mkdir()
    for k in range(8):
        f = bg.copy()
        f[30:62, 20 + 4 * k:52 + 4 * k] = sq
        (folder / f"f{k}.pgm").write_bytes(b"P5 160 96 255\n" + f.tobytes())
    return folder


def test_extract_features_fhdof(square_video):
    x, meta = artis.extract_features(str(square_video), **SMALL)
    assert x.shape == (8, 16 * 8) and x.dtype == np.float32
    assert np.all(x[0] == 0)  # first-frame rule
    assert x[1:].max() > 0
    grid = x[3].reshape(8, 16)  # row-major grid rows x cols
    # Motion only around the square (rows 2..5, cols ~2..7), zero far right.
    assert grid[1:7, 11:15].max() < 1e-3  # outer ring: Farneback border effect
    assert grid[2:6, 2:8].sum() > 10
    assert meta["method"] == "fhdof"
    assert meta["frame_count"] == 8
    assert (meta["frame_width"], meta["frame_height"]) == (160, 96)
    assert (meta["grid_cols"], meta["grid_rows"]) == (16, 8)
    assert meta["options"]["detector"] == "fast"
    assert meta["options"]["winsize"] == 15
    assert meta["artis_version"] == artis.__version__
    assert "fhdof" in artis.feature_methods()


def test_extract_features_options_and_errors(square_video, tmp_path):
    x, meta = artis.extract_features(str(square_video), stride=2, grid_cols=8, grid_rows=4,
                                     first_frame="copy_second", threaded=False,
                                     **{k: v for k, v in SMALL.items()
                                        if k not in ("grid_cols", "grid_rows")})
    assert x.shape == (4, 32)
    np.testing.assert_array_equal(x[0], x[1])
    with pytest.raises(ValueError, match="winsize"):
        artis.extract_features(str(square_video), winsize_typo=3)
    with pytest.raises(ValueError, match="grid_cols"):
        artis.extract_features(str(square_video), grid_cols=0)
    with pytest.raises(ValueError, match="farneback"):
        artis.extract_features(str(square_video), flow="lk")
    with pytest.raises(ValueError, match="registered"):
        artis.extract_features(str(square_video), method="nope")
    with pytest.raises(artis.IoError, match="missing.mp4"):
        artis.extract_features(str(tmp_path / "missing.mp4"))


def test_streaming_extractor_matches_batch(square_video):
    batch, _ = artis.extract_features(str(square_video), **SMALL)
    e = artis.FeatureExtractor("fhdof", **SMALL)
    assert e.dim == 128 and e.grid == (16, 8) and e.method == "fhdof"
    assert e.options["grid_cols"] == 16
    rows = [e.push(f) for f in artis.VideoSource(str(square_video))]
    np.testing.assert_array_equal(np.stack(rows), batch)
    e.reset()
    assert np.all(e.push(next(iter(artis.VideoSource(str(square_video))))) == 0)


def test_save_load_round_trip_and_h5py(tmp_path):
    x = np.arange(24, dtype=np.float32).reshape(6, 4) / 7
    meta = dict(method="fhdof", options={"grid_cols": 2, "grid_rows": 2}, source="v.mp4",
                fps=25.0, frame_width=64, frame_height=48, grid_cols=2, grid_rows=2,
                extra={"k": [1, 2]})
    p = tmp_path / "f.h5"
    artis.save_features(str(p), x, meta)
    y, m = artis.load_features(str(p))
    np.testing.assert_array_equal(x, y)
    assert m["options"] == meta["options"] and m["extra"] == meta["extra"]
    assert m["frame_count"] == 6 and m["fps"] == 25.0 and m["source"] == "v.mp4"
    with h5py.File(p, "r") as f:
        d = f["features"]
        assert d.shape == (6, 4) and d.dtype == np.float32
        np.testing.assert_array_equal(d[()], x)
        assert d.attrs["method"] == "fhdof"  # str, not bytes
        assert json.loads(d.attrs["options"]) == meta["options"]
        assert int(d.attrs["frame_count"]) == 6
        assert d.attrs["artis_version"] == artis.__version__
    # float64 input is accepted and stored as float32.
    artis.save_features(str(p), x.astype(np.float64), meta)
    assert artis.load_features(str(p))[0].dtype == np.float32
    with pytest.raises(ValueError, match="non-finite"):
        bad = x.copy()
        bad[2, 1] = np.nan
        artis.save_features(str(tmp_path / "bad.h5"), bad, meta)
    assert not (tmp_path / "bad.h5").exists()
    with pytest.raises(ValueError, match="unknown meta key"):
        artis.save_features(str(tmp_path / "bad.h5"), x, {"methd": "x"})


def _write_h5(path, data, skip=(), **overrides):
    attrs = dict(method="fhdof", options="{}", source="x", frame_count=len(data), fps=25.0,
                 frame_width=64, frame_height=48, grid_cols=2, grid_rows=2,
                 artis_version="0.0.0", extra="{}")
    attrs.update(overrides)
    with h5py.File(path, "w") as f:
        d = f.create_dataset("features", data=data)
        for k, v in attrs.items():
            if k not in skip:
                d.attrs[k] = v


def test_malformed_files_are_rejected_naming_the_file(tmp_path):
    good = np.ones((3, 4), np.float32)
    _write_h5(tmp_path / "ok.h5", good)
    assert artis.load_features(str(tmp_path / "ok.h5"))[0].shape == (3, 4)
    cases = {
        "float64.h5": (dict(data=good.astype(np.float64)), "float32"),
        "3d.h5": (dict(data=np.ones((3, 2, 2), np.float32)), "2-D"),
        "noattr.h5": (dict(data=good, skip=("grid_cols",)), "grid_cols"),
        "typo.h5": (dict(data=good, fps="fast"), "fps"),
        "nan.h5": (dict(data=np.where(np.eye(3, 4) > 0, np.nan, 1).astype(np.float32)),
                   "non-finite"),
    }
    for name, (kwargs, needle) in cases.items():
        _write_h5(tmp_path / name, **kwargs)
        with pytest.raises(artis.IoError, match=needle) as e:
            artis.load_features(str(tmp_path / name))
        assert name in str(e.value)
    raw = (tmp_path / "ok.h5").read_bytes()
    (tmp_path / "cut.h5").write_bytes(raw[: len(raw) // 2])
    with pytest.raises(artis.IoError, match="cut.h5"):
        artis.load_features(str(tmp_path / "cut.h5"))
    with pytest.raises(artis.IoError, match="nofile.h5"):
        artis.load_features(str(tmp_path / "nofile.h5"))


def test_extract_shared_sample_video(shared):
    path = shared("data/video-samples/box.mp4")
    x, meta = artis.extract_features(str(path), detector="fast", working_width=320,
                                     working_height=180, patch_size=0, flow_width=160,
                                     end_frame=40)
    assert x.shape == (40, 64 * 36)
    assert np.isfinite(x).all() and x.max() > 0
    assert (meta["frame_width"], meta["frame_height"]) == (640, 480)
    assert meta["fps"] == pytest.approx(29.97, abs=0.01)


def test_extract_seqslam(square_video):
    assert "seqslam" in artis.feature_methods()
    x, meta = artis.extract_features(str(square_video), method="seqslam")
    assert x.shape == (8, 64 * 32) and meta["method"] == "seqslam"
    assert (meta["grid_cols"], meta["grid_rows"]) == (64, 32)
    x2, _ = artis.extract_features(str(square_video), method="seqslam", width=32, height=16)
    assert x2.shape == (8, 512)
