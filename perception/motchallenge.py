"""The MOTChallenge text format: the one parser of ``det.txt``, ``gt.txt`` and tracks files.

Every reader of MOTChallenge text in the project goes through :func:`read_mot_table`: the
single-view tracker's input (:func:`kb.fusion.motfile.read_mot`), users' detection files
(:func:`perception.detection_files.read_mot_file`) and the simulator's exports read back
(:func:`perception.sim.formats.mot.read_mot`). Each turns the table into its own records.

A row is ``frame, id, left, top, width, height[, score[, c8[, c9[, c10]]]]``, comma-separated,
spaces around values allowed, blank lines skipped:

======  ==========================================================================
column  meaning, check
======  ==========================================================================
frame   1-based frame (MOTChallenge convention): an integer >= 1; stored 0-based
id      identity, -1 for detections: an integer
x, y    left, top of the box (pixels): finite numbers
w, h    width, height (pixels): finite numbers >= 0
score   detection score, or the evaluation flag of ``gt.txt``; 1 when absent
c8-c10  det files: world x, y, z (-1); MOT16+ ``gt.txt``: class, visibility;
        the simulator's ``gt.txt``: class, visibility, reason; -1 when absent
======  ==========================================================================

A row that breaks a check raises :class:`kb.errors.PerceptionInputError` with
``FILE:LINE: FIELD: found VALUE; expected WHAT``, e.g.
``view0/det.txt:3: w: found 'abc'; expected a number``. Whether a score must lie in [0, 1]
is the caller's rule (``scores=(0, 1)``; the tracker takes any score); other formats' readers
build the same form of message with :func:`row_error`.

>>> import tempfile, pathlib
>>> path = pathlib.Path(tempfile.mkdtemp()) / "det.txt"
>>> _ = path.write_text("1,-1,10,20,5,8,0.9,-1,-1,-1\\n2, 3, 11, 21, 5, 8\\n")
>>> table = read_mot_table(path)
>>> table.frame.tolist(), table.ident.tolist(), table.score.tolist(), table.line.tolist()
([0, 1], [-1, 3], [0.9, 1.0], [1, 2])
>>> _ = path.write_text("1,-1,10,20,5,8,0.9\\n0,-1,10,20,5,8,0.9\\n")
>>> read_mot_table(path)
Traceback (most recent call last):
...
kb.errors.PerceptionInputError: ...det.txt:2: frame: found '0'; expected an integer >= 1 (MOTChallenge frames start at 1)
"""

from __future__ import annotations

import logging
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from kb.errors import PerceptionInputError

log = logging.getLogger(__name__)

__all__ = ["FIELDS", "MotTable", "read_mot_table", "row_error"]

#: Column names used in error messages, in file order.
FIELDS = ("frame", "id", "x", "y", "w", "h", "score", "column 8", "column 9", "column 10")
MIN_COLUMNS, MAX_COLUMNS = 6, 10
_HEAD = "frame,id,x,y,w,h[,score,...]"


@dataclass(frozen=True, slots=True)
class MotTable:
    """The rows of one MOTChallenge text file, in file order.

    Attributes
    ----------
    path : pathlib.Path
        The file read.
    line : numpy.ndarray
        (N,) int64 1-based line number of each row (for callers' own messages).
    frame : numpy.ndarray
        (N,) int64 0-based frame index (the file's frame minus 1).
    ident : numpy.ndarray
        (N,) int64 identity (-1 for detections).
    box : numpy.ndarray
        (N, 4) float64 ``(left, top, width, height)``, pixels.
    score : numpy.ndarray
        (N,) float64 seventh column (score or evaluation flag), 1.0 where absent.
    extra : numpy.ndarray
        (N, 3) float64 columns 8 to 10, -1.0 where absent.
    """

    path: Path
    line: np.ndarray
    frame: np.ndarray
    ident: np.ndarray
    box: np.ndarray
    score: np.ndarray
    extra: np.ndarray

    def __len__(self) -> int:
        return len(self.frame)


def row_error(path: Path, line: int, field: str, found: object, expected: str) -> PerceptionInputError:
    """The error of one bad field: ``FILE:LINE: FIELD: found VALUE; expected WHAT``."""
    text = repr(found)
    text = text if len(text) <= 60 else text[:57] + "..."
    return PerceptionInputError(f"{path}:{line}: {field}: found {text}; expected {expected}")


def _read_text(path: Path) -> str:
    try:
        return path.read_text(encoding="utf-8-sig")  # a byte-order mark, if any, is not part of row 1
    except OSError as err:
        msg = f"{path}: cannot read: {err.strerror}; expected a MOTChallenge text file ({_HEAD})"
        raise PerceptionInputError(msg) from err
    except UnicodeDecodeError as err:
        msg = f"{path}: not UTF-8 text ({err.reason}); expected a MOTChallenge text file ({_HEAD})"
        raise PerceptionInputError(msg) from err


def _parse_row(path: Path, n: int, text: str, scores: tuple[float, float] | None) -> list[float]:
    """The checked values of one row (``MIN_COLUMNS`` to ``MAX_COLUMNS`` of them)."""
    parts = [p.strip() for p in text.split(",")]
    if not MIN_COLUMNS <= len(parts) <= MAX_COLUMNS:
        raise row_error(path, n, "row", text.strip(),
                        f"{MIN_COLUMNS} to {MAX_COLUMNS} comma-separated columns {_HEAD} (found {len(parts)})")
    values = []
    for field, part in zip(FIELDS, parts, strict=False):
        try:
            v = float(part)
        except ValueError:
            raise row_error(path, n, field, part, "a number") from None
        if not math.isfinite(v):
            raise row_error(path, n, field, part, "a finite number")
        values.append(v)
    if values[0] < 1 or values[0] != int(values[0]):
        raise row_error(path, n, "frame", parts[0], "an integer >= 1 (MOTChallenge frames start at 1)")
    if values[1] != int(values[1]):
        raise row_error(path, n, "id", parts[1], "an integer (-1 for detections)")
    for k in (4, 5):
        if values[k] < 0:
            raise row_error(path, n, FIELDS[k], parts[k], "a width/height >= 0")
    if scores is not None and len(values) > 6 and not scores[0] <= values[6] <= scores[1]:
        raise row_error(path, n, "score", parts[6], f"a detection score in [{scores[0]:g}, {scores[1]:g}]")
    return values + [1.0] * (7 - len(values)) + [-1.0] * (MAX_COLUMNS - max(7, len(values)))


def read_mot_table(path: str | Path, scores: tuple[float, float] | None = None) -> MotTable:
    """Read and check every row of a MOTChallenge text file (see the module docstring);
    with ``scores`` ``(lo, hi)``, a score column outside that range is refused too.

    Raises
    ------
    PerceptionInputError
        If the file cannot be read or a row is malformed (the message names FILE:LINE:FIELD,
        what was found and what was expected).
    """
    p = Path(path)
    lines, rows = [], []
    for n, text in enumerate(_read_text(p).splitlines(), 1):
        if text.strip():
            rows.append(_parse_row(p, n, text, scores))
            lines.append(n)
    a = np.asarray(rows, dtype=np.float64).reshape(-1, MAX_COLUMNS)
    log.debug("read %d MOTChallenge rows from %s", len(a), p)
    return MotTable(path=p, line=np.asarray(lines, dtype=np.int64), frame=a[:, 0].astype(np.int64) - 1,
                    ident=a[:, 1].astype(np.int64), box=a[:, 2:6].copy(), score=a[:, 6].copy(),
                    extra=a[:, 7:10].copy())  # fmt: skip
