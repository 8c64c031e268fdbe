"""Runs of unchanged state from the joint parse graph (take, carry, put)."""

from __future__ import annotations

import doctest

import numpy as np

import kb.fusion.states
from kb.fusion.joint import FusionResult
from kb.fusion.states import Place, StateRun, state_runs

PLACES = [Place("table", 0.0, 0.0, 2.0, 1.0, 0.75), Place("shelf", 3.0, 0.0, 4.0, 0.5, 1.2)]


def _result(rows):
    """rows: (frame, entity, x, y, z, holder)."""
    a = np.array(rows, dtype=np.float64)
    empty = np.zeros(0, dtype=np.int64)
    return FusionResult(
        frame=a[:, 0].astype(np.int64), entity=a[:, 1].astype(np.int64), position=a[:, 2:5],
        holder=a[:, 5].astype(np.int64), agent_frame=empty, agent=empty,
        agent_position=np.zeros((0, 3)), assigned=np.zeros((0, 5), dtype=np.int64),
    )  # fmt: skip


def test_doctests():
    assert doctest.testmod(kb.fusion.states).failed == 0


def test_take_carry_put_becomes_three_runs():
    rows = [(t, 0, 1.0, 0.5, 0.75, 0) for t in range(5)]
    rows += [(t, 0, 2.0 + 0.1 * t, 0.5, 1.0, 2) for t in range(5, 10)]
    rows += [(t, 0, 3.5, 0.25, 1.2, 0) for t in range(10, 15)]
    rows += [(t, 1, 9.0, 9.0, 0.0, 0) for t in range(15)]  # off the place map
    runs = state_runs(_result(rows), PLACES)
    assert runs == [
        StateRun(0, "at", "table", 0, 5),
        StateRun(0, "held", "agent1", 5, 10),
        StateRun(0, "at", "shelf", 10, 15),
        StateRun(1, "at", "unknown", 0, 15),
    ]
