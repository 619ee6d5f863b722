"""Regressions of the bad-input probe (issue 14) through Python: clear errors
instead of a crashed interpreter or pybind11's "Unable to cast"."""

import subprocess
import sys

import h5py
import numpy as np
import pytest

import artis


def _image_folder(tmp_path):
    # Two 8x8 gray PGM frames (PGM needs no encoder library).
    d = tmp_path / "frames"
    d.mkdir()
    for k in range(2):
        (d / f"f{k}.pgm").write_bytes(b"P5\n8 8\n255\n" + bytes([40 * k] * 64))
    return d


def test_clip_list_naming_itself_raises_and_the_interpreter_survives(tmp_path):
    folder = _image_folder(tmp_path)
    (tmp_path / "self.txt").write_text(f"{folder}\nself.txt\n")
    (tmp_path / "a.txt").write_text("b.txt\n")
    (tmp_path / "b.txt").write_text("a.txt\n")
    for name in ("self.txt", "a.txt"):
        with pytest.raises(artis.IoError, match="names itself"):
            artis.VideoSource(str(tmp_path / name))
    # The same in a fresh interpreter: it must exit normally (a stack overflow
    # killed it with SIGSEGV).
    code = (
        "import artis, sys\n"
        "try:\n"
        f"    artis.VideoSource({str(tmp_path / 'self.txt')!r})\n"
        "except OSError as e:\n"
        "    print('raised', e)\n"
    )
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert r.returncode == 0, r.stderr
    assert "names itself" in r.stdout


def test_nan_frame_index_is_a_clear_value_error():
    labels = [("A", 0, 9)]
    with pytest.raises(ValueError, match=r"matches\[0, 0\] \(obs_frame\) must be a whole frame index, got nan"):
        artis.evaluate_class_coverage(np.array([[np.nan, 0.0]]), labels, labels)
    with pytest.raises(ValueError, match=r"ref_frame"):
        artis.evaluate_class_coverage(np.array([[0.0, 1e20]]), labels, labels)


def test_wrong_types_name_the_argument(tmp_path):
    with pytest.raises(TypeError, match=r"labels\[0\] start has the wrong type"):
        artis.evaluate_class_coverage(np.zeros((0, 2)), [("A", "zero", 9)], [("A", 0, 9)])
    with pytest.raises(TypeError, match=r"meta\['fps'\] has the wrong type"):
        artis.save_features(str(tmp_path / "f.h5"), np.zeros((2, 3), np.float32), {"fps": "fast"})
    assert not (tmp_path / "f.h5").exists()


def test_video_source_of_a_wrong_type_names_the_argument(tmp_path):
    with pytest.raises(TypeError, match=r"source \(a path or a list of paths\) has the wrong type: got 5 \(int\)"):
        artis.VideoSource(5)
    with pytest.raises(TypeError, match=r"source \(a path or a list of paths\)"):
        artis.VideoSource([str(tmp_path), 3])


def test_feature_files_are_extendible_and_read_by_h5py(tmp_path):
    x = np.arange(600 * 7, dtype=np.float32).reshape(600, 7)
    artis.save_features(str(tmp_path / "f.h5"), x, {"method": "seqslam"})
    with h5py.File(tmp_path / "f.h5", "r") as f:
        d = f["features"]
        assert d.shape == (600, 7) and d.maxshape == (None, 7) and d.chunks == (256, 7)
        np.testing.assert_array_equal(d[()], x)
        assert d.attrs["frame_count"] == 600
    y, meta = artis.load_features(str(tmp_path / "f.h5"))
    np.testing.assert_array_equal(y, x)
    assert [p.name for p in tmp_path.iterdir()] == ["f.h5"]
