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

:data:`REGIMES` adds detector and camera effects that the basic model lacks and that real
detectors and sequences show (chosen from how detectors fail in general, not from any
one sequence's figures): *clutter* — persistent false positives (background structures
detected for several consecutive frames, Poisson(0.25) new ones per frame, each lasting
a geometric number of frames with mean 5, high-ish Beta(5, 2) scores) and partial boxes
(upper 50-70 % of a person, 5 % of the people each frame), and fewer random misses (5 %);
*moving* — clutter plus a panning camera (all boxes shift by a random-walk velocity,
up to ~6 px/frame) and a low frame rate (walking speed per frame x 2.5, as at 10 fps
instead of 25).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from kb.fusion.motfile import MotBoxes
from kb.tracking import iou_matrix

WIDTH, HEIGHT = 640.0, 480.0


@dataclass(frozen=True, slots=True)
class Regime:
    """Detector and camera effects of one synthetic family (see module docstring)."""

    miss: float = 0.1  # probability of missing an unoccluded person
    ghost_rate: float = 0.0  # new persistent false positives per frame (Poisson mean)
    ghost_life: float = 5.0  # mean lifetime of one, frames (geometric)
    partial: float = 0.0  # probability of an extra box on the upper part of a person
    pan: float = 0.0  # std of the camera's pan acceleration, px/frame^2
    speed: float = 1.0  # walking speed per frame, x basic


REGIMES = {
    "basic": Regime(),
    "clutter": Regime(miss=0.05, ghost_rate=0.25, partial=0.05),
    "moving": Regime(miss=0.05, ghost_rate=0.25, partial=0.05, pan=0.6, speed=2.5),
}


def _walkers(rng: np.random.Generator, n_people: int, n_frames: int, speed: float = 1.0):
    """(P, T, 4) boxes x, y, w, h of every person in every frame (NaN = not yet / gone)."""
    out = np.full((n_people, n_frames, 4), np.nan)
    for p in range(n_people):
        start = int(rng.integers(0, max(1, n_frames - 20)))
        h = rng.uniform(90, 300)
        y_bottom = 200 + (h - 90) / 210 * 270  # nearer people are larger and lower
        side = rng.choice([-1.0, 1.0])
        x = -0.3 * h if side > 0 else WIDTH
        vx = side * rng.uniform(1.0, 5.0) * speed
        vy = rng.normal(0, 0.3) * speed
        for t in range(start, n_frames):
            vx += rng.normal(0, 0.1) * speed
            vy += rng.normal(0, 0.05) * speed
            x += vx
            y_bottom += vy
            w = 0.41 * h
            if x > WIDTH + w or x < -2 * w:
                break
            out[p, t] = [x, y_bottom - h, w, h]
    return out


def _pan(rng: np.random.Generator, n_frames: int, std: float) -> np.ndarray:
    """(T,) horizontal camera offset, px: a random-walk velocity kept within +-6 px/frame."""
    velocity = np.clip(np.cumsum(rng.normal(0, std, n_frames)), -6.0, 6.0)
    return np.cumsum(velocity) if std > 0 else np.zeros(n_frames)


def _visible(box: np.ndarray) -> np.ndarray:
    """Clip (K, 4) boxes to the image; rows that lose more than half their width -> False."""
    x2 = np.minimum(box[:, 0] + box[:, 2], WIDTH)
    x1 = np.maximum(box[:, 0], 0.0)
    return (x2 - x1) > 0.5 * box[:, 2]


def _detect_frame(
    b: np.ndarray, rng: np.random.Generator, miss_rate: float = 0.1
) -> tuple[np.ndarray, np.ndarray]:
    """The synthetic detector on one frame's true boxes (K, 4) -> (boxes, scores)."""
    occluded = np.zeros(len(b), dtype=bool)
    if len(b) > 1:
        iou = iou_matrix(b, b)
        np.fill_diagonal(iou, 0.0)
        bottom = b[:, 1] + b[:, 3]
        nearer = bottom[None, :] > bottom[:, None]
        occluded = ((iou > 0.3) & nearer).any(axis=1)
    miss = rng.random(len(b)) < np.where(occluded, 0.7, miss_rate)
    kept = b[~miss] + rng.normal(0, 0.04, size=(int((~miss).sum()), 4)) * b[~miss, 3:4]
    n_fp = int(rng.poisson(0.6))
    h_fp = rng.uniform(60, 250, size=n_fp)
    fp = np.column_stack(
        [rng.uniform(0, WIDTH - 50, n_fp), rng.uniform(0, 250, n_fp), 0.41 * h_fp, h_fp]
    )
    scores = np.concatenate([rng.beta(8, 2, len(kept)), rng.beta(2, 2, n_fp)])
    return np.vstack([kept, fp]), scores


class _Clutter:
    """Persistent false positives and partial boxes of one sequence (own generator)."""

    def __init__(self, regime: Regime, rng: np.random.Generator) -> None:
        self.regime, self.rng = regime, rng
        self.ghosts = np.zeros((0, 4))  # x, y, w, h in scene coordinates
        self.life = np.zeros(0, dtype=np.int64)

    def frame(self, b: np.ndarray, shift: float) -> tuple[np.ndarray, np.ndarray]:
        """Extra (boxes, scores) for a frame with true boxes ``b`` and camera offset."""
        rng, r = self.rng, self.regime
        n = int(rng.poisson(r.ghost_rate))
        h = rng.uniform(60, 250, n)
        new = np.column_stack([rng.uniform(-shift, WIDTH - 50 - shift, n),
                               rng.uniform(0, 250, n), 0.41 * h, h])  # fmt: skip
        self.ghosts = np.vstack([self.ghosts, new])
        self.life = np.concatenate([self.life, rng.geometric(1.0 / r.ghost_life, n)])
        seen = rng.random(len(self.ghosts)) < 0.8
        ghost = (
            self.ghosts[seen] + rng.normal(0, 0.02, (int(seen.sum()), 4)) * self.ghosts[seen, 3:4]
        )
        ghost[:, 0] += shift
        self.life -= 1
        self.ghosts, self.life = self.ghosts[self.life > 0], self.life[self.life > 0]
        part = b[rng.random(len(b)) < r.partial].copy()
        part[:, 3] *= rng.uniform(0.5, 0.7, len(part))
        part[:, 0] += rng.normal(0, 0.05, len(part)) * part[:, 2]
        boxes = np.vstack([ghost, part])
        return boxes, np.concatenate([rng.beta(5, 2, len(ghost)), rng.beta(4, 2, len(part))])


def detections_from_gt(gt: MotBoxes, seed: int, regime: str = "basic") -> MotBoxes:
    """Synthetic detections of a real ground truth (real trajectories, simulated detector).

    ``regime`` "basic" or "clutter" (camera effects of "moving" do not apply here).
    """
    r = REGIMES[regime]
    rng, clutter = np.random.default_rng(seed), _Clutter(r, np.random.default_rng([seed, 1]))
    det_f, det_b, det_s = [], [], []
    for t in range(gt.n_frames):
        b = gt.box[gt.frame == t]
        boxes, scores = _detect_frame(b, rng, r.miss)
        if regime != "basic":
            extra_b, extra_s = clutter.frame(b, 0.0)
            boxes, scores = np.vstack([boxes, extra_b]), np.concatenate([scores, extra_s])
        keep = scores >= 0.3
        det_f += [t] * int(keep.sum())
        det_b += boxes[keep].tolist()
        det_s += scores[keep].tolist()
    return MotBoxes(np.array(det_f, np.int64), np.full(len(det_f), -1, np.int64),
                    np.array(det_b).reshape(-1, 4), np.array(det_s))  # fmt: skip


def synthetic_sequence(seed: int, n_frames: int = 150, n_people: int = 14, regime: str = "basic"):
    """Return ``(detections, ground_truth)`` MotBoxes of one seeded synthetic sequence.

    ``regime`` names an entry of :data:`REGIMES`; "basic" reproduces the original model
    exactly (the extra effects draw from a second generator seeded ``[seed, 1]``).
    """
    r = REGIMES[regime]
    rng, extra_rng = np.random.default_rng(seed), np.random.default_rng([seed, 1])
    boxes = _walkers(rng, n_people, n_frames, r.speed)
    shift = _pan(extra_rng, n_frames, r.pan)
    clutter = _Clutter(r, extra_rng)
    det_f, det_b, det_s, gt_f, gt_i, gt_b = [], [], [], [], [], []
    for t in range(n_frames):
        present = np.flatnonzero(~np.isnan(boxes[:, t, 0]))
        b = boxes[present, t] + np.array([shift[t], 0.0, 0.0, 0.0])
        present, b = present[_visible(b)], b[_visible(b)]
        gt_f += [t] * len(b)
        gt_i += (present + 1).tolist()
        gt_b += b.tolist()
        allb, scores = _detect_frame(b, rng, r.miss)
        if regime != "basic":
            extra_b, extra_s = clutter.frame(b, shift[t])
            allb, scores = np.vstack([allb, extra_b]), np.concatenate([scores, extra_s])
        keep = scores >= 0.3
        det_f += [t] * int(keep.sum())
        det_b += allb[keep].tolist()
        det_s += scores[keep].tolist()
    det = MotBoxes(np.array(det_f, np.int64), np.full(len(det_f), -1, np.int64),
                   np.array(det_b).reshape(-1, 4), np.array(det_s))  # fmt: skip
    gt = MotBoxes(np.array(gt_f, np.int64), np.array(gt_i, np.int64),
                  np.array(gt_b).reshape(-1, 4), np.ones(len(gt_f)))  # fmt: skip
    return det, gt
