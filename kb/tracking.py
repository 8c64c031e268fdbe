"""Single-view tracker: the robot parse graph of one view, standing alone.

Each frame, the boxes of the view's tracks are predicted by a constant-velocity Kalman
filter on ``(cx, cy, w, h)`` (:mod:`kb.tracking_kalman`, BoT-SORT's parametrisation) and
the detections are assigned to them by Kuhn-Munkres (``linear_sum_assignment``) with the
pair energy ``1 - IoU`` (the image-plane form of the spatial term; MOTChallenge
detections carry no appearance feature) and priced "missed" / "new" choices.
Association runs in two stages by detection score (after ByteTrack, Zhang et al., ECCV
2022): confident detections first, against all tracks, including lost ones kept for
``max_lost`` frames; then low-score detections, against the confirmed tracks still
unmatched that were seen in the previous frame; then the remaining confident detections
against tentative tracks. A track is born from an unmatched confident detection and is
reported only once it has ``min_hits`` consecutive matches (SORT, DeepSORT and OC-SORT's
3), from that match on, as those online trackers do (``backfill`` reports it from its
first frame, which the offline output would allow). The same standard holds for a track
re-found after a gap: a run of consecutive matches shorter than ``min_hits`` is not
reported (a re-association that would not have confirmed a new track), and gaps of at
most ``max_gap`` frames between the remaining runs are filled by linear interpolation.

Defaults are published defaults of those trackers, not values fitted to any sequence
(``docs/fusion.md`` says which choices were checked against which data).
"""

from __future__ import annotations

import logging
from dataclasses import dataclass

import numpy as np
from scipy.optimize import linear_sum_assignment

from kb import tracking_kalman as kalman
from kb.fusion.motfile import MotBoxes

log = logging.getLogger(__name__)

__all__ = ["TrackerConfig", "iou_matrix", "track"]


@dataclass(frozen=True, slots=True)
class TrackerConfig:
    """Parameters of :func:`track` (published defaults, see the module docstring).

    Attributes
    ----------
    high_score, low_score : float
        Detections with ``score >= high_score`` go to the first stage; those in
        ``[low_score, high_score)`` to the second; lower ones are dropped.
    birth_score : float
        Minimum score of an unmatched detection that starts a track.
    max_cost_high, max_cost_low, max_cost_tentative : float
        Largest ``1 - IoU`` accepted in the first stage, the second stage, and between
        tentative tracks and the remaining confident detections.
    min_hits : int
        Consecutive matches needed before a track is reported (a tentative track dies
        at its first miss).
    max_lost : int
        Frames a lost track is kept for re-identification.
    max_gap : int
        Longest gap (frames) filled by interpolation; 0 disables it.
    backfill : bool
        Report a confirmed track from its first frame (True) or, as the online trackers
        SORT, ByteTrack and OC-SORT do, from its ``min_hits``-th match (False; in the
        first ``min_hits`` frames of the sequence from its first, as they do too).
    detection_boxes : bool
        Report the matched detection's box (True) or the Kalman posterior (False).
    fuse_score : bool
        First-stage pair energy ``1 - IoU * score`` instead of ``1 - IoU`` (ByteTrack's
        default outside MOT20): a less confident detection must overlap more.
    min_run : int or None
        Shortest run of consecutive matches that is reported (None: ``min_hits``); a
        shorter run after a gap is dropped, and the gaps around it are then filled as one.
    """

    high_score: float = 0.5
    low_score: float = 0.1
    birth_score: float = 0.6
    max_cost_high: float = 0.8
    max_cost_low: float = 0.5
    max_cost_tentative: float = 0.7
    min_hits: int = 3
    max_lost: int = 30
    max_gap: int = 20
    backfill: bool = False
    detection_boxes: bool = False
    fuse_score: bool = True
    min_run: int | None = None


def iou_matrix(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """IoU of (N, 4) and (M, 4) ``x, y, w, h`` boxes -> (N, M) float64 in [0, 1].

    >>> iou_matrix(np.array([[0.0, 0.0, 2.0, 2.0]]), np.array([[1.0, 0.0, 2.0, 2.0]]))
    array([[0.33333333]])
    """
    ax2, ay2 = a[:, None, 0] + a[:, None, 2], a[:, None, 1] + a[:, None, 3]
    bx2, by2 = b[None, :, 0] + b[None, :, 2], b[None, :, 1] + b[None, :, 3]
    iw = np.minimum(ax2, bx2) - np.maximum(a[:, None, 0], b[None, :, 0])
    ih = np.minimum(ay2, by2) - np.maximum(a[:, None, 1], b[None, :, 1])
    inter = np.maximum(iw, 0.0) * np.maximum(ih, 0.0)
    union = (a[:, 2] * a[:, 3])[:, None] + (b[:, 2] * b[:, 3])[None, :] - inter
    return inter / np.maximum(union, 1e-12)


def _match(cost: np.ndarray, max_cost: float) -> np.ndarray:
    """(K, 2) ``(row, column)`` pairs of least total ``cost`` among those ``<= max_cost``.

    The same optimum as a padded Kuhn-Munkres problem with "missed" and "new" prices of
    ``max_cost / 2`` each (ByteTrack's ``lapjv(..., cost_limit=max_cost)``): a pair is
    worth taking when cheaper than leaving both unmatched, i.e. a maximum-weight matching
    with weights ``max_cost - cost``.
    """
    if cost.size == 0:
        return np.empty((0, 2), dtype=np.int64)
    weight = np.where(cost <= max_cost, max_cost - cost, 0.0)
    rows, cols = linear_sum_assignment(weight, maximize=True)
    ok = cost[rows, cols] <= max_cost
    return np.stack([rows[ok], cols[ok]], axis=1)


class _Tracks:
    """Struct of arrays over the live tracks of one view."""

    def __init__(self) -> None:
        self.mean = np.zeros((0, 8))
        self.cov = np.zeros((0, 4, 2, 2))
        self.key = np.zeros(0, dtype=np.int64)
        self.hits = np.zeros(0, dtype=np.int64)
        self.lost = np.zeros(0, dtype=np.int64)  # frames since the last match
        self.next_key = 0

    def keep(self, mask: np.ndarray) -> None:
        self.mean, self.cov, self.key = self.mean[mask], self.cov[mask], self.key[mask]
        self.hits, self.lost = self.hits[mask], self.lost[mask]

    def add(self, state: np.ndarray) -> np.ndarray:
        mean, cov = kalman.initiate(state)
        keys = self.next_key + np.arange(len(state))
        self.next_key += len(state)
        self.mean, self.cov = np.concatenate([self.mean, mean]), np.concatenate([self.cov, cov])
        self.key = np.concatenate([self.key, keys])
        self.hits = np.concatenate([self.hits, np.ones(len(state), dtype=np.int64)])
        self.lost = np.concatenate([self.lost, np.zeros(len(state), dtype=np.int64)])
        return keys


def _associate(tracks: _Tracks, box: np.ndarray, score: np.ndarray, cfg: TrackerConfig, frame: int):
    """Three matching passes; returns (track index, detection index) pairs and unmatched dets."""
    pred = kalman.to_box(tracks.mean)
    confirmed = tracks.hits >= cfg.min_hits
    is_high = score >= cfg.high_score
    free_t = np.ones(len(pred), dtype=bool)
    free_d = np.ones(len(box), dtype=bool)
    passes = (
        (confirmed, is_high, cfg.max_cost_high, cfg.fuse_score),
        (
            confirmed & (tracks.lost <= 1),
            ~is_high & (score >= cfg.low_score),
            cfg.max_cost_low,
            False,
        ),
        (~confirmed, is_high, cfg.max_cost_tentative, False),
    )
    pairs = []
    for track_mask, det_mask, max_cost, fuse in passes:
        t_idx = np.flatnonzero(track_mask & free_t)
        d_idx = np.flatnonzero(det_mask & free_d)
        cost = 1.0 - iou_matrix(pred[t_idx], box[d_idx]) * (score[d_idx] if fuse else 1.0)
        m = _match(cost, max_cost)
        t_sel, d_sel = t_idx[m[:, 0]], d_idx[m[:, 1]]
        free_t[t_sel] = False
        free_d[d_sel] = False
        pairs.append(np.stack([t_sel, d_sel], axis=1))
    return np.concatenate(pairs), np.flatnonzero(free_d & is_high)


def _step(tracks: _Tracks, box: np.ndarray, score: np.ndarray, cfg: TrackerConfig, frame: int):
    """One frame; returns (keys, boxes, scores) of the tracks matched in this frame."""
    if len(tracks.key):
        lost = tracks.lost > 0
        tracks.mean[lost, 6:] = 0.0  # a lost track keeps its size (BoT-SORT)
        tracks.mean, tracks.cov = kalman.predict(tracks.mean, tracks.cov)
    pairs, unmatched = _associate(tracks, box, score, cfg, frame)
    t, d = pairs[:, 0], pairs[:, 1]
    tracks.mean[t], tracks.cov[t] = kalman.update(
        tracks.mean[t], tracks.cov[t], kalman.to_state(box[d])
    )
    tracks.hits[t] += 1
    tracks.lost += 1
    tracks.lost[t] = 0
    out_box = box[d] if cfg.detection_boxes else kalman.to_box(tracks.mean[t])
    out_keys, out_score = tracks.key[t], score[d]
    tentative = tracks.hits < cfg.min_hits
    tracks.keep(~((tentative & (tracks.lost > 0)) | (tracks.lost > cfg.max_lost)))
    born = unmatched[score[unmatched] >= cfg.birth_score]
    keys = tracks.add(kalman.to_state(box[born]))
    return (
        np.concatenate([out_keys, keys]),
        np.concatenate([out_box, box[born]]),
        np.concatenate([out_score, score[born]]),
    )


def _run_lengths(f: np.ndarray, i: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Rows sorted by (ident, frame) -> consecutive-frame run length up to and from each row."""
    n = len(f)
    cont = np.zeros(n, dtype=bool)  # row k continues row k - 1's run
    cont[1:] = (i[1:] == i[:-1]) & (f[1:] - f[:-1] == 1)
    idx = np.arange(n)
    start = np.maximum.accumulate(np.where(cont, 0, idx))
    end = np.minimum.accumulate(np.where(np.append(cont[1:], False), n, idx)[::-1])[::-1]
    return idx - start + 1, end - idx + 1


def _interpolate(frame: np.ndarray, ident: np.ndarray, box: np.ndarray, max_gap: int):
    """Fill gaps of at most ``max_gap`` frames inside each track by linear interpolation."""
    new_f, new_i, new_b = [], [], []
    order = np.lexsort((frame, ident))
    f, i, b = frame[order], ident[order], box[order]
    gap = (i[1:] == i[:-1]) & (f[1:] - f[:-1] > 1) & (f[1:] - f[:-1] <= max_gap + 1)
    for k in np.flatnonzero(gap):
        steps = np.arange(f[k] + 1, f[k + 1])
        w = ((steps - f[k]) / (f[k + 1] - f[k]))[:, None]
        new_f.append(steps)
        new_i.append(np.full(len(steps), i[k]))
        new_b.append((1 - w) * b[k] + w * b[k + 1])
    if not new_f:
        return frame, ident, box, np.zeros(len(frame), dtype=bool)
    filled = np.concatenate(new_f)
    return (
        np.concatenate([frame, filled]),
        np.concatenate([ident, np.concatenate(new_i)]),
        np.concatenate([box, np.concatenate(new_b)]),
        np.concatenate([np.zeros(len(frame), dtype=bool), np.ones(len(filled), dtype=bool)]),
    )


def track(detections: MotBoxes, config: TrackerConfig | None = None) -> MotBoxes:
    """Track the detections of one view; returns tracks with ids 1, 2, ... (first seen first).

    Parameters
    ----------
    detections : MotBoxes
        Detections of one view (0-based frames; identities ignored).
    config : TrackerConfig, optional
        Parameters (default: the published defaults of the module docstring).

    Returns
    -------
    MotBoxes
        One row per reported track box; interpolated boxes have score 0.
    """
    cfg = config or TrackerConfig()
    order = np.argsort(detections.frame, kind="stable")
    frame, box, score = detections.frame[order], detections.box[order], detections.score[order]
    if len(score) and (score.min() < 0.0 or score.max() > 1.0):
        # not probabilities (e.g. a detector's raw margins): treat every detection as
        # confident, as SORT does, rather than compare them with probability thresholds
        log.warning("detection scores span [%g, %g], not [0, 1]: scores ignored",
                    score.min(), score.max())  # fmt: skip
        score = np.ones_like(score)
    n_frames = detections.n_frames
    bounds = np.searchsorted(frame, np.arange(n_frames + 1))
    tracks = _Tracks()
    rows_f, rows_k, rows_b, rows_s = [], [], [], []
    for f in range(n_frames):
        sl = slice(bounds[f], bounds[f + 1])
        keys, out_box, out_score = _step(tracks, box[sl], score[sl], cfg, f)
        rows_f.append(np.full(len(keys), f))
        rows_k.append(keys)
        rows_b.append(out_box)
        rows_s.append(out_score)
    return _report(rows_f, rows_k, rows_b, rows_s, cfg)


def _report(rows_f, rows_k, rows_b, rows_s, cfg: TrackerConfig) -> MotBoxes:
    """Keep tracks with ``min_hits`` matches, renumber them, drop short runs, fill gaps.

    Runs of consecutive matches shorter than ``min_run`` are dropped before gaps are
    filled; without ``backfill`` the first ``min_hits - 1`` matches of each track (before
    it was confirmed) are then left out, except in the sequence's first ``min_hits``
    frames, where the online trackers report every track at once.
    """
    empty = MotBoxes(np.zeros(0, np.int64), np.zeros(0, np.int64), np.zeros((0, 4)), np.zeros(0))
    if not rows_f:
        return empty
    frame, key = np.concatenate(rows_f), np.concatenate(rows_k)
    box, score = np.concatenate(rows_b).reshape(-1, 4), np.concatenate(rows_s)
    hits = np.bincount(key, minlength=1) if len(key) else np.zeros(1, np.int64)
    keep = hits[key] >= cfg.min_hits
    frame, key, box, score = frame[keep], key[keep], box[keep], score[keep]
    if len(key) == 0:
        return empty
    _, first = np.unique(key, return_index=True)
    rank = np.empty(key.max() + 1, dtype=np.int64)
    rank[key[np.sort(first)]] = np.arange(1, len(first) + 1)
    ident = rank[key]
    order = np.lexsort((frame, ident))
    nth = np.empty(len(ident), dtype=np.int64)  # index of each match within its track
    nth[order] = np.arange(len(ident)) - np.searchsorted(ident[order], ident[order])
    min_run = cfg.min_hits if cfg.min_run is None else cfg.min_run
    if min_run > 1:
        before, after = _run_lengths(frame[order], ident[order])
        long_run = np.empty(len(ident), dtype=bool)
        long_run[order] = before + after - 1 >= min_run
        frame, ident, box, score, nth = (a[long_run] for a in (frame, ident, box, score, nth))
    if cfg.max_gap > 0:
        frame, ident, box, filled = _interpolate(frame, ident, box, cfg.max_gap)
        score = np.concatenate([score, np.zeros(int(filled.sum()))])
        nth = np.concatenate([nth, np.full(int(filled.sum()), cfg.min_hits)])
    if not cfg.backfill:  # as SORT, ByteTrack, OC-SORT: tracks of the first frames at once
        late = (nth >= cfg.min_hits - 1) | (frame < cfg.min_hits)
        frame, ident, box, score = frame[late], ident[late], box[late], score[late]
    log.debug("tracked %d boxes in %d tracks", len(frame), len(first))
    return MotBoxes(frame=frame.astype(np.int64), ident=ident, box=box, score=score)
