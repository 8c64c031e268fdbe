"""Runs of unchanged state of the joint parse graph: where each object is, who holds it.

The joint parse graph gives, per frame, each object's world position and holder. For the
knowledge graph and for event extraction the useful form is intervals of unchanged
state (``held`` by an agent, ``at`` a place of the place map), never one record per
frame: :func:`state_runs` turns a :class:`kb.fusion.joint.FusionResult` into such runs,
merging frames with :func:`kb.graph.intervals` (end exclusive).
"""

from __future__ import annotations

import logging
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from kb.fusion.joint import FusionResult
from kb.graph import intervals

log = logging.getLogger(__name__)

__all__ = ["Place", "StateRun", "merge_runs", "place_of", "state_runs"]

#: Value of ``at`` when an object rests on no known place.
UNKNOWN = "unknown"


@dataclass(frozen=True, slots=True)
class Place:
    """A resting region of the place map: ``x0, y0, x1, y1`` (metres) at height ``z``."""

    name: str
    x0: float
    y0: float
    x1: float
    y1: float
    z: float


@dataclass(frozen=True, slots=True)
class StateRun:
    """Object ``entity`` is ``relation`` (``"held"`` / ``"at"``) ``value`` over ``[start, end)``.

    ``value`` is the holder (``"agent<j>"``, 0-based joint agent index) or a place name.
    """

    entity: int
    relation: str
    value: str
    start: int
    end: int


def merge_runs(runs: Sequence[StateRun]) -> list[StateRun]:
    """One entity's time-ordered ``runs`` with neighbours of equal state joined into one run.

    >>> merge_runs([StateRun(0, "at", "t", 0, 5), StateRun(0, "at", "t", 5, 9), StateRun(0, "held", "a", 9, 12)])
    [StateRun(entity=0, relation='at', value='t', start=0, end=9), StateRun(entity=0, relation='held', value='a', start=9, end=12)]
    """
    out: list[StateRun] = []
    for r in runs:
        if out and (out[-1].relation, out[-1].value) == (r.relation, r.value):
            out[-1] = StateRun(r.entity, r.relation, r.value, out[-1].start, r.end)
        else:
            out.append(r)
    return out


def place_of(position: np.ndarray, places: Sequence[Place], tolerance: float = 0.15) -> np.ndarray:
    """(R,) index of the place each (R, 3) position rests on, -1 if none.

    A position is on a place when inside its region (grown by ``tolerance``) and within
    ``tolerance`` of its height; the highest such place wins (a cup on a shelf above a box).

    >>> p = [Place("table", 0, 0, 1, 1, 0.75), Place("box", 0, 0, 1, 1, 0.05)]
    >>> place_of(np.array([[0.5, 0.5, 0.75], [0.5, 0.5, 0.1], [3.0, 0.0, 0.75]]), p).tolist()
    [0, 1, -1]
    """
    if len(places) == 0 or len(position) == 0:
        return np.full(len(position), -1, dtype=np.int64)
    box = np.array([[p.x0, p.y0, p.x1, p.y1, p.z] for p in places])
    x, y, z = position[:, 0:1], position[:, 1:2], position[:, 2:3]
    inside = (x >= box[:, 0] - tolerance) & (x <= box[:, 2] + tolerance)
    inside &= (y >= box[:, 1] - tolerance) & (y <= box[:, 3] + tolerance)
    inside &= np.abs(z - box[:, 4]) <= tolerance
    height = np.where(inside, box[:, 4], -np.inf)
    return np.where(inside.any(axis=1), height.argmax(axis=1), -1)


def state_runs(
    result: FusionResult, places: Sequence[Place], horizon: int | None = None
) -> list[StateRun]:
    """Intervals of unchanged ``held`` / ``at`` state of every object, sorted by object and time.

    A frame where an object is held gives ``held agent<j>``; otherwise ``at`` the place it
    rests on (``"unknown"`` off the place map). ``horizon`` is the last frame (default:
    the last frame in ``result``); runs end at ``horizon + 1``.
    """
    last = int(result.frame.max()) if horizon is None and len(result.frame) else int(horizon or 0)
    where = place_of(result.position, places)
    names = [p.name for p in places]
    runs: list[StateRun] = []
    for entity in np.unique(result.entity).tolist():
        sel = np.flatnonzero(result.entity == entity)
        values = [
            ("held", f"agent{h - 1}") if h > 0 else ("at", names[w] if w >= 0 else UNKNOWN)
            for h, w in zip(result.holder[sel].tolist(), where[sel].tolist(), strict=True)
        ]
        samples = [
            (int(f), f"{rel}:{val}")
            for f, (rel, val) in zip(result.frame[sel], values, strict=True)
        ]
        for value, start, end in intervals(samples, last):
            relation, _, name = value.partition(":")
            runs.append(StateRun(int(entity), relation, name, start, end))
    return runs
