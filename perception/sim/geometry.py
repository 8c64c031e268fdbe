"""Ray geometry kernels: object surface samples, capsule and box occlusion, exact ray hits.

Vectorised kernels used by the visibility computation, plus the exact ray
intersections (cylinder, sphere, capsule, axis-aligned box) that the brute-force
reference check in the tests uses. Lengths are metres; points are ``(..., 3)``.
"""

from __future__ import annotations

import logging

import numpy as np

from perception.sim.world import KINDS

log = logging.getLogger(__name__)

__all__ = [
    "bound_points",
    "ray_aabb_blocked",
    "segment_capsule_blocked",
    "surface_samples",
]


def bound_points(kind: str) -> np.ndarray:
    """(P, 3) local points whose projection bounds the object's image, bottom-centre origin."""
    shape, r, h, _ = KINDS[kind]
    if shape == "cuboid":
        return np.array([[x, y, z] for x in (-r, r) for y in (-r, r) for z in (0.0, h)])
    ang = np.linspace(0.0, 2 * np.pi, 16, endpoint=False)
    if shape == "sphere":
        el = np.linspace(-np.pi / 2, np.pi / 2, 7)
        a, e = np.meshgrid(ang, el)
        pts = np.stack([r * np.cos(e) * np.cos(a), r * np.cos(e) * np.sin(a), r + r * np.sin(e)], -1)
        return pts.reshape(-1, 3)
    ring = np.stack([r * np.cos(ang), r * np.sin(ang), np.zeros_like(ang)], axis=1)
    return np.concatenate([ring, ring + np.array([0.0, 0.0, h])])


def surface_samples(kind: str) -> tuple[np.ndarray, np.ndarray]:
    """Surface sample points and outward normals, both (K, 3), bottom-centre origin.

    A sample counts for visibility in a view when its normal faces the camera.
    """
    shape, r, h, _ = KINDS[kind]
    if shape == "sphere":
        ang = np.linspace(0.0, 2 * np.pi, 12, endpoint=False)
        el = np.array([-0.9, -0.45, 0.0, 0.45, 0.9])
        a, e = np.meshgrid(ang, el)
        n = np.stack([np.cos(e) * np.cos(a), np.cos(e) * np.sin(a), np.sin(e)], -1).reshape(-1, 3)
        n = np.concatenate([n, [[0.0, 0.0, 1.0]]])
        return n * r + [0.0, 0.0, r], n
    if shape == "cuboid":
        g = np.array([-0.6, 0.0, 0.6])
        pts, nrm = [], []
        for axis in (0, 1):
            for sgn in (-1.0, 1.0):
                for u in g:
                    for z in (0.2, 0.5, 0.8):
                        p = np.zeros(3)
                        p[axis] = sgn * r
                        p[1 - axis] = u * r
                        p[2] = z * h
                        nv = np.zeros(3)
                        nv[axis] = sgn
                        pts.append(p)
                        nrm.append(nv)
        for u in g:
            for v in g:
                pts.append([u * r, v * r, h])
                nrm.append([0.0, 0.0, 1.0])
        return np.array(pts), np.array(nrm)
    ang = np.linspace(0.0, 2 * np.pi, 12, endpoint=False)
    zs = np.array([0.15, 0.5, 0.85]) * h
    a, z = np.meshgrid(ang, zs)
    n = np.stack([np.cos(a), np.sin(a), np.zeros_like(a)], -1).reshape(-1, 3)
    pts = n * r * 0.999 + np.stack([np.zeros(z.size), np.zeros(z.size), z.ravel()], -1)
    top = np.array([[0.0, 0.0], [0.5, 0.0], [-0.5, 0.0], [0.0, 0.5], [0.0, -0.5]]) * r
    top_p = np.column_stack([top, np.full(len(top), h * 0.999)])
    top_n = np.tile([0.0, 0.0, 1.0], (len(top), 1))
    return np.concatenate([pts, top_p]), np.concatenate([n, top_n])


def segment_capsule_blocked(c: np.ndarray, p: np.ndarray, a: np.ndarray, b: np.ndarray,
                            radius: np.ndarray) -> np.ndarray:
    """Whether the segment from camera ``c`` to point ``p`` passes within ``radius`` of [a, b].

    Shapes broadcast: ``c`` (3,), ``p`` (..., 3), ``a``/``b`` (..., 3), ``radius`` (...,).
    Uses the clamped closest-points of two segments (Ericson, Real-Time Collision
    Detection, 5.1.9); the last 1 mm before ``p`` is excluded so a surface point does
    not block itself.
    """
    d1 = p - c
    length = np.sqrt(np.sum(d1 * d1, -1, keepdims=True))
    d1 = d1 * (1.0 - 1e-3 / np.maximum(length, 2e-3))
    d2 = b - a
    r = c - a
    aa = np.maximum(np.sum(d1 * d1, -1), 1e-12)
    ee = np.sum(d2 * d2, -1)
    ff = np.sum(d2 * r, -1)
    cc = np.sum(d1 * r, -1)
    bb = np.sum(d1 * d2, -1)
    point = ee <= 1e-12
    ee_safe = np.where(point, 1.0, ee)
    denom = aa * ee - bb * bb
    s = np.where(denom > 1e-12, np.clip((bb * ff - cc * ee) / np.where(denom > 1e-12, denom, 1.0), 0, 1), 0.0)
    t = (bb * s + ff) / ee_safe
    s = np.where(t < 0, np.clip(-cc / aa, 0, 1), np.where(t > 1, np.clip((bb - cc) / aa, 0, 1), s))
    t = np.clip(t, 0, 1)
    s = np.where(point, np.clip(-cc / aa, 0, 1), s)
    t = np.where(point, 0.0, t)
    q1 = c + s[..., None] * d1
    q2 = a + t[..., None] * d2
    return np.sum((q1 - q2) ** 2, -1) < radius**2


def ray_aabb_blocked(c: np.ndarray, p: np.ndarray, box: np.ndarray) -> np.ndarray:
    """Whether the open segment c -> p (..., 3) crosses the box ``(x0, y0, z0, x1, y1, z1)``."""
    d = p - c
    with np.errstate(divide="ignore", invalid="ignore"):
        inv = 1.0 / np.where(np.abs(d) < 1e-12, 1e-12, d)
        t0 = (box[:3] - c) * inv
        t1 = (box[3:] - c) * inv
    tmin = np.max(np.minimum(t0, t1), -1)
    tmax = np.min(np.maximum(t0, t1), -1)
    return (tmax >= np.maximum(tmin, 0.0)) & (tmin < 1.0 - 1e-6) & (tmax > 0.0)
