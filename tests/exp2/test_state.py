"""Perceived state: content readings voted per state run into ``set`` events (kb.events,
queries/exp2_state.py), and helping in fig5_milk_unseen answered from the detections."""

from __future__ import annotations

import numpy as np
import pytest

from kb.events import ParsedScene, StateReadings, extract_events
from kb.fusion.states import StateRun
from kb.model import PlaceSpec
from queries.engine import KB

CLASSES = ("full", "empty")


def _readings(spans: list[tuple[int, int, int]], noise: float = 0.1, seed: int = 0) -> StateReadings:
    """One reading per frame in each (start, end, class) span, a share ``noise`` of them wrong."""
    rng = np.random.default_rng(seed)
    frames, probs = [], []
    for a, b, c in spans:
        for f in range(a, b):
            k = 1 - c if rng.random() < noise else c
            frames.append(f)
            probs.append([0.8, 0.2] if k == 0 else [0.2, 0.8])
    return StateReadings("content", CLASSES, np.array(frames), np.array(probs))


def _scene(runs: tuple[StateRun, ...], readings: dict[str, tuple[StateReadings, ...]]) -> ParsedScene:
    T = 400
    room = np.zeros((T, 2), dtype=np.int64)
    room[200:, 1] = -1
    places = {"table": PlaceSpec("room1", True, (0, 0)), "counter": PlaceSpec("room1", True, (20, 0))}
    objects = {"b0": {"kind": "milk"}, "b1": {"kind": "milk"}}
    return ParsedScene("t", objects, runs, ("ann", "bob"), room, ("room1",), places, readings=readings)


def test_voted_change_while_held_is_a_set_by_the_holder() -> None:
    runs = (StateRun(1, "at", "table", 0, 100), StateRun(1, "held", "ann", 100, 150),
            StateRun(1, "at", "table", 150, 401), StateRun(0, "at", "counter", 0, 401))
    ex = extract_events(_scene(runs, {"b1": (_readings([(0, 140, 0), (140, 400, 1)]),),
                                      "b0": (_readings([(0, 400, 0)], seed=1),)}))
    got = [(f, str(e.term)) for f, e in zip(ex.frames, ex.scenario.events, strict=True)]
    assert got == [(100, "take(ann,b1)"), (149, "set(ann,b1,content,empty)"), (150, "put(ann,b1,table)"),
                   (200, "exit(bob,room1)")]
    assert ex.scenario.objects["b0"].state == {"content": "full"}
    assert ex.scenario.objects["b1"].state == {"content": "full"}
    kb = KB.from_scenario(ex.scenario)
    end = ex.step_at(399)
    assert [a.bindings for a in kb.ask(f"val(b1, content, V) @ {end}", explain=False)] == [{"V": "empty"}]
    assert [a.bindings for a in kb.ask(f"val(b1, content, V) @ {ex.step_at(140)}", explain=False)] == [{"V": "full"}]
    assert [a.bindings for a in kb.ask(f"val(b0, content, V) @ {end}", explain=False)] == [{"V": "full"}]


def test_change_nobody_handled_and_unclear_runs_are_ignored() -> None:
    runs = (StateRun(1, "at", "table", 0, 100), StateRun(1, "at", "counter", 100, 401))
    ex = extract_events(_scene(runs, {"b1": (_readings([(0, 100, 0), (100, 400, 1)]),)}))
    assert not [e for e in ex.scenario.events if e.term.name == "set"]
    assert ex.scenario.objects["b1"].state == {"content": "full"}
    # readings split half and half: no clear vote on any run, no state at all
    ex = extract_events(_scene(runs, {"b1": (_readings([(0, 400, 0)], noise=0.5, seed=3),)}))
    assert ex.scenario.objects["b1"].state == {}


def test_content_readings_follow_the_assigned_detections() -> None:
    from perception.sim import build_scene
    from queries.exp2_state import content_readings

    scene = build_scene("fig5_milk_unseen", seed=4, views=1, frames=120)
    table = scene.objects[0]
    start = np.searchsorted(table.frame, table.frame)
    rows = np.column_stack([np.zeros(len(table)), table.frame, np.zeros(len(table)),
                            np.arange(len(table)) - start, np.maximum(table.truth, 0)]).astype(np.int64)
    got = content_readings(scene.objects, rows)
    milk = [o for o, spec in enumerate(scene.world.objects) if spec.kind == "milk"]
    assert sorted(got) == milk  # cups carry no reading
    for o in milk:
        assert np.array_equal(got[o].prob, table.content[(table.truth == o)])


@pytest.mark.parametrize("seed", [2])
def test_fig5_milk_unseen_helping_reads_the_emptied_box(seed: int) -> None:
    """From the detections: the emptied box gets a set event, and h02 reaching for it is
    given the other (full) box, on the person's own box at a frame of the reach."""
    from perception.sim import build_scene
    from queries.exp2 import _helping_cands, _helping_outcomes, _qa

    scene = build_scene("fig5_milk_unseen", seed=seed, views=1)
    qa = _qa(scene, truth=False)
    sets = [str(e.term) for e in qa.parse.extraction.scenario.events if e.term.name == "set"]
    assert len(sets) == 1
    assert sets[0].endswith(",content,empty)")
    cands = _helping_cands(scene)
    b00 = scene.world.object_index("b00")
    assert cands
    assert all(give == b00 for _, _, _, give in cands)
    outs = _helping_outcomes(scene, qa, cands[:: max(1, len(cands) // 3)])
    assert all(o.needs_state for o in outs)
    assert all(o.correct for o in outs), [o.answer for o in outs]
