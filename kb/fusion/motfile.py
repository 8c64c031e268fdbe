"""MOTChallenge text files: read detections or tracks, write tracks atomically.

One line per box: ``frame, id, left, top, width, height, score, x, y, z`` with 1-based
frames (MOTChallenge convention). In memory, frames are 0-based, like
:class:`perception.records.Detection`; the conversion happens here and nowhere else.
"""

from __future__ import annotations

import logging
import os
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from kb.errors import PerceptionInputError
from perception.fileio import atomic_write_text

log = logging.getLogger(__name__)

__all__ = ["MotBoxes", "read_mot", "write_mot"]


@dataclass(frozen=True, slots=True)
class MotBoxes:
    """Boxes of one MOTChallenge file, sorted by frame.

    Attributes
    ----------
    frame : numpy.ndarray
        (K,) int64, 0-based frame index.
    ident : numpy.ndarray
        (K,) int64 identity (-1 for detections).
    box : numpy.ndarray
        (K, 4) float64 ``(left, top, width, height)`` in pixels.
    score : numpy.ndarray
        (K,) float64 confidence.
    """

    frame: np.ndarray
    ident: np.ndarray
    box: np.ndarray
    score: np.ndarray

    @property
    def n_frames(self) -> int:
        """Number of frames up to the last one that holds a box."""
        return int(self.frame.max()) + 1 if len(self.frame) else 0


def _parse(path: Path) -> np.ndarray:
    rows: list[list[float]] = []
    with path.open(encoding="utf-8") as handle:
        for lineno, line in enumerate(handle, start=1):
            text = line.strip()
            if not text:
                continue
            fields = text.replace(" ", "").split(",")
            try:
                values = [float(v) for v in fields[:7]]
            except ValueError as err:
                msg = f"{path}:{lineno}: not a number in {text!r}; expected frame,id,x,y,w,h,score,..."
                raise PerceptionInputError(msg) from err
            if len(values) < 6:
                msg = f"{path}:{lineno}: {len(values)} fields; expected at least frame,id,x,y,w,h"
                raise PerceptionInputError(msg)
            if values[0] < 1 or values[0] != int(values[0]):
                msg = f"{path}:{lineno}: frame {fields[0]!r}; expected an integer >= 1 (1-based)"
                raise PerceptionInputError(msg)
            rows.append(values + [1.0] * (7 - len(values)))
    return np.array(rows, dtype=np.float64).reshape(-1, 7)


def read_mot(path: str | os.PathLike[str]) -> MotBoxes:
    """Read a MOTChallenge ``det.txt`` / ``gt.txt`` / tracks file.

    Raises
    ------
    PerceptionInputError
        If the file is missing or a line is malformed (message names FILE:LINE).
    """
    path = Path(path)
    if not path.is_file():
        msg = (
            f"{path}: no such file; expected a MOTChallenge text file (frame,id,x,y,w,h,score,...)"
        )
        raise PerceptionInputError(msg)
    data = _parse(path)
    order = np.argsort(data[:, 0], kind="stable")
    data = data[order]
    log.debug("read %d boxes from %s", len(data), path)
    return MotBoxes(
        frame=data[:, 0].astype(np.int64) - 1,
        ident=data[:, 1].astype(np.int64),
        box=data[:, 2:6].copy(),
        score=data[:, 6].copy(),
    )


def write_mot(path: str | os.PathLike[str], boxes: MotBoxes) -> None:
    """Write tracks as MOTChallenge lines (1-based frames), atomically (temp file + rename)."""
    path = Path(path)
    order = np.lexsort((boxes.ident, boxes.frame))
    lines = [
        f"{boxes.frame[i] + 1},{boxes.ident[i]},{b[0]:.2f},{b[1]:.2f},{b[2]:.2f},{b[3]:.2f},"
        f"{boxes.score[i]:.4g},-1,-1,-1\n"
        for i, b in zip(order, boxes.box[order], strict=True)
    ]
    atomic_write_text(path, "".join(lines))
