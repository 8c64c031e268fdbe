"""Event extraction (kb.events) on hand-made runs and on a short simulated scene's truth."""

from __future__ import annotations

import numpy as np
import pytest

from kb.events import ParsedScene, extract_events, room_runs
from kb.fusion.states import StateRun
from kb.model import PlaceSpec
from queries.engine import KB


def _parsed() -> ParsedScene:
    T = 200
    room = np.zeros((T, 2), dtype=np.int64)
    room[60:140, 0] = -1  # sally leaves, comes back at 140
    runs = (
        StateRun(0, "held", "sally", 0, 30),
        StateRun(0, "at", "box", 30, 80),
        StateRun(0, "held", "anne", 80, 84),  # flicker: too short, still a take/put by its neighbours
        StateRun(0, "held", "anne", 84, 110),
        StateRun(0, "at", "basket", 110, 201),
    )
    places = {"basket": PlaceSpec("room1", True), "box": PlaceSpec("room1", False)}
    return ParsedScene("t", {"o0": {"kind": "ball"}}, runs, ("sally", "anne"), room, ("room1",), places)


def test_extraction_gives_sally_anne_events_in_frame_order() -> None:
    ex = extract_events(_parsed())
    assert [str(e.term) for e in ex.scenario.events] == [
        "put(sally,o0,box)", "exit(sally,room1)", "take(anne,o0)", "put(anne,o0,basket)", "enter(sally,room1)"]
    assert ex.frames == (30, 60, 80, 110, 140)
    assert [e.time for e in ex.scenario.events] == [0, 1, 2, 3, 4]
    assert all(0.0 < c <= 1.0 for c in ex.confidence)
    assert ex.step_at(79) == 2 and ex.step_at(80) == 3 and ex.step_at(199) == 5


def test_extracted_scenario_answers_false_belief() -> None:
    ex = extract_events(_parsed())
    kb = KB.from_scenario(ex.scenario)
    assert [a.bindings for a in kb.ask("believes(sally, at(o0, P))", explain=False)] == [{"P": "box"}]
    assert [a.bindings for a in kb.ask("believes(anne, at(o0, P))", explain=False)] == [{"P": "basket"}]


def test_room_runs_absorbs_short_flicker() -> None:
    seq = np.array([0] * 30 + [1] * 4 + [0] * 30 + [-1] * 40)
    assert room_runs(seq, 10) == [(0, 0, 64), (-1, 64, 104)]


@pytest.mark.parametrize("name", ["fig1_sally_anne"])
def test_truth_parse_of_paper_scene_matches_its_events(name: str) -> None:
    from perception.sim import build_scene
    from queries.exp2_parse import parse_from_truth

    scene = build_scene(name, seed=0, views=1)
    ex = parse_from_truth(scene).extraction
    got = [(f, str(e.term)) for f, e in zip(ex.frames, ex.scenario.events, strict=True)]
    # move(h01,m00,basket1) is compound in the simulator: a take at the grasp, a put at release
    assert got == [(51, "put(h00,m00,box1)"), (267, "exit(h00,room1)"), (446, "take(h01,m00)"),
                   (576, "put(h01,m00,basket1)"), (719, "enter(h00,room1)")]
    kb = KB.from_scenario(ex.scenario)
    assert [a.bindings for a in kb.ask("believes(h00, at(m00, P))", explain=False)] == [{"P": "box1"}]


def test_unseen_put_rests_where_the_object_was_last_held() -> None:
    from types import SimpleNamespace

    import numpy as np

    from kb.fusion import Place
    from kb.fusion.states import StateRun
    from queries.exp2_parse import unseen_puts

    places = [Place("table1", 1.7, 1.5, 3.3, 2.5, 0.75), Place("basket1", 4.35, 1.85, 4.65, 2.15, 0.03)]
    # entity 0 held over frames 0-19 ending above the basket, then "at table1" (the fusion's
    # guess) with no detection: put into the basket unseen. Entity 1: the same, but seen
    # on the table after the put, so its place stands.
    frame = np.tile(np.arange(40), 2)
    entity = np.repeat([0, 1], 40)
    pos = np.zeros((80, 3))
    pos[:, :2] = [4.2, 2.0]
    pos[20:40, :2] = [3.3, 1.45]
    pos[60:80, :2] = [3.3, 1.45]
    seen1 = np.column_stack([np.zeros(20), np.arange(20, 40), np.zeros(20), np.zeros(20), np.ones(20)])
    res = SimpleNamespace(frame=frame, entity=entity, position=pos, assigned=seen1.astype(np.int64))
    runs = [StateRun(0, "held", "agent0", 0, 20), StateRun(0, "at", "table1", 20, 40),
            StateRun(1, "held", "agent0", 0, 20), StateRun(1, "at", "table1", 20, 40)]
    out = unseen_puts(runs, res, places)
    assert [(r.relation, r.value) for r in out] == [("held", "agent0"), ("at", "basket1"),
                                                    ("held", "agent0"), ("at", "table1")]


def test_held_object_unseen_beside_its_seen_holder_was_put_down() -> None:
    from types import SimpleNamespace

    import numpy as np

    from kb.fusion import Place
    from kb.fusion.states import StateRun
    from queries.exp2_parse import unseen_holds

    places = [Place("basket2", 9.35, 1.85, 9.65, 2.15, 0.03)]
    # entity 0 "held" by agent 0 over frames 0-149, detected on 0-20 (last above the basket),
    # then "held" by agent 1 (seen again at 150): agent 0 is detected throughout, so the
    # object was put in the basket at 21.
    frame = np.arange(200)
    pos = np.tile([9.3, 2.2, 1.0], (200, 1))
    obj = [(0, f, 0, 0, 0) for f in [*range(21), *range(150, 200)]]
    ag = [(0, f, 1, 0, 0) for f in range(200)]
    res = SimpleNamespace(frame=frame, entity=np.zeros(200, dtype=np.int64), position=pos,
                          assigned=np.array(obj + ag, dtype=np.int64))
    runs = [StateRun(0, "held", "agent0", 0, 150), StateRun(0, "held", "agent1", 150, 200)]
    out = unseen_holds(runs, res, places)
    assert [(r.relation, r.value, r.start, r.end) for r in out] == [
        ("held", "agent0", 0, 21), ("at", "basket2", 21, 150), ("held", "agent1", 150, 200)]
    # seen again in the same hands away from the basket: carried (hidden by the body), the run stands
    carried = [StateRun(0, "held", "agent0", 0, 200)]
    moved = pos.copy()
    moved[150:, :2] = [7.0, 3.0]
    res_carried = SimpleNamespace(frame=frame, entity=res.entity, position=moved, assigned=res.assigned)
    assert unseen_holds(carried, res_carried, places) == carried
    # seen again beside the basket it vanished at: put in and taken out again, by the agent
    # nearest it then (agent 1 at 0.3 m; agent 0 is 3 m away)
    agents = SimpleNamespace(agent_frame=np.repeat(frame, 2), agent=np.tile([0, 1], 200),
                             agent_position=np.tile([[6.3, 2.2, 0.0], [9.3, 2.5, 0.0]], (200, 1)))
    res_back = SimpleNamespace(frame=frame, entity=res.entity, position=pos, assigned=res.assigned, **vars(agents))
    assert [(r.relation, r.value, r.start, r.end) for r in unseen_holds(carried, res_back, places)] == [
        ("held", "agent0", 0, 21), ("at", "basket2", 21, 150), ("held", "agent1", 150, 200)]
    # the holder unseen too (carried through the corridor, seen again elsewhere): the run stands
    res_away = SimpleNamespace(frame=frame, entity=res.entity, position=moved, assigned=np.array(obj, dtype=np.int64))
    assert unseen_holds(runs[:1], res_away, places) == runs[:1]


def test_object_first_seen_held_beside_a_basket_came_out_of_it() -> None:
    from types import SimpleNamespace

    import numpy as np

    from kb.fusion import Place
    from kb.fusion.states import StateRun
    from queries.exp2_parse import unseen_origins

    places = [Place("table1", 1.7, 1.5, 3.3, 2.5, 0.75), Place("basket1", 4.35, 1.85, 4.65, 2.15, 0.03)]
    frame = np.concatenate([np.arange(100, 200), np.arange(100, 200)])
    entity = np.repeat([0, 1], 100)
    pos = np.zeros((200, 3))
    pos[:100] = [4.2, 2.3, 1.0]  # born held next to the basket
    pos[100:] = [2.5, 2.6, 1.0]  # born held next to the table (not a hiding place)
    res = SimpleNamespace(frame=frame, entity=entity, position=pos)
    runs = [StateRun(0, "held", "agent0", 100, 200), StateRun(1, "held", "agent0", 100, 200)]
    out = unseen_origins(runs, res, places)
    assert out == [StateRun(0, "at", "basket1", 0, 100), *runs]


def test_held_run_ends_where_the_wrists_leave_the_object() -> None:
    from types import SimpleNamespace

    import numpy as np

    from kb.fusion import Place
    from kb.fusion.states import StateRun
    from queries.exp2_hands import hand_releases
    from queries.exp2_parse import _nearest_place

    places = [Place("table1", 1.7, 1.5, 3.3, 2.5, 0.75)]
    T = 100
    frame = np.arange(T)
    # one view: the cup's box stays at (300, 300); the wrists are on it until frame 40,
    # then 80 px away (the person stands by the table, hands down)
    objs = SimpleNamespace(frame=frame, box=np.tile([295.0, 290.0, 10.0, 20.0], (T, 1)))
    kp = np.zeros((T, 17, 3))
    kp[:, 9:11, :2] = [300.0, 300.0]
    kp[40:, 9:11, :2] = [300.0, 380.0]
    poses = SimpleNamespace(frame=frame, keypoints=kp)
    asg = np.array([(0, f, 0, 0, 0) for f in range(T)] + [(0, f, 1, 0, 0) for f in range(T)], dtype=np.int64)
    res = SimpleNamespace(frame=frame, entity=np.zeros(T, dtype=np.int64), position=np.tile([1.8, 1.6, 1.0], (T, 1)),
                          assigned=asg)
    scene = SimpleNamespace(objects=[objs], poses=[poses])
    out = hand_releases([StateRun(0, "held", "agent0", 0, T)], res, scene, places, _nearest_place)
    assert out == [StateRun(0, "held", "agent0", 0, 40), StateRun(0, "at", "table1", 40, T)]
    # wrists on the object throughout: still held
    kp[40:, 9:11, :2] = [300.0, 300.0]
    assert hand_releases([StateRun(0, "held", "agent0", 0, T)], res, scene, places, _nearest_place) == [
        StateRun(0, "held", "agent0", 0, T)]


def test_person_unseen_for_long_left_when_last_seen() -> None:
    """A short unseen gap keeps the room; a long one is out of every room from its first
    frame (not ``gap`` frames later), also at the end of the scene."""
    from types import SimpleNamespace

    import numpy as np

    from queries.exp2_parse import _agent_rooms

    room = SimpleNamespace(contains=lambda xy: np.asarray(xy)[..., 0] < 5.0)
    seen = [*range(0, 50), *range(70, 100), *range(200, 250)]  # gaps: 19 frames, 99 frames, to the end (50)
    frames = np.array(seen)
    res = SimpleNamespace(assigned=np.column_stack([np.zeros(len(seen)), frames, np.ones(len(seen)),
                                                    np.zeros(len(seen)), np.zeros(len(seen))]).astype(np.int64),
                          agent_frame=frames, agent=np.zeros(len(seen), dtype=np.int64),
                          agent_position=np.tile([1.0, 1.0, 0.0], (len(seen), 1)))
    scene = SimpleNamespace(n_frames=300, world=SimpleNamespace(rooms=[room]))
    got = _agent_rooms(scene, res, 1, gap=45)[:, 0]
    assert (got[:100] == 0).all()
    assert (got[100:200] == -1).all()
    assert (got[200:250] == 0).all()
    assert (got[250:] == -1).all()


def test_unseen_put_after_an_unknown_flicker_rests_where_last_held() -> None:
    """The fusion's frame of "unknown" between the held run and its guessed surface does not
    hide the unseen put: the following at run takes the container too."""
    from types import SimpleNamespace

    import numpy as np

    from kb.fusion import Place
    from kb.fusion.states import StateRun
    from queries.exp2_parse import unseen_puts

    places = [Place("table1", 1.7, 1.5, 3.3, 2.5, 0.75), Place("basket1", 4.35, 1.85, 4.65, 2.15, 0.03)]
    pos = np.tile([4.2, 2.0, 1.0], (40, 1))
    pos[21:, :] = [3.3, 1.45, 0.75]
    res = SimpleNamespace(frame=np.arange(40), entity=np.zeros(40, dtype=np.int64), position=pos,
                          assigned=np.zeros((0, 5), dtype=np.int64))
    runs = [StateRun(0, "held", "agent0", 0, 20), StateRun(0, "at", "unknown", 20, 21),
            StateRun(0, "at", "table1", 21, 40)]
    assert [r.value for r in unseen_puts(runs, res, places)] == ["agent0", "basket1", "basket1"]


def test_put_by_a_holder_who_left_is_by_the_person_in_the_room() -> None:
    """The tracker's holder of a box has left the room when it is put down; the person who
    is in the room then (and was there when it was taken) put it."""
    T = 200
    room = np.zeros((T, 2), dtype=np.int64)
    room[50:, 0] = -1  # sally leaves at 50
    runs = (StateRun(0, "at", "box", 0, 40), StateRun(0, "held", "sally", 40, 120),
            StateRun(0, "at", "basket", 120, 201))
    places = {"basket": PlaceSpec("room1", True), "box": PlaceSpec("room1", False)}
    parsed = ParsedScene("t", {"o0": {"kind": "ball"}}, runs, ("sally", "anne"), room, ("room1",), places)
    got = [str(e.term) for e in extract_events(parsed, present_holders=True).scenario.events]
    assert got == ["take(anne,o0)", "exit(sally,room1)", "put(anne,o0,basket)"]
    assert [str(e.term) for e in extract_events(parsed).scenario.events] == [
        "take(sally,o0)", "exit(sally,room1)", "put(sally,o0,basket)"]
