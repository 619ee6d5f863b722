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
