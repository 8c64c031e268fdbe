"""Decoding of top-down pose outputs into keypoints in model-input pixels.

=======  ===================================  =============================================
layout   outputs (K = 17, COCO order)         decoding
=======  ===================================  =============================================
heatmap  (B, K, Hh, Wh)                       argmax, quarter-pixel shift toward the higher
                                              neighbour (SimpleBaseline / HRNet / AlphaPose),
                                              times input/heatmap size; score = peak value
simcc    (B, K, Wi*k) x and (B, K, Hi*k) y    argmax / k (``simcc_split_ratio``); score =
                                              min(max_x, max_y) as MMPose, or the same on
                                              softmaxed vectors with ``score: softmax``
=======  ===================================  =============================================

The caller maps input pixels back to the image with the crop's inverse affine.
"""

from __future__ import annotations

import numpy as np

from kb.errors import PerceptionInputError

__all__ = ["decode_heatmaps", "decode_simcc"]


def decode_heatmaps(heatmaps: np.ndarray, size: tuple[int, int]) -> tuple[np.ndarray, np.ndarray]:
    """(K, Hh, Wh) heatmaps for a ``size`` = (h, w) input -> ((K, 2) input xy, (K,) scores)."""
    k, hh, wh = heatmaps.shape
    flat = heatmaps.reshape(k, -1)
    idx = np.argmax(flat, axis=1)
    ys, xs = np.divmod(idx, wh)
    coords = np.stack([xs, ys], axis=1).astype(np.float64)
    for j in range(k):
        x, y, hm = xs[j], ys[j], heatmaps[j]
        if 0 < x < wh - 1:
            coords[j, 0] += 0.25 * np.sign(hm[y, x + 1] - hm[y, x - 1])
        if 0 < y < hh - 1:
            coords[j, 1] += 0.25 * np.sign(hm[y + 1, x] - hm[y - 1, x])
    coords *= np.array([size[1] / wh, size[0] / hh])
    scores = np.clip(flat[np.arange(k), idx], 0.0, 1.0)
    return coords, scores.astype(np.float32)


def _softmax(v: np.ndarray) -> np.ndarray:
    e = np.exp(v - v.max(axis=1, keepdims=True))
    return e / e.sum(axis=1, keepdims=True)


def decode_simcc(simcc_x: np.ndarray, simcc_y: np.ndarray, size: tuple[int, int], split_ratio: float,
                 score: str, where: str) -> tuple[np.ndarray, np.ndarray]:
    """(K, Wi*k) and (K, Hi*k) SimCC vectors -> ((K, 2) input xy, (K,) scores)."""
    expected = (round(size[1] * split_ratio), round(size[0] * split_ratio))
    if simcc_x.shape[1] != expected[0] or simcc_y.shape[1] != expected[1]:
        raise PerceptionInputError(
            f"{where}: SimCC outputs have lengths {simcc_x.shape[1]} (x) and {simcc_y.shape[1]} (y); "
            f"expected {expected[0]} and {expected[1]} (input {size[1]}x{size[0]} times "
            f"simcc_split_ratio {split_ratio})")
    if score == "softmax":
        simcc_x, simcc_y = _softmax(simcc_x), _softmax(simcc_y)
    ix, iy = np.argmax(simcc_x, axis=1), np.argmax(simcc_y, axis=1)
    rows = np.arange(len(ix))
    coords = np.stack([ix, iy], axis=1).astype(np.float64) / split_ratio
    scores = np.minimum(simcc_x[rows, ix], simcc_y[rows, iy])
    return coords, np.clip(scores, 0.0, 1.0).astype(np.float32)
