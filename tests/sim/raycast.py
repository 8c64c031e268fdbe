"""Exact ray casting (an independent oracle for the visibility test).

Rays are ``origin + s * d`` with ``d`` (P, 3) unit; every function returns (P,) the
first hit distance ``s > 0`` or ``inf``.
"""

from __future__ import annotations

import numpy as np


def _quadratic_first(a: np.ndarray, b: np.ndarray, c: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    disc = b * b - 4 * a * c
    ok = (disc >= 0) & (np.abs(a) > 1e-12)
    sq = np.sqrt(np.where(ok, disc, 0.0))
    a2 = np.where(ok, 2 * a, 1.0)
    return np.where(ok, (-b - sq) / a2, np.inf), np.where(ok, (-b + sq) / a2, np.inf)


def ray_sphere(o: np.ndarray, d: np.ndarray, c: np.ndarray, r: float) -> np.ndarray:
    oc = o - c
    s0, s1 = _quadratic_first(np.sum(d * d, -1), 2 * np.sum(d * oc, -1), np.full(len(d), oc @ oc - r * r))
    return np.where(s0 > 0, s0, np.where(s1 > 0, s1, np.inf))


def ray_capsule(o: np.ndarray, d: np.ndarray, a: np.ndarray, b: np.ndarray, r: float) -> np.ndarray:
    best = np.minimum(ray_sphere(o, d, a, r), ray_sphere(o, d, b, r))
    axis = b - a
    length = np.linalg.norm(axis)
    if length < 1e-9:
        return best
    u = axis / length
    oa = o - a
    dp = d - np.outer(d @ u, u)
    op = oa - (oa @ u) * u
    s0, s1 = _quadratic_first(np.sum(dp * dp, -1), 2 * np.sum(dp * op, -1), np.full(len(d), op @ op - r * r))
    for s in (s0, s1):
        proj = (oa @ u) + s * (d @ u)
        ok = (s > 0) & np.isfinite(s) & (proj >= 0) & (proj <= length)
        best = np.where(ok, np.minimum(best, s), best)
    return best


def ray_box(o: np.ndarray, d: np.ndarray, box: np.ndarray) -> np.ndarray:
    inv = 1.0 / np.where(np.abs(d) < 1e-12, 1e-12, d)
    t0, t1 = (box[:3] - o) * inv, (box[3:] - o) * inv
    tmin, tmax = np.max(np.minimum(t0, t1), -1), np.min(np.maximum(t0, t1), -1)
    return np.where((tmax >= tmin) & (tmax > 0), np.where(tmin > 0, tmin, np.inf), np.inf)


def ray_vertical_cylinder(o: np.ndarray, d: np.ndarray, base: np.ndarray, r: float, h: float) -> np.ndarray:
    oc = o[:2] - base[:2]
    dxy = d[:, :2]
    s0, s1 = _quadratic_first(np.sum(dxy * dxy, -1), 2 * dxy @ oc, np.full(len(d), oc @ oc - r * r))
    best = np.full(len(d), np.inf)
    for s in (s0, s1):
        z = o[2] + s * d[:, 2]
        ok = (s > 0) & np.isfinite(s) & (z >= base[2]) & (z <= base[2] + h)
        best = np.where(ok, np.minimum(best, s), best)
    for zc in (base[2], base[2] + h):
        s = (zc - o[2]) / np.where(np.abs(d[:, 2]) < 1e-12, 1e-12, d[:, 2])
        p = o[:2] + s[:, None] * dxy
        ok = (s > 0) & (np.sum((p - base[:2]) ** 2, -1) <= r * r)
        best = np.where(ok, np.minimum(best, s), best)
    return best
