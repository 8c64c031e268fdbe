"""MOTA / IDF1 with TrackEval (CLEAR and Identity metrics), for the benchmarks only.

TrackEval 1.3.0 works with NumPy 2 (py-motmetrics 1.4.0 does not: ``np.asfarray``). Its
metric classes are fed directly with per-frame IoU similarity matrices, the same
protocol as the py-motmetrics reference figures of ``data/mot15/README.md``: IoU
threshold 0.5, all ground-truth boxes with confidence 1, no distractor classes.
Install it without its dependencies (``pip install --no-deps trackeval``): its
``opencv-python`` requirement would clash with the project's ``opencv-python-headless``,
and the two metric classes need only NumPy and SciPy.
"""

from __future__ import annotations

import contextlib
import io

import numpy as np


def iou_xywh(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """IoU of (N, 4) and (M, 4) ``x, y, w, h`` boxes -> (N, M)."""
    ax2, ay2 = a[:, None, 0] + a[:, None, 2], a[:, None, 1] + a[:, None, 3]
    bx2, by2 = b[None, :, 0] + b[None, :, 2], b[None, :, 1] + b[None, :, 3]
    iw = np.clip(np.minimum(ax2, bx2) - np.maximum(a[:, None, 0], b[None, :, 0]), 0, None)
    ih = np.clip(np.minimum(ay2, by2) - np.maximum(a[:, None, 1], b[None, :, 1]), 0, None)
    inter = iw * ih
    union = (a[:, 2] * a[:, 3])[:, None] + (b[:, 2] * b[:, 3])[None, :] - inter
    return inter / np.maximum(union, 1e-12)


def _sequence(gt: np.ndarray, tr: np.ndarray) -> dict:
    """TrackEval's per-sequence dict from (K, 6) rows ``frame, id, x, y, w, h``."""
    n_frames = int(max(gt[:, 0].max(initial=-1), tr[:, 0].max(initial=-1))) + 1
    gid = {v: i for i, v in enumerate(np.unique(gt[:, 1]).tolist())}
    tid = {v: i for i, v in enumerate(np.unique(tr[:, 1]).tolist())}
    data: dict = {
        "num_timesteps": n_frames, "num_gt_ids": len(gid), "num_tracker_ids": len(tid),
        "num_gt_dets": len(gt), "num_tracker_dets": len(tr),
        "gt_ids": [], "tracker_ids": [], "similarity_scores": [],
    }  # fmt: skip
    for f in range(n_frames):
        g, r = gt[gt[:, 0] == f], tr[tr[:, 0] == f]
        data["gt_ids"].append(np.array([gid[v] for v in g[:, 1].tolist()], dtype=int))
        data["tracker_ids"].append(np.array([tid[v] for v in r[:, 1].tolist()], dtype=int))
        data["similarity_scores"].append(iou_xywh(g[:, 2:6], r[:, 2:6]))
    return data


def evaluate(gt: np.ndarray, tracks: np.ndarray) -> dict[str, float]:
    """MOTA, IDF1, IDSW, MOTP, FP, FN of ``tracks`` against ``gt``, both (K, 6) rows.

    Rows are ``frame (0-based), id, x, y, w, h``. Raises ImportError without TrackEval.
    """
    with contextlib.redirect_stdout(io.StringIO()):  # TrackEval prints its config
        from trackeval.metrics import CLEAR, Identity

        data = _sequence(gt, tracks)
        clear = CLEAR({"PRINT_CONFIG": False}).eval_sequence(data)
        ident = Identity({"PRINT_CONFIG": False}).eval_sequence(data)
    return {
        "MOTA": float(clear["MOTA"]), "IDF1": float(ident["IDF1"]), "IDSW": int(clear["IDSW"]),
        "MOTP": float(clear["MOTP"]), "FP": int(clear["CLR_FP"]), "FN": int(clear["CLR_FN"]),
    }  # fmt: skip
