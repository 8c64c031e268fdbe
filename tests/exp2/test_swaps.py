"""Identity switches between a carried object and its resting look-alike (queries/exp2_swaps.py),
and short put-and-take-back flicker in event extraction (kb.events)."""

from __future__ import annotations

import numpy as np

from kb.events import ParsedScene, extract_events
from kb.fusion import Place, state_runs
from kb.fusion.joint import FusionResult
from kb.fusion.states import StateRun
from kb.model import PlaceSpec
from queries.exp2_swaps import undo_switches

SHELF = Place("shelf", 0.0, 0.0, 1.0, 1.0, 1.0)
ON_SHELF = (0.5, 0.5, 1.0)
TABLE = Place("table", 2.0, 0.0, 3.0, 1.0, 0.75)
ON_TABLE = (2.5, 0.5, 0.75)
IN_HAND = (2.0, 2.0, 1.0)


def _result(states: dict[int, list[tuple[int, int, tuple[float, float, float], int]]], T: int) -> FusionResult:
    """Rows from (entity -> [(start, end, position, holder)])."""
    rows = []
    for e, spans in states.items():
        for a, b, pos, h in spans:
            rows += [(t, e, pos, h) for t in range(a, b)]
    rows.sort(key=lambda r: (r[0], r[1]))
    frame = np.array([r[0] for r in rows], dtype=np.int64)
    entity = np.array([r[1] for r in rows], dtype=np.int64)
    assigned = np.array([(0, f, 0, 0, e) for f, e in zip(frame.tolist(), entity.tolist(), strict=True)],
                        dtype=np.int64)
    return FusionResult(frame=frame, entity=entity, position=np.array([r[2] for r in rows], dtype=np.float64),
                        holder=np.array([r[3] for r in rows], dtype=np.int64), agent_frame=np.zeros(0, np.int64),
                        agent=np.zeros(0, np.int64), agent_position=np.zeros((0, 3)), assigned=assigned)


def _switched(T: int = 300) -> FusionResult:
    # entity 0 rests on the shelf; entity 1 is carried by agent0 (holder 1). At 100 the fusion
    # "takes" 0 and at 110 "puts" 1 on the shelf; at 160 agent0 takes 1 from the shelf, still
    # holding 0: the first two are a switch of identities, the last the real take.
    return _result({0: [(0, 100, ON_SHELF, 0), (100, T, IN_HAND, 1)],
                    1: [(0, 110, IN_HAND, 1), (110, 160, ON_SHELF, 0), (160, T, IN_HAND, 1)]}, T)


def _holder_of(res: FusionResult, e: int) -> list[int]:
    return res.holder[res.entity == e].tolist()


def test_switch_between_carried_and_resting_lookalike_is_undone() -> None:
    res = undo_switches(_switched(), lambda r: state_runs(r, [SHELF], 299), 299, lambda x, y: True)
    # entity 0 rests until the real take at 160 (the fusion's 10 frames between the switched
    # take and put stay as they were: a held run that short is no event, see kb.events);
    # entity 1 is held throughout
    assert _holder_of(res, 0) == [0] * 100 + [1] * 10 + [0] * 50 + [1] * 140
    assert _holder_of(res, 1) == [1] * 300
    # the assignments follow the rows (exchanged on frames 100-159)
    asg = res.assigned
    assert set(asg[(asg[:, 1] >= 100) & (asg[:, 1] < 110), 4].tolist()) == {0, 1}
    assert int(np.sum(asg[:, 4] == 0)) == 300


def test_switch_left_alone_for_objects_that_look_different() -> None:
    res = undo_switches(_switched(), lambda r: state_runs(r, [SHELF], 299), 299, lambda x, y: False)
    assert _holder_of(res, 0) == _holder_of(_switched(), 0)


def test_real_exchange_of_lookalikes_is_left_alone() -> None:
    # a swap: 1 taken from the table, exchanged for 0 on the shelf at 100, 0 put on the table
    res0 = _result({0: [(0, 100, ON_SHELF, 0), (100, 150, IN_HAND, 1), (150, 300, ON_TABLE, 0)],
                    1: [(0, 40, ON_TABLE, 0), (40, 100, IN_HAND, 1), (100, 300, ON_SHELF, 0)]}, 300)
    res = undo_switches(res0, lambda r: state_runs(r, [SHELF, TABLE], 299), 299, lambda x, y: True)
    assert _holder_of(res, 0) == _holder_of(res0, 0)
    assert _holder_of(res, 1) == _holder_of(res0, 1)


def test_switch_without_retake_is_undone_to_the_end() -> None:
    # 1 carried from the table past the shelf, where its look-alike 0 rests; at 100 the fusion
    # "takes" 0 and at 103 "puts" 1 on the shelf; the carried one (labelled 0 from then on) is
    # put on the counter, not on the table 1 came from: a switch, not a swap
    far = (5.0, 5.0, 0.75)
    other = Place("counter", 4.5, 4.5, 5.5, 5.5, 0.75)
    res0 = _result({0: [(0, 100, ON_SHELF, 0), (100, 150, IN_HAND, 1), (150, 300, far, 0)],
                    1: [(0, 40, ON_TABLE, 0), (40, 103, IN_HAND, 1), (103, 300, ON_SHELF, 0)]}, 300)
    res = undo_switches(res0, lambda r: state_runs(r, [SHELF, TABLE, other], 299), 299, lambda x, y: True)
    assert _holder_of(res, 0) == [0] * 100 + [1] * 3 + [0] * 197  # on the shelf (3 frames of flicker)
    assert _holder_of(res, 1) == [0] * 40 + [1] * 110 + [0] * 150  # carried to the counter
    pos1 = res.position[res.entity == 1]
    assert tuple(pos1[-1]) == far


def test_short_put_and_take_back_by_the_same_holder_is_no_event() -> None:
    T = 200
    runs = (StateRun(0, "held", "anne", 0, 80), StateRun(0, "at", "box", 80, 92),
            StateRun(0, "held", "anne", 92, 150), StateRun(0, "at", "box", 150, T + 1))
    parsed = ParsedScene("t", {"o0": {"kind": "cup"}}, runs, ("anne",), np.zeros((T, 1), dtype=np.int64),
                         ("room1",), {"box": PlaceSpec("room1", True)})
    got = [str(e.term) for e in extract_events(parsed, noop_frames=30).scenario.events]
    assert got == ["put(anne,o0,box)"]
    assert [str(e.term) for e in extract_events(parsed).scenario.events] == [
        "put(anne,o0,box)", "take(anne,o0)", "put(anne,o0,box)"]
