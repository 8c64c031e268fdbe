"""Per-view ground truth: boxes, visibility fractions and reasons, 2D keypoints.

For each camera, every object and agent gets an image box (clipped to the image), the
fraction of its camera-facing surface samples that are inside the image and not
blocked, and a reason code (:data:`REASONS`). Occluders are the people's body capsules
(:data:`perception.sim.skeleton.CAPSULES`) and the furniture bodies; walls are opaque,
so a camera sees only its own room. Occlusion rays are tested only where the 2D boxes
of the occluder and the occluded overlap, which keeps the whole thing vectorised and fast.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass

import numpy as np

from perception.calibration import Camera
from perception.sim.geometry import (
    bound_points,
    ray_aabb_blocked,
    segment_capsule_blocked,
    surface_samples,
)
from perception.sim.skeleton import CAPSULES
from perception.sim.timeline import Timeline

log = logging.getLogger(__name__)

__all__ = ["REASONS", "ViewTruth", "view_truth"]

#: Reason codes of ``*_reason`` arrays.
REASONS: tuple[str, ...] = (
    "visible", "out_of_frame", "other_room", "inside_closed_container",
    "occluded_by_person", "occluded_by_furniture",
)
VISIBLE, OUT_OF_FRAME, OTHER_ROOM, INSIDE_CLOSED, OCC_PERSON, OCC_FURNITURE = range(6)
NEAR = 0.1  # metres: points closer to the camera plane count as out of frame
_CAP_A = np.array([c[0] for c in CAPSULES])
_CAP_B = np.array([c[1] for c in CAPSULES])
_CAP_R = np.array([c[2] for c in CAPSULES])


@dataclass(frozen=True, slots=True)
class ViewTruth:
    """Ground truth of one view over ``T`` frames (``O`` objects, ``A`` agents).

    Boxes are ``(x, y, w, h)`` float32 pixels clipped to the image (zeros when out of
    frame); ``*_vis`` are float32 fractions in [0, 1] (0 unless the reason is
    ``visible``); ``*_reason`` int8 indices into :data:`REASONS`; ``keypoints`` is
    (T, A, 17, 3) float32: x, y (pixels, unclipped) and 1.0 where the keypoint is in
    the image and unoccluded, else 0.0.
    """

    view: int
    obj_box: np.ndarray
    obj_vis: np.ndarray
    obj_reason: np.ndarray
    agent_box: np.ndarray
    agent_vis: np.ndarray
    agent_reason: np.ndarray
    keypoints: np.ndarray


def _clip_boxes(lo: np.ndarray, hi: np.ndarray, cam: Camera) -> tuple[np.ndarray, np.ndarray]:
    x0 = np.clip(lo[..., 0], 0, cam.width)
    y0 = np.clip(lo[..., 1], 0, cam.height)
    x1 = np.clip(hi[..., 0], 0, cam.width)
    y1 = np.clip(hi[..., 1], 0, cam.height)
    box = np.stack([x0, y0, x1 - x0, y1 - y0], axis=-1).astype(np.float32)
    ok = (box[..., 2] > 0.5) & (box[..., 3] > 0.5)
    return np.where(ok[..., None], box, 0.0).astype(np.float32), ok


def _in_image(uv: np.ndarray, depth: np.ndarray, cam: Camera) -> np.ndarray:
    return (depth > NEAR) & (uv[..., 0] >= 0) & (uv[..., 0] < cam.width) & (uv[..., 1] >= 0) & (
        uv[..., 1] < cam.height)


def _overlap(b1: np.ndarray, b2: np.ndarray) -> np.ndarray:
    return ((b1[..., 0] < b2[..., 0] + b2[..., 2]) & (b2[..., 0] < b1[..., 0] + b1[..., 2])
            & (b1[..., 1] < b2[..., 1] + b2[..., 3]) & (b2[..., 1] < b1[..., 1] + b1[..., 3]))


def _body_boxes(cam: Camera, bodies: np.ndarray) -> np.ndarray:
    """(B, 4) clipped image boxes of furniture bodies (B, 6)."""
    out = np.zeros((len(bodies), 4), np.float32)
    for i, b in enumerate(bodies):
        corners = np.array([[x, y, z] for x in (b[0], b[3]) for y in (b[1], b[4]) for z in (b[2], b[5])])
        uv, d = cam.project(corners)
        if np.all(d <= NEAR):
            continue
        uv = uv[d > NEAR]
        out[i] = _clip_boxes(uv.min(0), uv.max(0), cam)[0]
    return out


def _agent_geometry(tl: Timeline, cam: Camera) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Boxes (T, A, 4), in-front mask (T, A), projected body points (T, A, 20, 2) and
    capsule boxes (T, A, C, 4)."""
    uv, depth = cam.project(tl.body)
    front = np.all(depth > NEAR, axis=-1)
    rpx_a = cam.K[0, 0] * _CAP_R / np.maximum(depth[..., _CAP_A], NEAR)  # (T, A, C)
    rpx_b = cam.K[0, 0] * _CAP_R / np.maximum(depth[..., _CAP_B], NEAR)
    ua, ub = uv[..., _CAP_A, :], uv[..., _CAP_B, :]
    lo = np.minimum(ua - rpx_a[..., None], ub - rpx_b[..., None])
    hi = np.maximum(ua + rpx_a[..., None], ub + rpx_b[..., None])
    cap_box = np.concatenate([lo, hi - lo], axis=-1).astype(np.float32)
    box, ok = _clip_boxes(lo.min(-2), hi.max(-2), cam)
    return box, front & ok, uv, cap_box


def _person_blocked(tl: Timeline, c: np.ndarray, pts: np.ndarray, cand: np.ndarray,
                    cap_box: np.ndarray, box: np.ndarray) -> np.ndarray:
    """(N, K) blocked flags of sample rays pts (N, K, 3) by agent bodies.

    ``cand`` (N, 2) holds (frame, agent); only capsules whose image box overlaps the
    occluded box (N, 4) are tested.
    """
    out = np.zeros(pts.shape[:2], bool)
    n_i, c_i = np.nonzero(_overlap(cap_box[cand[:, 0], cand[:, 1]], box[:, None]))  # (N, C) mask
    if len(n_i) == 0:
        return out
    # conservative cull: the ray to the sample centroid must pass within radius + spread
    centre = pts.mean(axis=1)  # (N, 3)
    spread = np.sqrt(np.max(np.sum((pts - centre[:, None]) ** 2, -1), axis=1))  # (N,)
    t_i, a_i = cand[n_i, 0], cand[n_i, 1]
    a = tl.body[t_i, a_i, _CAP_A[c_i]]  # (M, 3) float32
    b = tl.body[t_i, a_i, _CAP_B[c_i]]
    near = segment_capsule_blocked(c, centre[n_i], a, b, _CAP_R[c_i] + spread[n_i] + 1e-3)
    n_i, c_i, a, b = n_i[near], c_i[near], a[near], b[near]
    if len(n_i) == 0:
        return out
    # float32 is ample for metre-scale rays and halves the memory traffic
    bl = segment_capsule_blocked(c.astype(np.float32), pts[n_i].astype(np.float32), a[:, None], b[:, None],
                                 _CAP_R[c_i][:, None].astype(np.float32))
    np.logical_or.at(out, n_i, bl)
    return out


def view_truth(tl: Timeline, cam: Camera, room: int, view: int = 0) -> ViewTruth:
    """Ground truth of one camera looking at room index ``room``."""
    w = tl.world
    T, n_obj, _A = tl.n_frames, len(w.objects), len(w.agents)
    bodies = np.array([p.body for p in w.places if p.body is not None], dtype=np.float64).reshape(-1, 6)
    body_place = np.array([i for i, p in enumerate(w.places) if p.body is not None], dtype=np.int64)
    body_box = _body_boxes(cam, bodies)
    agent_box, agent_ok, agent_uv, cap_box = _agent_geometry(tl, cam)
    agent_here = (tl.agent_room == room) & agent_ok
    obj_box = np.zeros((T, n_obj, 4), np.float32)
    obj_vis = np.zeros((T, n_obj), np.float32)
    obj_reason = np.full((T, n_obj), OUT_OF_FRAME, np.int8)
    for kind in sorted({o.kind for o in w.objects}):
        idx = np.array([i for i, o in enumerate(w.objects) if o.kind == kind])
        _objects_of_kind(tl, cam, room, kind, idx, (bodies, body_place, body_box),
                         (agent_box, agent_here, cap_box), (obj_box, obj_vis, obj_reason))
    a_vis, a_reason, kp = _agents_visibility(tl, cam, room, (bodies, body_box), (agent_box, agent_here, cap_box),
                                             agent_uv)
    # rounded to the precision of gt.txt (0.01 px, 1e-4) so the files round-trip exactly
    return ViewTruth(view=view, obj_box=np.round(obj_box, 2), obj_vis=np.round(obj_vis, 4), obj_reason=obj_reason,
                     agent_box=np.round(np.where(agent_here[..., None], agent_box, 0.0), 2).astype(np.float32),
                     agent_vis=np.round(a_vis, 4), agent_reason=a_reason, keypoints=kp)


def _object_samples(cam: Camera, kind: str, pos_all: np.ndarray) -> tuple[np.ndarray, ...]:
    """Boxes (N, 4), in-frame (N,), usable / facing samples (N, K) and sample points (N, K, 3).

    Resting objects repeat their position frame after frame, so each distinct position
    is projected once and the results are gathered back.
    """
    pos, inv = np.unique(pos_all, axis=0, return_inverse=True)
    inv = inv.ravel()
    uv, depth = cam.project(pos[:, None, :] + bound_points(kind))
    ubox, uok = _clip_boxes(uv.min(-2), uv.max(-2), cam)
    uok &= np.all(depth > NEAR, axis=-1)
    sp, sn = surface_samples(kind)
    upts = pos[:, None, :] + sp
    ufacing = np.sum(sn * (cam.centre - upts), -1) > 0
    suv, sdepth = cam.project(upts)
    ugood = ufacing & _in_image(suv, sdepth, cam)
    return ubox[inv], uok[inv], ugood[inv], ufacing[inv], upts[inv]


def _object_reasons(tl: Timeline, vis: np.ndarray, ok: np.ndarray, good: np.ndarray, blocked_p: np.ndarray,
                    place: np.ndarray) -> np.ndarray:
    """(N,) reason codes of object rows (all in the camera's room)."""
    reason = np.full(len(vis), VISIBLE, np.int8)
    n_p = np.sum(good & blocked_p, -1)
    reason[(vis <= 0)] = np.where(n_p[vis <= 0] >= 1, OCC_PERSON, OCC_FURNITURE)
    reason[~ok | (good.sum(-1) == 0)] = OUT_OF_FRAME
    closed = np.array([not p.visible_inside for p in tl.world.places])
    reason[(place >= 0) & closed[np.clip(place, 0, None)]] = INSIDE_CLOSED
    return reason


def _objects_of_kind(tl: Timeline, cam: Camera, room: int, kind: str, idx: np.ndarray,
                     furniture: tuple, agents: tuple, out: tuple) -> None:
    """Fill the object arrays for objects ``idx`` of one kind (rows in the camera's room only)."""
    bodies, body_place, body_box = furniture
    agent_box, agent_here, cap_box = agents
    t_r, j_r = np.nonzero(tl.obj_room[:, idx] == room)
    o_r = idx[j_r]
    reason = np.full(len(t_r), VISIBLE, np.int8)
    vis = np.zeros(len(t_r))
    box = np.zeros((len(t_r), 4), np.float32)
    if len(t_r):
        box, ok, good, facing, pts = _object_samples(cam, kind, tl.obj_pos[t_r, o_r].astype(np.float64))
        place = tl.place_of[t_r, o_r]
        blocked_p = np.zeros(good.shape, bool)
        blocked_f = np.zeros(good.shape, bool)
        r_i, a_i = np.nonzero(ok[:, None] & agent_here[t_r] & _overlap(box[:, None], agent_box[t_r]))
        if len(r_i):
            bl = _person_blocked(tl, cam.centre, pts[r_i], np.stack([t_r[r_i], a_i], 1), cap_box, box[r_i])
            np.logical_or.at(blocked_p, r_i, bl)
        for b in range(len(bodies)):
            r_i = np.flatnonzero(ok & _overlap(box, body_box[b]) & (place != body_place[b]))
            if len(r_i):
                blocked_f[r_i] |= ray_aabb_blocked(cam.centre, pts[r_i], bodies[b])
        vis = (good & ~blocked_p & ~blocked_f).sum(-1) / np.maximum(facing.sum(-1), 1)
        reason = _object_reasons(tl, vis, ok, good, blocked_p, place)
        vis = np.where(reason == VISIBLE, vis, 0.0)
        keep = (reason == VISIBLE) | ((reason >= INSIDE_CLOSED) & ok)
        box = np.where(keep[:, None], box, 0.0)
    for arr, rows, fill in zip(out, (box, vis, reason), (0.0, 0.0, OTHER_ROOM), strict=True):
        sub = np.full((tl.n_frames, len(idx), *arr.shape[2:]), fill, arr.dtype)
        sub[t_r, j_r] = rows
        arr[:, idx] = sub


def _agents_visibility(tl: Timeline, cam: Camera, room: int, furniture: tuple, agents: tuple,
                       agent_uv: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    bodies, body_box = furniture
    agent_box, agent_here, cap_box = agents
    c = cam.centre
    T, A = agent_here.shape
    pts = tl.body.astype(np.float64)  # (T, A, 20, 3)
    _, depth = cam.project(pts)
    good = _in_image(agent_uv, depth, cam)
    blocked_p = np.zeros(good.shape, bool)
    blocked_f = np.zeros(good.shape, bool)
    ov = agent_here[:, :, None] & agent_here[:, None, :] & _overlap(agent_box[:, :, None], agent_box[:, None])
    ov &= ~np.eye(A, dtype=bool)[None]
    t_i, a_i, b_i = np.nonzero(ov)
    if len(t_i):
        bl = _person_blocked(tl, c, pts[t_i, a_i], np.stack([t_i, b_i], 1), cap_box, agent_box[t_i, a_i])
        np.logical_or.at(blocked_p, (t_i, a_i), bl)
    for b in range(len(bodies)):
        t_i, a_i = np.nonzero(agent_here & _overlap(agent_box, body_box[b]))
        if len(t_i):
            blocked_f[t_i, a_i] |= ray_aabb_blocked(c, pts[t_i, a_i], bodies[b])
    seen = good & ~blocked_p & ~blocked_f
    vis = seen.sum(-1) / pts.shape[2]
    reason = np.full((T, A), VISIBLE, np.int8)
    reason[vis <= 0] = OCC_PERSON
    reason[~agent_here] = OUT_OF_FRAME
    reason[tl.agent_room != room] = OTHER_ROOM
    vis = np.where(reason == VISIBLE, vis, 0.0).astype(np.float32)
    kp = np.concatenate([agent_uv[:, :, :17], seen[:, :, :17, None]], axis=-1).astype(np.float32)
    kp[reason != VISIBLE] = 0.0
    return vis, reason, kp

