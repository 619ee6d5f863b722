"""The trivial baselines, step accuracy, per-class scores, calibration and the
action tracker through Python (hand-worked cases as in tests/eval/ and
tests/online/action_tracker_test.cc)."""

import math

import numpy as np
import pytest

import artis

AB = [("A", 0, 9), ("B", 10, 19)]
ABC = [("A", 0, 9), ("B", 10, 19), ("C", 20, 29)]


def test_linear_time_warp_hand_worked():
    m = artis.linear_time_warp_matches(4, 3)
    assert m.shape == (3, 4)
    np.testing.assert_array_equal(m[:, 0], [0, 1, 2])
    np.testing.assert_array_equal(m[:, 1], [0, 2, 3])  # 1.5 rounds up
    np.testing.assert_array_equal(artis.linear_time_warp_matches(7, 1)[:, 1], [0])
    with pytest.raises(ValueError):
        artis.linear_time_warp_matches(0, 3)


def test_random_matches_seeded_and_uniform():
    a = artis.random_matches(4, 20000, seed=1)
    np.testing.assert_array_equal(a, artis.random_matches(4, 20000, seed=1))
    assert not np.array_equal(a[:, 1], artis.random_matches(4, 20000, seed=2)[:, 1])
    counts = np.bincount(a[:, 1].astype(int), minlength=4)
    assert a[:, 1].min() >= 0 and a[:, 1].max() < 4 and len(counts) == 4
    np.testing.assert_allclose(counts, 5000, atol=250)


def test_diagonal_exactly_right_and_exactly_wrong():
    # Same order at half speed: every frame right; swapped order: all wrong.
    half = [("A", 0, 19), ("B", 20, 39)]
    right = artis.evaluate_alignment(artis.linear_time_warp_matches(20, 40), AB, half, 20, 40)
    assert right["coverage_f1"] == 1.0 and right["frame_f1"] == 1.0 and right["step_accuracy"] == 1.0
    swapped = [("B", 0, 9), ("A", 10, 19)]
    wrong = artis.evaluate_alignment(artis.linear_time_warp_matches(20, 20), AB, swapped, 20, 20)
    assert (wrong["tp"], wrong["fp"], wrong["fn"]) == (0, 2, 2)
    assert wrong["coverage_f1"] == 0.0 and wrong["step_accuracy"] == 0.0


def test_step_accuracy_bad_class_visible():
    # A -> A, B -> C (every B frame), C -> C for 20..24, 25..29 unmatched.
    rows = [[o, o] for o in range(10)] + [[o, o + 10] for o in range(10, 20)]
    rows += [[o, o] for o in range(20, 25)] + [[o, -1] for o in range(25, 30)]
    r = artis.evaluate_step_accuracy(np.array(rows, dtype=float), ABC, ABC)
    assert (r.labelled_frames, r.correct_frames, r.unmatched_frames) == (30, 15, 5)
    assert r.accuracy == 0.5
    a, b, c = r.classes
    assert (a.accuracy, a.f1, a.coverage_hit) == (1.0, 1.0, True)
    assert (b.accuracy, b.f1, b.coverage, b.coverage_hit) == (0.0, 0.0, 0.0, False)
    assert c.predicted == 15 and c.accuracy == 0.5
    assert c.f1 == pytest.approx(0.4)
    assert c.coverage == 0.5 and not c.coverage_hit


def test_calibration_hand_worked():
    r = artis.evaluate_calibration([0.95, 0.92, 0.5, 0.1, 1.0, 0.85], [1, 0, 1, 0, 1, -1])
    assert (r.frames, r.high_frames, r.high_right) == (5, 3, 2)
    assert r.high_accuracy == pytest.approx(2 / 3)
    assert r.high_share == pytest.approx(0.6)
    assert r.expected_calibration_error == pytest.approx(0.294)
    assert r.bins[9]["frames"] == 3 and math.isnan(r.bins[0]["accuracy"])
    none = artis.evaluate_calibration([0.2], [1])
    assert math.isnan(none.high_accuracy)
    assert artis.action_correctness(["A", "B", ""], [("A", 0, 1)]) == [1, 0, -1]
    with pytest.raises(ValueError):
        artis.evaluate_calibration([0.5], [2])


def test_track_matches_and_next_step_rate():
    # Observation A C B against reference A B C: on A the tracker announces
    # B (wrong for A -> C); on C, B is pending (right for C -> B).
    rows = [[o, o] for o in range(10)] + [[o, o + 10] for o in range(10, 20)]
    rows += [[o, o - 10] for o in range(20, 30)]
    cur, nxt = artis.track_matches(np.array(rows, dtype=float), 30, ABC, ["A", "B", "C"], 30)
    assert cur[14] == "C" and nxt[19] == "B" and nxt[9] == "B"
    obs = [("A", 0, 9), ("C", 10, 19), ("B", 20, 29)]
    rep = artis.evaluate_anticipation(obs, cur, nxt)
    assert (rep["num_transitions"], rep["num_anticipated"]) == (2, 1)
    r = artis.evaluate_alignment(np.array(rows, dtype=float), ABC, obs, 30, 30)
    assert r["next_announced_rate"] == 0.5 and r["step_accuracy"] == 1.0


def test_evaluate_with_baselines_has_both():
    perfect = np.array([[o, o] for o in range(30)], dtype=float)
    res = artis.evaluate_with_baselines({"oracle": perfect}, ABC, ABC, 30, 30)
    assert set(res) == {"oracle", artis.LINEAR_BASELINE, artis.RANDOM_BASELINE}
    assert res["oracle"]["coverage_f1"] == 1.0
    assert res["linear"]["step_accuracy"] == 1.0  # same order, same length
    assert 0.1 < res["random"]["step_accuracy"] < 0.6
    assert res["random"]["seeds"] == [1, 2, 3, 4, 5]
    # Per-frame id labels work too.
    ids = np.repeat([0, 1, 2], 10)
    res2 = artis.evaluate_with_baselines({"oracle": perfect}, ids, ids, 30, 30)
    assert res2["oracle"]["next_announced_rate"] == 1.0
