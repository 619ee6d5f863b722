"""Temporal rank pooling (artis.rank_pool*) against scikit-learn and numpy."""

import os

import numpy as np
import pytest

import artis

SHARED = os.path.join(os.path.dirname(__file__), "..", "..", "..", "shared")
NORDLAND = os.path.join(SHARED, "data", "nordland", "summer")


def numpy_preprocess(X):
    """VideoDarwin steps 1-3 (ALGORITHM.md): time-varying mean, SSR, row L2."""
    X = np.asarray(X, dtype=np.float64)
    m = np.cumsum(X, axis=0) / np.arange(1, len(X) + 1)[:, None]
    v = np.sign(m) * np.sqrt(np.abs(m))
    n = np.linalg.norm(v, axis=1, keepdims=True)
    return v / np.where(n > 0, n, 1.0)


def sklearn_svr(V, C=1.0, epsilon=0.1):
    from sklearn.svm import LinearSVR

    y = np.arange(1, len(V) + 1, dtype=np.float64)
    svr = LinearSVR(
        loss="squared_epsilon_insensitive",
        fit_intercept=False,
        dual=False,
        epsilon=epsilon,
        C=C,
        tol=1e-8,
        max_iter=100000,
    )
    svr.fit(V, y)
    return svr.coef_


def nordland_frames(start, count):
    if not os.path.isdir(NORDLAND):
        pytest.skip("../shared/data/nordland is absent; skip")
    import matplotlib.image as mpimg

    names = sorted(os.listdir(NORDLAND))[start : start + count]
    frames = []
    for name in names:
        rgb = mpimg.imread(os.path.join(NORDLAND, name))[..., :3]
        frames.append(rgb.mean(axis=2).ravel())  # SeqSLAM-like 32 x 64 gray
    return np.asarray(frames, dtype=np.float32)


def random_features(T, D, seed):
    rng = np.random.default_rng(seed)
    steps = 0.1 * rng.standard_normal((T, D))
    return np.maximum(0.0, rng.random(D) + np.cumsum(steps, axis=0)).astype(np.float32)


def relative(a, b):
    return np.linalg.norm(a - b) / np.linalg.norm(b)


def test_preprocess_matches_numpy():
    X = random_features(20, 30, 0)
    np.testing.assert_allclose(artis.rank_pool_preprocess(X), numpy_preprocess(X), atol=1e-12)


@pytest.mark.parametrize("C", [1.0, 10.0])
def test_ceres_matches_sklearn_on_random_features(C):
    X = random_features(30, 500, 1)
    V = numpy_preprocess(X)
    w_sklearn = sklearn_svr(V, C=C)
    for span in (True, False):
        w = artis.rank_svr(V, C=C, epsilon=0.1, solve_in_span=span)
        assert relative(w, w_sklearn) < 1e-4, (span, relative(w, w_sklearn))


@pytest.mark.parametrize("start", [0, 1000, 3000])
def test_ceres_matches_sklearn_on_nordland_frames(start):
    X = nordland_frames(start, 30)
    assert X.shape == (30, 2048)
    V = numpy_preprocess(X)
    w_sklearn = sklearn_svr(V)
    w = artis.rank_svr(V)
    assert relative(w, w_sklearn) < 1e-4, relative(w, w_sklearn)
    # The full pipeline: forward on X, reverse on X[::-1].
    u = artis.rank_pool(X)
    assert u.shape == (4096,) and u.dtype == np.float32
    assert relative(u[:2048], w_sklearn) < 1e-4
    w_rev = sklearn_svr(numpy_preprocess(X[::-1]))
    assert relative(u[2048:], w_rev) < 1e-4
    assert relative(u[2048:], u[:2048]) > 0.1


def test_approximate_matches_formula():
    X = random_features(25, 40, 2)
    T = len(X)
    H = np.concatenate([[0.0], np.cumsum(1.0 / np.arange(1, T + 1))])
    t = np.arange(1, T + 1)
    alpha = 2 * (T - t + 1) - (T + 1) * (H[T] - H[t - 1])
    np.testing.assert_allclose(artis.approximate_rank_pooling_weights(T), alpha, atol=1e-12)
    expected = np.concatenate([alpha @ X.astype(np.float64), alpha @ X[::-1].astype(np.float64)])
    d = artis.rank_pool(X, solver="approximate")
    np.testing.assert_allclose(d, expected, rtol=1e-5, atol=1e-4)
    # beta_t = 2t - T - 1 on the preprocessed rows.
    beta = 2 * t - T - 1
    d2 = artis.rank_pool(X, solver="approximate", approximate_input="preprocessed", reverse=False)
    np.testing.assert_allclose(d2, beta @ numpy_preprocess(X), rtol=1e-5, atol=1e-5)


def test_sequence_windows():
    X = random_features(50, 16, 3)
    P = artis.rank_pool_sequence(X, window=10)
    assert P.shape == (40, 32)  # the paper's n - W windows
    for i in (0, 17, 39):
        np.testing.assert_allclose(P[i], artis.rank_pool(X[i : i + 10]), rtol=1e-4, atol=1e-4)
    cold = artis.rank_pool_sequence(X, window=10, warm_start=False)
    np.testing.assert_allclose(cold, P, rtol=1e-4, atol=1e-4)
    assert artis.rank_pool_sequence(X, window=10, include_last_window=True).shape == (41, 32)


def test_errors_are_value_errors():
    with pytest.raises(ValueError, match="nonlinearity"):
        artis.rank_pool(np.ones((3, 2), np.float32), nonlinearity="chi2")
    with pytest.raises(ValueError, match="C = "):
        artis.rank_pool(np.ones((3, 2), np.float32), C=-1.0)
    with pytest.raises(ValueError):
        artis.rank_pool_sequence(np.ones((5, 2), np.float32), window=5)


def test_tpdf_pipeline_on_order_swapped_nordland():
    """Reference: segments A B; observation: B A (later frames of the same
    route); cosine + threshold + temporal consistency recover the swap."""
    X = nordland_frames(0, 160)
    ref = X[:160]
    obs = np.concatenate([X[80:160], X[0:80]]) + 0.01 * np.random.default_rng(0).random(
        (160, 2048)
    ).astype(np.float32)
    P_ref = artis.rank_pool_sequence(ref, window=10)
    P_obs = artis.rank_pool_sequence(obs, window=10)
    A, S, T = artis.cosine_similarity(P_ref, P_obs)
    assert T.shape == (1,)
    assert np.isclose(T[0], A.mean() + 0.5 * A.std(ddof=1), rtol=1e-4)
    matches, chains = artis.temporal_consistency_search(S)
    assert len(chains) >= 2
    good = 0
    inside = 0
    for j, i, _, _ in matches:
        j = int(j)
        if j % 80 > 70:
            continue  # window straddles the cut
        inside += 1
        expected = j + 80 if j < 80 else j - 80
        good += i >= 0 and abs(i - expected) <= 3
    assert good > 0.8 * inside, (good, inside)


GESTURES = os.path.join(SHARED, "data", "gestures")


def gesture_task(person, order, trial, width=32, height=24):
    """One person's gesture clips played back to back: SeqSLAM-like 32 x 24
    gray frames, and the gesture label of every frame."""
    frames, labels = [], []
    for gesture in order:
        path = os.path.join(GESTURES, f"PS7A{gesture}P{person}T{trial}.avi")
        before = len(frames)
        for frame in artis.VideoSource(path, width=width, height=height, grayscale=True):
            frames.append(np.asarray(frame, dtype=np.float32).ravel() / 255.0)
        labels += [gesture] * (len(frames) - before)
    return np.asarray(frames), np.asarray(labels)


def test_tpdf_on_gesture_tasks_in_another_macro_order():
    """Person 1's task in order 1 2 3 (trial 1) as reference, the same
    person's task in order 2 3 1 (trial 2) as observation: the matched
    reference window shows the same gesture as the observed one."""
    if not os.path.isdir(GESTURES):
        pytest.skip("../shared/data/gestures is absent; skip")
    ref, ref_labels = gesture_task(1, (1, 2, 3), 1)
    obs, obs_labels = gesture_task(1, (2, 3, 1), 2)
    W = 30
    A, S, _ = artis.cosine_similarity(
        artis.rank_pool_sequence(ref, window=W), artis.rank_pool_sequence(obs, window=W)
    )
    matches, chains = artis.temporal_consistency_search(S)
    assert len(chains) >= 2  # the macro order differs: several line segments
    centre = W // 2
    j = matches[:, 0].astype(int)
    i = matches[:, 1].astype(int)
    matched = i >= 0
    assert matched.mean() > 0.8
    correct = ref_labels[i[matched] + centre] == obs_labels[j[matched] + centre]
    assert correct.mean() > 0.9, correct.mean()


def test_causal_search_is_the_online_class():
    rng = np.random.default_rng(5)
    S = rng.uniform(-1, 1, (40, 60)).astype(np.float32)
    for j in range(60):
        S[min(39, 5 + j // 2), j] = 0.95
    S[S < 0.3] = -np.inf
    batch, chains = artis.temporal_consistency_search(S, causal=True)
    assert chains == []
    online = artis.CausalTemporalConsistency(40)
    for j in range(60):
        obs, ref, _ = online.add_column(S[:, j])
        assert obs == j and ref == batch[j, 1]
    assert online.num_columns == 60
    assert (batch[:, 1] >= 0).sum() > 30
