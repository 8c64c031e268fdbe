"""All views of one frame at once: stacked proposals and the camera rig as arrays.

Fusion of one frame works on the proposals of every view together, so each energy is
one array operation over (entities x all proposals of the frame) instead of one per
view. :class:`ViewBatch` stacks the proposals of one kind (objects or agents) with the
view index of each; :class:`CameraRig` holds every camera as arrays so that projection
and back-projection of a whole batch are single operations.
"""

from __future__ import annotations

import logging
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from kb.fusion.views import ViewProposals, ground_points

log = logging.getLogger(__name__)

__all__ = ["CameraRig", "ViewBatch", "stack_views"]


@dataclass(frozen=True, slots=True)
class ViewBatch:
    """Proposals of one kind from all views of one frame, sorted by view.

    Attributes
    ----------
    view : numpy.ndarray
        (M,) int64 view index of each proposal (non-decreasing).
    uv : numpy.ndarray
        (M, 2) float64 ground point (bottom centre of the box), pixels.
    height : numpy.ndarray
        (M,) float64 box height, pixels.
    score : numpy.ndarray
        (M,) float64 detection score.
    feature : numpy.ndarray
        (M, D) float64 appearance features (D may be 0).
    attr_prob : tuple[numpy.ndarray, ...]
        One (M, C_k) array of class probabilities per attribute key.
    index : numpy.ndarray
        (M,) int64 index of the proposal within its view.
    """

    view: np.ndarray
    uv: np.ndarray
    height: np.ndarray
    score: np.ndarray
    feature: np.ndarray
    attr_prob: tuple[np.ndarray, ...]
    index: np.ndarray

    def __len__(self) -> int:
        return len(self.view)

    @property
    def attr(self) -> np.ndarray:
        """(M, K) int64 most likely class per attribute key."""
        if not self.attr_prob:
            return np.zeros((len(self.view), 0), dtype=np.int64)
        out = np.empty((len(self.view), len(self.attr_prob)), dtype=np.int64)
        for k, p in enumerate(self.attr_prob):
            out[:, k] = p.argmax(axis=1)
        return out


def stack_views(views: Sequence[ViewProposals], kind: int) -> ViewBatch:
    """Stack the object (``kind=0``) or agent (``kind=1``) proposals of all views."""
    views = sorted(views, key=lambda v: v.view)
    boxes = [v.agent_box if kind else v.obj_box for v in views]
    counts = [len(b) for b in boxes]
    stacked = np.concatenate(boxes).reshape(-1, 4) if views else np.zeros((0, 4))
    feats = [v.agent_feature if kind else v.obj_feature for v in views]
    n_keys = 0 if kind or not views else len(views[0].obj_attr_prob)
    return ViewBatch(
        view=np.repeat([v.view for v in views], counts).astype(np.int64),
        uv=ground_points(stacked),
        height=stacked[:, 3].copy(),
        score=np.concatenate(
            [v.agent_score if kind else v.obj_score for v in views] or [np.zeros(0)]
        ),
        feature=np.concatenate(feats) if feats else np.zeros((0, 0)),
        attr_prob=tuple(np.concatenate([v.obj_attr_prob[k] for v in views]) for k in range(n_keys)),
        index=np.concatenate([np.arange(c) for c in counts] or [np.zeros(0)]).astype(np.int64),
    )


#: Up to this many (view, pixel) products :meth:`CameraRig.rays` multiplies every pixel by every view's
#: rays; above, each view's pixels alone (the same products, checked equal on the frozen test inputs).
RAYS_ALL_VIEWS = 4096

#: (2,) pixel offset one row down the image.
ONE_PIXEL_DOWN = np.array([0.0, 1.0])


def norm(x: np.ndarray, axis: int) -> np.ndarray:
    """``np.linalg.norm(x, axis=axis)`` of a real array: the same expression numpy evaluates
    (``sqrt(add.reduce(x * x, axis))``) without its argument handling."""
    return np.sqrt(np.add.reduce(x * x, axis=axis))


def _quiet_divide(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """``a / b`` without division warnings (x / 0 = ±inf, 0 / 0 = NaN, as IEEE gives).

    Entering ``np.errstate`` costs more than the division of a frame's arrays, so it is
    entered only when some divisor is 0 (the only case that warns, NaN aside).
    """
    if np.count_nonzero(b) == b.size:
        return a / b
    with np.errstate(divide="ignore", invalid="ignore"):
        return a / b


class CameraRig:
    """Every view's pinhole camera as arrays (cameras need ``K``, ``R``, ``t``, size).

    ``ray`` (V, 3, 3) maps homogeneous pixels to world ray directions (``R^T K^-1``),
    ``centre`` (V, 3) is each camera centre, ``P`` (V, 3, 4) each projection matrix.
    """

    def __init__(self, cameras: Sequence[object]) -> None:
        K = np.stack([np.asarray(c.K, dtype=np.float64) for c in cameras])  # type: ignore[attr-defined]
        R = np.stack([np.asarray(c.R, dtype=np.float64) for c in cameras])  # type: ignore[attr-defined]
        t = np.stack([np.asarray(c.t, dtype=np.float64) for c in cameras])  # type: ignore[attr-defined]
        self.ray = np.transpose(R, (0, 2, 1)) @ np.linalg.inv(K)
        self._ray_uv = np.ascontiguousarray(self.ray[:, :, :2].transpose(0, 2, 1))  # (V, 2, 3)
        self._ray_1 = np.ascontiguousarray(self.ray[:, None, :, 2])  # (V, 1, 3)
        self.centre = -np.einsum("vji,vj->vi", R, t)
        self.P = K @ np.concatenate([R, t[:, :, None]], axis=2)
        self.size = np.array([[c.width, c.height] for c in cameras], dtype=np.float64)  # type: ignore[attr-defined]
        self._P3, self._P4 = self.P[:, :, :3], self.P[:, :, 3:]  # views, as in the product
        self._width, self._height = self.size[:, 0:1].copy(), self.size[:, 1:2].copy()

    def __len__(self) -> int:
        return len(self.centre)

    def rays(self, uv: np.ndarray, view: np.ndarray) -> np.ndarray:
        """(M, 3) world directions (not normalised) of the rays through pixels ``uv``."""
        if len(self) * len(uv) <= RAYS_ALL_VIEWS:  # every pixel through every view's rays (V, M, 3), then its own
            return (uv @ self._ray_uv + self._ray_1)[view, np.arange(len(uv))]
        out = np.empty((len(uv), 3))  # many pixels (frames at once, many views): each view's own pixels only
        for v in np.unique(view).tolist():
            sel = np.flatnonzero(view == v)
            out[sel] = uv[sel] @ self._ray_uv[v] + self._ray_1[v]
        return out

    @staticmethod
    def on_plane(c: np.ndarray, d: np.ndarray, z: float | np.ndarray) -> np.ndarray:
        """(M, 3) points where rays from centres ``c`` (M, 3) along ``d`` (M, 3) meet plane(s) ``z``.

        Rows whose ray does not meet the plane in front of the camera are NaN.
        """
        s = _quiet_divide(z - c[:, 2], d[:, 2])
        s[~(s > 0)] = np.nan
        return c + s[:, None] * d

    def backproject(self, uv: np.ndarray, view: np.ndarray, z: float | np.ndarray) -> np.ndarray:
        """(M, 2) pixels of views ``view`` (M,) -> (M, 3) world points on plane(s) ``z``.

        Rows whose ray does not meet the plane in front of the camera are NaN.
        """
        return self.on_plane(self.centre[view], self.rays(uv, view), z)

    def backproject_surfaces(
        self, uv: np.ndarray, view: np.ndarray, surfaces: np.ndarray, default_z: float
    ) -> np.ndarray:
        """(M, 3) world points on the first support surface each pixel's ray meets.

        ``surfaces`` is (S, 5) rows ``x0, y0, x1, y1, z`` (resting regions of tables,
        shelves, containers, metres). A ray may cross several surface planes inside their
        regions; the first one along the ray (nearest the camera) is where the object
        rests. Rays meeting none fall back to the plane ``default_z``.
        """
        return self.surfaces_hit(self.centre[view], self.rays(uv, view), surfaces, default_z)

    def surfaces_hit(
        self, c: np.ndarray, d: np.ndarray, surfaces: np.ndarray, default_z: float
    ) -> np.ndarray:
        """:meth:`backproject_surfaces` of rays from ``c`` (M, 3) along ``d`` (M, 3)."""
        world = self.on_plane(c, d, default_z)
        if len(surfaces) == 0 or len(c) == 0:
            return world
        s = _quiet_divide(surfaces[:, 4:5] - c[None, :, 2], d[None, :, 2])  # (S, M)
        x = c[None, :, 0] + s * d[None, :, 0]  # (S, M): c + s d, one coordinate at a time
        y = c[None, :, 1] + s * d[None, :, 1]
        inside = (
            (s > 0)
            & (x >= surfaces[:, 0:1]) & (x <= surfaces[:, 2:3])
            & (y >= surfaces[:, 1:2]) & (y <= surfaces[:, 3:4])
        )  # fmt: skip
        s = np.where(inside, s, np.inf)
        first = s.argmin(axis=0)
        s_first = s[first, np.arange(len(c))]
        on = np.isfinite(s_first).nonzero()[0]
        world[on] = c[on] + s_first[on, None] * d[on]
        return world

    def metres_per_pixel(
        self, uv: np.ndarray, view: np.ndarray, z: float | np.ndarray, world: np.ndarray
    ) -> np.ndarray:
        """(M,) metres moved on plane ``z`` by one pixel down from ``uv`` (``world`` = its back-projection).

        The vertical image direction is the one that back-projection stretches most on a
        horizontal plane, so this bounds how far one pixel of box noise moves the point.
        """
        return norm(self.backproject(uv + ONE_PIXEL_DOWN, view, z) - world, axis=1)

    def visible(self, points: np.ndarray) -> np.ndarray:
        """(V, N) bool: world points (N, 3) in front of each camera and inside its image."""
        return self.project(points)[1]

    def project(self, points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(V, 2, N) pixels of world points (N, 3) in every view, and :meth:`visible` (V, N).

        One projection for both (the same products and divisions as each alone).
        """
        uvw = self._P3 @ points.T + self._P4  # (V, 3, N)
        depth = uvw[:, 2:3]
        uv = _quiet_divide(uvw[:, :2], depth)
        u, v = uv[:, 0], uv[:, 1]
        vis = (depth[:, 0] > 0) & (u >= 0) & (v >= 0) & (u < self._width) & (v < self._height)
        return uv, vis
