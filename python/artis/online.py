"""On-line recognition helpers around :class:`artis.OnlineRecognizer`."""

from typing import Iterable, Iterator, Optional, Sequence, Union

import numpy as np

from ._artis import OnlineRecognizer, VideoSource


def recognize_online(
    reference,
    ref_labels,
    source: Union[str, np.ndarray, Iterable],
    actions: Optional[Sequence[str]] = None,
    method: str = "fhdof",
    **options,
) -> Iterator[dict]:
    """Yield one estimate dict per frame of ``source``.

    ``reference``: (n, d) reference descriptors or a path (video, image folder,
    clip list, .h5 feature file). ``ref_labels``: label CSV path or list of
    (action, start, end). ``source``: a video / device spec (str, opened with
    :class:`artis.VideoSource`), an (n, d) array of descriptors, or any
    iterable of frames (uint8 images) or descriptors. ``options`` are those of
    :class:`artis.OnlineRecognizer`. Frames are processed one at a time and
    never stored.
    """
    recognizer = OnlineRecognizer(reference, ref_labels, list(actions or []), method, **options)
    frames = VideoSource(source) if isinstance(source, str) else source
    for item in frames:
        yield recognizer.push(np.asarray(item))


def render_overlay(frame, reference_frame, estimate: dict, renderer) -> np.ndarray:
    """Draw the live overlay of one estimate (the picture of ``artis_online
    --overlay`` and the ROS node's ``~overlay``).

    ``renderer``: an :class:`artis.OverlayRenderer` (it keeps the strip of
    recent matches; make one per run with ``artis.OverlayRenderer(recognizer)``)
    or an :class:`artis.OnlineRecognizer` (a fresh renderer: no history).
    ``frame``: the camera frame (uint8); ``reference_frame``: the matched
    reference frame or None; ``estimate``: a ``push()`` dict. Returns uint8 BGR.
    """
    from ._artis import OverlayRenderer

    if isinstance(renderer, OnlineRecognizer):
        renderer = OverlayRenderer(renderer)
    return renderer.render(np.asarray(frame), reference_frame, estimate)
