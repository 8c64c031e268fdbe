"""AlphaPose-style results JSON (people, COCO-17 keypoints): export and import.

A JSON list of ``{"image_id": "000123.png", "category_id": 1, "keypoints": [x1, y1, c1,
..., x17, y17, c17], "score", "box": [x, y, w, h]}`` (AlphaPose's ``--format`` default
output with boxes), plus the optional ``"feature_row"`` into the sidecar
``<file stem>.features.npy`` (re-id embeddings). Keypoints follow
:data:`perception.records.COCO17_KEYPOINTS`.
"""

from __future__ import annotations

import logging
from pathlib import Path
from typing import Any

import numpy as np

from kb.errors import PerceptionInputError
from perception.sim.formats.coco import features_path, frame_of_image_id
from perception.sim.formats.fileio import (
    atomic_write_text,
    dumps_lines,
    load_json,
    load_npy,
    save_npy,
)
from perception.sim.tables import PoseTable, sort_by_frame

log = logging.getLogger(__name__)

__all__ = ["read_alphapose", "write_alphapose"]


def write_alphapose(path: str | Path, table: PoseTable) -> None:
    """Write one view's person detections (and the features sidecar)."""
    kp = table.keypoints.astype(np.float64)
    kp = np.concatenate([np.round(kp[:, :, :2], 2), np.round(kp[:, :, 2:], 4)], axis=2).reshape(len(table), 51).tolist()
    frames = table.frame.tolist()
    scores = np.round(table.score.astype(np.float64), 4).tolist()
    boxes = np.round(table.box.astype(np.float64), 2).tolist()
    items = [{
        "image_id": f"{frames[i]:06d}.png",
        "category_id": 1,
        "keypoints": kp[i],
        "score": scores[i],
        "box": boxes[i],
        "feature_row": i,
    } for i in range(len(table))]
    atomic_write_text(path, dumps_lines(items))
    save_npy(features_path(path), table.feature.astype(np.float32))


def _box_of(e: dict[str, Any], kp: np.ndarray, where: str) -> list[float]:
    box = e.get("box")
    if box is None:  # AlphaPose without boxes: the keypoints' extent
        xs, ys = kp[:, 0], kp[:, 1]
        return [float(xs.min()), float(ys.min()), float(xs.max() - xs.min()), float(ys.max() - ys.min())]
    if not (isinstance(box, list) and len(box) == 4):
        msg = f"{where}.box: found {box!r}; expected [x, y, w, h]"
        raise PerceptionInputError(msg)
    return [float(v) for v in box]


def read_alphapose(path: str | Path, view: int = 0) -> PoseTable:
    """Read an AlphaPose results file (ours or a user's) as a :class:`PoseTable`."""
    data = load_json(path)
    if not isinstance(data, list):
        msg = f"{path}: expected a JSON list of poses (AlphaPose results), found {type(data).__name__}"
        raise PerceptionInputError(msg)
    feats = load_npy(features_path(path)) if features_path(path).exists() else None
    frames, boxes, scores, kps, rows = [], [], [], [], []
    for i, e in enumerate(data):
        where = f"{path}: [{i}]"
        if not isinstance(e, dict) or not {"image_id", "keypoints", "score"} <= set(e):
            msg = f"{where}: expected keys image_id, keypoints, score"
            raise PerceptionInputError(msg)
        k = e["keypoints"]
        if not (isinstance(k, list) and len(k) == 51):
            msg = f"{where}.keypoints: found {len(k) if isinstance(k, list) else k!r} values; expected 51 (COCO-17 x, y, score)"
            raise PerceptionInputError(msg)
        kp = np.asarray(k, dtype=np.float64).reshape(17, 3)
        frames.append(frame_of_image_id(e["image_id"], where))
        boxes.append(_box_of(e, kp, where))
        scores.append(float(e["score"]))
        kps.append(kp)
        rows.append(int(e.get("feature_row", -1)))
    n = len(frames)
    idx = np.asarray(rows, dtype=np.int64)
    if feats is not None and n and (idx.min() < 0 or idx.max() >= len(feats)):
        msg = f"{path}: feature_row out of range for {features_path(path)} with {len(feats)} rows"
        raise PerceptionInputError(msg)
    cols = {
        "frame": np.asarray(frames, dtype=np.int32),
        "box": np.asarray(boxes, dtype=np.float32).reshape(n, 4),
        "score": np.asarray(scores, dtype=np.float32),
        "keypoints": np.asarray(kps, dtype=np.float32).reshape(n, 17, 3),
        "feature": feats[idx].astype(np.float32) if feats is not None and n else np.zeros((n, 0), np.float32),
        "truth": np.full(n, -1, np.int32),
    }
    if n and np.any(np.diff(cols["frame"]) < 0):
        cols = sort_by_frame(cols)
    return PoseTable(view=view, **cols)
