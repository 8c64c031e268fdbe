"""Why Experiment 1 queries fail: each wrong answer put in one category (``bench exp1 --failures``).

A diagnostic for development on TRAINING scenes (it reads the simulator's ``truth``
columns). For every query answered wrongly by the joint parse graph it records:

- **step 1** (locating the queried object at ``t`` in view ``k``): ``none`` (no entity),
  ``det_ok`` (the entity of a detection of that object), ``det_wrong`` (the entity of another
  object's detection), ``proj`` (an entity not detected there, found by projection);
- **step 2** (its box at ``t_q``): ``det_ok`` / ``det_wrong`` (a detection assigned to the
  entity at ``t_q`` is / is not of the object: then the IoU failed, or an identity switch),
  ``held`` / ``proj`` (not detected at ``t_q``, held / free in the parse graph: the box is
  predicted), ``dead`` (the entity has no row at ``t_q``: born later or merged away, i.e.
  the object's identity was split);
- whether the object is truly held at ``t_q`` and whether some view detected it then, and
  if so whether that detection went to another entity (a duplicate or a switch).
"""

from __future__ import annotations

import logging
from collections import Counter

import numpy as np

from kb.fusion.joint import FusionResult
from queries.exp1 import Queries, _Index, _locate

log = logging.getLogger(__name__)

__all__ = ["failure_reasons"]


def _truth_by_entity(scene, res: FusionResult) -> dict[tuple[int, int], set[int]]:  # type: ignore[no-untyped-def]
    """(frame, entity) -> true objects of the detections the fusion assigned to it."""
    a = res.assigned[res.assigned[:, 2] == 0]
    out: dict[tuple[int, int], set[int]] = {}
    for v, table in enumerate(scene.objects):
        m = a[:, 0] == v
        rows = np.searchsorted(table.frame, a[m, 1]) + a[m, 3]
        for f, e, t in zip(a[m, 1].tolist(), a[m, 4].tolist(), table.truth[rows].tolist(), strict=True):
            out.setdefault((f, e), set()).add(int(t))
    return out


def _step2(key: dict, held: dict, ent: int, o: int, tq: int) -> str:
    if ent < 0:
        return "-"
    got = key.get((tq, ent))
    if got:
        return "det_ok" if o in got else "det_wrong"
    h = held.get((tq, ent))
    return "dead" if h is None else ("held" if h > 0 else "proj")


def failure_reasons(scene, res: FusionResult, q: Queries, ok: np.ndarray) -> Counter:  # type: ignore[no-untyped-def]
    """Counter of ``(bin, step1, step2, truly held at t_q, detected at t_q)`` over the failed queries."""
    ix = _Index(scene, res)
    key = _truth_by_entity(scene, res)
    held = dict(zip(zip(res.frame.tolist(), res.entity.tolist(), strict=True), res.holder.tolist(), strict=True))
    out: Counter = Counter()
    for i in np.flatnonzero(~ok).tolist():
        o, t, tq, k = int(q.obj[i]), int(q.t[i]), int(q.t_q[i]), int(q.view[i])
        ent = _locate(ix, k, t, q.box[i])
        at_t = key.get((t, ent))
        step1 = "none" if ent < 0 else ("det_ok" if at_t and o in at_t else ("det_wrong" if at_t else "proj"))
        step2 = _step2(key, held, ent, o, tq)
        detected = any(((tb.frame == tq) & (tb.truth == o)).any() for tb in scene.objects)
        elsewhere = detected and any(o in s for (f, _e), s in key.items() if f == tq and _e != ent)
        det = "detected elsewhere" if elsewhere else ("detected" if detected else "not detected")
        truly = "held" if scene.timeline.held_by[tq, o] >= 0 else "free"
        out[(min(int(q.scene_interactions[i]), 3), step1, step2, truly, det)] += 1
    return out
