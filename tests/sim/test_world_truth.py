"""Ground-truth consistency: holders vs places, event replay, beliefs of the paper set-ups."""

from __future__ import annotations

import numpy as np
import pytest

from perception.sim import PAPER_SCRIPTS, build_scene
from perception.sim.beliefs import true_token
from perception.sim.formats.truth import state_at
from perception.sim.layout import camera_coverage, default_world


def _replay(initial: dict, events) -> dict:
    at, held, inn = dict(initial["at"]), dict(initial["held"]), dict(initial["in"])
    for e in events:
        a = e.args
        if e.name == "enter":
            inn[a[0]] = a[1]
        elif e.name == "exit":
            inn.pop(a[0], None)
        elif e.name == "take":
            at.pop(a[1])
            held[a[1]] = a[0]
        elif e.name == "put":
            assert held.pop(a[1]) == a[0]
            at[a[1]] = a[2]
        elif e.name == "move":
            at.pop(a[1], None)
            held.pop(a[1], None)
            at[a[1]] = a[2]
        elif e.name == "swap":
            at[a[1]], at[a[2]] = at[a[2]], at[a[1]]
    return {"at": at, "held": held, "in": inn}


def _check_consistent(scene) -> None:
    tl = scene.timeline
    # a held object is at no place; a resting object has exactly one place
    assert np.all((tl.held_by >= 0) != (tl.place_of >= 0))
    # no two resting objects share a position
    for f in range(0, tl.n_frames, 97):
        rest = tl.obj_pos[f][tl.place_of[f] >= 0]
        d = np.linalg.norm(rest[:, None, :2] - rest[None, :, :2], axis=-1) + np.eye(len(rest)) * 9
        assert d.min() > 0.05
    # events replay from the initial state to the final state
    final = _replay(state_at(scene, 0), scene.events)
    assert final == state_at(scene, tl.n_frames - 1)


@pytest.mark.parametrize("name", PAPER_SCRIPTS)
def test_paper_scripts_are_consistent(name: str) -> None:
    _check_consistent(build_scene(name, seed=0, views=1))


def test_random_scene_is_consistent(random_scene) -> None:
    _check_consistent(random_scene)
    names = {e.name for e in random_scene.events}
    assert {"enter", "exit", "take", "put"} <= names


def test_held_object_moves_with_the_hand(fig3_scene) -> None:
    tl = fig3_scene.timeline
    f, o = np.argwhere(tl.held_by >= 0)[50]
    a = tl.held_by[f, o]
    assert np.linalg.norm(tl.obj_pos[f, o] + [0, 0, 0.05] - tl.body[f, a, 10]) < 1e-5


def test_default_views_overlap_in_part() -> None:
    cov = camera_coverage(default_world())
    for a, b in (("cam0", "cam1"), ("cam2", "cam3")):
        shared, only_a, only_b = set(cov[a]) & set(cov[b]), set(cov[a]) - set(cov[b]), set(cov[b]) - set(cov[a])
        assert shared
        assert only_a
        assert only_b


@pytest.mark.parametrize(("name", "agent", "obj", "believed"), [
    ("fig1_sally_anne", "h00", "m00", ("at", "box1")),
    ("fig3_twin_cups", "h00", "c00", ("at", "table1")),
    ("fig4_noodle_same", "h00", "n00", ("at", "microwave1")),
    ("fig4_noodle_diff", "h00", "n00", ("at", "table1")),
])
def test_paper_beliefs(name: str, agent: str, obj: str, believed) -> None:
    """Hand-written answers of the paper's figures (where does the person think it is?)."""
    s = build_scene(name, seed=0, views=1)
    assert s.beliefs.location(agent, obj, s.n_frames - 1) == believed


def test_false_belief_is_false_and_control_is_true() -> None:
    s = build_scene("fig4_noodle_same", seed=0, views=1)
    o = s.world.object_index("n00")
    assert true_token(s.timeline, o, s.n_frames - 1) == ("at", "table1")
    unseen = build_scene("fig5_milk_unseen", seed=0, views=1)
    seen = build_scene("fig5_milk_seen", seed=0, views=1)
    assert unseen.beliefs.value("h02", "b01", "content", unseen.n_frames - 1) == "full"
    assert seen.beliefs.value("h02", "b01", "content", seen.n_frames - 1) == "empty"


def test_witnesses_are_the_people_in_the_room(fig3_scene) -> None:
    take = next(e for e in fig3_scene.events if e.name == "take")
    assert take.term == "take(h02,c00)"
    assert take.witnesses == ("h02",)
    put1 = next(e for e in fig3_scene.events if e.term == "put(h01,c01,table1)")
    assert put1.witnesses == ("h00", "h01")


def test_interaction_counts(fig3_scene) -> None:
    assert fig3_scene.interactions("c00") == 2  # held from the start, then taken by h02
    assert fig3_scene.interactions("c01") == 1
    assert fig3_scene.interactions("c04") == 0
    assert fig3_scene.interactions("c00", frame=10) == 1


def test_script_errors_name_the_step(tmp_path) -> None:
    from kb.errors import ScenarioError
    from perception.sim.script import parse_script

    data = {"name": "bad", "objects": [{"name": "c00", "kind": "cup", "colour": "red", "material": "paper"}],
            "initial": {"at": {"c00": "table1"}, "agents": {"h00": "room1"}},
            "steps": [{"agent": "h00", "do": "take", "object": "c00"},
                      {"agent": "h00", "do": "put", "object": "c00", "place": "tabel1"}]}
    with pytest.raises(ScenarioError, match=r"script bad: steps\[1\] \(h00 put\): unknown place 'tabel1'.*did you mean 'table1'"):
        build_scene(parse_script(data), views=1)
