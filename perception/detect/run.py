"""Run the built-in detector over synchronised views: one detector (and background) per view."""

from __future__ import annotations

import logging
from collections.abc import Iterable, Iterator, Sequence

from perception.detect.background import BackgroundModel
from perception.detect.builtin import BuiltinDetector, BuiltinParams
from perception.readers import Frame, FrameSource
from perception.records import Detection, Pose

log = logging.getLogger(__name__)

__all__ = ["detectors_for_views", "run_builtin"]


def detectors_for_views(sources: Sequence[FrameSource], samples: int = 25,
                        params: BuiltinParams | None = None) -> dict[int, BuiltinDetector]:
    """One :class:`BuiltinDetector` per view, its background the median of ``samples`` frames."""
    out = {}
    for source in sources:
        frames = source.sample(samples)
        log.info("view %d: background from the median of %d frames of %s", source.view, len(frames), source.path)
        out[source.view] = BuiltinDetector(BackgroundModel.from_frames(frames, params.background if params else None),
                                           params)
    return out


def run_builtin(steps: Iterable[list[Frame]], detectors: dict[int, BuiltinDetector]) -> Iterator[Detection | Pose]:
    """Detections then poses of each frame of each step."""
    for frames in steps:
        for frame in frames:
            result = detectors[frame.view].detect(frame.image, frame.view, frame.index)
            yield from result.detections
            yield from result.poses
