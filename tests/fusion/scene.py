"""A tiny two-view world for fusion tests: ideal pinhole cameras, cups, one walking agent.

The camera here is a test helper (look-at pinhole, no distortion) with the members of
:class:`kb.fusion.views.ViewCamera`; it is independent of perception/calibration.py.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from kb.fusion.views import ViewProposals


@dataclass(frozen=True)
class PinholeCamera:
    K: np.ndarray
    R: np.ndarray
    t: np.ndarray
    width: int = 640
    height: int = 480

    @classmethod
    def look_at(cls, eye, target, focal=525.0):
        eye, target = np.asarray(eye, float), np.asarray(target, float)
        fwd = (target - eye) / np.linalg.norm(target - eye)
        right = np.cross(fwd, [0.0, 0.0, 1.0])
        right /= np.linalg.norm(right)
        down = np.cross(fwd, right)
        R = np.stack([right, down, fwd])
        K = np.array([[focal, 0, 319.5], [0, focal, 239.5], [0, 0, 1.0]])
        return cls(K, R, -R @ eye)

    def project(self, points):
        cam = np.asarray(points, float) @ self.R.T + self.t
        uvw = cam @ self.K.T
        return uvw[..., :2] / uvw[..., 2:3], cam[..., 2]

    def backproject_to_plane(self, uv, z=0.0):
        uv = np.asarray(uv, float)
        d = (
            np.concatenate([uv, np.ones((*uv.shape[:-1], 1))], -1)
            @ np.linalg.inv(self.K).T
            @ self.R
        )
        c = -self.R.T @ self.t
        with np.errstate(divide="ignore", invalid="ignore"):
            s = (z - c[2]) / d[..., 2]
        s = np.where(s > 0, s, np.nan)
        return c + s[..., None] * d


CUP_H, CUP_R, PERSON_H, PERSON_W = 0.12, 0.05, 1.7, 0.5


def box_of(cam, base, height, radius):
    """Image box of an upright cylinder standing at ``base`` (3,) -> (x, y, w, h) or None."""
    pts = np.array([base + np.array([dx, dy, dz]) for dx in (-radius, radius) for dy in (-radius, radius)
                    for dz in (0.0, height)])  # fmt: skip
    uv, depth = cam.project(pts)
    if (depth <= 0).any():
        return None
    foot, _ = cam.project(base)
    lo, hi = uv.min(0), uv.max(0)
    if foot[0] < 0 or foot[0] >= cam.width or foot[1] < 0 or foot[1] >= cam.height:
        return None
    w = hi[0] - lo[0]
    return (foot[0] - w / 2, foot[1] - (hi[1] - lo[1]), w, hi[1] - lo[1])


def proposals(view, frame, cam, cups, agents, colours, rng, jitter=0.5):
    """Detections of visible cups (colour attribute) and agents in one view."""
    ob, oc, ab = [], [], []
    for base, colour in zip(cups, colours, strict=True):
        if base is None:
            continue
        b = box_of(cam, np.asarray(base, float), CUP_H, CUP_R)
        if b is not None:
            ob.append(np.array(b) + rng.normal(0, jitter, 4))
            oc.append(colour)
    for base in agents:
        b = box_of(cam, np.asarray(base, float), PERSON_H, PERSON_W / 2)
        if b is not None:
            ab.append(np.array(b) + rng.normal(0, jitter, 4))
    prob = np.full((len(ob), 3), 0.05)
    prob[np.arange(len(ob)), oc] = 0.9
    return ViewProposals(
        view=view, frame=frame,
        obj_box=np.array(ob).reshape(-1, 4), obj_score=np.full(len(ob), 0.9),
        obj_feature=np.zeros((len(ob), 0)), obj_attr_prob=(prob,),
        agent_box=np.array(ab).reshape(-1, 4), agent_score=np.full(len(ab), 0.95),
        agent_feature=np.zeros((len(ab), 0)),
    )  # fmt: skip
