"""The "hofmbh" and "stack" frame-feature methods through the Python module:
HOF of a texture moved right lands in bin 0; the stack's blocks are the
methods' descriptors, L2-normalised and scaled by sqrt(weight / sum)."""

import numpy as np
import pytest

import artis


def _texture(h=260, w=360, seed=3):
    rng = np.random.default_rng(seed)
    small = rng.integers(0, 256, size=(h // 4, w // 4)).astype(np.float32)
    big = np.kron(small, np.ones((4, 4), dtype=np.float32))  # blocky, trackable
    return big.astype(np.uint8)


def test_hofmbh_translation_lands_in_bin_zero():
    tex = _texture()
    e = artis.FeatureExtractor("hofmbh", grid_cols=1, grid_rows=1, temporal_cells=1,
                               frames_per_cell=1, flow_width=0)
    assert e.dim == 25 and e.options["bins"] == 8
    first = e.push(np.ascontiguousarray(tex[10:250, 20:340]))
    assert not first.any()  # no predecessor
    second = e.push(np.ascontiguousarray(tex[10:250, 18:338]))  # content moves right
    hof = second[:9]
    assert int(np.argmax(hof)) == 0
    assert hof[0] > 0.9


def test_stack_blocks_are_weighted_unit_blocks():
    tex = _texture()
    frames = [np.ascontiguousarray(tex[10:250, 20 - k:340 - k]) for k in range(3)]
    seq = artis.FeatureExtractor("seqslam")
    hof = artis.FeatureExtractor("hofmbh", temporal_cells=1)
    st = artis.FeatureExtractor("stack", methods="seqslam,hofmbh", weights=[1, 3],
                                hofmbh={"temporal_cells": 1})
    blocks = st.options["blocks"]
    assert [b["method"] for b in blocks] == ["seqslam", "hofmbh"]
    assert blocks[1]["offset"] == seq.dim and st.dim == seq.dim + hof.dim
    for f in frames:
        a, b, y = seq.push(f), hof.push(f), st.push(f)
        for x, w, blk in ((a, 0.25, blocks[0]), (b, 0.75, blocks[1])):
            part = y[blk["offset"]:blk["offset"] + blk["dim"]]
            n = np.linalg.norm(x)
            expected = x * np.sqrt(w) / n if n > 0 else x
            np.testing.assert_allclose(part, expected, atol=1e-6)
    with pytest.raises(ValueError, match="twice"):
        artis.FeatureExtractor("stack", methods="hofmbh,hofmbh")
