"""COCO results JSON (object detections, RetinaNet/Detectron style): export and import.

One file per view: a JSON list of ``{"image_id", "category_id", "bbox": [x, y, w, h],
"score"}`` as in the COCO results format, plus two optional keys the simulator writes
and any user file may carry: ``"attributes"`` (``{"colour": {...}, "material": {...}}``
probabilities, and ``"content": {"full": p, "empty": q}`` on detections with a state
reading; files without it read as no reading) and ``"feature_row"`` (row of the ``(N, D)`` float32 array in the sidecar
``<file stem>.features.npy``). ``image_id`` is the 0-based frame index (an integer, or
a file name whose digits give it, e.g. ``"000123.png"``).
"""

from __future__ import annotations

import logging
import re
from pathlib import Path
from typing import Any

import numpy as np

from kb.errors import PerceptionInputError
from perception.sim.formats.fileio import (
    atomic_write_text,
    dumps_lines,
    load_json,
    load_npy,
    save_npy,
)
from perception.sim.tables import CONTENTS, LABELS, ObjectTable, sort_by_frame
from perception.sim.world import COLOURS, MATERIALS

log = logging.getLogger(__name__)

__all__ = ["CATEGORY_IDS", "features_path", "frame_of_image_id", "read_coco_results", "write_coco_results"]

#: COCO category ids of our labels ("box" is not a COCO class: 1001).
CATEGORY_IDS: dict[str, int] = {"person": 1, "cup": 47, "bowl": 51, "sports ball": 37, "box": 1001}
_LABEL_OF_ID = {v: k for k, v in CATEGORY_IDS.items()}


def features_path(path: str | Path) -> Path:
    p = Path(path)
    return p.with_name(p.stem + ".features.npy")


def frame_of_image_id(image_id: Any, where: str) -> int:
    """0-based frame index of a COCO/AlphaPose ``image_id`` (int or file name with digits)."""
    if isinstance(image_id, bool):
        image_id = None
    if isinstance(image_id, int) and image_id >= 0:
        return image_id
    if isinstance(image_id, str):
        digits = re.findall(r"\d+", Path(image_id).stem)
        if digits:
            return int(digits[-1])
    msg = f"{where}.image_id: found {image_id!r}; expected a frame index or a file name like '000123.png'"
    raise PerceptionInputError(msg)


def write_coco_results(path: str | Path, table: ObjectTable) -> None:
    """Write one view's object detections (and the features sidecar)."""
    # rounding in float64 gives the same decimals as round(float(v)) for these values
    # (they were rounded to this precision when generated), and is vectorised
    frames = table.frame.tolist()
    cats = [CATEGORY_IDS[LABELS[k]] for k in table.label.tolist()]
    boxes = np.round(table.box.astype(np.float64), 2).tolist()
    scores = np.round(table.score.astype(np.float64), 4).tolist()
    colours = np.round(table.colour.astype(np.float64), 4).tolist()
    materials = np.round(table.material.astype(np.float64), 4).tolist()
    content = table.contents()
    has_state = content.any(axis=1).tolist()
    states = np.round(content.astype(np.float64), 4).tolist()
    items = [{
        "image_id": frames[i],
        "category_id": cats[i],
        "bbox": boxes[i],
        "score": scores[i],
        "attributes": {"colour": dict(zip(COLOURS, colours[i], strict=True)),
                       "material": dict(zip(MATERIALS, materials[i], strict=True)),
                       **({"content": dict(zip(CONTENTS, states[i], strict=True))} if has_state[i] else {})},
        "feature_row": i,
    } for i in range(len(table))]
    atomic_write_text(path, dumps_lines(items))
    save_npy(features_path(path), table.feature.astype(np.float32))


def _probs(entry: dict[str, Any], key: str, names: tuple[str, ...], where: str) -> list[float]:
    attrs = entry.get("attributes") or {}
    d = attrs.get(key)
    if d is None:
        return [0.0] * len(names)
    if not isinstance(d, dict) or any(k not in names for k in d):
        msg = f"{where}.attributes.{key}: found {d!r}; expected probabilities over {list(names)}"
        raise PerceptionInputError(msg)
    return [float(d.get(n, 0.0)) for n in names]


def read_coco_results(path: str | Path, view: int = 0) -> ObjectTable:
    """Read a COCO results file (ours or a user's) as an :class:`ObjectTable`.

    Categories other than :data:`CATEGORY_IDS` are skipped (logged); missing attributes
    (``content`` included: files written before it existed) read as zeros, a missing feature sidecar as zero-width features.
    """
    data = load_json(path)
    if not isinstance(data, list):
        msg = f"{path}: expected a JSON list of detections (COCO results format), found {type(data).__name__}"
        raise PerceptionInputError(msg)
    feats = load_npy(features_path(path)) if features_path(path).exists() else None
    cols: dict[str, list[Any]] = {k: [] for k in ("frame", "box", "score", "label", "colour", "material", "content",
                                                   "row")}
    skipped = 0
    for i, e in enumerate(data):
        where = f"{path}: [{i}]"
        if not isinstance(e, dict) or not {"image_id", "category_id", "bbox", "score"} <= set(e):
            msg = f"{where}: expected keys image_id, category_id, bbox, score; found {sorted(e) if isinstance(e, dict) else e!r}"
            raise PerceptionInputError(msg)
        label = _LABEL_OF_ID.get(e["category_id"])
        if label is None:
            skipped += 1
            continue
        bbox = e["bbox"]
        if not (isinstance(bbox, list) and len(bbox) == 4):
            msg = f"{where}.bbox: found {bbox!r}; expected [x, y, w, h]"
            raise PerceptionInputError(msg)
        cols["frame"].append(frame_of_image_id(e["image_id"], where))
        cols["box"].append([float(v) for v in bbox])
        cols["score"].append(float(e["score"]))
        cols["label"].append(LABELS.index(label))
        cols["colour"].append(_probs(e, "colour", COLOURS, where))
        cols["material"].append(_probs(e, "material", MATERIALS, where))
        cols["content"].append(_probs(e, "content", CONTENTS, where))
        cols["row"].append(int(e.get("feature_row", -1)))
    if skipped:
        log.info("%s: skipped %d detections of other categories", path, skipped)
    return _table(cols, feats, view, path)


def _table(cols: dict[str, list[Any]], feats: np.ndarray | None, view: int, path: str | Path) -> ObjectTable:
    n = len(cols["frame"])
    rows = np.asarray(cols["row"], dtype=np.int64)
    if feats is not None and n and (rows.min() < 0 or rows.max() >= len(feats)):
        msg = f"{path}: feature_row out of range for {features_path(path)} with {len(feats)} rows"
        raise PerceptionInputError(msg)
    feature = feats[rows].astype(np.float32) if feats is not None and n else np.zeros((n, 0), np.float32)
    arrays = {
        "frame": np.asarray(cols["frame"], dtype=np.int32),
        "box": np.asarray(cols["box"], dtype=np.float32).reshape(n, 4),
        "score": np.asarray(cols["score"], dtype=np.float32),
        "label": np.asarray(cols["label"], dtype=np.int8),
        "colour": np.asarray(cols["colour"], dtype=np.float32).reshape(n, 4),
        "material": np.asarray(cols["material"], dtype=np.float32).reshape(n, 3),
        "feature": feature,
        "truth": np.full(n, -1, np.int32),
        "content": np.asarray(cols["content"], dtype=np.float32).reshape(n, len(CONTENTS)),
    }
    order_ok = n == 0 or bool(np.all(np.diff(arrays["frame"]) >= 0))
    if not order_ok:
        arrays = sort_by_frame(arrays)
    return ObjectTable(view=view, **arrays)
