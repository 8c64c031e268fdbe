"""Columnar per-view detections (objects and people) and their conversion to records.

A scene's detections run to hundreds of thousands of rows, so they are kept as numpy
columns sorted by frame; :meth:`ObjectTable.records` and :meth:`PoseTable.records`
build the shared :class:`perception.records.Detection` / :class:`Pose` records for a
frame range on demand. ``truth`` columns (ground-truth entity index or -1 for a false
positive) are simulator-only and never written to detection files. ``content`` is a
mutable state reading (full / empty), not appearance: kept apart from ``colour`` and
``material`` so that identity (the fusion's attribute term) never sees it.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass

import numpy as np

from perception.records import Detection, Pose
from perception.sim.world import COLOURS, MATERIALS

log = logging.getLogger(__name__)

__all__ = ["CONTENTS", "LABELS", "ObjectTable", "PoseTable"]

#: Detector class names; the index is the ``label`` column.
LABELS: tuple[str, ...] = ("person", "cup", "bowl", "box", "sports ball")
#: Classes of the ``content`` state reading (column order of ``ObjectTable.content``).
CONTENTS: tuple[str, ...] = ("full", "empty")


def _box(row: np.ndarray) -> tuple[float, float, float, float]:
    """A float32 box row as the 0.01 px floats the export formats carry."""
    return (round(float(row[0]), 2), round(float(row[1]), 2), round(float(row[2]), 2), round(float(row[3]), 2))


def _frame_slice(frames: np.ndarray, lo: int, hi: int) -> slice:
    a, b = np.searchsorted(frames, [lo, hi], side="left")
    return slice(int(a), int(b))


@dataclass(frozen=True, slots=True)
class ObjectTable:
    """Object detections of one view, sorted by frame.

    Columns: ``frame`` (N,) int32; ``box`` (N, 4) float32 ``(x, y, w, h)`` px;
    ``score`` (N,) float32; ``label`` (N,) int8 into :data:`LABELS`; ``colour`` (N, 4)
    and ``material`` (N, 3) float32 probabilities in :data:`COLOURS` /
    :data:`MATERIALS` order; ``feature`` (N, D) float32 L2-normalised; ``truth`` (N,)
    int32 object index or -1 (false positive); ``content`` (N, 2) float32 probabilities
    in :data:`CONTENTS` order, a row of zeros where the detector gives no state reading
    (objects without a content, false positives), or None (no column: read as zeros, see
    :meth:`contents`).
    """

    view: int
    frame: np.ndarray
    box: np.ndarray
    score: np.ndarray
    label: np.ndarray
    colour: np.ndarray
    material: np.ndarray
    feature: np.ndarray
    truth: np.ndarray
    content: np.ndarray | None = None

    def __len__(self) -> int:
        return len(self.frame)

    def contents(self) -> np.ndarray:
        """(N, 2) float32 content probabilities, zeros where there is no reading."""
        if self.content is None:
            return np.zeros((len(self.frame), len(CONTENTS)), np.float32)
        return self.content

    def records(self, lo: int = 0, hi: int | None = None) -> list[Detection]:
        """Detections of frames ``lo <= frame < hi`` as records (row order kept); a state
        reading, where there is one, is the ``content`` attribute."""
        sl = _frame_slice(self.frame, lo, np.iinfo(np.int32).max if hi is None else hi)
        content = self.contents()
        out = []
        for i in range(sl.start, sl.stop):
            attrs = {
                "colour": {c: round(float(p), 4) for c, p in zip(COLOURS, self.colour[i], strict=True)},
                "material": {m: round(float(p), 4) for m, p in zip(MATERIALS, self.material[i], strict=True)},
            }
            if content[i].any():
                attrs["content"] = {c: round(float(p), 4) for c, p in zip(CONTENTS, content[i], strict=True)}
            out.append(Detection(view=self.view, frame=int(self.frame[i]), box=_box(self.box[i]),
                                 score=round(float(self.score[i]), 4),
                                 label=LABELS[int(self.label[i])], attributes=attrs,
                                 feature=self.feature[i] if self.feature.shape[1] else None))
        return out


@dataclass(frozen=True, slots=True)
class PoseTable:
    """Person detections of one view, sorted by frame.

    Columns: ``frame`` (N,) int32; ``box`` (N, 4) float32; ``score`` (N,) float32;
    ``keypoints`` (N, 17, 3) float32 (x, y px, confidence); ``feature`` (N, D) float32;
    ``truth`` (N,) int32 agent index or -1.
    """

    view: int
    frame: np.ndarray
    box: np.ndarray
    score: np.ndarray
    keypoints: np.ndarray
    feature: np.ndarray
    truth: np.ndarray

    def __len__(self) -> int:
        return len(self.frame)

    def records(self, lo: int = 0, hi: int | None = None) -> list[Pose]:
        """Poses of frames ``lo <= frame < hi`` as records."""
        sl = _frame_slice(self.frame, lo, np.iinfo(np.int32).max if hi is None else hi)
        return [Pose(view=self.view, frame=int(self.frame[i]), box=_box(self.box[i]),
                     score=round(float(self.score[i]), 4), keypoints=self.keypoints[i],
                     feature=self.feature[i] if self.feature.shape[1] else None)
                for i in range(sl.start, sl.stop)]


def sort_by_frame(cols: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
    """The same columns reordered by (frame, x) with a stable sort."""
    order = np.lexsort((cols["box"][:, 0], cols["frame"]))
    return {k: v[order] for k, v in cols.items()}
