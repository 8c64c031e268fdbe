"""Seeded synthetic MOTChallenge sequences: walking boxes, occlusion, misses, false positives.

Used to choose tracker options on data that is neither TUD-Campus (development data)
nor any held-out sequence, and to measure the tracker on sequences it has never seen.
People are boxes (aspect 0.41, height 90-300 px) walking at constant velocity with a
small random acceleration across a 640x480 image, entering and leaving it. The
detector: a box farther from the camera (smaller bottom edge) overlapped by a nearer
one with IoU > 0.3 is missed with probability 0.7, any box with probability 0.1; kept
boxes get jitter of 4 % of their height; false positives are Poisson(0.6) per frame;
scores are Beta(8, 2) for true and Beta(2, 2) for false detections, and detections
scoring under 0.3 are dropped.
"""

from __future__ import annotations

import numpy as np

from kb.fusion.motfile import MotBoxes
from kb.tracking import iou_matrix

WIDTH, HEIGHT = 640.0, 480.0


def _walkers(rng: np.random.Generator, n_people: int, n_frames: int) -> np.ndarray:
    """(P, T, 4) boxes x, y, w, h of every person in every frame (NaN = not yet / gone)."""
    out = np.full((n_people, n_frames, 4), np.nan)
    for p in range(n_people):
        start = int(rng.integers(0, max(1, n_frames - 20)))
        h = rng.uniform(90, 300)
        y_bottom = 200 + (h - 90) / 210 * 270  # nearer people are larger and lower
        side = rng.choice([-1.0, 1.0])
        x = -0.3 * h if side > 0 else WIDTH
        vx = side * rng.uniform(1.0, 5.0)
        vy = rng.normal(0, 0.3)
        for t in range(start, n_frames):
            vx += rng.normal(0, 0.1)
            vy += rng.normal(0, 0.05)
            x += vx
            y_bottom += vy
            w = 0.41 * h
            if x > WIDTH + w or x < -2 * w:
                break
            out[p, t] = [x, y_bottom - h, w, h]
    return out


def _visible(box: np.ndarray) -> np.ndarray:
    """Clip (K, 4) boxes to the image; rows that lose more than half their width -> False."""
    x2 = np.minimum(box[:, 0] + box[:, 2], WIDTH)
    x1 = np.maximum(box[:, 0], 0.0)
    return (x2 - x1) > 0.5 * box[:, 2]


def _detect_frame(b: np.ndarray, rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
    """The synthetic detector on one frame's true boxes (K, 4) -> (boxes, scores)."""
    occluded = np.zeros(len(b), dtype=bool)
    if len(b) > 1:
        iou = iou_matrix(b, b)
        np.fill_diagonal(iou, 0.0)
        bottom = b[:, 1] + b[:, 3]
        nearer = bottom[None, :] > bottom[:, None]
        occluded = ((iou > 0.3) & nearer).any(axis=1)
    miss = rng.random(len(b)) < np.where(occluded, 0.7, 0.1)
    kept = b[~miss] + rng.normal(0, 0.04, size=(int((~miss).sum()), 4)) * b[~miss, 3:4]
    n_fp = int(rng.poisson(0.6))
    h_fp = rng.uniform(60, 250, size=n_fp)
    fp = np.column_stack(
        [rng.uniform(0, WIDTH - 50, n_fp), rng.uniform(0, 250, n_fp), 0.41 * h_fp, h_fp]
    )
    scores = np.concatenate([rng.beta(8, 2, len(kept)), rng.beta(2, 2, n_fp)])
    return np.vstack([kept, fp]), scores


def detections_from_gt(gt: MotBoxes, seed: int) -> MotBoxes:
    """Synthetic detections of a real ground truth (real trajectories, simulated detector)."""
    rng = np.random.default_rng(seed)
    det_f, det_b, det_s = [], [], []
    for t in range(gt.n_frames):
        boxes, scores = _detect_frame(gt.box[gt.frame == t], rng)
        keep = scores >= 0.3
        det_f += [t] * int(keep.sum())
        det_b += boxes[keep].tolist()
        det_s += scores[keep].tolist()
    return MotBoxes(np.array(det_f, np.int64), np.full(len(det_f), -1, np.int64),
                    np.array(det_b).reshape(-1, 4), np.array(det_s))  # fmt: skip


def synthetic_sequence(seed: int, n_frames: int = 150, n_people: int = 14):
    """Return ``(detections, ground_truth)`` MotBoxes of one seeded synthetic sequence."""
    rng = np.random.default_rng(seed)
    boxes = _walkers(rng, n_people, n_frames)
    det_f, det_b, det_s, gt_f, gt_i, gt_b = [], [], [], [], [], []
    for t in range(n_frames):
        present = np.flatnonzero(~np.isnan(boxes[:, t, 0]))
        present = present[_visible(boxes[present, t])]
        b = boxes[present, t]
        gt_f += [t] * len(b)
        gt_i += (present + 1).tolist()
        gt_b += b.tolist()
        allb, scores = _detect_frame(b, rng)
        keep = scores >= 0.3
        det_f += [t] * int(keep.sum())
        det_b += allb[keep].tolist()
        det_s += scores[keep].tolist()
    det = MotBoxes(np.array(det_f, np.int64), np.full(len(det_f), -1, np.int64),
                   np.array(det_b).reshape(-1, 4), np.array(det_s))  # fmt: skip
    gt = MotBoxes(np.array(gt_f, np.int64), np.array(gt_i, np.int64),
                  np.array(gt_b).reshape(-1, 4), np.ones(len(gt_f)))  # fmt: skip
    return det, gt
