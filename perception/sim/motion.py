"""Frame-by-frame motion of one agent, built by appending segments (walk, stand, reach).

:class:`AgentMotion` is the planner's pen: each call appends frames to the agent's
motion channels and returns the frame numbers of interest (e.g. the grasp instant of
a reach). Timing constants are at 30 frames per second.
"""

from __future__ import annotations

import logging

import numpy as np

from perception.sim.skeleton import MotionChannels

log = logging.getLogger(__name__)

__all__ = ["REACH_DOWN", "REACH_UP", "WALK_SPEED", "AgentMotion"]

WALK_SPEED = 0.042  # metres per frame (1.26 m/s at 30 fps)
STRIDE_CYCLE = 1.3  # metres per gait cycle
REACH_UP, REACH_DOWN = 16, 14  # frames to extend and to retract the arm


class AgentMotion:
    """Growing motion channels of one agent (see :class:`MotionChannels`)."""

    def __init__(self, xy: tuple[float, float], heading: float = np.pi / 2) -> None:
        self._root: list[np.ndarray] = []
        self._heading: list[np.ndarray] = []
        self._phase: list[np.ndarray] = []
        self._stride: list[np.ndarray] = []
        self._reach: list[np.ndarray] = []
        self._target: list[np.ndarray] = []
        self._carry: list[np.ndarray] = []
        self.xy = (float(xy[0]), float(xy[1]))
        self.heading = float(heading)
        self.phase = 0.0
        self.carrying = False
        self.frame = 0

    def _append(self, root: np.ndarray, heading: np.ndarray, phase: np.ndarray, stride: np.ndarray,
                reach: np.ndarray, target: np.ndarray) -> None:
        n = len(root)
        self._root.append(root)
        self._heading.append(heading)
        self._phase.append(phase)
        self._stride.append(stride)
        self._reach.append(reach)
        self._target.append(target)
        self._carry.append(np.full(n, self.carrying))
        self.frame += n

    def stand(self, n: int, face: tuple[float, float] | None = None) -> None:
        """Stand still for n frames, optionally turning to face a floor point."""
        if n <= 0:
            return
        if face is not None:
            self.heading = float(np.arctan2(face[1] - self.xy[1], face[0] - self.xy[0]))
        root = np.tile([self.xy[0], self.xy[1], 0.0], (n, 1))
        self._append(root, np.full(n, self.heading), np.full(n, self.phase), np.zeros(n),
                     np.zeros(n), np.zeros((n, 3)))

    def walk(self, waypoints: list[tuple[float, float]]) -> None:
        """Walk at constant speed through the waypoints (the current point excluded)."""
        pts = np.array([self.xy, *waypoints], dtype=np.float64)
        seg = np.diff(pts, axis=0)
        seg_len = np.linalg.norm(seg, axis=1)
        total = float(seg_len.sum())
        n = int(np.ceil(total / WALK_SPEED))
        if n == 0:
            return
        cum = np.concatenate([[0.0], np.cumsum(seg_len)])
        s = np.linspace(0.0, total, n + 1)[1:]
        x = np.interp(s, cum, pts[:, 0])
        y = np.interp(s, cum, pts[:, 1])
        idx = np.clip(np.searchsorted(cum, s, side="left") - 1, 0, len(seg) - 1)
        heading = np.arctan2(seg[idx, 1], seg[idx, 0])
        phase = self.phase + 2.0 * np.pi * s / STRIDE_CYCLE
        # ease the gait in and out over the first and last 6 frames
        ramp = np.minimum(1.0, np.minimum(np.arange(1, n + 1), np.arange(n, 0, -1)) / 6.0)
        root = np.stack([x, y, np.zeros(n)], axis=1)
        self._append(root, heading, phase, ramp, np.zeros(n), np.zeros((n, 3)))
        self.xy = (float(x[-1]), float(y[-1]))
        self.heading = float(heading[-1])
        self.phase = float(phase[-1])

    def walk_frames(self, waypoints: list[tuple[float, float]]) -> int:
        """Frames :meth:`walk` would take for these waypoints."""
        pts = np.array([self.xy, *waypoints], dtype=np.float64)
        return int(np.ceil(float(np.linalg.norm(np.diff(pts, axis=0), axis=1).sum()) / WALK_SPEED))

    def reach(self, target: np.ndarray, hold: int = 0, carry_after: bool | None = None) -> tuple[int, int]:
        """Extend the right hand to ``target`` (3,), hold, retract.

        Returns ``(start, peak)``: the frame the arm starts moving and the first frame
        at full extension (when a grasp or release happens). ``carry_after`` switches
        the carry flag at the peak.
        """
        self.stand(0, None)
        self.heading = float(np.arctan2(target[1] - self.xy[1], target[0] - self.xy[0]))
        start = self.frame
        up = 0.5 - 0.5 * np.cos(np.linspace(0.0, np.pi, REACH_UP + 1)[1:])
        self._reach_segment(up, target)
        peak = self.frame - 1
        if carry_after is not None:
            self.carrying = carry_after
        self._reach_segment(np.ones(hold), target)
        down = 0.5 + 0.5 * np.cos(np.linspace(0.0, np.pi, REACH_DOWN + 1)[1:])
        self._reach_segment(down, target)
        return start, peak

    def _reach_segment(self, w: np.ndarray, target: np.ndarray) -> None:
        n = len(w)
        if n == 0:
            return
        root = np.tile([self.xy[0], self.xy[1], 0.0], (n, 1))
        self._append(root, np.full(n, self.heading), np.full(n, self.phase), np.zeros(n), w,
                     np.tile(np.asarray(target, float), (n, 1)))

    def channels(self, length: int) -> MotionChannels:
        """The channels padded (standing still) or cut to ``length`` frames."""
        if self.frame < length:
            self.stand(length - self.frame)
        cat = {k: np.concatenate(getattr(self, "_" + k))[:length] if getattr(self, "_" + k)
               else np.zeros((0,)) for k in ("root", "heading", "phase", "stride", "reach", "target", "carry")}
        return MotionChannels(root=cat["root"], heading=cat["heading"], phase=cat["phase"],
                              stride=cat["stride"], reach=cat["reach"], target=cat["target"],
                              carry=cat["carry"].astype(bool))
