"""Compound steps (move, swap, set) as the cameras see them: a ``take`` at the grasp and a
``put`` at the release, so who believes what follows what each person could watch.

Until 2026-12-13 the planner emitted one ``move`` / ``swap`` / ``set`` event at the end of the
action (up to 610 frames after the pick-up), and a person who watched the pick-up and left
kept believing the object was at its origin (notes/exp2-needs.md item 10).
"""

from __future__ import annotations

import numpy as np
import pytest

from perception.sim import build_scene
from perception.sim.randomscript import random_script
from perception.sim.script import parse_script

CUPS = [{"name": "c00", "kind": "cup", "colour": "red", "material": "plastic"},
        {"name": "c01", "kind": "cup", "colour": "red", "material": "plastic"},  # c00's look-alike
        {"name": "c02", "kind": "cup", "colour": "blue", "material": "ceramic"}]


def _scene(steps: list[dict], at: dict[str, str]):  # type: ignore[no-untyped-def]
    return build_scene(parse_script({
        "name": "compound", "objects": CUPS, "agents": ["h00", "h01"],
        "initial": {"at": at, "agents": {"h00": "room1", "h01": "room1"}}, "steps": steps}), views=1)


def _frame(scene, term: str) -> int:  # type: ignore[no-untyped-def]
    return next(e.frame for e in scene.events if e.term == term)


@pytest.fixture(scope="module")
def swap_scene():
    """h01 swaps c00 (basket1) with its look-alike c01 (table1); h00 walks out meanwhile."""
    return _scene([{"agent": "h01", "do": "swap", "objects": ["c00", "c01"]},
                   {"agent": "h00", "do": "exit", "at": 60}],
                  {"c00": "basket1", "c01": "table1", "c02": "shelf1"})


def test_swap_is_take_put_take_put_at_the_hand_changes(swap_scene) -> None:
    ev = [(e.frame, e.term) for e in swap_scene.events if e.name in ("take", "put", "swap")]
    grasp, exchange = _frame(swap_scene, "take(h01,c00)"), _frame(swap_scene, "take(h01,c01)")
    release = _frame(swap_scene, "put(h01,c01,basket1)")
    assert ev == [(grasp, "take(h01,c00)"), (exchange, "take(h01,c01)"),
                  (exchange, "put(h01,c00,table1)"), (release, "put(h01,c01,basket1)")]
    tl = swap_scene.timeline
    assert tl.held_by[grasp - 1, 0] == -1
    assert tl.held_by[grasp, 0] == 1
    assert tl.held_by[exchange, 0] == -1
    assert tl.held_by[exchange, 1] == 1
    assert tl.held_by[release, 1] == -1


def test_watcher_who_leaves_after_the_grasp_believes_the_object_held(swap_scene) -> None:
    grasp, exchange = _frame(swap_scene, "take(h01,c00)"), _frame(swap_scene, "take(h01,c01)")
    left = _frame(swap_scene, "exit(h00,room1)")
    assert grasp < left < exchange  # the set-up: h00 sees the pick-up, not the exchange
    take = next(e for e in swap_scene.events if e.term == "take(h01,c00)")
    assert take.witnesses == ("h00", "h01")
    end = swap_scene.n_frames - 1
    # not at its origin (basket1, where its look-alike now is): what h00 last saw
    assert swap_scene.beliefs.location("h00", "c00", end) == ("held", "h01")
    assert swap_scene.beliefs.location("h00", "c01", end) == ("at", "table1")
    assert swap_scene.beliefs.location("h01", "c00", end) == ("at", "table1")
    assert swap_scene.beliefs.location("h01", "c01", end) == ("at", "basket1")


def test_watcher_of_a_move_out_of_the_room_believes_it_carried_off() -> None:
    # h01 moves c00 from table1 to room 2; its look-alike c01 stays on table1 in h00's view
    scene = _scene([{"agent": "h01", "do": "move", "object": "c00", "place": "table2"}],
                   {"c00": "table1", "c01": "table1", "c02": "shelf1"})
    assert [e.term for e in scene.events if e.name in ("take", "put", "move")] == [
        "take(h01,c00)", "put(h01,c00,table2)"]
    put = next(e for e in scene.events if e.term == "put(h01,c00,table2)")
    assert put.witnesses == ("h01",)
    end = scene.n_frames - 1
    assert scene.beliefs.location("h00", "c00", end) == ("held", "h01")
    assert scene.beliefs.location("h01", "c00", end) == ("at", "table2")


def test_set_is_take_set_put() -> None:
    scene = build_scene("fig5_milk_unseen", seed=0, views=1)
    ev = [(e.frame, e.term) for e in scene.events if e.args[1:2] == ("b01",) and e.name != "reach"]
    grasp, release = ev[0][0], ev[1][0]
    assert [t for _, t in ev] == ["take(h01,b01)", "set(h01,b01,content,empty)", "put(h01,b01,table1)"]
    assert ev[2][0] == release
    assert release - grasp >= 45  # the 1.5 s of handling lie between the grasp and the release


@pytest.mark.parametrize("seed", [1002, 2004])
def test_every_hand_change_is_a_take_or_put(seed: int) -> None:
    """held_by changes frame by frame exactly where take / put events are (random scenes)."""
    from perception.sim.layout import default_world
    from perception.sim.scene import simulate

    script = random_script(seed, frames=2272, name="scene")
    tl = simulate(script, default_world(1), 2272)
    w = tl.world
    got = sorted((e.frame, e.name, e.args[1]) for e in tl.events if e.name in ("take", "put", "move", "swap"))
    want = []
    for o, spec in enumerate(w.objects):
        col = tl.held_by[:, o]
        for f in np.flatnonzero(col[1:] != col[:-1]) + 1:
            if col[f - 1] >= 0:
                want.append((int(f), "put", spec.name))
            if col[f] >= 0:
                want.append((int(f), "take", spec.name))
    assert got == sorted(want)
    assert len(want) > 4


def test_second_object_is_carried_in_the_left_hand() -> None:
    """fig4_noodle_same: h01 carries n01 and takes n00; the one grasped last is in the right
    hand, the other at the left wrist (not at one point, where look-alikes are one blob)."""
    from perception.sim.layout import default_world
    from perception.sim.scene import simulate
    from perception.sim.world import KINDS

    tl = simulate("fig4_noodle_same", default_world(1), 2506)
    w = tl.world
    n0, n1, h01 = w.object_index("n00"), w.object_index("n01"), w.agent_index("h01")
    both = np.flatnonzero((tl.held_by[:, n0] == h01) & (tl.held_by[:, n1] == h01))
    assert len(both) > 30
    half = np.array([0.0, 0.0, KINDS["noodle"][2] / 2.0], dtype=np.float32)
    f = both[len(both) // 2]
    assert np.allclose(tl.obj_pos[f, n0] + half, tl.body[f, h01, 10])  # n00, grasped last: right
    assert np.allclose(tl.obj_pos[f, n1] + half, tl.body[f, h01, 9])  # n01: left
    assert np.linalg.norm(tl.obj_pos[f, n0] - tl.obj_pos[f, n1]) > 0.2
    alone = np.flatnonzero((tl.held_by[:, n1] == h01) & (tl.held_by[:, n0] < 0))
    assert np.allclose(tl.obj_pos[alone, n1] + half, tl.body[alone, h01, 10])
