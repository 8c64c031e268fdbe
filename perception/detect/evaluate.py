"""Detector quality against ground truth: matching, precision, recall, attribute accuracy, reach.

Metrics are small pure functions named after what they count (py-motmetrics
style). A frame's detections are matched greedily to ground-truth boxes of the
same label, by decreasing score, when IoU >= ``iou`` (the COCO / PASCAL rule).
Ground truth marked ``ignore`` (for example objects less than half visible)
neither needs to be found nor counts a detection on it as false.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field

import numpy as np

from perception.onnx.nms import box_iou
from perception.records import Detection, Pose

__all__ = ["DetectionCounts", "TruthBox", "count_frame", "match_frame", "reach_angle_error", "summarise"]


@dataclass(frozen=True, slots=True)
class TruthBox:
    """One ground-truth object in one frame: ``(x, y, w, h)`` box, label, attribute values."""

    box: tuple[float, float, float, float]
    label: str
    attributes: dict[str, str] = field(default_factory=dict)
    ignore: bool = False


@dataclass(slots=True)
class DetectionCounts:
    """Running counts: true/false positives, misses, and attribute hits per key."""

    tp: int = 0
    fp: int = 0
    fn: int = 0
    attr_correct: dict[str, int] = field(default_factory=dict)
    attr_total: dict[str, int] = field(default_factory=dict)

    @property
    def precision(self) -> float:
        """TP / (TP + FP); NaN when nothing was detected."""
        return self.tp / (self.tp + self.fp) if self.tp + self.fp else math.nan

    @property
    def recall(self) -> float:
        """TP / (TP + FN); NaN when there was nothing to find."""
        return self.tp / (self.tp + self.fn) if self.tp + self.fn else math.nan

    def attribute_accuracy(self, key: str) -> float:
        """Share of matched detections whose most probable ``key`` value is the true one."""
        total = self.attr_total.get(key, 0)
        return self.attr_correct.get(key, 0) / total if total else math.nan


def _xyxy(box: Sequence[float]) -> np.ndarray:
    return np.array([box[0], box[1], box[0] + box[2], box[1] + box[3]], np.float64)


def match_frame(detections: Sequence[Detection], truths: Sequence[TruthBox], iou: float = 0.5) -> list[tuple[int, int]]:
    """Greedy (detection index, truth index) pairs, same label, IoU >= ``iou``, best score first."""
    if not detections or not truths:
        return []
    gt = np.stack([_xyxy(t.box) for t in truths])
    taken = np.zeros(len(truths), bool)
    pairs = []
    for d in sorted(range(len(detections)), key=lambda i: (-detections[i].score, i)):
        overlaps = box_iou(_xyxy(detections[d].box), gt)
        overlaps[taken | np.array([t.label != detections[d].label for t in truths])] = -1.0
        best = int(np.argmax(overlaps))
        if overlaps[best] >= iou:
            taken[best] = True
            pairs.append((d, best))
    return pairs


def count_frame(counts: DetectionCounts, detections: Sequence[Detection], truths: Sequence[TruthBox],
                iou: float = 0.5) -> list[tuple[int, int]]:
    """Add one frame's TP / FP / FN and attribute hits to ``counts``; return the matches."""
    pairs = match_frame(detections, truths, iou)
    matched_det = {d for d, _ in pairs}
    matched_gt = {g for _, g in pairs}
    for d, g in pairs:
        if truths[g].ignore:
            continue
        counts.tp += 1
        for key, value in truths[g].attributes.items():
            probs = detections[d].attributes.get(key)
            if probs:
                counts.attr_total[key] = counts.attr_total.get(key, 0) + 1
                counts.attr_correct[key] = counts.attr_correct.get(key, 0) + int(max(probs, key=probs.get) == value)
    counts.fp += sum(1 for d in range(len(detections)) if d not in matched_det
                     and not _on_ignored(detections[d], truths, iou))
    counts.fn += sum(1 for g, t in enumerate(truths) if g not in matched_gt and not t.ignore)
    return pairs


def _on_ignored(det: Detection, truths: Sequence[TruthBox], iou: float) -> bool:
    ignored = [t for t in truths if t.ignore and t.label == det.label]
    if not ignored:
        return False
    return bool(box_iou(_xyxy(det.box), np.stack([_xyxy(t.box) for t in ignored])).max() >= iou)


def reach_angle_error(pose: Pose, true_keypoints: np.ndarray) -> float:
    """Degrees between the true and the estimated shoulder -> wrist direction of the reaching arm.

    The reaching arm is the true arm (either side) whose wrist lies farther from
    its shoulder; the estimate is the estimated arm pointing farther out (side
    is not trusted: a silhouette does not tell left from right). ``true_keypoints``
    is (17, 3) in COCO order.
    """
    arms = ((5, 9), (6, 10))
    t_sh, t_wr = max(arms, key=lambda a: np.linalg.norm(true_keypoints[a[1], :2] - true_keypoints[a[0], :2]))
    p_sh, p_wr = max(arms, key=lambda a: np.linalg.norm(pose.keypoints[a[1], :2] - pose.keypoints[a[0], :2]))
    t = true_keypoints[t_wr, :2] - true_keypoints[t_sh, :2]
    p = pose.keypoints[p_wr, :2].astype(np.float64) - pose.keypoints[p_sh, :2]
    cos = float(np.dot(t, p) / max(np.linalg.norm(t) * np.linalg.norm(p), 1e-9))
    return math.degrees(math.acos(max(-1.0, min(1.0, cos))))


def summarise(counts: DetectionCounts, keys: Iterable[str] = ("colour", "material")) -> dict[str, float | int]:
    """Flat dict of the figures (for JSON and docs)."""
    out: dict[str, float | int] = {"tp": counts.tp, "fp": counts.fp, "fn": counts.fn,
                                   "precision": counts.precision, "recall": counts.recall}
    for key in keys:
        out[f"{key}_accuracy"] = counts.attribute_accuracy(key)
    return out
