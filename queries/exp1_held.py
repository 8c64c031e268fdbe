"""Experiment 1's box for a held object that no view detects at ``t_q`` (step 2 of the answer).

The joint parse graph carries a held object with its holder (``s = j``), so when no detection
is assigned to it at ``t_q`` its box is predicted from what the fused state gives about the
holder there: the person detections the fusion assigned to agent ``j`` in each view, with their
COCO-17 keypoints. The object is in the carrying hand (:data:`CARRY_WRIST`).

- **View** (:func:`wrist_box`): among the views where the holder has a person detection at
  ``t_q``, the first by (wrist inside the image, not :func:`behind_torso`, wrist keypoint
  seen, wrist confidence). A keypoint's confidence says whether *another* body or the
  furniture hides it, not the holder's own torso, which hides a carried cup from a camera
  behind the person; so the torso test uses the pose's geometry: the person's back faces the
  view (left shoulder and hip drawn left of the right ones) and the wrist lies within
  :data:`TORSO_HALF` of the neck-pelvis line.
- **Centre** (:func:`wrist_point`): the carrying wrist fitted by a line over the holder's
  detections in that view within ``+-WRIST_WINDOW`` frames (seen keypoints only: an occluded
  keypoint's position is three times noisier); when that line fits more than
  :data:`JUMP_FACTOR` times worse than one over the :data:`WRIST_SIDE` frames on one side of
  ``t_q`` (the wrist's track jumps there), the one-sided line; then triangulated with the
  same estimate in the other views that see the wrist and projected back (:func:`_across_views`).
- **Size** (:func:`_cup_size`): the median of the entity's own detections in that view
  nearest in time to ``t_q`` (within :data:`SIZE_SPAN` frames, before or after: the parse
  graph covers the whole video); without one, :data:`CUP_TO_PERSON` x the holder's median
  person box height at the median aspect of the entity's detections. The box is clipped to
  the image, like the ground truth's.

When the holder is not detected within ``+-WRIST_WINDOW`` frames of ``t_q``, :func:`held_snap`
answers the detection nearest the object's fused (hand-height) position in any view within
:data:`HELD_SNAP` box heights. Measured on the development sets (docs/experiment1.md, changes
25-28).
"""

from __future__ import annotations

import logging

import numpy as np

log = logging.getLogger(__name__)

__all__ = [
    "CARRY_WRIST",
    "CUP_TO_PERSON",
    "behind_torso",
    "held_snap",
    "triangulate",
    "wrist_box",
    "wrist_point",
]

#: COCO-17 index of the carrying wrist (right): the true box of a held, visible cup is centred on
#: it (training scene 1003, all four views).
CARRY_WRIST = 10
L_SHOULDER, R_SHOULDER, L_HIP, R_HIP = 5, 6, 11, 12
#: Cup box height / person box height while carried (median 0.077-0.091 over the four views of
#: training scene 1003's true boxes); the box's aspect comes from the entity's own detections.
CUP_TO_PERSON = 0.08
#: Frames either side of t_q over which the wrist is fitted by a line.
WRIST_WINDOW = 2
#: Frames of a one-sided fit (ending or starting at t_q), used when the track jumps.
WRIST_SIDE = 4
#: How much worse (RMS residual) the centred fit must be than a one-sided one to be dropped.
JUMP_FACTOR = 3.0
#: A keypoint confidence above this is a keypoint the detector saw (not occluded).
SEEN = 0.5
#: Back to the view: left shoulder / hip at least this fraction of the person box width left of
#: the right ones (in the image).
FACING_AWAY = 0.3
#: Wrist within this many person box heights of the neck-pelvis line: inside the torso's outline.
TORSO_HALF = 0.12
#: The object's size in the chosen view: median of its own nearest detections there, within
#: this many frames of t_q.
SIZE_DETECTIONS, SIZE_SPAN = 5, 30
HELD_SNAP = 6.0  # box heights: snapping radius of a held object's answer without its holder


def behind_torso(kp: np.ndarray, box: np.ndarray) -> bool:
    """Whether the carrying wrist is hidden behind the holder's own torso in this view.

    ``kp`` (17, 3) keypoints (x, y px, confidence), ``box`` (4,) person box (x, y, w, h px).
    """
    width, height = max(float(box[2]), 1e-9), max(float(box[3]), 1e-9)
    facing = ((kp[L_SHOULDER, 0] - kp[R_SHOULDER, 0]) + (kp[L_HIP, 0] - kp[R_HIP, 0])) / 2 / width
    if facing >= -FACING_AWAY:
        return False
    neck = (kp[L_SHOULDER, :2] + kp[R_SHOULDER, :2]) / 2
    axis = (kp[L_HIP, :2] + kp[R_HIP, :2]) / 2 - neck
    wrist = kp[CARRY_WRIST, :2]
    along = float(
        np.clip(np.dot(wrist - neck, axis) / max(float(np.dot(axis, axis)), 1e-9), 0.0, 1.0)
    )
    return float(np.linalg.norm(wrist - (neck + along * axis))) / height < TORSO_HALF


def _view_rank(ix, j: int) -> tuple[bool, bool, bool, float]:  # type: ignore[no-untyped-def]
    """Sort key of the holder's person detection ``j`` (index into ``ix.a_*``): larger is better."""
    view, row = int(ix.a_view[j]), int(ix.a_row[j])
    kp = np.asarray(ix.poses[view].keypoints[row], np.float64)
    box = np.asarray(ix.poses[view].box[row], np.float64)
    width, height = ix.rig.size[view]
    x, y, conf = kp[CARRY_WRIST]
    inside = bool(0 <= x < width and 0 <= y < height)
    return (inside, not behind_torso(kp, box), bool(conf > SEEN), float(conf))


def _line(ix, agent: int, view: int, t_q: int, lo: int, hi: int) -> tuple[np.ndarray | None, float]:  # type: ignore[no-untyped-def]
    """Seen wrist keypoints of ``agent`` in ``view`` at frames ``t_q+lo .. t_q+hi`` fitted by a line.

    Returns the line's (2,) pixel at ``t_q`` and its RMS residual (pixels; inf when fewer
    than three seen keypoints), or ``(None, inf)``.
    """
    dt_all = ix.a_frame - t_q
    near = np.flatnonzero(
        (ix.a_view == view) & (ix.a_ent == agent) & (dt_all >= lo) & (dt_all <= hi)
    )
    kp = np.asarray(ix.poses[view].keypoints[ix.a_row[near], CARRY_WRIST], np.float64)
    seen = kp[:, 2] > SEEN
    dt = dt_all[near][seen].astype(np.float64)
    if len(dt) < 3 or np.ptp(dt) == 0:
        return None, float("inf")
    design = np.column_stack([np.ones_like(dt), dt])
    coef, *_ = np.linalg.lstsq(design, kp[seen, :2], rcond=None)
    resid = kp[seen, :2] - design @ coef
    return coef[0], float(np.sqrt(np.sum(resid**2) / (len(dt) - 2)))


def wrist_point(ix, agent: int, view: int, t_q: int, row: int) -> np.ndarray:  # type: ignore[no-untyped-def]
    """(2,) pixel of ``agent``'s carrying wrist in ``view`` at ``t_q`` (see the module doc).

    ``row`` is the agent's pose row in that view at ``t_q`` (its keypoint is the fallback).
    """
    point, rms = _line(ix, agent, view, t_q, -WRIST_WINDOW, WRIST_WINDOW)
    sides = [
        _line(ix, agent, view, t_q, -WRIST_SIDE, 0),
        _line(ix, agent, view, t_q, 0, WRIST_SIDE),
    ]
    side_point, side_rms = min(sides, key=lambda s: s[1])
    if side_point is not None and (point is None or rms > JUMP_FACTOR * side_rms):
        point = side_point
    if point is None:
        point = np.asarray(ix.poses[view].keypoints[row, CARRY_WRIST, :2], np.float64)
    return point


def _cup_size(ix, entity: int, view: int, t_q: int, person_h: float) -> tuple[float, float]:  # type: ignore[no-untyped-def]
    """(w, h) px of ``entity``'s box in ``view`` near ``t_q``: the median of its own detections there.

    The :data:`SIZE_DETECTIONS` detections of the entity in ``view`` nearest in time within
    ``+-SIZE_SPAN`` frames (the object's distance to the camera barely changes); without one,
    ``CUP_TO_PERSON`` x ``person_h`` at the median aspect of all the entity's detections.
    """
    mine = np.flatnonzero(ix.entity == entity)
    here = mine[(ix.view[mine] == view) & (np.abs(ix.frame[mine] - t_q) <= SIZE_SPAN)]
    if len(here):
        nearest = here[np.argsort(np.abs(ix.frame[here] - t_q), kind="stable")[:SIZE_DETECTIONS]]
        return float(np.median(ix.box[nearest, 2])), float(np.median(ix.box[nearest, 3]))
    h = CUP_TO_PERSON * person_h
    if len(mine) == 0:
        return 0.7 * h, h
    return h * float(np.median(ix.box[mine, 2] / np.maximum(ix.box[mine, 3], 1e-9))), h


def triangulate(P: np.ndarray, uv: np.ndarray) -> np.ndarray:
    """(3,) world point (metres) seen at pixels ``uv`` (N, 2) by cameras ``P`` (N, 3, 4); N >= 2 (DLT)."""
    rows = np.concatenate([uv[:, :1] * P[:, 2] - P[:, 0], uv[:, 1:] * P[:, 2] - P[:, 1]])
    _, _, vt = np.linalg.svd(rows)
    point: np.ndarray = vt[-1, :3] / vt[-1, 3]
    return point


def _across_views(ix, agent: int, view: int, t_q: int, own: np.ndarray) -> np.ndarray:  # type: ignore[no-untyped-def]
    """(2,) the wrist in ``view``: ``own`` (its estimate there) triangulated with the other views'.

    Every other view where the holder's detection at ``t_q`` has the wrist seen adds its
    :func:`wrist_point`; the triangulated point is projected back into ``view`` (one view's
    keypoint noise is reduced along the directions the others constrain). ``own`` alone when
    no other view sees the wrist.
    """
    here = np.flatnonzero((ix.a_frame == t_q) & (ix.a_ent == agent) & (ix.a_view != view))
    if len(here) == 0:
        return own
    uvs, cams = [own], [ix.rig.P[view]]
    for j in here.tolist():
        v, row = int(ix.a_view[j]), int(ix.a_row[j])
        if ix.poses[v].keypoints[row, CARRY_WRIST, 2] > SEEN:
            uvs.append(wrist_point(ix, agent, v, t_q, row))
            cams.append(ix.rig.P[v])
    if len(uvs) < 2:
        return own
    uv = ix.project(triangulate(np.array(cams), np.array(uvs))[None], view)[0]
    return uv if np.isfinite(uv[0]) else own


def wrist_box(ix, agent: int, t_q: int, entity: int) -> tuple[int, np.ndarray] | None:  # type: ignore[no-untyped-def]
    """``(view, (4,) box px)`` of held, undetected ``entity`` on its holder ``agent``'s carrying wrist.

    ``ix`` is :class:`queries.exp1._Index`. The agent's person detections at ``t_q``, or if it
    has none there, at the frame within ``+-WRIST_WINDOW`` nearest to it (its wrist line still
    covers ``t_q``); None when there is none.
    """
    near_t = np.flatnonzero((ix.a_ent == agent) & (np.abs(ix.a_frame - t_q) <= WRIST_WINDOW))
    if len(near_t) == 0:
        return None
    gap = np.abs(ix.a_frame[near_t] - t_q)
    here = near_t[gap == gap.min()]
    j = int(max(here.tolist(), key=lambda i: _view_rank(ix, i)))
    view = int(ix.a_view[j])
    wrist = _across_views(ix, agent, view, t_q, wrist_point(ix, agent, view, t_q, int(ix.a_row[j])))
    near = np.flatnonzero(
        (ix.a_view == view) & (ix.a_ent == agent) & (np.abs(ix.a_frame - t_q) <= WRIST_WINDOW)
    )
    person_h = float(np.median(np.asarray(ix.poses[view].box[ix.a_row[near], 3], np.float64)))
    w, h = _cup_size(ix, entity, view, t_q, person_h)
    return view, _clip(np.array([wrist[0] - w / 2, wrist[1] - h / 2, w, h]), ix.rig.size[view])


def _clip(box: np.ndarray, size: np.ndarray) -> np.ndarray:
    """(4,) box clipped to the image ``size`` (width, height px), as the ground-truth boxes are."""
    lo = np.clip(box[:2], 0.0, size)
    hi = np.clip(box[:2] + box[2:], 0.0, size)
    return np.concatenate([lo, hi - lo])


def held_snap(ix, point: np.ndarray, t_q: int, h: float) -> tuple[int, np.ndarray] | None:  # type: ignore[no-untyped-def]
    """A held, undetected entity whose holder is unseen: the detection nearest its fused position.

    ``point`` (3,) the entity's fused position (metres, hand height), ``h`` its latest box height
    (px). The hand is not observed, so the radius is ``HELD_SNAP`` box heights; None when no view
    has a detection that near.
    """
    best: tuple[float, int, np.ndarray] | None = None
    for view in range(len(ix.tables)):
        uv = ix.project(point[None, :], view)[0]
        cand = ix.raw_boxes(view, t_q)
        if not np.isfinite(uv[0]) or len(cand) == 0:
            continue
        centres = cand[:, :2] + cand[:, 2:] / 2
        d = np.linalg.norm(centres - (uv - np.array([0.0, h / 2])), axis=1)
        j = int(d.argmin())
        if d[j] <= HELD_SNAP * cand[j, 3] and (best is None or d[j] < best[0]):
            best = (float(d[j]), view, cand[j])
    return None if best is None else (best[1], best[2])
