"""Visibility of the ground truth agrees with a brute-force per-pixel ray cast."""

from __future__ import annotations

import numpy as np
import pytest

from perception.sim import build_scene
from perception.sim.groundtruth import OCC_FURNITURE, OCC_PERSON, VISIBLE
from perception.sim.randomscript import random_script
from perception.sim.skeleton import CAPSULES
from perception.sim.world import KINDS
from tests.sim.raycast import ray_box, ray_capsule, ray_vertical_cylinder


def _pixel_fraction(scene, view: int, t: int, o: int) -> float:
    """Fraction of the object's pixels (pixel centres in its box) where it is the first hit."""
    w, tl = scene.world, scene.timeline
    cam, room = w.cameras[view], w.room_index(w.camera_rooms[view])
    x, y, bw, bh = scene.truths[view].obj_box[t, o]
    us, vs = np.meshgrid(np.arange(np.floor(x), np.ceil(x + bw)) + 0.5, np.arange(np.floor(y), np.ceil(y + bh)) + 0.5)
    uv = np.stack([us.ravel(), vs.ravel()], -1)
    c, d = cam.centre, cam.rays(uv)
    _, r, h, _ = KINDS[w.objects[o].kind]
    s_obj = ray_vertical_cylinder(c, d, tl.obj_pos[t, o].astype(np.float64), r, h)
    s_occ = np.full(len(d), np.inf)
    for a in range(len(w.agents)):
        if tl.agent_room[t, a] != room:
            continue
        body = tl.body[t, a].astype(np.float64)
        for i, j, rad, _ in CAPSULES:
            s_occ = np.minimum(s_occ, ray_capsule(c, d, body[i], body[j], rad))
    for pi, p in enumerate(w.places):
        if p.body is not None and tl.place_of[t, o] != pi:
            s_occ = np.minimum(s_occ, ray_box(c, d, np.asarray(p.body, float)))
    hit = np.isfinite(s_obj)
    return float(np.sum(hit & (s_obj < s_occ)) / max(hit.sum(), 1))


@pytest.mark.parametrize("seed", [1, 2])
def test_visibility_matches_ray_cast(seed: int) -> None:
    scene = build_scene(random_script(seed, frames=600), seed=seed, views=2)
    rng = np.random.default_rng(seed)
    gt, px = [], []
    for view in range(2):
        vt = scene.truths[view]
        occluded = np.argwhere(np.isin(vt.obj_reason, (OCC_PERSON, OCC_FURNITURE)))
        partial = np.argwhere((vt.obj_reason == VISIBLE) & (vt.obj_vis < 0.99))
        full = np.argwhere((vt.obj_reason == VISIBLE) & (vt.obj_vis >= 0.99))
        for rows, k in ((occluded, 30), (partial, 40), (full, 20)):
            for t, o in rows[rng.permutation(len(rows))[:k]]:
                gt.append(float(vt.obj_vis[t, o]))
                px.append(_pixel_fraction(scene, view, int(t), int(o)))
    gt_a, px_a = np.array(gt), np.array(px)
    assert len(gt_a) >= 100
    # the two estimates agree closely on average and on whether anything is seen
    assert np.mean(np.abs(gt_a - px_a)) < 0.08
    clear = (px_a == 0) | (px_a > 0.15)
    assert np.mean((gt_a[clear] > 0) == (px_a[clear] > 0)) > 0.95


def test_keypoint_visibility_matches_ray_cast() -> None:
    """Each COCO keypoint flagged visible is the first thing its camera ray meets (exact oracle)."""
    scene = build_scene(random_script(3, frames=600), seed=3, views=2)
    w, tl = scene.world, scene.timeline
    rng = np.random.default_rng(3)
    agree, total = 0, 0
    for view in range(2):
        cam, room = w.cameras[view], w.room_index(w.camera_rooms[view])
        vt = scene.truths[view]
        rows = np.argwhere(vt.agent_reason == VISIBLE)
        for t, a in rows[rng.permutation(len(rows))[:40]]:
            pts = tl.body[t, a, :17].astype(np.float64)
            d = pts - cam.centre
            dist = np.linalg.norm(d, axis=1)
            d /= dist[:, None]
            s_occ = np.full(17, np.inf)
            for b in range(len(w.agents)):
                if b == a or tl.agent_room[t, b] != room:
                    continue
                body = tl.body[t, b].astype(np.float64)
                for i, j, rad, _ in CAPSULES:
                    s_occ = np.minimum(s_occ, ray_capsule(cam.centre, d, body[i], body[j], rad))
            for p in w.places:
                if p.body is not None:
                    s_occ = np.minimum(s_occ, ray_box(cam.centre, d, np.asarray(p.body, float)))
            uv, _ = cam.project(pts)
            inside = (uv[:, 0] >= 0) & (uv[:, 0] < cam.width) & (uv[:, 1] >= 0) & (uv[:, 1] < cam.height)
            oracle = inside & (s_occ >= dist - 1e-3)
            agree += int(np.sum(oracle == (vt.keypoints[t, a, :, 2] > 0)))
            total += 17
    assert total >= 17 * 60
    assert agree / total > 0.995
