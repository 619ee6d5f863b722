"""High-level matching: `artis.match(reference, observation, method=...)`."""

from __future__ import annotations

import json
import os
from typing import Any, Mapping, Optional, Union

import numpy as np

from . import _artis

Source = Union[str, os.PathLike, np.ndarray]


def _features(source: Source, feature_method: str, feature_options: Mapping[str, Any],
              cache_dir: Optional[str]) -> np.ndarray:
    if isinstance(source, np.ndarray):
        return source
    kwargs = dict(feature_options)
    if cache_dir:
        kwargs["cache_dir"] = str(cache_dir)
    features, _meta = _artis.extract_features(os.fspath(source), feature_method, **kwargs)
    return features


def match(reference: Source, observation: Source, method: str = "fhdof",
          options: Optional[Union[Mapping[str, Any], str, "_artis.MatcherOptions"]] = None,
          feature_options: Optional[Mapping[str, Any]] = None,
          cache_dir: Optional[str] = None) -> dict:
    """Aligns an observation run with a reference run.

    reference, observation: descriptor arrays (frames x dims) or sources
      (video file, image folder, clip list, HDF5 feature file) whose features
      are extracted with the matcher's feature method (fhdof -> "fhdof",
      seqslam -> "seqslam", tpdf -> "cnn") and `feature_options`; with
      `cache_dir` they are cached there as HDF5.
    method: "fhdof", "seqslam" or "tpdf".
    options: matcher options as an artis.MatcherOptions, a (partial) nested
      dict or JSON string, e.g. {"fhdof": {"search": {"ds": 20}}}; see
      artis.matcher_options().

    Returns a dict with `matches` ((N, 4) [obs_frame, ref_frame, score,
    ratio], ref_frame -1 where none), `matrix`, `higher_is_better`, the
    matrix's frame offsets and step, `threshold` (tpdf), `options`, `report`.
    """
    feature_method = _artis.feature_method_for(method)
    ref = _features(reference, feature_method, feature_options or {}, cache_dir)
    obs = _features(observation, feature_method, feature_options or {}, cache_dir)
    if options is None:
        options_json = "{}"
    elif isinstance(options, str):
        options_json = options
    elif isinstance(options, _artis.MatcherOptions):
        options_json = options.to_json()
    else:
        options_json = json.dumps(options)
    return _artis.match_sequences(np.ascontiguousarray(ref, dtype=np.float32),
                                  np.ascontiguousarray(obs, dtype=np.float32),
                                  method, options_json)
