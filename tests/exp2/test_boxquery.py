"""Box queries and the Experiment 2 harness on a short paper scene (ground-truth tracks and
the detections pipeline), plus the CLI."""

from __future__ import annotations

import json

import pytest

from perception.sim import build_scene
from queries.boxquery import BoxQA
from queries.exp2 import gt_should_give, iou, run_exp2
from queries.exp2_parse import parse_from_truth


@pytest.fixture(scope="module")
def sally():
    return build_scene("fig1_sally_anne", seed=0, views=1)


def test_box_query_with_truth_tracks_reads_the_true_belief(sally) -> None:
    import numpy as np

    from queries.exp2 import _belief_candidates, _stratified

    rng = np.random.default_rng(0)
    picks = _stratified(_belief_candidates(sally, rng, [0], 3000, True, "all"), 6)
    assert picks
    vt = sally.truths[0]
    qa = BoxQA(sally.world, parse_from_truth(sally), sally.objects)
    queries = [(t_o, tuple(vt.obj_box[t_o, o]), tuple(vt.agent_box[t_q, a]), t_q)
               for o, a, _, t_o, _, _, t_q, *_ in picks]
    answers = qa.single_view(queries)
    for (o, a, *_, place, _false), ans in zip(picks, answers, strict=True):
        assert ans.agent == sally.world.agents[a].name
        assert ans.place == place, ans.why


def test_gt_should_give_follows_the_semantics_for_the_milk_scene() -> None:
    scene = build_scene("fig5_milk_unseen", seed=3, views=1)
    w = scene.world
    reach = [e for e in scene.events if e.name == "reach" and e.args == ("h02", "b01")]
    assert reach
    give = gt_should_give(scene, w.agent_index("h02"), w.object_index("b01"), reach[-1].frame + 20)
    # h02 did not see b01 emptied: she wants a full milk box, not b01
    assert give is not None and w.objects[give].name != "b01"


def test_harness_on_a_short_scene_counts_every_query(sally) -> None:
    summary, rows = run_exp2([], [sally], seed=0, truth=True, n_multi=0, n_single=10, sampling="all")
    single = summary["single_view"]
    assert single["queries"] == len(rows) == 10
    kinds = {r.kind for r in rows}
    assert kinds <= {"true_belief", "false_belief", "helping"}
    assert 0.0 <= single["overall"] <= 1.0 and 0.0 <= single["random"] <= 1.0
    assert single["overall"] == sum(r.correct for r in rows) / 10


def test_iou_identity_and_disjoint() -> None:
    assert iou((0, 0, 5, 5), (0, 0, 5, 5)) == 1.0
    assert iou((0, 0, 5, 5), (10, 10, 5, 5)) == 0.0


def test_cli_ask_box_rejects_a_bad_box(capsys) -> None:
    from queries.cli import main

    code = main(["ask-box", "fig1_sally_anne", "--object", "0:10:1,2,3",
                 "--person", "0:10:1,2,3,4", "--at", "5"])
    assert code == 2 and "expected x,y,w,h" in capsys.readouterr().err


def test_predecessor_is_the_lookalike_last_seen_where_the_object_was_born() -> None:
    from types import SimpleNamespace

    import numpy as np

    from queries.exp2_parse import Parse

    # o0 lives in frames 0-9 at x = 1.0, o1 (same look) is born at frame 10 at x = 1.05,
    # o2 (same look) sits at x = 3.0 all along, o3 looks different and sits at x = 1.05
    frame = np.concatenate([np.arange(10), np.arange(10, 20), np.arange(20), np.arange(20)])
    entity = np.repeat([0, 1, 2, 3], [10, 10, 20, 20])
    x = np.repeat([1.0, 1.05, 3.0, 1.05], [10, 10, 20, 20])
    pos = np.column_stack([x, np.zeros_like(x), np.full_like(x, 0.75)])
    red, blue = {"colour": "red"}, {"colour": "blue"}
    parse = Parse(frame, entity, pos, np.zeros(len(x), dtype=np.int64), frame[:0], entity[:0], pos[:0],
                  ("o0", "o1", "o2", "o3"), (), {"o0": red, "o1": red, "o2": red, "o3": blue}, None, "test")
    qa = SimpleNamespace(parse=parse)
    assert BoxQA._predecessor(qa, "o1") == "o0"
    assert BoxQA._predecessor(qa, "o3") is None


def test_sally_anne_sampling_asks_about_moved_objects_and_spreads_over_beliefs() -> None:
    import numpy as np

    from queries.exp2 import _belief_candidates, _moved, _stratified

    scene = build_scene("fig3_twin_cups", seed=0, views=1)
    rng = np.random.default_rng(0)
    picks = _stratified(_belief_candidates(scene, rng, [0], 3000, True), 12)
    assert picks
    moved = _moved(scene)
    assert all(moved[t_q, o] for o, _, _, _, _, _, t_q, *_ in picks)
    beliefs = [(o, a, place) for o, a, *_, place, _false in picks]
    # round-robin over beliefs: no belief is asked twice before every belief is asked once
    first_repeat = next((i for i, b in enumerate(beliefs) if b in beliefs[:i]), len(beliefs))
    assert len(set(beliefs[:first_repeat])) == first_repeat


def test_single_view_helping_quota_and_state_flag() -> None:
    seen, unseen = (build_scene(n, seed=0, views=1) for n in ("fig5_milk_seen", "fig5_milk_unseen"))
    summary, rows = run_exp2([], [seen, unseen], seed=0, truth=True, n_multi=0, n_single=10)
    helping = [r for r in rows if r.kind == "helping"]
    assert summary["single_view"]["queries"] == len(rows) == 10
    assert {r.scene for r in helping} == {"fig5_milk_seen", "fig5_milk_unseen"}
    assert len(helping) == 2
    # only the box emptied unseen needs the content to be perceived
    assert [r.needs_state for r in helping if r.scene == "fig5_milk_unseen"] == [True]
    assert [r.needs_state for r in helping if r.scene == "fig5_milk_seen"] == [False]
    assert summary["single_view"]["helping_needs_state"] == 1


def test_a_lookalike_still_live_after_the_birth_is_no_predecessor() -> None:
    from types import SimpleNamespace

    import numpy as np

    from queries.exp2_parse import Parse

    # o0 sits at x = 1.0 over frames 0-99 (another milk box next to it); o1 is born at
    # frame 0 at x = 1.05: o0 is no earlier identity of o1.
    frame = np.concatenate([np.arange(100), np.arange(100)])
    entity = np.repeat([0, 1], 100)
    x = np.repeat([1.0, 1.05], 100)
    pos = np.column_stack([x, np.zeros_like(x), np.full_like(x, 0.75)])
    white = {"colour": "white"}
    parse = Parse(frame, entity, pos, np.zeros(len(x), dtype=np.int64), frame[:0], entity[:0], pos[:0],
                  ("o0", "o1"), (), {"o0": white, "o1": white}, None, "test")
    assert BoxQA._predecessor(SimpleNamespace(parse=parse), "o1") is None


def test_a_lookalike_kept_alive_without_detections_is_a_predecessor() -> None:
    """o0 is last detected at frame 9 and kept by the fusion to frame 99; o1 is born at 50
    where o0 was: o0 is o1's earlier identity. Detected to frame 99, it is another object."""
    from types import SimpleNamespace

    import numpy as np

    from queries.exp2_parse import Parse

    frame = np.concatenate([np.arange(100), np.arange(50, 100)])
    entity = np.repeat([0, 1], [100, 50])
    pos = np.column_stack([np.full(150, 1.0), np.zeros(150), np.full(150, 0.75)])
    white = {"colour": "white"}

    def parse(last_seen: int) -> Parse:
        seen = [(0, f, 0, 0, 0) for f in range(last_seen + 1)] + [(0, f, 0, 1, 1) for f in range(50, 100)]
        return Parse(frame, entity, pos, np.zeros(150, dtype=np.int64), frame[:0], entity[:0], pos[:0],
                     ("o0", "o1"), (), {"o0": white, "o1": white}, None, "test",
                     np.array(seen, dtype=np.int64))

    assert BoxQA._predecessor(SimpleNamespace(parse=parse(9)), "o1") == "o0"
    assert BoxQA._predecessor(SimpleNamespace(parse=parse(99)), "o1") is None


def test_drawer_writes_one_picture_per_kind_and_outcome(sally, tmp_path) -> None:
    from queries.cli_exp2 import _drawer

    run_exp2([], [sally], seed=0, truth=True, n_multi=0, n_single=4, sampling="all", on_answer=_drawer(tmp_path, 1))
    pngs = sorted(p.name for p in tmp_path.glob("*.png"))
    assert pngs
    assert all(p.split("_")[0] in ("true", "false") for p in pngs)
    assert len(pngs) == len({tuple(p.split("_")[:3]) for p in pngs})  # one per (kind, outcome)


def test_a_drawn_box_has_the_size_of_the_object_kind() -> None:
    scene = build_scene("fig5_milk_seen", seed=0, views=1)
    qa = BoxQA(scene.world, parse_from_truth(scene))
    w = scene.world
    for name in ("b01", "c00"):
        j = w.object_index(name)
        _, box = qa._draw(scene.timeline.obj_pos[100, j].astype(float), 100, name)
        assert iou(box, tuple(float(v) for v in scene.truths[0].obj_box[100, j])) > 0.5, name


def test_detected_on_finds_a_lookalike_detection_on_the_place() -> None:
    """Step 3 without a free look-alike in the parse: a detection with the object's attributes
    on the believed place (fig3: identical red cups on table1 at frame 300)."""
    scene = build_scene("fig3_twin_cups", seed=0, views=1)
    qa = BoxQA(scene.world, parse_from_truth(scene), scene.objects)
    w, vt, f = scene.world, scene.truths[0], 300
    c01 = w.objects[w.object_index("c01")]
    on_table = [o for o in range(len(w.objects)) if scene.timeline.place_of[f, o] == w.place_index("table1")
                and w.objects[o].appearance == c01.appearance]
    assert on_table
    view, box = qa._detected_on({"colour": "red", "material": c01.attr("material"), "kind": "cup"}, "table1", f)
    assert view == 0
    assert max(iou(box, tuple(vt.obj_box[f, o])) for o in on_table) > 0.5
    # no detection of that look on a place without such a cup
    assert qa._detected_on({"colour": "red", "material": c01.attr("material"), "kind": "cup"}, "box1", f) is None


def test_loose_match_votes_the_entity_of_low_iou_detections_nearby(sally) -> None:
    """locate_object's last resort: detections a few frames away overlapping the query box only
    loosely (IoU above LOOSE_IOU, below MATCH_IOU) vote for the entity they were given."""
    from dataclasses import replace
    from types import SimpleNamespace

    import numpy as np

    from queries.boxquery import LOOSE_IOU, MATCH_IOU, WINDOW

    parse = parse_from_truth(sally)
    e = next(i for i, n in enumerate(parse.names) if n)
    frames = np.array([100, 103, 103, 130], dtype=np.int64)  # 130 is outside the window
    boxes = np.array([[5, 10, 20, 20], [10, 10, 20, 20], [200, 200, 20, 20], [10, 10, 20, 20]], dtype=np.float64)
    table = SimpleNamespace(frame=frames, box=boxes)
    # detection p of each frame (its index among that frame's rows) -> entity
    assigned = np.array([[0, 100, 0, 0, e], [0, 103, 0, 0, e], [0, 103, 0, 1, e + 1], [0, 130, 0, 0, e]])
    qa = BoxQA(sally.world, replace(parse, assigned=assigned), [table])
    query = (22.0, 10.0, 20.0, 20.0)  # IoU 0.25 with the frame-103 box, 0.08 with the frame-100 one
    assert LOOSE_IOU < iou(query, tuple(boxes[1])) <= MATCH_IOU
    assert iou(query, tuple(boxes[0])) <= LOOSE_IOU
    assert qa._loose_match(0, 103 + WINDOW, query) == parse.names[e]
    assert qa._loose_match(0, 103 + WINDOW + 1, query) is None  # out of reach of every detection
    assert qa._loose_match(0, 103, (300.0, 300.0, 5.0, 5.0)) is None  # overlaps nothing
