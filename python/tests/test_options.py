"""The options classes (python/src/options_class.h): generated from the same
description as the apps' flags and config files, so every field has the same
name and default in Python, in the C++ JSON and in docs/OPTIONS.md."""

import json
import math
import os
import pathlib

import pytest

import artis

CLASSES = {
    # class: (flag prefix in the apps, the C++ JSON of the defaults or None)
    "MatcherOptions": ("", lambda: json.loads(artis.matcher_options())),
    "FhdofOptions": ("features.fhdof.", lambda: artis.FeatureExtractor("fhdof").options),
    "HofMbhOptions": ("features.hofmbh.", lambda: artis.FeatureExtractor("hofmbh").options),
    "SeqslamDescriptorOptions": ("features.seqslam.",
                                 lambda: artis.FeatureExtractor("seqslam").options),
    "StepTrackerOptions": ("track.", lambda: json.loads(artis.matcher_options())["track"]),
    "CnnFeatureOptions": ("features.cnn.", None),
    "OnlineRecognizerOptions": ("online.", None),
    "HandFeatureOptions": ("features.hands.", None),
    "StackOptions": ("features.stack.", None),
    # Keys of a method's options JSON only (no flags).
    "HandCropOptions": (None, None),
    "HandMotionOptions": (None, None),
    "VideoSourceOptions": ("video.", None),
    "PipelineOptions": ("pipeline.", None),
    "ClassCoverageOptions": ("eval.coverage.", None),
    "FrameEvaluationOptions": ("eval.frames.", None),
    "RandomBaselineOptions": ("eval.random_baseline.", None),
    "CalibrationOptions": ("eval.calibration.", None),
    "EvaluationFeatureOptions": ("features.", None),
    "EvaluateOptions": ("eval.", None),
}


def flag_of(cls_name, prefix, path):
    """The apps' flag of a field (None: no flag, e.g. a positional)."""
    if prefix is None:
        return None
    if cls_name == "OnlineRecognizerOptions" and (path == "method" or path.startswith("tracker.")):
        return None
    if cls_name == "EvaluateOptions":
        # Its groups have their own flags; the dataset is artis_eval's
        # positional argument.
        if path == "dataset":
            return None
        if path.startswith("matcher."):
            return "--" + path[len("matcher."):]
        if path.split(".")[0] in ("features", "video", "pipeline"):
            return "--" + path
    return f"--{prefix}{path}"
DOCS = pathlib.Path(__file__).resolve().parents[2] / "docs" / "OPTIONS.md"


def flatten(d, prefix=""):
    out = {}
    for k, v in d.items():
        if isinstance(v, dict):
            out.update(flatten(v, prefix + k + "."))
        else:
            out[prefix + k] = v
    return out


def changed(value, types, path):
    """A value other than `value` that the field accepts."""
    if isinstance(value, bool):
        return not value
    if isinstance(value, int):
        return value + 3
    if isinstance(value, float):
        if math.isinf(value):
            return 2.5
        return value * 2 + 0.5 if value * 2 + 0.5 != value else value + 1  # (-0.5)
    if isinstance(value, list):
        if types[path] == "string list":
            return ["a", "b"]
        return [4, 5] if not value else [7] * len(value)
    if isinstance(value, str):
        if types[path] == "string":
            return value + "x"
        return next(n for n in types[path].split("|") if n != value)  # enum
    raise AssertionError(f"{path}: unexpected {value!r}")


def resolve(obj, path):
    *parents, name = path.split(".")
    for p in parents:
        obj = getattr(obj, p)
    return obj, name


def same(a, b):
    if isinstance(a, tuple):
        a = list(a)
    if isinstance(a, float) and isinstance(b, float):
        return a == b or (math.isnan(a) and math.isnan(b))
    return a == b


@pytest.mark.parametrize("cls_name", sorted(CLASSES))
def test_every_field_has_the_cpp_name_default_and_round_trips(cls_name):
    cls = getattr(artis, cls_name)
    prefix, cpp_defaults = CLASSES[cls_name]
    o = cls()
    d = flatten(o.to_dict())
    types = {path: t for path, t, _doc in cls.fields()}
    assert sorted(types) == sorted(d)
    # The same names and defaults as the C++ JSON (configs, feature files).
    if cpp_defaults is not None:
        assert json.loads(o.to_json()) == cpp_defaults()
    docs = DOCS.read_text()
    for path, default in d.items():
        owner, name = resolve(o, path)
        assert same(getattr(owner, name), default), path
        assert getattr(type(owner), name).__doc__, path
        # The same name as the apps' flag (docs/OPTIONS.md lists them).
        flag = flag_of(cls_name, prefix, path)
        if flag is not None:
            assert f"`{flag}`" in docs, path
        # Attribute, to_dict, from_dict, keyword construction.
        value = changed(default, types, path)
        p = cls()
        p_owner, _ = resolve(p, path)
        setattr(p_owner, name, value)
        got = flatten(p.to_dict())[path]
        assert not same(got, default), path
        assert cls.from_dict(p.to_dict()) == p, path
        assert cls.from_dict({path: value}) == p, path
        if "." not in path:
            assert cls(**{path: value}) == p, path
        for other, v in flatten(p.to_dict()).items():
            if other != path:
                assert same(v, d[other]), (path, other)


def test_evaluate_options_errors_name_the_key_and_the_nearest_one():
    with pytest.raises(ValueError, match=r"coverage\.fixed_treshold.*did you mean 'coverage\.fixed_threshold'"):
        artis.EvaluateOptions.from_dict({"coverage": {"fixed_treshold": 0.3}})
    with pytest.raises(ValueError, match="did you mean 'first-as-reference'"):
        artis.EvaluateOptions(pairs="first-as-ref")
    with pytest.raises(ValueError, match=r"video\.strid.*did you mean 'video\.stride'"):
        artis.EvaluateOptions.from_dict({"video.strid": 2})
    ok, why = artis.VideoSourceOptions(stride=0).check()
    assert not ok and "stride" in why


def test_errors_name_the_key_and_the_nearest_one():
    with pytest.raises(ValueError, match=r"fhdof\.search\.dss.*did you mean 'fhdof\.search\.ds'"):
        artis.MatcherOptions.from_dict({"fhdof": {"search": {"dss": 3}}})
    with pytest.raises(ValueError, match="expected an integer"):
        artis.MatcherOptions.from_dict({"fhdof.search.ds": "many"})
    with pytest.raises(ValueError, match="did you mean 'dis'"):
        artis.FhdofOptions(flow="disk")
    o = artis.MatcherOptions()
    with pytest.raises(ValueError):
        o.fhdof.enhancement.mode = "round"


def test_options_objects_are_accepted_where_options_are_taken():
    import numpy as np
    rng = np.random.default_rng(0)
    ref = rng.random((40, 8), dtype=np.float32)
    o = artis.MatcherOptions()
    o.fhdof.search.ds = 6
    r = artis.match(ref, ref, "fhdof", options=o)
    assert json.loads(r["options"])["fhdof"]["search"]["ds"] == 6
    f = artis.FhdofOptions(grid_cols=16, grid_rows=9, working_width=240,
                           working_height=135)
    e = artis.FeatureExtractor("fhdof", **f.to_dict())
    assert e.grid == (16, 9)
    assert artis.FhdofOptions.from_dict(e.options) == f
