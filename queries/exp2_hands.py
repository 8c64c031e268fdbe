"""Held objects released early, read off the holder's wrists (Experiment 2 parse).

The fusion keeps a put-down object ``held`` while its holder stays within reach of it (a
sticky holder, docs/fusion.md), so a ``put`` is extracted late, when the person walks off.
:func:`hand_releases` checks each held run against the holder's pose detections: from the
first frame after which the object's detected box is away from both wrists on most views
where both are detected, the object rests on the place nearest its position there. Only
detections (boxes, keypoints) and the fusion's assignment are read.
"""

from __future__ import annotations

import logging
from dataclasses import replace

import numpy as np

from kb.fusion import Place
from kb.fusion.states import StateRun

log = logging.getLogger(__name__)

__all__ = ["hand_releases"]

WRISTS = (9, 10)  # COCO-17 left and right wrist
#: A wrist is on the object when within this many box heights of the box centre (or
#: ``NEAR_PX`` pixels, whichever is larger).
NEAR_BOX = 1.5
NEAR_PX = 20.0
#: Released: at least ``MIN_OBS`` observations after the frame, at most ``NEAR_SHARE`` of
#: them with a wrist on the object, the first of them not on it.
MIN_OBS = 15
NEAR_SHARE = 0.2


def _near(res, scene, entity: int, agent: int, start: int, end: int) -> tuple[np.ndarray, np.ndarray]:  # type: ignore[no-untyped-def]
    """(frames, near) of views/frames in [start, end) where the object and its holder are
    both detected: near = a wrist on the object's box."""
    asg = res.assigned
    frames, near = [], []
    for v, (objs, poses) in enumerate(zip(scene.objects, scene.poses, strict=True)):
        o = asg[(asg[:, 0] == v) & (asg[:, 2] == 0) & (asg[:, 4] == entity) & (asg[:, 1] >= start) & (asg[:, 1] < end)]
        a = asg[(asg[:, 0] == v) & (asg[:, 2] == 1) & (asg[:, 4] == agent) & (asg[:, 1] >= start) & (asg[:, 1] < end)]
        both, io, ia = np.intersect1d(o[:, 1], a[:, 1], return_indices=True)
        if len(both) == 0:
            continue
        box = objs.box[np.searchsorted(objs.frame, both) + o[io, 3]].astype(np.float64)
        kp = poses.keypoints[np.searchsorted(poses.frame, both) + a[ia, 3]].astype(np.float64)
        centre = box[:, :2] + box[:, 2:] / 2
        d = np.min([np.linalg.norm(kp[:, w, :2] - centre, axis=1) for w in WRISTS], axis=0)
        frames.append(both)
        near.append(d <= np.maximum(NEAR_BOX * box[:, 3], NEAR_PX))
    if not frames:
        return np.zeros(0, dtype=np.int64), np.zeros(0, dtype=bool)
    f, n = np.concatenate(frames), np.concatenate(near)
    order = np.argsort(f, kind="stable")
    return f[order], n[order]


def _release(frames: np.ndarray, near: np.ndarray) -> int | None:
    """First observation frame from which the wrists stay off the object (None: never)."""
    if len(frames) < MIN_OBS:
        return None
    # share of near observations from each index to the end
    tail_near = np.cumsum(near[::-1])[::-1]
    tail_n = np.arange(len(near), 0, -1)
    ok = (~near) & (tail_n >= MIN_OBS) & (tail_near <= NEAR_SHARE * tail_n)
    idx = np.flatnonzero(ok)
    return int(frames[idx[0]]) if len(idx) else None


def hand_releases(runs: list[StateRun], res, scene, regions: list[Place], nearest) -> list[StateRun]:  # type: ignore[no-untyped-def]
    """``runs`` with held runs ended where the holder's wrists left the object, the rest of
    the run ``at`` the place ``nearest(xy)`` gives (unchanged when it gives None)."""
    out: list[StateRun] = []
    for r in runs:
        if r.relation != "held" or not r.value.startswith("agent"):
            out.append(r)
            continue
        frames, near = _near(res, scene, r.entity, int(r.value[5:]), r.start, r.end)
        f = _release(frames, near)
        row = np.flatnonzero((res.entity == r.entity) & (res.frame == f)) if f is not None else []
        place = nearest(res.position[row[0], :2], regions) if len(row) else None
        if f is None or place is None or f <= r.start:
            out.append(r)
            continue
        log.debug("entity %d: released by %s at %d (run to %d) on %s", r.entity, r.value, f, r.end, place)
        out += [replace(r, end=f), StateRun(r.entity, "at", place, f, r.end)]
    return out
