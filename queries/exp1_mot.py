"""Experiment 1's MOT metrics: MOTA and IDF1 of the fused objects per view and globally.

:func:`mot_metrics` feeds TrackEval's ``CLEAR`` and ``Identity`` metrics with per-frame IoU
matrices between the simulator's visible object boxes and the detections the fusion assigned to
confirmed joint entities (TrackEval is installed with ``--no-deps``; see docs/fusion.md).
"""

from __future__ import annotations

import logging

import numpy as np

from kb.fusion.joint import FusionResult

log = logging.getLogger(__name__)

__all__ = ["mot_metrics"]

VISIBLE = 0  # perception.sim.groundtruth.VISIBLE


def _trackeval_sequence(gt: np.ndarray, tr: np.ndarray) -> dict:
    """TrackEval's per-sequence dict from (K, 6) rows ``frame, id, x, y, w, h`` (IoU similarity)."""
    from perception.sim.calibrate import iou

    n_frames = int(max(gt[:, 0].max(initial=-1), tr[:, 0].max(initial=-1))) + 1
    gid = {v: i for i, v in enumerate(np.unique(gt[:, 1]).tolist())}
    tid = {v: i for i, v in enumerate(np.unique(tr[:, 1]).tolist())}
    data: dict = {"num_timesteps": n_frames, "num_gt_ids": len(gid), "num_tracker_ids": len(tid),
                  "num_gt_dets": len(gt), "num_tracker_dets": len(tr),
                  "gt_ids": [], "tracker_ids": [], "similarity_scores": []}  # fmt: skip
    gb = np.searchsorted(gt[:, 0], np.arange(n_frames + 1))
    tb = np.searchsorted(tr[:, 0], np.arange(n_frames + 1))
    for f in range(n_frames):
        g, r = gt[gb[f] : gb[f + 1]], tr[tb[f] : tb[f + 1]]
        data["gt_ids"].append(np.array([gid[v] for v in g[:, 1].tolist()], dtype=int))
        data["tracker_ids"].append(np.array([tid[v] for v in r[:, 1].tolist()], dtype=int))
        data["similarity_scores"].append(
            iou(g[:, None, 2:6], r[None, :, 2:6]).reshape(len(g), len(r))
        )
    return data


def mot_metrics(scene, res: FusionResult) -> dict[str, dict[str, float]]:  # type: ignore[no-untyped-def]
    """MOTA and IDF1 (TrackEval, IoU 0.5) of the objects per view and for global identities.

    Ground truth of view ``v``: every object box with ``obj_reason == VISIBLE``; tracks: the
    detections the fusion assigned to confirmed joint entities, with the entity as id.
    "global" concatenates the views (frame ``v * T + t``), so one id must hold across views.
    Raises :class:`kb.errors.BeliefKBError` when TrackEval is not installed.
    """
    import contextlib
    import io

    from kb.errors import BeliefKBError

    try:
        with contextlib.redirect_stdout(io.StringIO()):
            from trackeval.metrics import CLEAR, Identity
    except ImportError as err:
        raise BeliefKBError(
            "mot metrics: TrackEval is not installed; `pip install --no-deps trackeval`"
        ) from err
    from queries.exp1 import _Index

    ix, T = _Index(scene, res), scene.n_frames
    gts, trs = [], []
    for v, vt in enumerate(scene.truths):
        t, o = np.nonzero(vt.obj_reason == VISIBLE)
        gts.append(np.column_stack([t + v * T, o, vt.obj_box[t, o]]).astype(np.float64))
        m = ix.view == v
        trs.append(
            np.column_stack([ix.frame[m] + v * T, ix.entity[m], ix.box[m]]).astype(np.float64)
        )
    out: dict[str, dict[str, float]] = {}
    for name, g, r in [*((str(v), gts[v], trs[v]) for v in range(len(gts))),
                       ("global", np.concatenate(gts), np.concatenate(trs))]:  # fmt: skip
        g, r = g[np.argsort(g[:, 0], kind="stable")], r[np.argsort(r[:, 0], kind="stable")]
        with contextlib.redirect_stdout(io.StringIO()):
            data = _trackeval_sequence(g, r)
            clear = CLEAR({"PRINT_CONFIG": False}).eval_sequence(data)
            ident = Identity({"PRINT_CONFIG": False}).eval_sequence(data)
        out[name] = {
            "MOTA": float(clear["MOTA"]),
            "IDF1": float(ident["IDF1"]),
            "IDSW": int(clear["IDSW"]),
        }
    return out
