"""Pinhole camera model: world <-> image projection and back-projection to a plane.

Conventions (used by the simulator, its calibration JSON and the fusion code):

- World frame: metres, right-handed, ``z`` up, the floor is ``z = 0``.
- Camera frame: OpenCV convention, ``x`` right, ``y`` down, ``z`` forward (metres).
- Extrinsics map world to camera: ``X_cam = R @ X_world + t``; the camera centre is
  ``C = -R.T @ t``.
- Intrinsics ``K`` are 3x3 in pixels; pixel ``(u, v)`` has ``(0, 0)`` at the centre of
  the top-left pixel. No lens distortion (the simulator renders an ideal pinhole).

Back-projection of a pixel is a ray; it meets a horizontal plane ``z = h`` (the floor,
a table top) in one point, which is how a 2D detection gets a 3D position
(the paper's ``f`` in the spatial term E_S).
"""

from __future__ import annotations

import logging
from dataclasses import dataclass

import numpy as np

from kb.errors import PerceptionInputError

log = logging.getLogger(__name__)

__all__ = ["Camera", "look_at"]


@dataclass(frozen=True, slots=True)
class Camera:
    """One calibrated view.

    Attributes
    ----------
    K : numpy.ndarray
        (3, 3) float64 intrinsics, pixels.
    R : numpy.ndarray
        (3, 3) float64 rotation world -> camera.
    t : numpy.ndarray
        (3,) float64 translation world -> camera, metres.
    width, height : int
        Image size in pixels.
    name : str
        View name, e.g. ``"cam0"``.
    """

    K: np.ndarray
    R: np.ndarray
    t: np.ndarray
    width: int = 640
    height: int = 480
    name: str = "cam"

    @property
    def centre(self) -> np.ndarray:
        """(3,) camera centre in world coordinates, metres."""
        return -self.R.T @ self.t

    @property
    def P(self) -> np.ndarray:
        """(3, 4) projection matrix ``K [R | t]``."""
        return self.K @ np.hstack([self.R, self.t[:, None]])

    def to_camera(self, points: np.ndarray) -> np.ndarray:
        """World points (..., 3) -> camera-frame points (..., 3), metres."""
        pts = np.asarray(points, dtype=np.float64)
        return pts @ self.R.T + self.t

    def project(self, points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Project world points.

        Parameters
        ----------
        points : numpy.ndarray
            (..., 3) world coordinates, metres.

        Returns
        -------
        uv : numpy.ndarray
            (..., 2) float64 pixel coordinates (meaningless where ``depth <= 0``).
        depth : numpy.ndarray
            (...,) float64 depth along the optical axis, metres.
        """
        cam = self.to_camera(points)
        depth = cam[..., 2]
        safe = np.where(np.abs(depth) < 1e-9, 1e-9, depth)
        uv = np.empty((*cam.shape[:-1], 2), dtype=np.float64)
        uv[..., 0] = self.K[0, 0] * cam[..., 0] / safe + self.K[0, 1] * cam[..., 1] / safe + self.K[0, 2]
        uv[..., 1] = self.K[1, 1] * cam[..., 1] / safe + self.K[1, 2]
        return uv, depth

    def rays(self, uv: np.ndarray) -> np.ndarray:
        """Unit ray directions in world coordinates (..., 3) through pixels (..., 2)."""
        uv = np.asarray(uv, dtype=np.float64)
        homog = np.concatenate([uv, np.ones((*uv.shape[:-1], 1))], axis=-1)
        d_cam = homog @ np.linalg.inv(self.K).T
        d_world = d_cam @ self.R  # R.T @ d for each row
        return d_world / np.linalg.norm(d_world, axis=-1, keepdims=True)

    def backproject_to_plane(self, uv: np.ndarray, z: float | np.ndarray = 0.0) -> np.ndarray:
        """Intersect the rays through pixels with the horizontal plane(s) ``z``.

        Parameters
        ----------
        uv : numpy.ndarray
            (..., 2) pixels.
        z : float or numpy.ndarray
            Plane height(s) in metres, broadcast against ``uv[..., 0]``.

        Returns
        -------
        numpy.ndarray
            (..., 3) world points, metres; NaN where the ray is parallel to the plane
            or the plane is behind the camera.
        """
        d = self.rays(uv)
        c = self.centre
        z = np.asarray(z, dtype=np.float64)
        with np.errstate(divide="ignore", invalid="ignore"):
            s = (z - c[2]) / d[..., 2]
        s = np.where((np.abs(d[..., 2]) < 1e-12) | (s <= 0), np.nan, s)
        return c + s[..., None] * d

    def floor_homography(self, z: float = 0.0) -> np.ndarray:
        """(3, 3) homography mapping image pixels to world ``(x, y)`` on the plane ``z``."""
        P = self.P
        H_world_to_img = np.column_stack([P[:, 0], P[:, 1], P[:, 2] * z + P[:, 3]])
        H = np.linalg.inv(H_world_to_img)
        return H / H[2, 2]

    def to_dict(self) -> dict[str, object]:
        """JSON-ready dict (lists of floats), see :meth:`from_dict`."""
        return {
            "name": self.name,
            "width": int(self.width),
            "height": int(self.height),
            "K": [[float(v) for v in row] for row in self.K],
            "R": [[float(v) for v in row] for row in self.R],
            "t": [float(v) for v in self.t],
            "dist": [0.0, 0.0, 0.0, 0.0, 0.0],
        }

    @classmethod
    def from_dict(cls, data: dict[str, object], where: str = "calibration") -> Camera:
        """Build a camera from :meth:`to_dict` output; bad fields raise PerceptionInputError."""
        try:
            K = np.asarray(data["K"], dtype=np.float64)
            R = np.asarray(data["R"], dtype=np.float64)
            t = np.asarray(data["t"], dtype=np.float64)
            width, height = int(data["width"]), int(data["height"])  # type: ignore[call-overload]
        except (KeyError, TypeError, ValueError) as err:
            msg = f"{where}: camera entry needs K (3x3), R (3x3), t (3), width, height: {err}"
            raise PerceptionInputError(msg) from err
        if K.shape != (3, 3) or R.shape != (3, 3) or t.shape != (3,):
            msg = f"{where}: found K{K.shape} R{R.shape} t{t.shape}; expected K (3,3), R (3,3), t (3,)"
            raise PerceptionInputError(msg)
        if not np.allclose(R @ R.T, np.eye(3), atol=1e-6):
            msg = f"{where}: R is not a rotation matrix (R R^T != I)"
            raise PerceptionInputError(msg)
        dist = data.get("dist", [0.0] * 5)
        if any(abs(float(v)) > 0 for v in dist):  # type: ignore[union-attr]
            msg = f"{where}: non-zero lens distortion {dist}; undistort first (pinhole model only)"
            raise PerceptionInputError(msg)
        return cls(K=K, R=R, t=t, width=width, height=height, name=str(data.get("name", "cam")))


def look_at(
    eye: tuple[float, float, float],
    target: tuple[float, float, float],
    focal: float = 525.0,
    width: int = 640,
    height: int = 480,
    name: str = "cam",
) -> Camera:
    """Camera at ``eye`` (metres) looking at ``target``, world ``z`` up in the image.

    ``focal`` is in pixels (525 px at 640x480 is a Kinect-class 63 degree horizontal field
    of view); the principal point is the image centre.

    >>> cam = look_at((0.0, -3.0, 1.0), (0.0, 0.0, 1.0))
    >>> uv, depth = cam.project([0.0, 0.0, 1.0])
    >>> [round(float(v), 6) for v in uv], round(float(depth), 6)
    ([319.5, 239.5], 3.0)
    """
    eye_v = np.asarray(eye, dtype=np.float64)
    fwd = np.asarray(target, dtype=np.float64) - eye_v
    fwd /= np.linalg.norm(fwd)
    right = np.cross(fwd, np.array([0.0, 0.0, 1.0]))
    right /= np.linalg.norm(right)
    down = np.cross(fwd, right)
    R = np.stack([right, down, fwd])
    t = -R @ eye_v
    K = np.array([[focal, 0.0, (width - 1) / 2.0], [0.0, focal, (height - 1) / 2.0], [0.0, 0.0, 1.0]])
    return Camera(K=K, R=R, t=t, width=width, height=height, name=name)
