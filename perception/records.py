"""Record types that cross the perception -> kb boundary.

These are the only perception types ``kb`` may import. Boxes are pixel
coordinates ``(x, y, w, h)`` with ``(x, y)`` the top-left corner, as in
MOTChallenge and COCO. Frames are 0-based indices within one view.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

__all__ = ["COCO17_KEYPOINTS", "Detection", "Pose", "Track"]

#: Keypoint order of the COCO-17 skeleton (AlphaPose, MMPose, YOLOv8-pose).
COCO17_KEYPOINTS: tuple[str, ...] = (
    "nose", "left_eye", "right_eye", "left_ear", "right_ear",
    "left_shoulder", "right_shoulder", "left_elbow", "right_elbow",
    "left_wrist", "right_wrist", "left_hip", "right_hip",
    "left_knee", "right_knee", "left_ankle", "right_ankle",
)


@dataclass(frozen=True, slots=True)
class Detection:
    """One object or person proposal in one view and frame.

    Attributes
    ----------
    view, frame : int
        Camera index and 0-based frame index.
    box : tuple[float, float, float, float]
        ``(x, y, w, h)`` in pixels.
    score : float
        Detector confidence in [0, 1].
    label : str
        Class name (``"cup"``, ``"person"``, ``"box"``, ...).
    attributes : dict[str, dict[str, float]]
        Attribute probabilities per key, e.g. ``{"colour": {"red": 0.9, "blue": 0.1}}``.
    feature : numpy.ndarray or None
        (D,) float32 appearance embedding, L2-normalised, or None.
    """

    view: int
    frame: int
    box: tuple[float, float, float, float]
    score: float
    label: str = "object"
    attributes: dict[str, dict[str, float]] = field(default_factory=dict)
    feature: np.ndarray | None = None


@dataclass(frozen=True, slots=True)
class Pose:
    """One person's body keypoints in one view and frame.

    ``keypoints`` is (17, 3) float32: x, y in pixels and a confidence in [0, 1],
    in :data:`COCO17_KEYPOINTS` order.
    """

    view: int
    frame: int
    box: tuple[float, float, float, float]
    score: float
    keypoints: np.ndarray
    feature: np.ndarray | None = None


@dataclass(frozen=True, slots=True)
class Track:
    """A tracked box: a detection with an identity (MOTChallenge row)."""

    view: int
    frame: int
    track_id: int
    box: tuple[float, float, float, float]
    score: float = 1.0
    label: str = "object"
