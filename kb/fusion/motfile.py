"""MOTChallenge text files: read detections or tracks, write tracks atomically.

One line per box: ``frame, id, left, top, width, height, score, x, y, z`` with 1-based
frames (MOTChallenge convention). In memory, frames are 0-based, like
:class:`perception.records.Detection`. Reading (and its checks and messages) is the project's
one MOTChallenge parser, :mod:`perception.motchallenge`; :func:`write_mot` writes 1-based.
"""

from __future__ import annotations

import logging
import os
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from perception.fileio import atomic_write_text
from perception.motchallenge import read_mot_table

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


def read_mot(path: str | os.PathLike[str]) -> MotBoxes:
    """Read a MOTChallenge ``det.txt`` / ``gt.txt`` / tracks file, rows sorted by frame (stable).

    Parsing and checks are :func:`perception.motchallenge.read_mot_table`'s (6 to 10 columns,
    a missing score reads as 1; any score is accepted: the tracker rescales them).

    Raises
    ------
    PerceptionInputError
        If the file cannot be read or a row is malformed (message names FILE:LINE: FIELD).
    """
    table = read_mot_table(Path(path))
    order = np.argsort(table.frame, kind="stable")
    log.debug("read %d boxes from %s", len(table), path)
    return MotBoxes(
        frame=table.frame[order],
        ident=table.ident[order],
        box=table.box[order],
        score=table.score[order],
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
