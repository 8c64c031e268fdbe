"""3D COCO-17 skeletons of walking, reaching and carrying people, and their body capsules.

A pose is computed from a few motion channels (root, heading, gait phase and
amplitude, reach weight and target, carry flag) by fixed body proportions and a
two-bone inverse kinematics for the right arm. Everything is vectorised over a
leading time axis. The same capsules serve the visibility test (occluders), the
person boxes and the renderer, so pixels and ground truth agree.

Body point order: the 17 COCO keypoints (``perception.records.COCO17_KEYPOINTS``),
then ``NECK`` (17), ``PELVIS`` (18), ``HEAD`` (19, head centre).
"""

from __future__ import annotations

import logging
from dataclasses import dataclass

import numpy as np

log = logging.getLogger(__name__)

__all__ = ["CAPSULES", "HEAD", "NECK", "PELVIS", "MotionChannels", "body_points"]

NECK, PELVIS, HEAD = 17, 18, 19
#: (point a, point b, radius m, part) -- part names the renderer's colour choice.
CAPSULES: tuple[tuple[int, int, float, str], ...] = (
    (NECK, PELVIS, 0.11, "shirt"),
    (5, 11, 0.075, "shirt"),
    (6, 12, 0.075, "shirt"),
    (11, 13, 0.075, "trousers"),
    (12, 14, 0.075, "trousers"),
    (13, 15, 0.055, "trousers"),
    (14, 16, 0.055, "trousers"),
    (5, 7, 0.045, "shirt"),
    (6, 8, 0.045, "shirt"),
    (7, 9, 0.038, "skin"),
    (8, 10, 0.038, "skin"),
    (HEAD, HEAD, 0.11, "skin"),
)
UPPER_ARM, FOREARM = 0.17, 0.165  # fractions of body height

# Static local offsets (forward, left, up) as fractions of height, per keypoint.
_LOCAL = np.array([
    (0.07, 0.0, 0.935), (0.06, 0.03, 0.95), (0.06, -0.03, 0.95), (0.0, 0.06, 0.94),
    (0.0, -0.06, 0.94), (0.0, 0.11, 0.815), (0.0, -0.11, 0.815), (0.0, 0.13, 0.65),
    (0.0, -0.13, 0.65), (0.02, 0.12, 0.49), (0.02, -0.12, 0.49), (0.0, 0.055, 0.52),
    (0.0, -0.055, 0.52), (0.0, 0.06, 0.285), (0.0, -0.06, 0.285), (0.0, 0.06, 0.045),
    (0.0, -0.06, 0.045),
])
_UPPER_BODY = np.array([0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10])


@dataclass(frozen=True, slots=True)
class MotionChannels:
    """Per-frame motion of one agent; every array has leading length T.

    Attributes
    ----------
    root : (T, 3) float floor point under the pelvis, metres.
    heading : (T,) float facing angle in radians (0 = +x).
    phase : (T,) float gait phase, radians.
    stride : (T,) float gait amplitude in [0, 1] (0 standing).
    reach : (T,) float right-hand reach weight in [0, 1].
    target : (T, 3) float right-wrist target while reaching, metres.
    carry : (T,) bool right hand holds something.
    """

    root: np.ndarray
    heading: np.ndarray
    phase: np.ndarray
    stride: np.ndarray
    reach: np.ndarray
    target: np.ndarray
    carry: np.ndarray


def _frame(heading: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    f = np.stack([np.cos(heading), np.sin(heading), np.zeros_like(heading)], axis=-1)
    left = np.stack([-np.sin(heading), np.cos(heading), np.zeros_like(heading)], axis=-1)
    return f, left


def body_points(m: MotionChannels, height: float) -> np.ndarray:
    """(T, 20, 3) float64 body points (COCO-17 then neck, pelvis, head centre), metres."""
    H = height
    f, left = _frame(m.heading)
    up = np.array([0.0, 0.0, 1.0])
    loc = np.broadcast_to(_LOCAL * H, (len(m.root), *_LOCAL.shape)).copy()  # (T,17,3)
    s, ph = m.stride, m.phase
    swing = np.sin(ph) * s
    # legs: knees and ankles swing forward/back in antiphase; the swinging foot lifts
    loc[:, 13, 0] += 0.07 * H * swing
    loc[:, 15, 0] += 0.14 * H * swing
    loc[:, 14, 0] -= 0.07 * H * swing
    loc[:, 16, 0] -= 0.14 * H * swing
    loc[:, 15, 2] += 0.03 * H * s * np.clip(np.cos(ph), 0, None)
    loc[:, 16, 2] += 0.03 * H * s * np.clip(-np.cos(ph), 0, None)
    # arms swing opposite to the legs
    loc[:, 7, 0] -= 0.04 * H * swing
    loc[:, 9, 0] -= 0.09 * H * swing
    loc[:, 8, 0] += 0.04 * H * swing
    loc[:, 10, 0] += 0.09 * H * swing
    # lean forward while reaching
    lean = np.maximum(m.reach, 0.0)
    loc[:, _UPPER_BODY, 0] += (0.09 * H * lean)[:, None]
    loc[:, _UPPER_BODY, 2] -= (0.04 * H * lean)[:, None]
    pts = (m.root[:, None, :] + loc[..., 0:1] * f[:, None, :] + loc[..., 1:2] * left[:, None, :]
           + loc[..., 2:3] * up)
    _right_arm(pts, m, f, left, H)
    neck = (pts[:, 5] + pts[:, 6]) / 2.0
    pelvis = (pts[:, 11] + pts[:, 12]) / 2.0
    head = (pts[:, 3] + pts[:, 4]) / 2.0 + 0.01 * H * f
    return np.concatenate([pts, neck[:, None], pelvis[:, None], head[:, None]], axis=1)


def _right_arm(pts: np.ndarray, m: MotionChannels, f: np.ndarray, left: np.ndarray, H: float) -> None:
    """Place the right wrist (rest, carry or reach) and solve the elbow in place."""
    shoulder = pts[:, 6]
    carry_wrist = shoulder + 0.2 * H * f - 0.06 * H * left - np.array([0.0, 0.0, 0.2 * H])
    base = np.where(m.carry[:, None], carry_wrist, pts[:, 10])
    w = np.clip(m.reach, 0.0, 1.0)[:, None]
    wrist = (1.0 - w) * base + w * m.target
    l1, l2 = UPPER_ARM * H, FOREARM * H
    d_vec = wrist - shoulder
    d = np.linalg.norm(d_vec, axis=1, keepdims=True)
    u = d_vec / np.maximum(d, 1e-9)
    dc = np.clip(d, 1e-6, l1 + l2 - 1e-6)
    a = (l1**2 - l2**2 + dc**2) / (2.0 * dc)
    h = np.sqrt(np.clip(l1**2 - a**2, 0.0, None))
    pole = np.array([0.0, 0.0, -1.0]) - 0.6 * left - 0.3 * f
    pole = pole - np.sum(pole * u, axis=1, keepdims=True) * u
    pole /= np.maximum(np.linalg.norm(pole, axis=1, keepdims=True), 1e-9)
    elbow = shoulder + a * u + h * pole
    # beyond arm's length the arm is straight and the wrist still reaches the target
    pts[:, 8] = elbow
    pts[:, 10] = wrist
