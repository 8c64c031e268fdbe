"""Atomic file writing and deterministic JSON for every exporter.

Outputs are written to a temporary file in the target folder and renamed into place,
so a crash never leaves a half-written file. JSON lists are written one element per
line with sorted keys, so files are byte-identical for equal data and diff well.
"""

from __future__ import annotations

import json
import logging
from pathlib import Path
from typing import Any

import numpy as np

from kb.errors import PerceptionInputError
from perception.fileio import atomic_write_bytes, atomic_write_text

log = logging.getLogger(__name__)

__all__ = ["atomic_write_bytes", "atomic_write_text", "dumps_lines", "load_json", "load_npy", "save_npy"]


def dumps_lines(items: list[Any]) -> str:
    """A JSON list with one compact, key-sorted element per line."""
    if not items:
        return "[]\n"
    body = ",\n".join(json.dumps(x, sort_keys=True, separators=(",", ":")) for x in items)
    return "[\n" + body + "\n]\n"


def dumps(obj: Any) -> str:
    """Deterministic indented JSON for small documents."""
    return json.dumps(obj, sort_keys=True, indent=1) + "\n"


def load_json(path: str | Path) -> Any:
    """Parse a JSON file; errors name the file and the line."""
    p = Path(path)
    try:
        return json.loads(p.read_text(encoding="utf-8"))
    except OSError as err:
        msg = f"{p}: cannot read: {err.strerror}"
        raise PerceptionInputError(msg) from err
    except json.JSONDecodeError as err:
        msg = f"{p}:{err.lineno}: invalid JSON: {err.msg}"
        raise PerceptionInputError(msg) from err


def save_npy(path: str | Path, array: np.ndarray) -> None:
    """Atomic ``numpy.save`` (the bytes are fully determined by the array)."""
    import io

    buf = io.BytesIO()
    np.save(buf, np.ascontiguousarray(array), allow_pickle=False)
    atomic_write_bytes(path, buf.getvalue())


def load_npy(path: str | Path) -> np.ndarray:
    p = Path(path)
    try:
        return np.load(p, allow_pickle=False)
    except (OSError, ValueError) as err:
        msg = f"{p}: cannot read numpy array: {err}"
        raise PerceptionInputError(msg) from err
