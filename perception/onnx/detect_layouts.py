"""Decoding of object-detector output layouts into candidate boxes in model-input pixels.

Each decoder returns ``(boxes, scores, classes)``: (N, 4) float32 xyxy in model
input pixels, (N,) float32 scores and (N,) int64 class indices, keeping only
scores >= the threshold; NMS and mapping back to the image happen in the caller.

Layouts (``C`` classes, ``N`` candidates):

=========  ==========================================  ======================================
layout     outputs                                     meaning
=========  ==========================================  ======================================
yolov8     (1, 4+C, N) (Ultralytics) or (1, N, 4+C)    cx, cy, w, h in input pixels; class
                                                       probabilities (no objectness)
yolox      (1, N, 5+C), N = sum (H/s)(W/s), s=8,16,32  raw: (x+gx)*s, (y+gy)*s, exp(w)*s,
                                                       exp(h)*s; obj and class sigmoided;
                                                       score = obj * cls. ``decoded: true``
                                                       if the export already applied grids
retinanet  class logits (1, N, C) + box deltas          torchvision: anchors per level in
           (1, N, 4), or per level (1, A*C, H, W)       (y, x, anchor) order, anchor = (ratio,
           then (1, A*4, H, W)                          size); deltas (dx, dy, dw, dh) / weights;
                                                       score = sigmoid(logit), every class
                                                       above threshold kept (multi-label)
=========  ==========================================  ======================================
"""

from __future__ import annotations

import logging
import math

import numpy as np

from kb.errors import PerceptionInputError
from perception.onnx.config import DetectorSpec

log = logging.getLogger(__name__)

__all__ = ["decode_retinanet", "decode_yolov8", "decode_yolox", "retinanet_anchors"]

Candidates = tuple[np.ndarray, np.ndarray, np.ndarray]
_BBOX_CLIP = math.log(1000.0 / 16)  # torchvision BoxCoder.bbox_xform_clip


def _cxcywh_to_xyxy(b: np.ndarray) -> np.ndarray:
    half = b[:, 2:4] / 2.0
    return np.concatenate([b[:, :2] - half, b[:, :2] + half], axis=1).astype(np.float32)


def _best_class(scores: np.ndarray, threshold: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(N, C) scores -> indices kept, their best score and class (one box per candidate)."""
    classes = np.argmax(scores, axis=1)
    best = scores[np.arange(len(scores)), classes]
    keep = np.flatnonzero(best >= threshold)
    return keep, best[keep].astype(np.float32), classes[keep].astype(np.int64)


def _shape_error(where: str, shape: tuple[int, ...], expected: str) -> PerceptionInputError:
    return PerceptionInputError(f"{where}: model output has shape {shape}; expected {expected}")


def decode_yolov8(output: np.ndarray, spec: DetectorSpec, where: str) -> Candidates:
    """Ultralytics YOLOv8 head: (1, 4+C, N) or (1, N, 4+C) -> candidates."""
    n_cls = len(spec.classes)
    if output.ndim != 3 or output.shape[0] != 1 or (4 + n_cls) not in output.shape[1:]:
        raise _shape_error(where, output.shape, f"(1, {4 + n_cls}, N) for {n_cls} classes")
    rows = output[0].T if output.shape[1] == 4 + n_cls else output[0]
    keep, score, cls = _best_class(rows[:, 4:], spec.score_threshold)
    return _cxcywh_to_xyxy(rows[keep, :4]), score, cls


def _yolox_grid(size: tuple[int, int], strides: tuple[int, ...]) -> tuple[np.ndarray, np.ndarray]:
    """(N, 2) grid cell offsets (x, y) and (N, 1) strides, row-major per stride level."""
    grids, expanded = [], []
    for s in strides:
        h, w = size[0] // s, size[1] // s
        yv, xv = np.meshgrid(np.arange(h), np.arange(w), indexing="ij")
        grids.append(np.stack([xv, yv], axis=2).reshape(-1, 2))
        expanded.append(np.full((h * w, 1), s))
    return np.concatenate(grids).astype(np.float32), np.concatenate(expanded).astype(np.float32)


def decode_yolox(output: np.ndarray, spec: DetectorSpec, size: tuple[int, int], where: str) -> Candidates:
    """YOLOX head (1, N, 5+C) -> candidates; applies the grid decode unless ``spec.decoded``."""
    n_cls = len(spec.classes)
    if output.ndim != 3 or output.shape[0] != 1 or output.shape[2] != 5 + n_cls:
        raise _shape_error(where, output.shape, f"(1, N, {5 + n_cls}) for {n_cls} classes")
    rows = output[0].astype(np.float32)
    if not spec.decoded:
        grid, stride = _yolox_grid(size, spec.strides)
        if len(grid) != len(rows):
            raise _shape_error(where, output.shape, f"N = {len(grid)} cells for input {size} and strides "
                               f"{list(spec.strides)} (set decoded: true if the export decodes boxes)")
        rows = rows.copy()
        rows[:, :2] = (rows[:, :2] + grid) * stride
        rows[:, 2:4] = np.exp(rows[:, 2:4]) * stride
    keep, score, cls = _best_class(rows[:, 4:5] * rows[:, 5:], spec.score_threshold)
    return _cxcywh_to_xyxy(rows[keep, :4]), score, cls


def retinanet_anchors(size: tuple[int, int], spec: DetectorSpec, grids: list[tuple[int, int]]) -> np.ndarray:
    """(N, 4) xyxy anchors over FPN levels, torchvision ``AnchorGenerator`` order and rounding.

    Level ``l`` has grid ``grids[l]`` = (h, w) and stride ``size // grid``; base
    anchors are ratio-major, size-minor: ``w = size / sqrt(r)``, ``h = size * sqrt(r)``,
    rounded, centred at ``(x + anchor_offset) * stride``.
    """
    levels = []
    for (gh, gw), sizes in zip(grids, spec.anchor_sizes, strict=True):
        sy, sx = size[0] // gh, size[1] // gw
        h_ratio = np.sqrt(np.asarray(spec.aspect_ratios, np.float64))
        ws = ((1.0 / h_ratio)[:, None] * np.asarray(sizes)[None, :]).reshape(-1)
        hs = (h_ratio[:, None] * np.asarray(sizes)[None, :]).reshape(-1)
        base = np.round(np.stack([-ws, -hs, ws, hs], axis=1) / 2.0)
        ys, xs = np.meshgrid((np.arange(gh) + spec.anchor_offset) * sy,
                             (np.arange(gw) + spec.anchor_offset) * sx, indexing="ij")
        shifts = np.stack([xs.ravel(), ys.ravel(), xs.ravel(), ys.ravel()], axis=1)
        levels.append((shifts[:, None, :] + base[None, :, :]).reshape(-1, 4))
    return np.concatenate(levels).astype(np.float32)


def _level_grids(size: tuple[int, int], spec: DetectorSpec) -> list[tuple[int, int]]:
    return [(-(-size[0] // s), -(-size[1] // s)) for s in spec.strides]


def _flatten_level(t: np.ndarray, k: int) -> np.ndarray:
    """(1, A*K, H, W) -> (H*W*A, K), torchvision's RetinaNet head permutation."""
    _, ak, h, w = t.shape
    return t.reshape(ak // k, k, h, w).transpose(2, 3, 0, 1).reshape(-1, k)


def decode_retinanet(outputs: list[np.ndarray], spec: DetectorSpec, size: tuple[int, int], where: str) -> Candidates:
    """RetinaNet raw heads -> candidates: anchors + ``BoxCoder.decode``, sigmoid scores."""
    n_cls, n_anchor = len(spec.classes), len(spec.aspect_ratios) * len(spec.anchor_sizes[0])
    if len(outputs) == 2 and outputs[0].ndim == 3:
        logits, deltas = outputs[0][0], outputs[1][0]
        grids = _level_grids(size, spec)
    elif len(outputs) % 2 == 0 and all(o.ndim == 4 for o in outputs):
        half = len(outputs) // 2
        if any(o.shape[1] != n_anchor * n_cls for o in outputs[:half]):
            raise _shape_error(where, outputs[0].shape, f"class maps (1, {n_anchor * n_cls}, H, W)")
        logits = np.concatenate([_flatten_level(o, n_cls) for o in outputs[:half]])
        deltas = np.concatenate([_flatten_level(o, 4) for o in outputs[half:]])
        grids = [o.shape[2:] for o in outputs[:half]]
    else:
        raise _shape_error(where, tuple(o.shape for o in outputs), "(1, N, C) logits and (1, N, 4) deltas, "
                           "or per-level (1, A*C, H, W) maps then (1, A*4, H, W) maps")
    if len(grids) != len(spec.anchor_sizes):
        raise _shape_error(where, (len(grids),), f"{len(spec.anchor_sizes)} levels (one per anchor_sizes entry)")
    anchors = retinanet_anchors(size, spec, grids)
    if logits.shape != (len(anchors), n_cls) or deltas.shape != (len(anchors), 4):
        raise _shape_error(where, logits.shape, f"({len(anchors)}, {n_cls}) logits and ({len(anchors)}, 4) deltas")
    probs = 1.0 / (1.0 + np.exp(-logits.astype(np.float64)))
    keep, cls = np.nonzero(probs >= spec.score_threshold)  # multi-label, as torchvision
    boxes = _apply_deltas(anchors[keep], deltas[keep], spec.box_weights)
    return boxes, probs[keep, cls].astype(np.float32), cls.astype(np.int64)


def _apply_deltas(anchors: np.ndarray, deltas: np.ndarray, weights: tuple[float, ...]) -> np.ndarray:
    """torchvision ``BoxCoder.decode_single``: (N, 4) anchors, (N, 4) deltas -> (N, 4) xyxy."""
    w = anchors[:, 2] - anchors[:, 0]
    h = anchors[:, 3] - anchors[:, 1]
    cx = anchors[:, 0] + 0.5 * w
    cy = anchors[:, 1] + 0.5 * h
    d = deltas.astype(np.float64) / np.asarray(weights)
    pcx, pcy = d[:, 0] * w + cx, d[:, 1] * h + cy
    pw = np.exp(np.minimum(d[:, 2], _BBOX_CLIP)) * w
    ph = np.exp(np.minimum(d[:, 3], _BBOX_CLIP)) * h
    return np.stack([pcx - 0.5 * pw, pcy - 0.5 * ph, pcx + 0.5 * pw, pcy + 0.5 * ph], axis=1).astype(np.float32)
