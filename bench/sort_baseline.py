"""BASELINE, not beliefkb: a minimal, faithful re-implementation of SORT for comparison.

SORT is Bewley, Ge, Ott, Ramos, Upcroft, "Simple Online and Realtime Tracking", ICIP 2016
(reference code: abewley/sort, GPL-3.0; this file re-implements its algorithm from the
paper and that code's documented defaults, it copies none of it). The filterpy Kalman
filter of the reference is written out here with NumPy (same equations, including
filterpy's Joseph-form covariance update). Defaults are the reference script's:
``max_age=1, min_hits=3, iou_threshold=0.3``. Used only by ``bench/bench_track.py`` to
measure SORT's accuracy and speed on this machine in the same run as ours.
"""

from __future__ import annotations

import numpy as np
import scipy as sp

_F = np.eye(7)
_F[0, 4] = _F[1, 5] = _F[2, 6] = 1.0
_H = np.eye(4, 7)


def _x_to_z(bbox: np.ndarray) -> np.ndarray:
    w, h = bbox[2] - bbox[0], bbox[3] - bbox[1]
    return np.array([bbox[0] + w / 2.0, bbox[1] + h / 2.0, w * h, w / float(h)])


def _x_to_bbox(x: np.ndarray) -> np.ndarray:
    w = np.sqrt(x[2] * x[3])
    h = x[2] / w
    return np.array([x[0] - w / 2.0, x[1] - h / 2.0, x[0] + w / 2.0, x[1] + h / 2.0])


class _KalmanBoxTracker:
    count = 0

    def __init__(self, bbox: np.ndarray) -> None:
        self.R = np.eye(4)
        self.R[2:, 2:] *= 10.0
        self.P = np.eye(7)
        self.P[4:, 4:] *= 1000.0
        self.P *= 10.0
        self.Q = np.eye(7)
        self.Q[-1, -1] *= 0.01
        self.Q[4:, 4:] *= 0.01
        self.x = np.zeros(7)
        self.x[:4] = _x_to_z(bbox)
        self.time_since_update = 0
        self.id = _KalmanBoxTracker.count
        _KalmanBoxTracker.count += 1
        self.hits = 0
        self.hit_streak = 0
        self.age = 0

    def update(self, bbox: np.ndarray) -> None:
        self.time_since_update = 0
        self.hits += 1
        self.hit_streak += 1
        y = _x_to_z(bbox) - _H @ self.x
        S = _H @ self.P @ _H.T + self.R
        K = self.P @ _H.T @ np.linalg.inv(S)
        self.x = self.x + K @ y
        ikh = np.eye(7) - K @ _H
        self.P = ikh @ self.P @ ikh.T + K @ self.R @ K.T

    def predict(self) -> np.ndarray:
        if self.x[6] + self.x[2] <= 0:
            self.x[6] = 0.0
        self.x = _F @ self.x
        self.P = _F @ self.P @ _F.T + self.Q
        self.age += 1
        if self.time_since_update > 0:
            self.hit_streak = 0
        self.time_since_update += 1
        return _x_to_bbox(self.x)

    def get_state(self) -> np.ndarray:
        return _x_to_bbox(self.x)


def _iou_batch(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    xx1 = np.maximum(a[:, None, 0], b[None, :, 0])
    yy1 = np.maximum(a[:, None, 1], b[None, :, 1])
    xx2 = np.minimum(a[:, None, 2], b[None, :, 2])
    yy2 = np.minimum(a[:, None, 3], b[None, :, 3])
    inter = np.maximum(0.0, xx2 - xx1) * np.maximum(0.0, yy2 - yy1)
    area_a = (a[:, 2] - a[:, 0]) * (a[:, 3] - a[:, 1])
    area_b = (b[:, 2] - b[:, 0]) * (b[:, 3] - b[:, 1])
    return inter / (area_a[:, None] + area_b[None, :] - inter)


def _associate(dets: np.ndarray, trks: np.ndarray, iou_threshold: float):
    if len(trks) == 0:
        return np.empty((0, 2), int), np.arange(len(dets)), np.empty(0, int)
    iou = _iou_batch(dets, trks)
    if min(iou.shape) > 0:
        a = (iou > iou_threshold).astype(np.int32)
        if a.sum(1).max() == 1 and a.sum(0).max() == 1:
            matched = np.stack(np.where(a), axis=1)
        else:
            matched = np.stack(sp.optimize.linear_sum_assignment(-iou), axis=1)
    else:
        matched = np.empty((0, 2), int)
    keep = iou[matched[:, 0], matched[:, 1]] >= iou_threshold
    matches = matched[keep]
    unmatched_d = np.setdiff1d(np.arange(len(dets)), matches[:, 0])
    unmatched_t = np.setdiff1d(np.arange(len(trks)), matches[:, 1])
    return matches, unmatched_d, unmatched_t


class Sort:
    """SORT: Kalman filter in (u, v, s, r) + Hungarian matching on IoU."""

    def __init__(self, max_age: int = 1, min_hits: int = 3, iou_threshold: float = 0.3) -> None:
        self.max_age, self.min_hits, self.iou_threshold = max_age, min_hits, iou_threshold
        self.trackers: list[_KalmanBoxTracker] = []
        self.frame_count = 0
        _KalmanBoxTracker.count = 0

    def update(self, dets: np.ndarray) -> np.ndarray:
        """``dets`` (K, 5) x1, y1, x2, y2, score -> (L, 5) x1, y1, x2, y2, id (1-based)."""
        self.frame_count += 1
        trks = np.zeros((len(self.trackers), 5))
        to_del = []
        for t, trk in enumerate(trks):
            pos = self.trackers[t].predict()
            trk[:] = [pos[0], pos[1], pos[2], pos[3], 0]
            if np.any(np.isnan(pos)):
                to_del.append(t)
        trks = np.ma.compress_rows(np.ma.masked_invalid(trks))
        for t in reversed(to_del):
            self.trackers.pop(t)
        matched, unmatched_dets, _ = _associate(dets, trks, self.iou_threshold)
        for m in matched:
            self.trackers[m[1]].update(dets[m[0], :])
        for i in unmatched_dets:
            self.trackers.append(_KalmanBoxTracker(dets[i, :]))
        ret = []
        i = len(self.trackers)
        for trk in reversed(self.trackers):
            d = trk.get_state()
            if trk.time_since_update < 1 and (
                trk.hit_streak >= self.min_hits or self.frame_count <= self.min_hits
            ):
                ret.append(np.concatenate((d, [trk.id + 1])).reshape(1, -1))
            i -= 1
            if trk.time_since_update > self.max_age:
                self.trackers.pop(i)
        return np.concatenate(ret) if ret else np.empty((0, 5))


def run_sort(frame: np.ndarray, box: np.ndarray, score: np.ndarray, n_frames: int) -> np.ndarray:
    """Run SORT over 0-based ``frame`` (K,), ``box`` (K, 4) x, y, w, h and ``score`` (K,).

    Returns (L, 6) rows ``frame (0-based), id, x, y, w, h``, like the reference script.
    """
    tracker = Sort()
    out = []
    order = np.argsort(frame, kind="stable")
    frame, box, score = frame[order], box[order], score[order]
    bounds = np.searchsorted(frame, np.arange(n_frames + 1))
    for f in range(n_frames):
        sl = slice(bounds[f], bounds[f + 1])
        dets = np.column_stack([box[sl, :2], box[sl, :2] + box[sl, 2:], score[sl]])
        for d in tracker.update(dets):
            out.append([f, d[4], d[0], d[1], d[2] - d[0], d[3] - d[1]])
    return np.array(out, dtype=np.float64).reshape(-1, 6)
