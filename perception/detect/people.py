"""COCO-17 keypoints of a person from their foreground silhouette (no learned model).

Body proportions follow a standing adult (shoulders about 0.19 of the height
below the top of the head, hips 0.48, knees 0.72, ankles 0.96; shoulder
half-width 0.11 of the height). The arms are what the paper's reaching direction
needs: on each side of the torso axis, the silhouette pixel farthest from the
axis in the arm band is taken as the wrist when it sticks out beyond a resting
arm; otherwise the wrist rests beside the hip with low confidence. Left/right
assume the person faces the camera (their left is the image right).
"""

from __future__ import annotations

from itertools import pairwise

import numpy as np

__all__ = ["silhouette_keypoints", "split_people"]

# (keypoint index, x offset in heights from the torso axis (+ = image right), y from top in heights, conf)
_FIXED = (
    (0, 0.0, 0.065, 0.4), (1, 0.03, 0.05, 0.3), (2, -0.03, 0.05, 0.3), (3, 0.06, 0.06, 0.2), (4, -0.06, 0.06, 0.2),
    (5, 0.11, 0.185, 0.5), (6, -0.11, 0.185, 0.5),
    (11, 0.055, 0.48, 0.4), (12, -0.055, 0.48, 0.4), (13, 0.06, 0.715, 0.4), (14, -0.06, 0.715, 0.4),
    (15, 0.06, 0.955, 0.4), (16, -0.06, 0.955, 0.4),
)
_REST_REACH = 0.17   # |x - axis| / height beyond which a silhouette pixel is an extended arm
_ARM_BAND = (0.15, 0.62)


def _axis(xs: np.ndarray, ys: np.ndarray, height: float) -> float:
    """Torso axis x: median silhouette x in the hip band, else of the whole silhouette."""
    band = (ys > 0.4 * height) & (ys < 0.56 * height)
    return float(np.median(xs[band] if band.any() else xs))


def _wrist(xs: np.ndarray, ys: np.ndarray, axis: float, height: float, width_unit: float,
           side: int) -> tuple[float, float, float]:
    """(x, y, conf) of the wrist on ``side`` (+1 image right, -1 image left), mask pixels.

    ``height`` is the body height in mask rows, ``width_unit`` the same length in mask columns.
    """
    band = (ys > _ARM_BAND[0] * height) & (ys < _ARM_BAND[1] * height) & (side * (xs - axis) > 0)
    if band.any():
        reach = side * (xs[band] - axis)
        far = reach.max()
        if far > _REST_REACH * width_unit:
            tip = reach >= far - 1.5
            return float(xs[band][tip].mean()), float(ys[band][tip].mean()), 0.8
    return axis + side * 0.12 * width_unit, 0.51 * height, 0.3


def silhouette_keypoints(mask: np.ndarray, box: tuple[float, float, float, float]) -> np.ndarray:
    """(h, w) uint8 silhouette mask of the box ``(x, y, w, h)`` (any scale) -> (17, 3) float32.

    Rows are x, y in image pixels (full resolution of ``box``) and a confidence.
    """
    ys, xs = np.nonzero(mask)
    keypoints = np.zeros((17, 3), np.float32)
    if len(xs) == 0:
        return keypoints
    mh = float(mask.shape[0])
    sx, sy = box[2] / mask.shape[1], box[3] / mask.shape[0]
    axis, width_unit = _axis(xs, ys, mh), mh * sy / sx  # body height in mask columns
    for k, dx, fy, conf in _FIXED:
        keypoints[k] = (axis + dx * width_unit, fy * mh, conf)
    for wrist, elbow, shoulder, side in ((9, 7, 5, 1), (10, 8, 6, -1)):
        wx, wy, conf = _wrist(xs, ys, axis, mh, width_unit, side)
        keypoints[wrist] = (wx, wy, conf)
        keypoints[elbow, :2] = (keypoints[shoulder, :2] + keypoints[wrist, :2]) / 2.0
        keypoints[elbow, 2] = 0.8 * conf
    keypoints[:, 0] = keypoints[:, 0] * sx + box[0]
    keypoints[:, 1] = keypoints[:, 1] * sy + box[1]
    return keypoints


def split_people(mask: np.ndarray, min_sep: float = 0.12, min_drop: float = 0.08,
                 min_peak: float = 0.65) -> list[tuple[int, int]]:
    """Column ranges ``[c0, c1)`` of the people in one foreground blob, split between heads.

    The blob's top profile (per column, the height of the highest foreground
    pixel) has one peak per head. Peaks at least ``min_peak`` of the tallest,
    ``min_sep`` blob heights apart, with a valley at least ``min_drop`` heights
    below both, separate two people; the blob is cut at the valley's lowest column.
    """
    h, w = mask.shape
    has = mask.any(axis=0)
    profile = np.where(has, h - mask.argmax(axis=0), 0).astype(np.float64)
    k = max(3, h // 25)
    smooth = np.convolve(profile, np.ones(k) / k, mode="same")
    sep = max(2, int(min_sep * h))
    peaks = [c for c in range(w) if smooth[c] >= min_peak * smooth.max()
             and smooth[c] == smooth[max(0, c - sep):c + sep + 1].max()]
    peaks = [c for i, c in enumerate(peaks) if i == 0 or c - peaks[i - 1] > sep]  # one column per plateau
    cuts = []
    for a, b in pairwise(peaks):
        valley = a + int(np.argmin(smooth[a:b + 1]))
        if min(smooth[a], smooth[b]) - smooth[valley] >= min_drop * h:
            cuts.append(valley)
    edges = [0, *cuts, w]
    return [(edges[i], edges[i + 1]) for i in range(len(edges) - 1)]
