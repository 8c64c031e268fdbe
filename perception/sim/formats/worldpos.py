"""Per-frame world positions of every entity (``world.txt``) and 3D skeletons (``skeletons.npy``).

``world.txt`` rows: ``frame, id, x, y, z`` (frames 1-based as in MOTChallenge, ids as in
``gt.txt``, metres with 4 decimals): the pelvis of each agent and the bottom centre of each
object, at every frame (also out of every view, e.g. carried in the corridor).
``skeletons.npy`` is (T, A, 17, 3) float32 COCO-17 keypoints in world metres.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from kb.errors import PerceptionInputError
from perception.sim.formats.fileio import atomic_write_text

log = logging.getLogger(__name__)

__all__ = ["WorldRows", "read_world_positions", "world_rows", "write_world_positions"]


@dataclass(frozen=True, slots=True)
class WorldRows:
    """``frame`` (N,) int 0-based, ``ids`` (N,) int, ``xyz`` (N, 3) float64 metres."""

    frame: np.ndarray
    ids: np.ndarray
    xyz: np.ndarray


def world_rows(scene: Any) -> WorldRows:
    """Rows of a scene, frame-major, agents then objects, positions rounded to 0.1 mm."""
    from perception.sim.api import track_id

    tl, w = scene.timeline, scene.world
    T, A, n_obj = tl.n_frames, len(w.agents), len(w.objects)
    ids = np.array([track_id(w, "agent", a) for a in range(A)] + [track_id(w, "object", o) for o in range(n_obj)])
    xyz = np.concatenate([tl.body[:, :, 18, :], tl.obj_pos], axis=1).astype(np.float64)  # (T, A + n_obj, 3)
    return WorldRows(frame=np.repeat(np.arange(T), A + n_obj), ids=np.tile(ids, T),
                     xyz=np.round(xyz.reshape(-1, 3), 4))


def write_world_positions(path: str | Path, rows: WorldRows) -> None:
    lines = [f"{f + 1},{i},{p[0]:.4f},{p[1]:.4f},{p[2]:.4f}\n" for f, i, p in zip(rows.frame, rows.ids, rows.xyz, strict=True)]
    atomic_write_text(path, "".join(lines))


def read_world_positions(path: str | Path) -> WorldRows:
    p = Path(path)
    try:
        a = np.loadtxt(p, delimiter=",", ndmin=2)
    except (OSError, ValueError) as err:
        msg = f"{p}: expected rows 'frame,id,x,y,z' of numbers: {err}"
        raise PerceptionInputError(msg) from err
    if a.size and a.shape[1] != 5:
        msg = f"{p}: found {a.shape[1]} columns; expected 5 (frame, id, x, y, z)"
        raise PerceptionInputError(msg)
    a = a.reshape(-1, 5)
    return WorldRows(frame=a[:, 0].astype(np.int64) - 1, ids=a[:, 1].astype(np.int64), xyz=a[:, 2:5].copy())
