"""The "hands" frame-feature method (MediaPipe Hands through cv::dnn, docs/HANDS.md)."""

import numpy as np
import pytest

import artis


def models_or_skip():
    for name in ("palm_detection_full.onnx", "hand_landmark_lite.onnx"):
        try:
            artis.resolve_model_path(name)
        except artis.IoError as e:
            pytest.skip(f"{name} is absent (run scripts/export_hand_models.py): {e}")


def test_hands_is_a_frame_feature_method(shared):
    assert "hands" in artis.feature_methods()
    models_or_skip()
    e = artis.FeatureExtractor("hands", max_num_hands=1)
    assert e.dim == 134 and e.options["max_num_hands"] == 1
    # No hand on a blank frame: the whole descriptor is 0.
    assert not e.push(np.zeros((240, 320, 3), np.uint8)).any()
    with pytest.raises(ValueError):
        artis.FeatureExtractor("hands", bogus=1)
    # cup.mp4: one hand holding a cup in every frame (docs/hands_cup.png).
    video = str(shared("data/video-samples/cup.mp4"))
    f, meta = artis.extract_features(video, method="hands", end_frame=4)
    assert meta["method"] == "hands" and f.shape == (4, 134)
    present = f[:, 0] + f[:, 64]
    np.testing.assert_array_equal(present, 1.0)
    assert (f[:, 128] == 0).all()  # never two hands
