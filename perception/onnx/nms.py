"""Non-maximum suppression in numpy: greedy per class, as torchvision's ``batched_nms``."""

from __future__ import annotations

import numpy as np

__all__ = ["box_iou", "class_nms", "nms"]


def box_iou(box: np.ndarray, boxes: np.ndarray) -> np.ndarray:
    """IoU of one (4,) xyxy box against (N, 4) xyxy boxes -> (N,) float.

    >>> float(box_iou(np.array([0, 0, 2, 2.]), np.array([[1, 0, 3, 2.]]))[0])
    0.3333333333333333
    """
    ix1 = np.maximum(box[0], boxes[:, 0])
    iy1 = np.maximum(box[1], boxes[:, 1])
    ix2 = np.minimum(box[2], boxes[:, 2])
    iy2 = np.minimum(box[3], boxes[:, 3])
    inter = np.clip(ix2 - ix1, 0, None) * np.clip(iy2 - iy1, 0, None)
    area = (box[2] - box[0]) * (box[3] - box[1])
    areas = (boxes[:, 2] - boxes[:, 0]) * (boxes[:, 3] - boxes[:, 1])
    union = area + areas - inter
    return np.where(union > 0, inter / np.where(union > 0, union, 1), 0.0)


def nms(boxes: np.ndarray, scores: np.ndarray, iou: float) -> np.ndarray:
    """Greedy NMS: indices of kept (N, 4) xyxy boxes, by decreasing score.

    A box is dropped when its IoU with a kept, higher-scoring box is > ``iou``.
    Ties in score keep the lower index first (stable sort), so output is deterministic.
    """
    order = np.argsort(-scores, kind="stable")
    keep: list[int] = []
    while order.size:
        best = int(order[0])
        keep.append(best)
        rest = order[1:]
        order = rest[box_iou(boxes[best], boxes[rest]) <= iou]
    return np.asarray(keep, np.int64)


def class_nms(boxes: np.ndarray, scores: np.ndarray, classes: np.ndarray, iou: float) -> np.ndarray:
    """Class-wise NMS: boxes of different classes never suppress each other.

    Returns kept indices sorted by decreasing score (ties: lower index first).
    """
    kept = [np.flatnonzero(classes == c)[nms(boxes[classes == c], scores[classes == c], iou)]
            for c in np.unique(classes)]
    if not kept:
        return np.zeros(0, np.int64)
    idx = np.concatenate(kept)
    return idx[np.lexsort((idx, -scores[idx]))]
