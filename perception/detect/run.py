"""Run the built-in detector over synchronised views: one detector (and background) per view."""

from __future__ import annotations

import logging
from collections.abc import Callable, Iterable, Iterator, Sequence
from pathlib import Path

import cv2

from kb.errors import PerceptionInputError
from perception.detect.background import BackgroundModel
from perception.detect.builtin import BuiltinDetector, BuiltinParams
from perception.readers import Frame, FrameSource
from perception.records import Detection, Pose

log = logging.getLogger(__name__)

__all__ = ["detectors_for_views", "run_builtin"]


def detectors_for_views(sources: Sequence[FrameSource], samples: int = 25, params: BuiltinParams | None = None,
                        plates: Sequence[Path] = ()) -> dict[int, BuiltinDetector]:
    """One :class:`BuiltinDetector` per view.

    The background is the empty-room image ``plates[i]`` of view ``i`` when given
    (recommended: people who stand still do not vanish into it), else the median
    of ``samples`` frames sampled over the view.
    """
    if plates and len(plates) != len(sources):
        raise PerceptionInputError(f"--plate: {len(plates)} images for {len(sources)} views; "
                                   "expected one empty-room image per view, in view order")
    bg_params = params.background if params else None
    out = {}
    for i, source in enumerate(sources):
        if plates:
            image = cv2.imread(str(plates[i]), cv2.IMREAD_COLOR)
            if image is None:
                raise PerceptionInputError(f"{plates[i]}: unreadable or corrupt image (empty-room plate of "
                                           f"view {source.view})")
            background = BackgroundModel(image, bg_params, is_plate=True)
        else:
            frames = source.sample(samples)
            log.info("view %d: background from the median of %d frames of %s", source.view, len(frames),
                     source.path)
            background = BackgroundModel.from_frames(frames, bg_params)
        out[source.view] = BuiltinDetector(background, params)
    return out


def run_builtin(steps: Iterable[list[Frame]], detectors: dict[int, BuiltinDetector],
                refine: Callable[[Frame, tuple[Detection, ...], tuple[Pose, ...]], list[Detection | Pose]] | None = None,
                ) -> Iterator[Detection | Pose]:
    """Detections then poses of each frame of each step; ``refine`` may rework them (user models)."""
    for frames in steps:
        for frame in frames:
            result = detectors[frame.view].detect(frame.image, frame.view, frame.index)
            if refine is not None:
                yield from refine(frame, result.detections, result.poses)
            else:
                yield from result.detections
                yield from result.poses
