"""Constant-velocity Kalman filter on ``(cx, cy, w, h)`` boxes for the single-view tracker.

State of one track, (8,): ``cx, cy, w, h, vcx, vcy, vw, vh`` (centre, width and height
in pixels, and their velocities in pixels per frame). This is BoT-SORT's parametrisation
(Aharon, Orfaig, Bobrovsky, 2022, Sec. 3.1): every noise standard deviation is
proportional to the box *width* for ``cx, w`` and to the box *height* for ``cy, h``,
with the DeepSORT / ByteTrack weights ``std_position = 1/20`` and
``std_velocity = 1/160`` of the box size. Unlike the ``(cx, cy, a, h)`` filter of
:mod:`kb.fusion.kalman`, whose aspect-ratio noise is a constant (initial std 0.01,
measurement std 0.1), the width here follows the detections at the same relative rate
as the height, so a track whose first detection has an unusual aspect ratio does not
keep it for tens of frames.

Every function takes ``K`` tracks at once: means (K, 8), covariances (K, 8, 8); the
covariances stay diagonal-by-blocks, so the update solves 4 independent 2x2 systems
(position and velocity of one coordinate) in closed form.
"""

from __future__ import annotations

import logging

import numpy as np

log = logging.getLogger(__name__)

__all__ = ["initiate", "predict", "to_box", "to_state", "update"]

STD_POSITION = 1.0 / 20.0
STD_VELOCITY = 1.0 / 160.0

# per coordinate (cx, cy, w, h): which size scales its noise (0 = width, 1 = height)
_SCALE = np.array([0, 1, 0, 1])


def to_state(box: np.ndarray) -> np.ndarray:
    """(K, 4) ``x, y, w, h`` boxes (left, top, width, height; px) -> (K, 4) ``cx, cy, w, h``."""
    out = np.array(box, dtype=np.float64)
    out[:, :2] += out[:, 2:] / 2
    return out


def to_box(mean: np.ndarray) -> np.ndarray:
    """(K, >=4) states -> (K, 4) ``x, y, w, h`` boxes (px)."""
    out = mean[:, :4].copy()
    out[:, :2] -= out[:, 2:] / 2
    return out


def _size(mean: np.ndarray) -> np.ndarray:
    """(K, 4) the size that scales each coordinate's noise: ``w, h, w, h`` (px, > 0)."""
    return np.maximum(mean[:, 2:4][:, _SCALE], 1e-3)


def initiate(box: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """New tracks from (K, 4) ``cx, cy, w, h`` measurements.

    Returns means (K, 8) with zero velocity and covariances as (K, 4, 2, 2): per
    coordinate, the 2x2 covariance of (position, velocity).
    """
    mean = np.zeros((len(box), 8))
    mean[:, :4] = box
    size = _size(mean)
    cov = np.zeros((len(box), 4, 2, 2))
    cov[:, :, 0, 0] = (2 * STD_POSITION * size) ** 2
    cov[:, :, 1, 1] = (10 * STD_VELOCITY * size) ** 2
    return mean, cov


def predict(mean: np.ndarray, cov: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """One frame ahead: ``x <- F x``, ``P <- F P F^T + Q(w, h)``; returns new arrays."""
    size = _size(mean)
    mean = mean.copy()
    mean[:, :4] += mean[:, 4:]
    mean[:, 2:4] = np.maximum(mean[:, 2:4], 1.0)  # a box keeps a positive size (px)
    p00, p01, p11 = cov[:, :, 0, 0], cov[:, :, 0, 1], cov[:, :, 1, 1]
    out = np.empty_like(cov)
    out[:, :, 0, 0] = p00 + 2 * p01 + p11 + (STD_POSITION * size) ** 2
    out[:, :, 0, 1] = out[:, :, 1, 0] = p01 + p11
    out[:, :, 1, 1] = p11 + (STD_VELOCITY * size) ** 2
    return mean, out


def measurement_var(mean: np.ndarray, cov: np.ndarray) -> np.ndarray:
    """(K, 4) innovation variances ``H P H^T + R`` of ``cx, cy, w, h`` (px^2)."""
    return cov[:, :, 0, 0] + (STD_POSITION * _size(mean)) ** 2


def update(mean: np.ndarray, cov: np.ndarray, box: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Correct K tracks with K measurements (K, 4) ``cx, cy, w, h``; returns new arrays."""
    s = measurement_var(mean, cov)  # (K, 4)
    k0, k1 = cov[:, :, 0, 0] / s, cov[:, :, 0, 1] / s  # gains of position and velocity
    innovation = box - mean[:, :4]
    mean = mean.copy()
    mean[:, :4] += k0 * innovation
    mean[:, 4:] += k1 * innovation
    p00, p01, p11 = cov[:, :, 0, 0], cov[:, :, 0, 1], cov[:, :, 1, 1]
    out = np.empty_like(cov)
    out[:, :, 0, 0] = p00 - k0 * p00
    out[:, :, 0, 1] = out[:, :, 1, 0] = p01 - k0 * p01
    out[:, :, 1, 1] = p11 - k1 * p01
    return mean, out
