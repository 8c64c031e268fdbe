"""Constant-velocity Kalman filter in box space, vectorised over tracks.

State of one track, (8,): ``cx, cy, a, h, vcx, vcy, va, vh`` (centre in pixels, aspect
ratio ``w / h``, height in pixels, and their velocities per frame). Process and
measurement noise scale with the box height, as in DeepSORT and ByteTrack
(``std_position = h / 20``, ``std_velocity = h / 160``), so one setting serves near and
far boxes. Every function takes ``K`` tracks at once: means (K, 8), covariances (K, 8, 8).
"""

from __future__ import annotations

import logging

import numpy as np

log = logging.getLogger(__name__)

__all__ = ["initiate", "predict", "to_xyah", "to_xywh", "update"]

STD_POSITION = 1.0 / 20.0
STD_VELOCITY = 1.0 / 160.0

_F = np.eye(8)
_F[:4, 4:] = np.eye(4)


def to_xyah(box: np.ndarray) -> np.ndarray:
    """(K, 4) ``x, y, w, h`` boxes -> (K, 4) ``cx, cy, a, h``."""
    out = np.array(box, dtype=np.float64)
    out[:, :2] += out[:, 2:] / 2
    out[:, 2] /= out[:, 3]
    return out


def to_xywh(mean: np.ndarray) -> np.ndarray:
    """(K, >=4) states -> (K, 4) ``x, y, w, h`` boxes."""
    out = mean[:, :4].copy()
    out[:, 2] *= out[:, 3]
    out[:, :2] -= out[:, 2:] / 2
    return out


_EYE8 = np.eye(8)
_EYE4 = np.eye(4)
# std = h * _H_COEF + _CONST for each state component (cx, cy, a, h, then velocities)
_INIT_COEF = np.array([2, 2, 0, 2, 10 * STD_VELOCITY / STD_POSITION, 10 * STD_VELOCITY / STD_POSITION, 0,
                       10 * STD_VELOCITY / STD_POSITION]) * STD_POSITION  # fmt: skip
_INIT_CONST = np.array([0, 0, 1e-2, 0, 0, 0, 1e-5, 0])
_Q_COEF = np.array([STD_POSITION] * 2 + [0, STD_POSITION] + [STD_VELOCITY] * 2 + [0, STD_VELOCITY])
_Q_CONST = np.array([0, 0, 1e-2, 0, 0, 0, 1e-5, 0])
_R_COEF = np.array([STD_POSITION, STD_POSITION, 0, STD_POSITION])
_R_CONST = np.array([0, 0, 1e-1, 0])


def _diag(h: np.ndarray, coef: np.ndarray, const: np.ndarray) -> np.ndarray:
    """(K, D, D) diagonal covariances with std ``h * coef + const``."""
    std = h[:, None] * coef + const
    eye = _EYE8 if len(coef) == 8 else _EYE4
    return eye * (std * std)[:, None, :]


def initiate(xyah: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """New tracks from (K, 4) measurements -> means (K, 8), covariances (K, 8, 8)."""
    mean = np.zeros((len(xyah), 8))
    mean[:, :4] = xyah
    return mean, _diag(xyah[:, 3], _INIT_COEF, _INIT_CONST)


def predict(mean: np.ndarray, cov: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """One step ahead: ``x <- F x``, ``P <- F P F^T + Q(h)``."""
    q = _diag(mean[:, 3], _Q_COEF, _Q_CONST)
    return mean @ _F.T, _F @ cov @ _F.T + q


def update(mean: np.ndarray, cov: np.ndarray, xyah: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Correct K tracks with K measurements (K, 4) ``cx, cy, a, h``."""
    ph = cov[:, :, :4]  # P H^T, (K, 8, 4)
    s = cov[:, :4, :4] + _diag(mean[:, 3], _R_COEF, _R_CONST)  # H P H^T + R, (K, 4, 4)
    gain = np.linalg.solve(s, ph.transpose(0, 2, 1)).transpose(0, 2, 1)  # (K, 8, 4)
    innovation = xyah - mean[:, :4]
    mean = mean + np.einsum("kij,kj->ki", gain, innovation)
    cov = cov - gain @ s @ gain.transpose(0, 2, 1)
    return mean, cov
