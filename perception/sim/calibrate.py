"""Calibration of the detector noise: how hard is single-view localisation of untouched cups?

The paper reports 0.98 accuracy for objects never interacted with (Table I, column 0).
We calibrate the default preset against a deliberately simple *reference localiser*,
so the difficulty is a property of the detections, not of any tracker:

- a query ``(k, t, b, t_q)`` asks where the object seen in view ``k`` at frame ``t``
  in box ``b`` is at frame ``t_q``; queries are drawn, like the paper's, from
  ground-truth tracks: an untouched cup (never held in the scene) at least 30 %
  visible in view ``k`` both at ``t`` and at ``t_q`` (so the difficulty measured is
  the detector's, not the camera layout's: an object hidden from view ``k`` at
  ``t_q`` needs another view, which is the fusion's job);
- the reference takes the detection of view ``k`` at ``t`` nearest to ``b`` (centre
  distance), then answers with the detection of view ``k`` at ``t_q`` nearest to that
  one: one view, one frame each, no temporal smoothing;
- an answer is correct when the object is visible in view ``k`` at ``t_q`` and the
  IoU with its ground-truth box exceeds 0.5 (the paper's criterion).

:func:`calibrate_scale` bisects the overall difficulty factor of
:meth:`NoiseModel.scaled` until the reference scores the target on calibration
scenes whose seeds (``CALIBRATION_SEEDS``) are never used by the dataset builder's
defaults.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass

import numpy as np

from perception.sim.api import Scene, build_scene
from perception.sim.noise import NoiseModel
from perception.sim.randomscript import random_script

log = logging.getLogger(__name__)

__all__ = ["CALIBRATION_SEEDS", "Calibration", "calibrate_scale", "iou", "reference_accuracy"]

CALIBRATION_SEEDS: tuple[int, ...] = (90001, 90002, 90003, 90004)
#: A query box must show at least this fraction of the object (a box an annotator would draw).
MIN_QUERY_VISIBILITY = 0.3


def iou(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Intersection over union of ``(x, y, w, h)`` boxes, broadcasting (..., 4)."""
    x0 = np.maximum(a[..., 0], b[..., 0])
    y0 = np.maximum(a[..., 1], b[..., 1])
    x1 = np.minimum(a[..., 0] + a[..., 2], b[..., 0] + b[..., 2])
    y1 = np.minimum(a[..., 1] + a[..., 3], b[..., 1] + b[..., 3])
    inter = np.clip(x1 - x0, 0, None) * np.clip(y1 - y0, 0, None)
    union = a[..., 2] * a[..., 3] + b[..., 2] * b[..., 3] - inter
    return np.where(union > 0, inter / np.where(union > 0, union, 1.0), 0.0)


def _queries(scene: Scene, n: int, rng: np.random.Generator) -> np.ndarray:
    """(n, 4) int queries (view, object, t, t_q) on untouched cups shown in view k at t and t_q."""
    tl = scene.timeline
    untouched = np.flatnonzero(np.all(tl.held_by < 0, axis=0))
    shown = np.stack([vt.obj_vis >= MIN_QUERY_VISIBILITY for vt in scene.truths])  # (V, T, O)
    cand = np.argwhere(shown[:, :, untouched])  # (k, t, j)
    if len(cand) == 0:
        return np.zeros((0, 4), np.int64)
    out = []
    for _ in range(n):
        k, t, j = cand[rng.integers(len(cand))]
        o = untouched[j]
        tq_all = np.flatnonzero(shown[k, :, o])
        out.append((k, o, t, tq_all[rng.integers(len(tq_all))]))
    return np.asarray(out, np.int64)


def _nearest(boxes: np.ndarray, centre: np.ndarray) -> int:
    c = boxes[:, :2] + boxes[:, 2:] / 2
    return int(np.argmin(np.sum((c - centre) ** 2, axis=1)))


def reference_accuracy(scene: Scene, n_queries: int = 2000, seed: int = 0) -> float:
    """Accuracy of the reference localiser on ``n_queries`` untouched-cup queries (NaN if none)."""
    rng = np.random.default_rng(seed)
    qs = _queries(scene, n_queries, rng)
    correct = 0
    for k, o, t, tq in qs:
        table, vt = scene.objects[k], scene.truths[k]
        lo, hi = np.searchsorted(table.frame, [t, t + 1])
        lo_q, hi_q = np.searchsorted(table.frame, [tq, tq + 1])
        if hi == lo or hi_q == lo_q:
            continue
        b = vt.obj_box[t, o]
        d0 = table.box[lo + _nearest(table.box[lo:hi], b[:2] + b[2:] / 2)]
        ans = table.box[lo_q + _nearest(table.box[lo_q:hi_q], d0[:2] + d0[2:] / 2)]
        correct += bool(iou(ans, vt.obj_box[tq, o]) > 0.5)
    return correct / len(qs) if len(qs) else float("nan")


@dataclass(frozen=True, slots=True)
class Calibration:
    """Result of :func:`calibrate_scale`: the factor and the accuracy at each probe."""

    scale: float
    accuracy: float
    probes: tuple[tuple[float, float], ...]


def _mean_accuracy(model: NoiseModel, seeds: tuple[int, ...], frames: int, n_queries: int) -> float:
    accs = []
    for s in seeds:
        scene = build_scene(random_script(s, frames=frames), seed=s, noise=model)
        accs.append(reference_accuracy(scene, n_queries, seed=s))
    return float(np.nanmean(accs))


def calibrate_scale(target: float = 0.98, seeds: tuple[int, ...] = CALIBRATION_SEEDS, frames: int = 2272,
                    n_queries: int = 2000, lo: float = 0.25, hi: float = 4.0, steps: int = 7,
                    base: NoiseModel | None = None) -> Calibration:
    """Bisect (in log scale) the difficulty factor of ``base`` so the reference scores ``target``."""
    base = base or NoiseModel()
    probes = []
    for _ in range(steps):
        mid = float(np.sqrt(lo * hi))
        acc = _mean_accuracy(base.scaled(mid), seeds, frames, n_queries)
        probes.append((round(mid, 4), round(acc, 4)))
        log.info("calibration: scale %.3f -> accuracy %.4f", mid, acc)
        if acc > target:
            lo = mid
        else:
            hi = mid
    best = min(probes, key=lambda p: abs(p[1] - target))
    return Calibration(scale=best[0], accuracy=best[1], probes=tuple(probes))
