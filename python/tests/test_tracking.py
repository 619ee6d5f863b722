"""The step tracker from Python: track_sequence and OnlineRecognizer("track")."""

import numpy as np

import artis


def _task(seed=0):
    rng = np.random.default_rng(seed)
    # Two steps, each a smooth random walk; the observation does them in
    # the other order.
    a = np.cumsum(rng.normal(size=(40, 16)), axis=0).astype(np.float32)
    b = np.cumsum(rng.normal(size=(40, 16)), axis=0).astype(np.float32) + 20
    ref = np.vstack([a, b])
    obs = np.vstack([b, a]) + rng.normal(scale=0.3, size=(80, 16)).astype(np.float32)
    truth = np.concatenate([np.arange(40, 80), np.arange(40)])
    labels = [("A", 0, 39), ("B", 40, 79)]
    return ref, obs, truth, labels


def test_track_sequence_follows_swapped_steps():
    ref, obs, truth, labels = _task()
    r = artis.track_sequence(ref, obs, labels, ["A", "B"])
    path = r["matches"][:, 1].astype(int)
    assert np.mean(np.abs(path - truth) <= 2) >= 0.9
    on = r["online"]
    want = (truth >= 40).astype(int)
    assert np.mean(on["action_id"] == want) >= 0.9
    assert on["action_probabilities"].shape == (80, 2)
    assert r["posterior"].shape == (80, 80)
    # Options by the matcher's names.
    r2 = artis.track_sequence(ref, obs, labels, ["A", "B"],
                              '{"track": {"emission": {"beta": 1.5}}}')
    assert '"beta": 1.5' in r2["options"]


def test_track_sequence_between_steps():
    # Labels leave reference frames 30-39 unlabelled: the gap before B. The
    # reference played back: on the gap's frames the current step is held at
    # A, B is announced and the time to it counts down within the gap
    # (announce_in_gaps, the default). Without the rule the current step
    # turns to B before B starts, and the time to next counts A's 30 frames.
    ref, _, _, _ = _task()
    labels = [("A", 0, 29), ("B", 40, 79)]
    on = artis.track_sequence(ref, ref, labels, ["A", "B"])["online"]
    off = artis.track_sequence(ref, ref, labels, ["A", "B"],
                               '{"track": {"announce_in_gaps": false}}')["online"]
    gap = np.arange(30, 40)
    assert (on["action_id"][gap] == 0).all()
    assert (on["next_action_id"][gap] == 1).all()
    ftn = on["frames_to_next"][gap]
    assert (ftn > 0).all() and (ftn <= 10).all() and (np.diff(ftn) < 0).all()
    assert (off["action_id"][gap] == 1).any()
    assert (off["frames_to_next"][30:35] > 20).all()
    # Inside the steps both agree.
    assert (on["action_id"][45:] == 1).all() and (off["action_id"][45:] == 1).all()
    assert (on["action_id"][5:30] == off["action_id"][5:30]).all()


def test_track_sequence_fixed_lag():
    # Entry t of lagged_action_id is frame t - L's smoothed action (-1 for the
    # first L frames); the causal outputs are those of the tracker without it.
    ref, obs, truth, labels = _task()
    lag = 4
    r = artis.track_sequence(ref, obs, labels, ["A", "B"], '{"track": {"fixed_lag": 4}}')
    on = r["online"]
    assert (on["lagged_action_id"][:lag] == -1).all()
    want = (truth >= 40).astype(int)
    assert np.mean(on["lagged_action_id"][lag:] == want[:-lag]) >= 0.95
    assert (on["lagged_probability"][lag:] > 0.5).all()
    plain = artis.track_sequence(ref, obs, labels, ["A", "B"])
    assert (plain["online"]["action_id"] == on["action_id"]).all()
    assert (plain["online"]["lagged_action_id"] == -1).all()
    assert (plain["online"]["lagged_confidence"] == 0).all()


def test_track_sequence_lagged_confidence():
    # lagged_confidence = lagged_probability x the factor of frame t's
    # confidence: confidence / posterior of the current action (confidence
    # "agreement", the default: the running agreement); with "posterior" the
    # lagged probability itself; 0 for the first L frames.
    ref, obs, truth, labels = _task()
    lag = 4
    on = artis.track_sequence(ref, obs, labels, ["A", "B"], '{"track": {"fixed_lag": 4}}')["online"]
    assert (on["lagged_confidence"][:lag] == 0).all()
    t = np.arange(lag, len(obs))
    assert (on["action_id"][t] >= 0).all()
    posterior = on["action_probabilities"][t, on["action_id"][t]]
    factor = on["confidence"][t] / posterior
    np.testing.assert_allclose(on["lagged_confidence"][t], on["lagged_probability"][t] * factor,
                               rtol=1e-12, atol=1e-15)
    assert factor.min() < 0.9  # the agreement starts at 0.5: not trivially 1
    post = artis.track_sequence(ref, obs, labels, ["A", "B"],
                                '{"track": {"fixed_lag": 4, "confidence": "posterior"}}')["online"]
    assert (post["lagged_confidence"] == post["lagged_probability"]).all()
    assert (post["lagged_probability"] == on["lagged_probability"]).all()


def test_online_recognizer_track():
    ref, obs, truth, labels = _task(1)
    rec = artis.OnlineRecognizer(ref, labels, ["A", "B"], method="track",
                                 options_json='{"track": {"emission": {"beta": 0.5}}}')
    ok = 0
    for t in range(len(obs)):
        e = rec.push(obs[t])
        assert len(e["action_probabilities"]) in (0, 2)
        ok += e["action"] == ("B" if truth[t] >= 40 else "A")
    assert ok >= 0.85 * len(obs)
    assert artis.feature_method_for("track") == "stack"


def test_online_recognizer_fixed_lag():
    # track.fixed_lag through the on-line recogniser: frame by frame the
    # lagged step of push() is the tracker's (track_sequence's online
    # arrays, the same StepTracker run): frame t - L, its action and smoothed
    # probability; -1 / "" for the first L frames and without the lag.
    ref, obs, truth, labels = _task()
    lag = 4
    opts = '{"track": {"fixed_lag": 4}}'
    want = artis.track_sequence(ref, obs, labels, ["A", "B"], opts)["online"]
    rec = artis.OnlineRecognizer(ref, labels, ["A", "B"], method="track", options_json=opts)
    plain = artis.OnlineRecognizer(ref, labels, ["A", "B"], method="track")
    renderer = artis.OverlayRenderer(rec)
    plain_renderer = artis.OverlayRenderer(plain)
    frame = np.full((90, 160, 3), 100, np.uint8)
    for t in range(len(obs)):
        e = rec.push(obs[t])
        p = plain.push(obs[t])
        assert e["fixed_lag"] == lag and p["fixed_lag"] == 0
        assert e["lagged_frame"] == (t - lag if t >= lag else -1)
        assert e["lagged_action_id"] == want["lagged_action_id"][t]
        assert e["lagged_probability"] == want["lagged_probability"][t]
        assert e["lagged_confidence"] == want["lagged_confidence"][t]
        assert e["lagged_action"] == ("AB"[e["lagged_action_id"]] if e["lagged_action_id"] >= 0
                                      else "")
        assert e["action_id"] == p["action_id"]  # the causal step is unchanged
        assert (p["lagged_frame"], p["lagged_action_id"], p["lagged_action"]) == (-1, -1, "")
        assert p["lagged_confidence"] == 0.0
    assert np.mean(want["lagged_action_id"][lag:] == (truth >= 40)[:-lag]) >= 0.95
    # The overlay adds the "step at t-L" line (one line, 24 pixels) with the lag.
    with_lag = artis.render_overlay(frame, None, e, renderer)
    without = artis.render_overlay(frame, None, p, plain_renderer)
    assert with_lag.shape[0] == without.shape[0] + 24
    # The paper's methods have no lag whatever the tracker's option says.
    fhdof = artis.OnlineRecognizer(ref, labels, ["A", "B"], method="fhdof", options_json=opts)
    e = [fhdof.push(x) for x in obs][-1]
    assert (e["fixed_lag"], e["lagged_frame"], e["lagged_action_id"]) == (0, -1, -1)
