"""Class-coverage and frame-based evaluation through Python (the hand-worked
cases of tests/eval/*_test.cc) and the matplotlib plotting helpers."""

import numpy as np
import pytest

import artis


def line(obs_begin, obs_end, ref_offset):
    return [[o, o + ref_offset] for o in range(obs_begin, obs_end)]


def arr(rows):
    return np.asarray(rows, dtype=np.float64).reshape(-1, 2)


ABC = [("A", 0, 9), ("B", 10, 19), ("C", 20, 29)]
ABC_IDS = np.repeat([0, 1, 2], 10)


def counts(c):
    return (c.tp, c.fp, c.fn, pytest.approx(c.precision), pytest.approx(c.recall), pytest.approx(c.f1))


def area(result, ref_class, obs_class):
    (a,) = [a for a in result.areas if a.ref_class == ref_class and a.obs_class == obs_class]
    return a


class TestClassCoverage:
    def test_perfect_diagonal(self):
        # 3 within-class areas with coverage 10 / min(10, 10) = 1, 6 empty
        # between-class areas: TP 3, FP 0, FN 0 at 0.5; nothing exceeds 1.0.
        r = artis.evaluate_class_coverage(arr(line(0, 30, 0)), ABC, ABC)
        assert (r.num_within_areas, r.num_between_areas) == (3, 6)
        assert [a.coverage for a in r.areas[:3]] == [1.0, 1.0, 1.0]
        assert (r.at_fixed.tp, r.at_fixed.fp, r.at_fixed.fn) == (3, 0, 0)
        assert r.at_fixed.f1 == 1.0
        np.testing.assert_allclose(r.thresholds, np.linspace(0, 1, 21), atol=1e-12)
        np.testing.assert_array_equal(r.recall, [1.0] * 20 + [0.0])
        np.testing.assert_array_equal(r.f1, [c.f1 for c in r.sweep])
        np.testing.assert_array_equal(r.precision, [c.precision for c in r.sweep])
        assert r.best.threshold == 0.0
        assert "within  B x B" in r.report()

    def test_label_forms_agree(self):
        m = arr(line(0, 30, 0))
        a = artis.evaluate_class_coverage(m, ABC, ABC).as_dict()
        b = artis.evaluate_class_coverage(m, ABC_IDS, ABC_IDS).as_dict()
        c = artis.evaluate_class_coverage(m, list(ABC_IDS), [(0, 0, 9), (1, 10, 19), (2, 20, 29)]).as_dict()
        for d in (b, c):
            assert d["at_fixed"] == a["at_fixed"]
            assert [x["coverage"] for x in d["areas"]] == [x["coverage"] for x in a["areas"]]

    def test_empty_match_set(self):
        r = artis.evaluate_class_coverage(np.zeros((0, 2)), ABC, ABC)
        assert counts(r.at_fixed) == (0, 0, 3, 0, 0, 0)
        assert np.all(r.precision == 0) and np.all(r.recall == 0)

    def test_all_matches_between_class(self):
        # obs A -> ref B: (ref B, obs A) coverage 1 -> FP 1; FN 3.
        r = artis.evaluate_class_coverage(arr(line(0, 10, 10)), ABC, ABC)
        assert area(r, 1, 0).coverage == 1.0
        assert counts(r.at_fixed) == (0, 1, 3, 0, 0, 0)

    def test_threshold_edge_is_exclusive(self):
        # 5 of 10 frames: coverage exactly 0.5 does not exceed 0.5.
        r = artis.evaluate_class_coverage(arr(line(0, 5, 0)), [("A", 0, 9)], [("A", 0, 9)], thresholds=[0.49, 0.5])
        assert r.areas[0].coverage == 0.5
        assert [c.tp for c in r.sweep] == [1, 0]
        assert r.at_fixed.tp == 0 and r.best.threshold == 0.49

    def test_repeated_classes(self):
        # Reference S [0,9], D [10,19]; observation S D S D (5 frames each);
        # obs 0..4 -> ref 15 (D), then the other path.
        ref = [("S", 0, 9), ("D", 10, 19)]
        obs = [("S", 0, 4), ("D", 5, 9), ("S", 10, 14), ("D", 15, 19)]
        m = arr([[o, 15] for o in range(5)] + line(5, 10, 5) + line(10, 15, -5) + line(15, 20, 0))
        r = artis.evaluate_class_coverage(m, ref, obs, thresholds=[0.45, 0.5])
        assert (area(r, 0, 0).coverage, area(r, 1, 1).coverage, area(r, 1, 0).coverage) == (0.5, 1.0, 0.5)
        assert len(area(r, 0, 0).rects) == 2
        assert counts(r.at_fixed) == (1, 0, 1, 1, 0.5, 2 / 3)
        assert counts(r.sweep[0]) == (2, 1, 0, 2 / 3, 1, 0.8)
        s = artis.evaluate_class_coverage(m, ref, obs, area_mode="segment-pairs")
        assert (s.num_within_areas, s.num_between_areas) == (4, 4)
        assert counts(s.at_fixed) == (3, 1, 1, 0.75, 0.75, 0.75)

    def test_class_missing_from_one_run(self):
        obs = [("A", 0, 9), ("B", 10, 19), ("D", 20, 29)]
        r = artis.evaluate_class_coverage(arr(line(0, 30, 0)), ABC, obs)
        assert (r.num_within_areas, r.num_between_areas) == (2, 7)
        assert counts(r.at_fixed) == (2, 1, 0, 2 / 3, 1, 0.8)
        names = r.class_names
        assert [names[c] for c in r.classes_only_in_reference] == ["C"]
        assert [names[c] for c in r.classes_only_in_observation] == ["D"]

    def test_unlabelled_frames_and_no_match(self):
        ref = np.array([0] * 10 + [-1] * 5 + [1] * 10)
        obs = np.array([0] * 10 + [1] * 10)
        m = np.array(line(0, 25, 0) + [[30, 0], [25, -1]], dtype=np.float64)
        r = artis.evaluate_class_coverage(m, ref, obs)
        assert (r.num_no_match, r.num_unlabelled, r.num_in_within_areas) == (1, 11, 15)
        assert area(r, 1, 1).coverage == 0.5
        assert counts(r.at_fixed) == (1, 0, 1, 1, 0.5, 2 / 3)
        assert r.counts_at(0.45).f1 == 1.0

    def test_sweep_is_monotone(self):
        rng = np.random.default_rng(3)
        for _ in range(20):
            ref = rng.integers(-1, 4, size=60).repeat(3)
            obs = rng.integers(-1, 4, size=50).repeat(3)
            m = np.stack([rng.integers(0, 150, 200), rng.integers(-1, 180, 200)], axis=1)
            r = artis.evaluate_class_coverage(m, ref, obs)
            tp = np.array([c.tp for c in r.sweep])
            fp = np.array([c.fp for c in r.sweep])
            assert np.all(np.diff(tp) <= 0) and np.all(np.diff(fp) <= 0)
            assert np.all(np.diff(r.recall) <= 0)

    def test_summary(self):
        a = artis.evaluate_class_coverage(arr(line(0, 30, 0)), ABC, ABC)
        b = artis.evaluate_class_coverage(arr(line(0, 10, 10)), ABC, ABC)
        s = artis.summarize_class_coverage([a, b])
        assert counts(s.at_fixed) == (3, 1, 3, 0.75, 0.5, 0.6)
        assert s.pairs == 2
        np.testing.assert_array_equal(s.precision, [c.precision for c in s.sweep])

    def test_errors(self):
        with pytest.raises(ValueError):
            artis.evaluate_class_coverage(np.zeros((3, 5)), ABC, ABC)
        with pytest.raises(ValueError):
            artis.evaluate_class_coverage(arr([[-1, 0]]), ABC, ABC)
        with pytest.raises(ValueError):
            artis.evaluate_class_coverage(arr([[0, 0]]), [("A", 0, 9), ("B", 9, 12)], ABC)
        with pytest.raises(ValueError):
            artis.evaluate_class_coverage(arr([[0, 0]]), ABC, ABC, thresholds=[0.5, 0.2])
        with pytest.raises(ValueError):
            artis.evaluate_class_coverage(arr([[0, 0]]), ABC, ABC, area_mode="bogus")
        with pytest.raises(ValueError):
            artis.evaluate_class_coverage(arr([[0, 0]]), np.array([0, -2]), ABC)
        with pytest.raises(ValueError):
            artis.evaluate_class_coverage(arr([[0, 0]]), "A", ABC)


class TestFrames:
    AB = [("A", 0, 9), ("B", 10, 19)]

    def test_perfect_diagonal(self):
        r = artis.evaluate_frames(arr(line(0, 20, 0)), self.AB, self.AB, true_alignment=np.arange(20))
        assert (r.precision, r.recall, r.f1, r.mean_abs_frame_error) == (1.0, 1.0, 1.0, 0.0)

    def test_shifted_line(self):
        # P = 16/18, R = 16/20, F1 = 16/19; every error is 2.
        m = np.array(line(0, 18, 2) + [[18, -1], [19, -1]], dtype=np.float64)
        r = artis.evaluate_frames(m, self.AB, self.AB, true_alignment=np.arange(20))
        assert r.precision == pytest.approx(8 / 9)
        assert r.recall == pytest.approx(0.8)
        assert r.f1 == pytest.approx(16 / 19)
        assert (r.mean_abs_frame_error, r.median_abs_frame_error, r.max_abs_frame_error) == (2, 2, 2)
        assert r.num_no_match == 2
        assert artis.evaluate_frames(m, self.AB, self.AB, np.arange(20), frame_tolerance=1).within_tolerance == 0

    def test_empty(self):
        r = artis.evaluate_frames(np.zeros((0, 2)), self.AB, self.AB)
        assert (r.precision, r.recall, r.f1, r.has_alignment) == (0, 0, 0, False)
        assert "mean_abs_frame_error" not in r.as_dict()

    def test_unlabelled_unmatchable_several(self):
        ref = [("A", 0, 4), ("B", 5, 9)]
        obs = [("A", 0, 4), ("C", 5, 7), ("B", 10, 14)]
        m = arr([[0, 0], [0, 5], [1, 1], [1, 1], [5, 5], [8, 8], [10, 7], [11, -1]])
        truth = np.r_[np.arange(10), -np.ones(5, dtype=int)]
        r = artis.evaluate_frames(m, ref, obs, true_alignment=truth)
        assert (r.num_evaluated, r.num_correct, r.num_duplicates, r.num_unlabelled) == (5, 3, 1, 1)
        assert (r.num_labelled_obs_frames, r.num_recall_frames, r.num_recalled_frames) == (13, 10, 3)
        assert (r.precision, r.recall, r.f1) == (pytest.approx(0.6), pytest.approx(0.3), pytest.approx(0.4))
        assert (r.mean_abs_frame_error, r.median_abs_frame_error, r.max_abs_frame_error) == (1.0, 0.0, 5)
        a = artis.evaluate_frames(m, ref, obs, count_unmatchable_frames=True)
        assert a.recall == pytest.approx(3 / 13)

    def test_errors(self):
        with pytest.raises(ValueError):
            artis.evaluate_frames(arr([[0, -3]]), self.AB, self.AB)
        with pytest.raises(ValueError):
            artis.evaluate_frames(arr([[0, 0]]), self.AB, self.AB, true_alignment=np.zeros((2, 2)))
        with pytest.raises(ValueError):
            artis.evaluate_frames(arr([[0, 0]]), self.AB, self.AB, frame_tolerance=-1)


class TestPlots:
    def png_shape(self, path):
        import matplotlib.image

        assert path.stat().st_size > 1000
        return matplotlib.image.imread(str(path)).shape

    def test_plot_matches(self, tmp_path):
        ref = [("S", 0, 49), ("D", 50, 99)]
        obs = [("S", 0, 24), ("D", 25, 49), ("S", 50, 74), ("D", 75, 99)]
        m = np.array(line(0, 25, 0) + line(25, 50, 25) + line(50, 75, -25) + line(75, 100, 0))
        p = artis.plot_matches(None, m, ref, obs, tmp_path / "m.png", title="two paths")
        assert self.png_shape(tmp_path / "m.png")[:2] == (560, 1200)
        assert p == str(tmp_path / "m.png")
        rng = np.random.default_rng(0)
        d = rng.random((100, 100)).astype(np.float32)
        artis.plot_matches(d, m, ref, obs, tmp_path / "d.png", panels="combined", figsize=(6, 5), dpi=80)
        assert self.png_shape(tmp_path / "d.png")[:2] == (400, 480)
        assert sorted(x.name for x in tmp_path.iterdir()) == ["d.png", "m.png"]  # no temporaries
        with pytest.raises(ValueError):
            artis.plot_matches(d[:10], m, ref, obs, tmp_path / "x.png")
        with pytest.raises(OSError):
            artis.plot_matches(None, m, ref, obs, tmp_path / "missing" / "x.png")

    def test_plot_pr_curve(self, tmp_path):
        a = artis.evaluate_class_coverage(np.array(line(0, 30, 0)), ABC, ABC)
        b = artis.evaluate_class_coverage(np.array(line(0, 10, 10) + line(10, 30, 0)), ABC, ABC)
        artis.plot_pr_curve({"diag": a, "half": b, "pair": ([0, 1], [1, 0])}, tmp_path / "pr.png")
        assert self.png_shape(tmp_path / "pr.png")[:2] == (600, 600)
        artis.plot_pr_curve([artis.summarize_class_coverage([a, b])], tmp_path / "s.png", dpi=50)
        assert self.png_shape(tmp_path / "s.png")[:2] == (300, 300)

    def test_plot_similarity(self, tmp_path):
        s = np.eye(40) + 0.1 * np.random.default_rng(1).random((40, 40))
        artis.plot_similarity(s, tmp_path / "s.png", matches=np.array(line(0, 40, 0)))
        assert self.png_shape(tmp_path / "s.png")[:2] == (500, 600)
        with pytest.raises(ValueError):
            artis.plot_similarity(np.zeros(3), tmp_path / "x.png")
