"""Per-view proposals of one frame, as arrays, and the camera interface fusion needs.

:class:`ViewProposals` is what one robot parse graph contributes at one frame: object
boxes with scores, appearance features and attribute probabilities, and agent boxes
with scores and features. :func:`proposals_from_records` builds it from the
:class:`perception.records.Detection` and :class:`perception.records.Pose` records.
Fusion needs from a camera only what :class:`ViewCamera` lists (the pinhole camera of
``perception/calibration.py`` has these members).
"""

from __future__ import annotations

import logging
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Protocol

import numpy as np

from kb.errors import PerceptionInputError
from perception.records import Detection, Pose

log = logging.getLogger(__name__)

__all__ = ["ViewCamera", "ViewProposals", "ground_points", "proposals_from_records"]


class ViewCamera(Protocol):
    """Calibration of one view: image size, projection and back-projection to a plane."""

    width: int
    height: int

    def project(self, points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """World points (..., 3) -> pixels (..., 2) and depth (...,)."""
        ...

    def backproject_to_plane(self, uv: np.ndarray, z: float | np.ndarray = 0.0) -> np.ndarray:
        """Pixels (..., 2) -> world points (..., 3) on the plane ``z`` (NaN if none)."""
        ...


@dataclass(frozen=True, slots=True)
class ViewProposals:
    """Proposals of one view at one frame.

    Attributes
    ----------
    view, frame : int
        View index and 0-based frame.
    obj_box : numpy.ndarray
        (M, 4) float64 ``x, y, w, h`` pixels.
    obj_score : numpy.ndarray
        (M,) float64 detection scores in [0, 1].
    obj_feature : numpy.ndarray
        (M, D) float64 appearance features (D may be 0).
    obj_attr_prob : tuple[numpy.ndarray, ...]
        One (M, C_k) float64 array of class probabilities per attribute key.
    agent_box : numpy.ndarray
        (A, 4) float64 person boxes, pixels.
    agent_score : numpy.ndarray
        (A,) float64 pose scores.
    agent_feature : numpy.ndarray
        (A, Dh) float64 person re-identification features (Dh may be 0).
    """

    view: int
    frame: int
    obj_box: np.ndarray
    obj_score: np.ndarray
    obj_feature: np.ndarray
    obj_attr_prob: tuple[np.ndarray, ...]
    agent_box: np.ndarray
    agent_score: np.ndarray
    agent_feature: np.ndarray

    @property
    def obj_attr(self) -> np.ndarray:
        """(M, K) int most likely class per attribute key."""
        if not self.obj_attr_prob:
            return np.zeros((len(self.obj_box), 0), dtype=np.int64)
        return np.column_stack([p.argmax(axis=1) for p in self.obj_attr_prob])


def ground_points(box: np.ndarray) -> np.ndarray:
    """(K, 4) boxes -> (K, 2) bottom-centre pixels (where an object or a person stands)."""
    return np.column_stack([box[:, 0] + box[:, 2] / 2, box[:, 1] + box[:, 3]])


def _features(items: Sequence[Detection | Pose], where: str) -> np.ndarray:
    feats = [it.feature for it in items if it.feature is not None]
    if not feats:
        return np.zeros((len(items), 0))
    if len(feats) != len(items) or len({f.shape for f in feats}) != 1:
        msg = f"{where}: some proposals have appearance features and some do not; expected all or none"
        raise PerceptionInputError(msg)
    return np.stack(feats).astype(np.float64)


def _attr_probs(
    dets: Sequence[Detection], vocab: dict[str, tuple[str, ...]]
) -> tuple[np.ndarray, ...]:
    out = []
    for key, classes in vocab.items():
        prob = np.full((len(dets), len(classes)), 1.0 / len(classes))
        for i, det in enumerate(dets):
            given = det.attributes.get(key)
            if given:
                prob[i] = [given.get(c, 0.0) for c in classes]
        out.append(prob)
    return tuple(out)


def proposals_from_records(
    view: int,
    frame: int,
    detections: Sequence[Detection],
    poses: Sequence[Pose],
    attribute_classes: dict[str, tuple[str, ...]],
) -> ViewProposals:
    """Arrays of one view and frame from records (attribute keys in ``attribute_classes`` order).

    A detection without a key gets a uniform distribution over that key's classes.
    """
    where = f"view {view} frame {frame}"
    return ViewProposals(
        view=view,
        frame=frame,
        obj_box=np.array([d.box for d in detections], dtype=np.float64).reshape(-1, 4),
        obj_score=np.array([d.score for d in detections], dtype=np.float64),
        obj_feature=_features(detections, where),
        obj_attr_prob=_attr_probs(detections, attribute_classes),
        agent_box=np.array([p.box for p in poses], dtype=np.float64).reshape(-1, 4),
        agent_score=np.array([p.score for p in poses], dtype=np.float64),
        agent_feature=_features(poses, where),
    )
