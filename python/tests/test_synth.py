import numpy as np
import pytest

import artis

TINY = dict(size=(64, 36), min_step_frames=4, max_step_frames=8, min_gap_frames=1, max_gap_frames=3)


def test_synthetic_tasks_follow_table_one():
    assert artis.synthetic_tasks() == ["kallax", "lack_side", "lack_coffee", "lack_tv"]
    assert artis.synthetic_task_actions("lack_side") == [
        "attach legs", "spin legs", "rotate table", "put down"]
    assert len(artis.synthetic_task_actions("kallax")) == 6


def test_generate_task_writes_a_loadable_dataset(tmp_path):
    ds = artis.generate_task(task="kallax", runs=2, seed=0, out_dir=str(tmp_path), **TINY)
    assert ds["dir"] == str(tmp_path / "kallax")
    assert ds["actions"] == artis.synthetic_task_actions("kallax")
    runs = ds["runs"]
    assert [r["name"] for r in runs] == ["run00", "run01"]
    assert runs[0]["macro_order"] != runs[1]["macro_order"]
    assert runs[0]["person"] != runs[1]["person"]
    loaded = artis.load_task(ds["dir"])
    assert loaded["actions"] == ds["actions"]
    for r, l in zip(runs, loaded["runs"]):
        assert l["labels"] == r["labels"]
        src = artis.VideoSource(r["video"])
        assert src.frame_count == r["num_frames"] == len(list(src))
        align = r["alignment"]
        assert align.shape == (r["num_frames"],)
        labelled = np.zeros(r["num_frames"], bool)
        for _, s, e in r["labels"]:
            labelled[s:e + 1] = True
        assert np.all((align >= 0) == labelled)
        csv = np.loadtxt(r["align_path"], delimiter=",", skiprows=1, dtype=int)
        assert np.array_equal(csv[:, 1], align)
    # The reference aligns to itself.
    ref = runs[0]["alignment"]
    assert np.array_equal(ref[ref >= 0], np.nonzero(ref >= 0)[0])


def test_render_is_deterministic_and_seed_dependent():
    a = artis.render_synthetic_frames("lack_side", 1, [0, 5], size=(64, 36), seed=3)
    b = artis.render_synthetic_frames("lack_side", 1, [0, 5], size=(64, 36), seed=3)
    c = artis.render_synthetic_frames("lack_side", 1, [0, 5], size=(64, 36), seed=4)
    assert a[0].shape == (36, 64, 3) and a[0].dtype == np.uint8
    assert all(np.array_equal(x, y) for x, y in zip(a, b))
    assert not np.array_equal(a[1], c[1])


def test_bad_options_raise_value_error(tmp_path):
    with pytest.raises(ValueError, match="width"):
        artis.generate_task(size=(1922, 1080), out_dir=str(tmp_path))
    with pytest.raises(ValueError, match="billy"):
        artis.synthetic_task_actions("billy")
    with pytest.raises(ValueError, match="task"):
        artis.generate_task(task="billy", out_dir=str(tmp_path))


def test_options_object_exposes_every_field(tmp_path):
    o = artis.SyntheticTaskOptions()
    assert o.check() == (True, "")
    o.task, o.runs, o.width, o.height = "lack_coffee", 1, 64, 36
    o.min_step_frames, o.max_step_frames, o.min_gap_frames, o.max_gap_frames = 4, 6, 1, 2
    o.noise, o.tremor, o.codec = 0.0, 0.0, "MJPG"
    assert "lack_coffee" in repr(o)
    ds = artis.generate_task(o, str(tmp_path))
    assert ds["runs"][0]["video"].endswith(".avi")
    assert [a for a, _, _ in ds["runs"][0]["labels"]][-1] == "put down"
    o.width = 63
    ok, why = o.check()
    assert not ok and "width" in why
    with pytest.raises(ValueError, match="width"):
        artis.generate_task(o, str(tmp_path))
