"""Geometry of the place map's rectangles: is a point on a support surface, how far is a region.

A surface or place region is a row ``x0, y0, x1, y1`` (metres, floor plane), with the
surface's height ``z`` as a fifth column where it matters (:data:`FusionConfig.surfaces`).
"""

from __future__ import annotations

import numpy as np

__all__ = ["on_surfaces", "region_distance"]


def on_surfaces(points: np.ndarray, surfaces: np.ndarray, z_tolerance: float) -> np.ndarray:
    """(P,) bool: each point (``points`` (P, 3) metres) lies on some support surface
    (``surfaces`` (S, 5) rows ``x0, y0, x1, y1, z``): inside its rectangle, within
    ``z_tolerance`` of its height."""
    return ((points[:, None, 0] >= surfaces[None, :, 0]) & (points[:, None, 0] <= surfaces[None, :, 2])
            & (points[:, None, 1] >= surfaces[None, :, 1]) & (points[:, None, 1] <= surfaces[None, :, 3])
            & (np.abs(points[:, None, 2] - surfaces[None, :, 4]) < z_tolerance)).any(axis=1)  # fmt: skip


def region_distance(xy: np.ndarray, regions: np.ndarray) -> np.ndarray:
    """(P, R) horizontal distance (m) from each point (``xy`` (P, 2+)) to each region
    (``regions`` (R, 4+) rows ``x0, y0, x1, y1, ...``), 0 inside.

    >>> region_distance(np.array([[0.5, 0.5], [4.0, 5.0]]), np.array([[0.0, 0.0, 1.0, 1.0]])).tolist()
    [[0.0], [5.0]]
    """
    dx = np.maximum(np.maximum(regions[None, :, 0] - xy[:, None, 0], xy[:, None, 0] - regions[None, :, 2]), 0.0)
    dy = np.maximum(np.maximum(regions[None, :, 1] - xy[:, None, 1], xy[:, None, 1] - regions[None, :, 3]), 0.0)
    return np.hypot(dx, dy)
