import numpy as np
import pytest

import artis


def test_version_matches_library():
    assert artis.__version__ == artis.library_version()
    assert artis.__version__.count(".") == 2


def test_video_source_streams_gesture_clip(shared):
    path = shared("data/gestures/PS7A1P1T1.avi")
    src = artis.VideoSource(str(path), width=160, grayscale=True, stride=2)
    assert src.native_size == (640, 480)
    assert src.frame_size == (160, 120)
    frames = list(src)
    assert len(frames) == len(src) == src.frame_count
    assert all(f.shape == (120, 160) and f.dtype == np.uint8 for f in frames)
    assert src.read() is None


def test_video_source_image_folder_natural_order(tmp_path):
    # 1x1-pixel-wide PGM images whose grey value encodes the frame number.
    for k in (10, 2, 1):
        (tmp_path / f"f{k}.pgm").write_bytes(b"P5 4 2 255\n" + bytes([k * 10] * 8))
    frames = list(artis.VideoSource(str(tmp_path), grayscale=True))
    assert [int(f[0, 0]) for f in frames] == [10, 20, 100]


def test_bad_sources_raise_ioerror_naming_path(tmp_path):
    with pytest.raises(artis.IoError, match="missing.mp4"):
        artis.VideoSource(str(tmp_path / "missing.mp4"))
    (tmp_path / "empty.mp4").write_bytes(b"")
    with pytest.raises(OSError, match="empty.mp4"):
        artis.VideoSource(str(tmp_path / "empty.mp4"))
    with pytest.raises(ValueError, match="stride = 0"):
        artis.VideoSource(str(tmp_path), stride=0)


def test_labels_roundtrip_and_errors(tmp_path):
    p = tmp_path / "run.csv"
    artis.write_labels(str(p), [("a", 0, 3), ("b", 6, 7), ("a", 8, 9)])
    assert artis.read_labels(str(p), ["a", "b"]) == [("a", 0, 3), ("b", 6, 7), ("a", 8, 9)]
    fa = artis.frame_actions(str(p), ["a", "b"], 11)
    assert fa.tolist() == [0, 0, 0, 0, -1, -1, 1, 1, 0, 0, -1]
    bad = tmp_path / "bad.csv"
    bad.write_text("action,start,end\nc,0,3\n")
    with pytest.raises(artis.IoError, match=r"bad.csv:2: unknown action 'c'"):
        artis.read_labels(str(bad), ["a", "b"])
