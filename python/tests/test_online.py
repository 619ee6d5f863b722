"""artis.OnlineRecognizer / artis.recognize_online on synthetic runs."""

import threading

import numpy as np
import pytest

import artis


def make_run(order, lengths, dim=32, keys=30, noise=0.1, seed=0, model_seed=7):
    """Every action is a path through `keys` random descriptors."""
    models = np.random.default_rng(model_seed).normal(size=(5, keys, dim)).astype(np.float32)
    rng = np.random.default_rng(seed)
    rows, labels, f = [], [], 0
    names = "ABCDE"
    for a, n in zip(order, lengths):
        u = np.arange(n) / n * (keys - 1)
        k0 = np.minimum(u.astype(int), keys - 2)
        w = (u - k0)[:, None]
        rows.append((1 - w) * models[a, k0] + w * models[a, k0 + 1])
        labels.append((names[a], f, f + n - 1))
        f += n
    x = np.concatenate(rows).astype(np.float32)
    x += rng.normal(scale=noise, size=x.shape).astype(np.float32)
    return x, labels


@pytest.fixture
def reference():
    return make_run([0, 1, 2, 3, 4], [80, 100, 70, 90, 80], seed=11)


def test_self_match(reference):
    ref, labels = reference
    r = artis.OnlineRecognizer(ref, labels, list("ABCDE"), "fhdof", hysteresis_frames=5)
    assert r.reference_frames == 420 and r.dim == 32
    estimates = [r.push(row) for row in ref]
    assert estimates[0]["ref_frame"] == -1  # warm-up: no full window yet
    e = estimates[220]
    assert (e["action"], e["next_action"]) == ("C", "D")
    assert abs(e["ref_frame"] - 220) <= 1
    assert 0.0 <= e["confidence"] <= 1.0
    assert e["progress"] == pytest.approx(221 / 420, abs=0.02)
    assert r.latest()["frame"] == 419
    truth = np.concatenate([[a] * (e - s + 1) for a, s, e in labels])
    got = np.array([x["action"] for x in estimates])
    assert (got[20:] == truth[20:]).mean() >= 0.9
    report = artis.evaluate_anticipation(
        labels, [x["action"] for x in estimates], [x["next_action"] for x in estimates]
    )
    assert report["num_transitions"] == 4
    assert report["num_anticipated"] == 4


def test_swapped_actions_next_follows_observed_order(reference):
    ref, labels = reference
    obs, obs_labels = make_run([0, 2, 1, 3, 4], [80, 70, 100, 90, 80], noise=0.2, seed=5)
    estimates = list(artis.recognize_online(ref, labels, obs, actions=list("ABCDE")))
    assert len(estimates) == len(obs)
    assert estimates[120]["action"] == "C"
    assert estimates[120]["next_action"] == "B"  # B was skipped: pending
    assert estimates[200]["action"] == "B"
    assert estimates[200]["next_action"] == "D"


def test_tpdf_and_options(reference):
    ref, labels = reference
    r = artis.OnlineRecognizer(ref, labels, method="tpdf", window=10, min_chain_length=5)
    out = [r.push(row) for row in ref[:60]]
    assert out[8]["ref_frame"] == -1
    assert out[59]["ref_frame"] == 59
    with pytest.raises(ValueError, match="unknown OnlineRecognizer option"):
        artis.OnlineRecognizer(ref, labels, bogus=1)
    with pytest.raises(ValueError):
        artis.OnlineRecognizer(ref, labels, method="dtw")
    r = artis.OnlineRecognizer(ref, labels)
    with pytest.raises(ValueError):
        r.push(np.zeros(33, np.float32))
    with pytest.raises(ValueError):
        r.push(np.zeros((2, 32), np.float32))


def test_push_from_thread_and_constant_memory(reference):
    ref, labels = reference
    r = artis.OnlineRecognizer(ref, labels, reference_precision="float16")
    before = r.buffer_floats
    seen = []

    def produce():
        for t in range(2000):
            r.push(ref[t % len(ref)])

    th = threading.Thread(target=produce)
    th.start()
    while th.is_alive():
        seen.append(r.latest()["frame"])
    th.join()
    assert seen == sorted(seen)
    assert r.frames == 2000 and r.latest()["frame"] == 1999
    assert r.buffer_floats == before
    assert "OnlineRecognizer(method=fhdof" in repr(r)


def test_frames_through_fhdof_extractor():
    # uint8 frames go through the FHDOF extractor; the reference comes from
    # the same extractor on the same frames.
    rng = np.random.default_rng(0)
    base = rng.random((240, 320))
    kernel = np.ones(5) / 5  # blur: trackable texture
    base = np.apply_along_axis(lambda r: np.convolve(r, kernel, "same"), 1, base)
    base = np.apply_along_axis(lambda c: np.convolve(c, kernel, "same"), 0, base)
    base = (base * 255).astype(np.uint8)
    # Motion of varying speed and direction, so that frames differ.
    shifts = np.cumsum([(1 + (t * 7) % 5) * (1 if (t // 15) % 2 == 0 else -1) for t in range(60)])
    frames = [np.ascontiguousarray(np.roll(base, int(s), axis=1 if t < 30 else 0)) for t, s in enumerate(shifts)]
    fe = artis.FeatureExtractor("fhdof")
    ref = np.asarray([fe.push(f) for f in frames], np.float32)
    r = artis.OnlineRecognizer(ref, [("A", 0, 29), ("B", 30, 59)])
    out = [r.push(f) for f in frames]
    assert out[-1]["frame"] == 59
    assert out[-1]["latency_ms"] > 0.0
    assert sum(e["ref_frame"] >= 0 for e in out) >= 40


def test_stamps_keep_speed_when_frames_are_dropped(reference):
    # A run at 1.25x the reference's speed; the half-rate recognizer gets
    # every other descriptor with its capture time (and doubled search
    # velocities, which are per pushed frame).
    ref, labels = reference
    obs, _ = make_run([0, 1, 2, 3, 4], [64, 80, 56, 72, 64], seed=5)
    full = artis.OnlineRecognizer(ref, labels, list("ABCDE"), vmin=0.8, vmax=1.6)
    half = artis.OnlineRecognizer(ref, labels, list("ABCDE"), vmin=1.6, vmax=3.2, vstep=0.2)
    a = [full.push(x, stamp=t / 30.0) for t, x in enumerate(obs)]
    b = {t: half.push(obs[t], t / 30.0) for t in range(0, len(obs), 2)}
    assert a[100]["stamp"] == pytest.approx(100 / 30.0)
    # Mid-segment frames (segment B = obs frames 64..143).
    for t in (100, 110, 120):
        assert a[t]["action"] == b[t]["action"] == "B"
        assert b[t]["speed"] == pytest.approx(a[t]["speed"], rel=0.1)
        assert b[t]["seconds_to_next"] == pytest.approx(a[t]["seconds_to_next"], rel=0.1)
    assert a[110]["speed"] == pytest.approx(1.25, rel=0.1)
    assert a[110]["action_probabilities"] == [0.0, 1.0, 0.0, 0.0, 0.0]
    with pytest.raises(ValueError, match="stamp"):
        half.push(obs[0], 0.0)  # back in time


def test_render_overlay(reference):
    ref, labels = reference
    r = artis.OnlineRecognizer(ref, labels, list("ABCDE"))
    renderer = artis.OverlayRenderer(r, panel_height=120, history=50)
    frame = np.full((90, 160, 3), 200, np.uint8)
    first = None
    for t in range(60):
        e = r.push(ref[t])
        picture = artis.render_overlay(frame, None if t % 2 else frame, e, renderer)
        first = picture if first is None else first
    # Two 120-high panels of the 16:9 frame side by side, text and strip below.
    assert picture.dtype == np.uint8 and picture.shape[1] == 2 * 213
    assert picture.shape[0] > 120 and picture.shape[2] == 3
    # The camera panel shows the frame; the strip has drawn matches since.
    assert (picture[60, 100] == 200).all()
    assert (picture[140:] != first[140:]).any()
    one_shot = artis.render_overlay(frame, frame, e, r)  # default 240 high
    assert one_shot.shape[1] == 2 * 427
