"""Detection files of other tools, one per view, checked line by line and read as records.

Formats (the simulator's exporters write them, ``docs/simulator.md``; users' own files are
read the same way):

- **COCO results JSON** (objects; RetinaNet / Detectron style): a list of
  ``{"image_id", "category_id", "bbox": [x, y, w, h], "score"}``, optional ``"attributes"``
  (``{"colour": {"red": 0.9, ...}, ...}``) and ``"feature_row"`` into the sidecar
  ``<stem>.features.npy``. ``image_id`` is the 0-based frame (or a file name whose digits
  give it). Category ids: :data:`perception.sim.formats.coco.CATEGORY_IDS` (person 1, cup 47,
  ...); other categories are skipped (logged).
- **AlphaPose JSON** (people): a list of ``{"image_id", "keypoints": 51 numbers (COCO-17
  x, y, score), "score"}``, optional ``"box"`` and ``"feature_row"``. AlphaPose's person
  score may exceed 1; it is clipped to [0, 1].
- **MOTChallenge det.txt** (objects or people): ``frame (1-based), id, x, y, w, h, score``
  and up to three more columns (ignored), parsed by :mod:`perception.motchallenge` (the
  project's one MOTChallenge parser; a score must also lie in [0, 1] here, and reads as 1
  when the column is absent). No class column: rows of an objects file are label
  ``object``; rows of a people file are people without keypoints.

Each element (JSON) or row (text) is checked before use; an error names the file, the line,
the field, what was found and what was expected (:class:`kb.errors.PerceptionInputError`).
"""

from __future__ import annotations

import json
import logging
import math
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from kb.errors import PerceptionInputError
from perception.motchallenge import read_mot_table, row_error
from perception.records import Detection, Pose

log = logging.getLogger(__name__)

__all__ = ["ViewFiles", "read_alphapose_file", "read_coco_file", "read_mot_file", "read_view_files"]

#: Errors of every format read here take one form: ``FILE:LINE: FIELD: found ...; expected ...``.
_fail = row_error


@dataclass(frozen=True, slots=True)
class ViewFiles:
    """The detection files of one view: objects from ``coco`` or ``mot``, people from
    ``alphapose`` or ``mot_people`` (else the person boxes of the COCO file, if any)."""

    view: int
    coco: Path | None = None
    mot: Path | None = None
    alphapose: Path | None = None
    mot_people: Path | None = None


def _read_text(path: Path) -> str:
    try:
        return Path(path).read_text(encoding="utf-8")
    except OSError as err:
        raise PerceptionInputError(f"{path}: cannot read: {err.strerror}") from err
    except UnicodeDecodeError as err:
        raise PerceptionInputError(f"{path}: not UTF-8 text ({err.reason}); expected a JSON or text file") from err


def json_elements(path: Path) -> Iterator[tuple[int, Any]]:
    """(line, element) of each element of the JSON list in ``path`` (line of its first character)."""
    text = _read_text(path)
    dec = json.JSONDecoder()
    pos, line = 0, 1

    def skip(i: int) -> int:
        while i < len(text) and text[i] in " \t\r\n":
            i += 1
        return i

    def advance(to: int) -> None:
        nonlocal pos, line
        line += text.count("\n", pos, to)
        pos = to

    i = skip(0)
    if i >= len(text) or text[i] != "[":
        advance(min(i, len(text)))
        raise _fail(path, line, "top level", text[i:i + 20], "a JSON list of detections '[{...}, ...]'")
    i = skip(i + 1)
    while True:
        advance(i)
        if i < len(text) and text[i] == "]":
            return
        try:
            element, end = dec.raw_decode(text, i)
        except json.JSONDecodeError as err:
            raise PerceptionInputError(f"{path}:{err.lineno}: invalid JSON: {err.msg}") from err
        yield line, element
        i = skip(end)
        if i < len(text) and text[i] == ",":
            i = skip(i + 1)
        elif i >= len(text) or text[i] != "]":
            advance(min(i, len(text)))
            raise _fail(path, line, "list", text[i:i + 20], "',' or ']' after an element")


def _number(path: Path, line: int, field: str, value: Any, lo: float = -math.inf, hi: float = math.inf) -> float:
    if isinstance(value, bool) or not isinstance(value, int | float) or not math.isfinite(value):
        raise _fail(path, line, field, value, "a finite number")
    if not lo <= value <= hi:
        raise _fail(path, line, field, value, f"a number in [{lo:g}, {hi:g}]")
    return float(value)


def _box(path: Path, line: int, field: str, value: Any) -> tuple[float, float, float, float]:
    if not isinstance(value, list) or len(value) != 4:
        raise _fail(path, line, field, value, "[x, y, w, h] (4 numbers, pixels)")
    x, y = (_number(path, line, f"{field}[{k}]", value[k]) for k in (0, 1))
    w, h = (_number(path, line, f"{field}[{k}]", value[k], 0.0) for k in (2, 3))
    return x, y, w, h


def _frame(path: Path, line: int, value: Any) -> int:
    from perception.sim.formats.coco import frame_of_image_id

    try:
        return frame_of_image_id(value, f"{path}:{line}")
    except PerceptionInputError:
        raise _fail(path, line, "image_id", value, "a frame index >= 0 or a file name like '000123.png'") from None


def _attributes(path: Path, line: int, value: Any) -> dict[str, dict[str, float]]:
    if value is None:
        return {}
    if not isinstance(value, dict):
        raise _fail(path, line, "attributes", value, "{key: {value: probability}}")
    out = {}
    for key, probs in value.items():
        if not isinstance(probs, dict) or not all(isinstance(k, str) for k in probs):
            raise _fail(path, line, f"attributes.{key}", probs, "{value name: probability}")
        given = {k: _number(path, line, f"attributes.{key}.{k}", p, 0.0, 1.0) for k, p in probs.items()}
        if sum(given.values()) > 0:  # all zeros: no information (left out, read as uniform)
            out[str(key)] = given
    return out


class _Features:
    """Rows of the optional ``<stem>.features.npy`` sidecar of a JSON file."""

    def __init__(self, path: Path) -> None:
        from perception.sim.formats.coco import features_path
        from perception.sim.formats.fileio import load_npy

        self.path = features_path(path)
        self.array = load_npy(self.path) if self.path.exists() else None
        if self.array is not None and self.array.ndim != 2:
            raise PerceptionInputError(f"{self.path}: array of shape {self.array.shape}; expected (N, D) features")

    def row(self, path: Path, line: int, value: Any) -> np.ndarray | None:
        if self.array is None or value is None:
            return None
        n = len(self.array)
        if isinstance(value, bool) or not isinstance(value, int) or not 0 <= value < n:
            raise _fail(path, line, "feature_row", value, f"a row index in [0, {n}) of {self.path.name}")
        return self.array[value].astype(np.float32)


def _need(path: Path, line: int, element: Any, keys: tuple[str, ...], what: str) -> dict[str, Any]:
    if not isinstance(element, dict):
        raise _fail(path, line, "element", element, f"an object with {', '.join(keys)} ({what})")
    missing = [k for k in keys if k not in element]
    if missing:
        raise _fail(path, line, missing[0], "nothing", f"keys {', '.join(keys)} ({what}); found {sorted(element)}")
    return element


def read_coco_file(path: Path, view: int) -> tuple[list[Detection], list[Pose]]:
    """Object detections (every known non-person category) and person boxes of one COCO results file."""
    from perception.sim.formats.coco import CATEGORY_IDS

    label_of = {v: k for k, v in CATEGORY_IDS.items()}
    feats = _Features(path)
    objects, people, skipped = [], [], 0
    for line, e in json_elements(path):
        e = _need(path, line, e, ("image_id", "category_id", "bbox", "score"), "COCO results")
        cat = e["category_id"]
        if isinstance(cat, bool) or not isinstance(cat, int):
            raise _fail(path, line, "category_id", cat, "an integer COCO category id")
        label = label_of.get(cat)
        frame, box = _frame(path, line, e["image_id"]), _box(path, line, "bbox", e["bbox"])
        score = _number(path, line, "score", e["score"], 0.0, 1.0)
        attrs = _attributes(path, line, e.get("attributes"))
        feature = feats.row(path, line, e.get("feature_row"))
        if label is None:
            skipped += 1
        elif label == "person":
            people.append(Pose(view, frame, box, score, np.zeros((17, 3), np.float32), feature))
        else:
            objects.append(Detection(view, frame, box, score, label, attrs, feature))
    if skipped:
        log.info("%s: skipped %d detections of categories other than %s", path, skipped, sorted(CATEGORY_IDS))
    return objects, people


def read_alphapose_file(path: Path, view: int) -> list[Pose]:
    """The people of one AlphaPose results file (box from ``box``, else the keypoints' extent)."""
    feats = _Features(path)
    out = []
    for line, e in json_elements(path):
        e = _need(path, line, e, ("image_id", "keypoints", "score"), "AlphaPose results")
        kp = e["keypoints"]
        if not isinstance(kp, list) or len(kp) != 51:
            raise _fail(path, line, "keypoints", kp, "51 numbers (COCO-17 x, y, score)")
        keypoints = np.array([_number(path, line, f"keypoints[{k}]", v) for k, v in enumerate(kp)],
                             np.float32).reshape(17, 3)
        if "box" in e:
            box = _box(path, line, "box", e["box"])
        else:
            lo, hi = keypoints[:, :2].min(axis=0), keypoints[:, :2].max(axis=0)
            box = (float(lo[0]), float(lo[1]), float(hi[0] - lo[0]), float(hi[1] - lo[1]))
        score = min(1.0, _number(path, line, "score", e["score"], 0.0))
        feature = feats.row(path, line, e.get("feature_row"))
        out.append(Pose(view, _frame(path, line, e["image_id"]), box, score, keypoints, feature))
    return out


def mot_rows(path: Path) -> Iterator[tuple[int, int, tuple[float, float, float, float], float]]:
    """(line, 0-based frame, box, score) of each row of a MOTChallenge det file.

    Rows are parsed and checked by :func:`perception.motchallenge.read_mot_table`; a
    detection's score must also lie in [0, 1] (a missing score column reads as 1).
    """
    table = read_mot_table(path, scores=(0.0, 1.0))
    for n, f, box, score in zip(table.line.tolist(), table.frame.tolist(), table.box.tolist(),
                                table.score.tolist(), strict=True):
        yield n, f, (box[0], box[1], box[2], box[3]), score


def read_mot_file(path: Path, view: int, people: bool) -> list[Detection] | list[Pose]:
    """Rows of a MOTChallenge det file as object detections (label ``object``) or as people."""
    if people:
        return [Pose(view, f, box, s, np.zeros((17, 3), np.float32)) for _, f, box, s in mot_rows(path)]
    return [Detection(view, f, box, s, "object") for _, f, box, s in mot_rows(path)]


def read_view_files(files: ViewFiles) -> tuple[list[Detection], list[Pose]]:
    """Objects and people of one view from its files (see :class:`ViewFiles`)."""
    if files.coco is not None and files.mot is not None:
        raise PerceptionInputError(f"view {files.view}: both {files.coco} and {files.mot} give objects; "
                                   "expected one objects file per view (COCO results or MOT det)")
    if files.alphapose is not None and files.mot_people is not None:
        raise PerceptionInputError(f"view {files.view}: both {files.alphapose} and {files.mot_people} give "
                                   "people; expected one people file per view (AlphaPose or MOT det)")
    objects: list[Detection] = []
    people: list[Pose] = []
    if files.coco is not None:
        objects, people = read_coco_file(files.coco, files.view)
    elif files.mot is not None:
        objects = read_mot_file(files.mot, files.view, people=False)  # type: ignore[assignment]
    if files.alphapose is not None:
        people = read_alphapose_file(files.alphapose, files.view)
    elif files.mot_people is not None:
        people = read_mot_file(files.mot_people, files.view, people=True)  # type: ignore[assignment]
    log.info("view %d: %d object detections, %d people read", files.view, len(objects), len(people))
    return objects, people
