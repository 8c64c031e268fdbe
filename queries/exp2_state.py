"""Perceived mutable state for Experiment 2: the detections' ``content`` readings per fused object.

The simulator's detector gives a ``content`` (full / empty) reading on detections of objects
that have one (an assumed state classifier, ``docs/simulator.md``); this module gathers the
readings of the detections the fusion assigned to each entity, as
:class:`kb.events.StateReadings` for the event extraction, which votes them per state run
and emits ``set`` events (:func:`kb.events.extract_events`). The fusion never reads them:
content is state, not identity. The ``truth`` columns are not read.
"""

from __future__ import annotations

import logging

import numpy as np

from kb.events import StateReadings
from perception.sim.tables import CONTENTS

log = logging.getLogger(__name__)

__all__ = ["content_readings"]


def content_readings(tables, assigned: np.ndarray) -> dict[int, StateReadings]:  # type: ignore[no-untyped-def]
    """Entity -> its detections' content readings (frames sorted), for entities with any.

    ``tables`` are the views' :class:`perception.sim.tables.ObjectTable`; ``assigned`` (P, 5)
    rows ``view, frame, kind (0 object), proposal index within the view's frame, entity``.
    """
    frames: dict[int, list[np.ndarray]] = {}
    probs: dict[int, list[np.ndarray]] = {}
    for v, table in enumerate(tables):
        rows = assigned[(assigned[:, 0] == v) & (assigned[:, 2] == 0)]
        if len(rows) == 0:
            continue
        idx = np.searchsorted(table.frame, rows[:, 1]) + rows[:, 3]
        content = table.contents()[idx]
        has = content.any(axis=1)
        for e in np.unique(rows[has, 4]).tolist():
            sel = has & (rows[:, 4] == e)
            frames.setdefault(e, []).append(rows[sel, 1])
            probs.setdefault(e, []).append(content[sel])
    out = {}
    for e, fs in frames.items():
        f = np.concatenate(fs)
        order = np.argsort(f, kind="stable")
        out[e] = StateReadings("content", CONTENTS, f[order].astype(np.int64),
                               np.concatenate(probs[e])[order].astype(np.float64))
    log.debug("content readings for %d entities", len(out))
    return out
