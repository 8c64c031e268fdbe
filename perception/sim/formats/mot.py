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

from kb.errors import PerceptionInputError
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
    """Read a ``gt.txt`` or ``det.txt`` (7 to 10 columns); errors name the line."""
    p = Path(path)
    try:
        text = p.read_text(encoding="utf-8")
    except OSError as err:
        msg = f"{p}: cannot read: {err.strerror}"
        raise PerceptionInputError(msg) from err
    vals = []
    for n, line in enumerate(text.splitlines(), 1):
        if not line.strip():
            continue
        parts = line.split(",")
        try:
            row = [float(x) for x in parts]
        except ValueError as err:
            msg = f"{p}:{n}: found {line!r}; expected comma-separated numbers frame,id,x,y,w,h,score,..."
            raise PerceptionInputError(msg) from err
        if not 7 <= len(row) <= 10:
            msg = f"{p}:{n}: found {len(row)} columns; expected 7 to 10 (MOTChallenge)"
            raise PerceptionInputError(msg)
        if row[0] < 1:
            msg = f"{p}:{n}: frame {row[0]:g}; MOTChallenge frames start at 1"
            raise PerceptionInputError(msg)
        vals.append(row + [-1.0] * (10 - len(row)))
    a = np.asarray(vals, dtype=np.float64).reshape(-1, 10)
    # gt.txt (9 columns: class, visibility) vs det.txt (x, y, z = -1)
    return MotRows(frame=a[:, 0].astype(np.int64) - 1, ids=a[:, 1].astype(np.int64), box=a[:, 2:6].copy(),
                   conf=a[:, 6].copy(), cls=a[:, 7].astype(np.int64), vis=a[:, 8].copy(),
                   reason=a[:, 9].astype(np.int64))
