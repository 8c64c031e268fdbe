"""Objects the cameras stop seeing, for Experiment 2: corrections of the fusion's state runs.

Objects put into a basket or a box (floor containers, whose insides the cameras do not see)
are (almost) never detected while inside; the fusion then rests them on the nearest surface it
sees or keeps them held by the last holder. The rules here read the fusion's runs with the
detections it assigned (:func:`unseen_puts`, :func:`unseen_holds`, :func:`unseen_origins`;
docs/experiment2.md, "Unseen put-downs"). Positions are metres; frames 0-based. The
detections' ``truth`` columns are never read.
"""

from __future__ import annotations

import logging
from dataclasses import replace

import numpy as np

from kb.fusion import Place
from kb.fusion.regions import region_distance
from kb.fusion.states import StateRun

log = logging.getLogger(__name__)

__all__ = ["unseen_holds", "unseen_origins", "unseen_puts"]

#: Unseen put-downs: an ``at`` run right after a ``held`` run with fewer than
#: ``UNSEEN_DETECTIONS`` detections of the object in its first ``UNSEEN_FRAMES`` frames (put
#: into a basket or box, out of the cameras' sight) rests on the place nearest where it was
#: last held (its mean position over the last ``HAND_FRAMES`` held frames), if that place is
#: within ``PUT_REACH`` metres (horizontal distance to its region); the fusion's own resting
#: position of an unseen object is a guess (docs/experiment2.md).
UNSEEN_FRAMES = 35  # 60 until 2026-12-13 (dev seeds 1/2/3 multi-view 0.900/0.885/0.935 -> 0.900/0.900/0.940)
#: ... and so do the ``at`` runs that follow it starting within ``UNSEEN_FRAMES`` (the
#: fusion often has a frame "unknown" before resting the unseen object on a surface).
FOLLOW_AT = True
UNSEEN_DETECTIONS = 3
HAND_FRAMES = 10
PUT_REACH = 0.35
#: Unseen while held: a ``held`` run whose object goes undetected for its last
#: ``UNSEEN_FRAMES`` frames or more, while its holder is detected on at least
#: ``HOLDER_SEEN`` of them, was put down where it was last seen (nearest place within
#: ``PUT_REACH``). An object seen again in the same hands was carried (hidden by the body).
HOLDER_SEEN = 0.5
#: A held object unseen for ``UNSEEN_FRAMES`` or more and seen again beside the floor
#: container (see ``FLOOR_Z``) nearest where it vanished was put into it and taken out
#: again (whether or not the holder was seen meanwhile), by the agent nearest it then
#: (within ``TAKER_REACH`` m; else the fusion's holder).
REFOUND = True
#: Where an object vanished / was seen again: median over this many sightings.
SIGHTINGS = 5
TAKER_REACH = 1.0
#: A held run right after an at run on a floor container, its object unseen for its first
#: ``UNSEEN_FRAMES`` frames: still inside until seen (the fusion rests it there for a frame
#: then keeps it held by the last holder).
STILL_INSIDE = True
#: A held object's last sighting is often at hand height beside a floor container, farther
#: than ``PUT_REACH`` from it: floor containers are accepted up to ``FLOOR_REACH`` m (set
#: on the development seeds' unseen gaps: objects really in a container were last seen
#: 0.14-0.51 m from it, objects carried or elsewhere 0.56 m or more, but one at 0.40 m).
FLOOR_REACH = 0.55
#: Unseen origins: an object first seen held, within ``PUT_REACH`` of a floor container
#: (a place lower than ``FLOOR_Z`` m: baskets and boxes, whose contents the cameras do not
#: see), was taken out of it: it rested there from frame 0.
FLOOR_Z = 0.1
BIRTH_FLICKER = 10
ORIGIN_REACH = 0.7  # metres from the mean of its first HAND_FRAMES held positions (0.5 until 2026-12-13: a cup first seen 11 frames after the grasp, 0.6 m from the basket)


def unseen_puts(runs: list[StateRun], res, regions: list[Place]) -> list[StateRun]:  # type: ignore[no-untyped-def]
    """``runs`` with the place of unseen put-downs taken from the last held positions
    (see ``UNSEEN_FRAMES``); other runs unchanged."""
    obj = res.assigned[res.assigned[:, 2] == 0]
    seen = {e: np.unique(obj[obj[:, 4] == e, 1]) for e in np.unique(obj[:, 4]).tolist()}
    out = list(runs)
    for i in range(1, len(out)):
        prev, cur = out[i - 1], out[i]
        if prev.entity != cur.entity or prev.relation != "held" or cur.relation != "at":
            continue
        frames = seen.get(cur.entity, np.zeros(0, dtype=np.int64))
        n_seen = int(np.count_nonzero((frames >= cur.start) & (frames < cur.start + UNSEEN_FRAMES)))
        if n_seen >= UNSEEN_DETECTIONS:
            continue
        rows = np.flatnonzero((res.entity == cur.entity) & (res.frame >= prev.end - HAND_FRAMES) & (res.frame < prev.end))
        if len(rows) == 0:
            continue
        place = _put_place(res.position[rows, :2].mean(axis=0), regions)
        if place is None:
            continue
        j = i  # the at runs that follow within the unseen window (after an "unknown" flicker) too
        while (j < len(out) and out[j].entity == cur.entity and out[j].relation == "at"
               and out[j].start < prev.end + UNSEEN_FRAMES and (j == i or FOLLOW_AT)
               and np.count_nonzero((frames >= out[j].start) & (frames < out[j].start + UNSEEN_FRAMES))
               < UNSEEN_DETECTIONS):
            if out[j].value != place:
                log.debug("entity %d: unseen put at frame %d on %s, not %s", cur.entity, out[j].start, place,
                          out[j].value)
                out[j] = replace(out[j], value=place)
            j += 1
    return out


def _floor(regions: list[Place]) -> list[Place]:
    """The floor containers among ``regions`` (lower than ``FLOOR_Z``)."""
    return [p for p in regions if p.z < FLOOR_Z]


def _nearest_place(xy: np.ndarray, regions: list[Place], reach: float = PUT_REACH) -> str | None:
    d = region_distance(xy[None, :2], np.array([[p.x0, p.y0, p.x1, p.y1] for p in regions], dtype=np.float64))[0]
    best = int(d.argmin())
    return regions[best].name if d[best] <= reach else None


def _put_place(xy: np.ndarray, regions: list[Place]) -> str | None:
    """Where an object last seen at ``xy`` was put unseen: the nearest place within
    ``PUT_REACH``, else the nearest floor container within ``FLOOR_REACH``."""
    floor = _floor(regions)
    near = _nearest_place(xy, regions)
    return near if near is not None or not floor else _nearest_place(xy, floor, FLOOR_REACH)


def _position(res, entity: int, frame: int) -> np.ndarray | None:  # type: ignore[no-untyped-def]
    row = np.flatnonzero((res.entity == entity) & (res.frame == frame))
    return res.position[row[0], :2] if len(row) else None


def _sighted(res, entity: int, frames: np.ndarray) -> np.ndarray | None:  # type: ignore[no-untyped-def]
    """Median floor position (2,) of ``entity`` over ``frames`` (a few sightings: one
    sighting's fused position can jump to another detection), None if none."""
    rows = np.flatnonzero((res.entity == entity) & np.isin(res.frame, frames))
    return np.median(res.position[rows, :2], axis=0) if len(rows) else None


def _taker(res, pos: np.ndarray, frame: int, default: str) -> str:  # type: ignore[no-untyped-def]
    """The joint agent nearest ``pos`` at ``frame`` (within ``TAKER_REACH`` m), else ``default``."""
    sel = np.flatnonzero(res.agent_frame == frame)
    if len(sel) == 0:
        return default
    d = np.linalg.norm(res.agent_position[sel, :2] - pos, axis=1)
    k = int(d.argmin())
    return f"agent{int(res.agent[sel[k]])}" if d[k] <= TAKER_REACH else default


def _split_held(run: StateRun, res, obj_frames: np.ndarray, holder_frames: np.ndarray,  # type: ignore[no-untyped-def]
                regions: list[Place]) -> list[StateRun]:
    """A held run cut where its object is unseen: put down (unseen to the end of the run
    while the holder is seen), or put into a floor container and taken out again (seen again
    beside the container it vanished at, ``REFOUND``; held after by the agent nearest then)."""
    seen = obj_frames[(obj_frames >= run.start) & (obj_frames < run.end)]
    if len(seen) == 0:
        return [run]
    floor = _floor(regions)
    out, cur, holder = [], run.start, run.value
    for a, b in zip(seen.tolist(), [*seen[1:].tolist(), run.end], strict=True):
        if b - a - 1 < UNSEEN_FRAMES:
            continue
        last = _sighted(res, run.entity, obj_frames[obj_frames <= a][-SIGHTINGS:])
        if last is None:
            continue
        nxt = obj_frames[obj_frames >= b][:SIGHTINGS]  # seen again at b (in this run or the next)?
        again = _sighted(res, run.entity, nxt) if len(nxt) and nxt[0] == b else None
        place = _nearest_place(last, floor, FLOOR_REACH) if REFOUND and floor and again is not None else None
        if place is not None and _nearest_place(again, floor, FLOOR_REACH) != place:
            place = None  # seen again elsewhere: carried (hidden by the body)
        if place is None and b == run.end:  # put down unseen if the holder was seen meanwhile
            gap = np.count_nonzero((holder_frames > a) & (holder_frames < b))
            place = _put_place(last, regions) if gap >= HOLDER_SEEN * (b - a - 1) else None
        if place is None:
            continue
        out += [replace(run, value=holder, start=cur, end=a + 1), StateRun(run.entity, "at", place, a + 1, b)]
        if b != run.end and again is not None:
            holder = _taker(res, again, b, run.value)
        cur = b
    if cur < run.end:
        out.append(replace(run, value=holder, start=cur, end=run.end))
    return out


def unseen_holds(runs: list[StateRun], res, regions: list[Place]) -> list[StateRun]:  # type: ignore[no-untyped-def]
    """``runs`` with held runs split where the object was put down unseen (``HOLDER_SEEN``)."""
    obj = res.assigned[res.assigned[:, 2] == 0]
    ag = res.assigned[res.assigned[:, 2] == 1]
    out: list[StateRun] = []
    for r in runs:
        if r.relation != "held" or not r.value.startswith("agent"):
            out.append(r)
            continue
        obj_frames = np.unique(obj[obj[:, 4] == r.entity, 1])
        holder_frames = np.unique(ag[ag[:, 4] == int(r.value[5:]), 1])
        if STILL_INSIDE and out and out[-1].entity == r.entity:
            r = _still_inside(out, r, res, obj_frames, regions)
            if r.start >= r.end:
                continue
        out += _split_held(r, res, obj_frames, holder_frames, regions)
    return out


def _still_inside(out: list[StateRun], run: StateRun, res, obj_frames: np.ndarray,  # type: ignore[no-untyped-def]
                  regions: list[Place]) -> StateRun:
    """A held run right after an ``at`` run on a floor container whose object is not seen
    for its first ``UNSEEN_FRAMES`` frames or more: still in the container until it is seen
    (the ``at`` run in ``out`` is extended), then held by the agent nearest it; returns the
    held part (the run unchanged otherwise)."""
    prev = out[-1]
    floor = {p.name for p in _floor(regions)}
    seen = obj_frames[(obj_frames >= run.start) & (obj_frames < run.end)]
    first = int(seen[0]) if len(seen) else run.end
    if prev.relation != "at" or prev.value not in floor or first - run.start < UNSEEN_FRAMES:
        return run
    out[-1] = replace(prev, end=first)
    if first >= run.end:
        out[-1] = replace(prev, end=run.end)
        return replace(run, start=run.end)
    pos = _position(res, run.entity, first)
    return replace(run, start=first, value=_taker(res, pos, first, run.value) if pos is not None else run.value)


def unseen_origins(runs: list[StateRun], res, regions: list[Place]) -> list[StateRun]:  # type: ignore[no-untyped-def]
    """``runs`` with an ``at`` run on a floor container before objects born held next to one
    (held from their first frame, or after a flicker of under ``BIRTH_FLICKER`` frames: the
    fusion's first estimate of an object seen in a hand may land on a surface)."""
    floor = _floor(regions)
    out: list[StateRun] = []
    born = -1
    for i, r in enumerate(runs):
        if i == 0 or runs[i - 1].entity != r.entity:
            born = r.start
            held = next((h for h in runs[i:] if h.entity == r.entity and h.relation == "held"), None)
            if floor and born > 0 and held is not None and held.start - born < BIRTH_FLICKER:
                rows = np.flatnonzero((res.entity == r.entity) & (res.frame >= held.start)
                                      & (res.frame < held.start + HAND_FRAMES))
                place = _nearest_place(res.position[rows, :2].mean(axis=0), floor, ORIGIN_REACH) if len(rows) else None
                if place is not None:
                    out.append(StateRun(r.entity, "at", place, 0, born))
        out.append(r)
    return out
