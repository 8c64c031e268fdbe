"""MOTChallenge text files: ``gt.txt`` (ground truth) and ``det.txt`` (detections).

Rows are comma-separated, frames 1-based as in MOTChallenge (our records are 0-based):

- ``gt.txt``: ``frame, id, x, y, w, h, flag, class, visibility, reason``. ``flag`` is 1 for
  rows to evaluate, 0 for objects inside a closed container (kept for completeness); classes
  are ``LABELS`` index + 1 (1 person, 2 cup, 3 bowl/cup noodle, 4 box, 5 sports ball);
  visibility is the visible fraction in [0, 1]; the tenth column (which MOTChallenge tools
  read as unused) is the :data:`perception.sim.groundtruth.REASONS` index.
- ``det.txt``: ``frame, -1, x, y, w, h, score, -1, -1, -1``.

Ids are global across views (:func:`perception.sim.api.track_id`): agents 1.., objects 101...
"""

from __future__ import annotations

import logging
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from perception.motchallenge import read_mot_table
from perception.sim.formats.fileio import atomic_write_text

log = logging.getLogger(__name__)

__all__ = ["MotRows", "read_mot", "write_mot_det", "write_mot_gt"]


@dataclass(frozen=True, slots=True)
class MotRows:
    """Rows of a MOTChallenge file: ``frame`` (N,) int 0-based, ``ids`` (N,) int,
    ``box`` (N, 4) float64, ``conf`` (N,) float64 (score or flag), ``cls`` (N,) int,
    ``vis`` (N,) float64 (-1 where absent), ``reason`` (N,) int (-1 where absent)."""

    frame: np.ndarray
    ids: np.ndarray
    box: np.ndarray
    conf: np.ndarray
    cls: np.ndarray
    vis: np.ndarray
    reason: np.ndarray

    def __len__(self) -> int:
        return len(self.frame)


def write_mot_gt(path: str | Path, rows: MotRows) -> None:
    lines = [f"{f + 1},{i},{b[0]:.2f},{b[1]:.2f},{b[2]:.2f},{b[3]:.2f},{int(c)},{k},{v:.4f},{r}"
             for f, i, b, c, k, v, r in zip(rows.frame, rows.ids, rows.box, rows.conf, rows.cls, rows.vis, rows.reason,
                                            strict=True)]
    atomic_write_text(path, "".join(line + "\n" for line in lines))


def write_mot_det(path: str | Path, rows: MotRows) -> None:
    lines = [f"{f + 1},-1,{b[0]:.2f},{b[1]:.2f},{b[2]:.2f},{b[3]:.2f},{c:.4f},-1,-1,-1"
             for f, b, c in zip(rows.frame, rows.box, rows.conf, strict=True)]
    atomic_write_text(path, "".join(line + "\n" for line in lines))


def read_mot(path: str | Path) -> MotRows:
    """Read a ``gt.txt`` or ``det.txt``; parsing, checks and messages (FILE:LINE: FIELD) are
    :func:`perception.motchallenge.read_mot_table`'s. Columns 8-10 read as class,
    visibility and reason (-1 where absent)."""
    t = read_mot_table(path)
    return MotRows(frame=t.frame, ids=t.ident, box=t.box, conf=t.score, cls=t.extra[:, 0].astype(np.int64),
                   vis=t.extra[:, 1].copy(), reason=t.extra[:, 2].astype(np.int64))
