"""Experiment 1 harness: query sampling, the scoring rule, Table I, the CLI's JSON."""

from __future__ import annotations

import json

import numpy as np
import pytest
from click.testing import CliRunner

from kb.fusion.config import FusionConfig
from queries import exp1, exp1_held


@pytest.fixture(scope="module")
def scene():  # type: ignore[no-untyped-def]
    from perception.sim.api import build_scene
    from perception.sim.randomscript import random_script

    return build_scene(random_script(7, frames=400), seed=7, frames=400)


def test_queries_show_the_object_at_t_and_some_view_at_tq(scene) -> None:  # type: ignore[no-untyped-def]
    q = exp1.sample_queries(scene, 300, np.random.default_rng(0))
    assert len(q) == 300
    for k, o, t, tq, b in zip(q.view, q.obj, q.t, q.t_q, q.box, strict=True):
        assert scene.truths[k].obj_vis[t, o] >= exp1.MIN_VISIBILITY
        assert np.array_equal(b, scene.truths[k].obj_box[t, o])
        assert max(vt.obj_vis[tq, o] for vt in scene.truths) >= exp1.MIN_VISIBILITY


def test_interaction_counts_match_the_scene(scene) -> None:  # type: ignore[no-untyped-def]
    q = exp1.sample_queries(scene, 200, np.random.default_rng(1))
    names = [o.name for o in scene.world.objects]
    for o, t, tq, between, total in zip(
        q.obj, q.t, q.t_q, q.interactions, q.scene_interactions, strict=True
    ):
        lo, hi = min(t, tq), max(t, tq)
        name = names[o]
        assert total == scene.interactions(name)
        assert between == scene.interactions(name, hi + 1) - scene.interactions(name, lo + 1)
    assert q.scene_interactions.max() >= 1  # the scene has handled cups


def test_score_accepts_either_visible_view_and_rejects_bad_boxes(scene) -> None:  # type: ignore[no-untyped-def]
    q = exp1.sample_queries(scene, 200, np.random.default_rng(2))
    views = np.full(len(q), -1)
    boxes = np.zeros((len(q), 4))
    for i, (o, tq) in enumerate(zip(q.obj, q.t_q, strict=True)):
        shown = [v for v, vt in enumerate(scene.truths) if vt.obj_reason[tq, o] == exp1.VISIBLE]
        views[i] = shown[-1]  # the last view showing it, not necessarily the query's
        boxes[i] = scene.truths[views[i]].obj_box[tq, o]
    assert exp1.score(scene, q, views, boxes).all()
    shifted = boxes + np.array([1.0, 0.0, 0.0, 0.0]) * boxes[:, 2:3]  # one box width right
    assert not exp1.score(scene, q, views, shifted).any()
    assert not exp1.score(scene, q, np.full(len(q), -1), boxes).any()


def test_run_scene_and_table(scene) -> None:  # type: ignore[no-untyped-def]
    part = exp1.run_scene(scene, 150, FusionConfig(), seed=0)
    tab = exp1.table([part])
    assert tab["queries"] == 150
    assert sum(tab["counts"].values()) == 150
    for name in ("joint", "without_humans"):
        assert part[name].dtype == bool
        assert len(part[name]) == 150
        assert tab[name]["overall"] == pytest.approx(part[name].mean())
    # untouched cups on a short scene are mostly found (the fusion works, not a stub)
    untouched = part["scene"] == 0
    assert part["joint"][untouched].mean() > 0.7


def test_cli_json_layout(tmp_path) -> None:  # type: ignore[no-untyped-def]
    from queries.cli import _attach, cli

    _attach()
    out = tmp_path / "t1.json"
    result = CliRunner().invoke(cli, ["bench", "exp1", "--seed", "3", "--scenes", "1", "--frames", "200",
                                      "--queries", "60", "--hide-progress", "--json", str(out)])  # fmt: skip
    assert result.exit_code == 0, result.output
    data = json.loads(out.read_text())
    assert data["queries"] == 60
    for name in ("joint", "without_humans"):
        assert set(data[name]) == {"0", "1", "2", "3", "overall"}
    assert "joint parsing acc." in result.output


def test_cli_needs_exactly_one_source() -> None:
    from queries.cli import main

    assert main(["bench", "exp1"]) == 2


def test_mot_metrics_perfect_tracks_and_keys(scene) -> None:  # type: ignore[no-untyped-def]
    pytest.importorskip("trackeval")
    from trackeval.metrics import CLEAR, Identity

    vt = scene.truths[0]
    t, o = np.nonzero(vt.obj_reason == exp1.VISIBLE)
    gt = np.column_stack([t, o, vt.obj_box[t, o]]).astype(np.float64)
    from queries.exp1_mot import _trackeval_sequence

    data = _trackeval_sequence(gt, gt.copy())
    assert CLEAR({"PRINT_CONFIG": False}).eval_sequence(data)["MOTA"] == pytest.approx(1.0)
    assert Identity({"PRINT_CONFIG": False}).eval_sequence(data)["IDF1"] == pytest.approx(1.0)
    res = exp1.fuse_scene(scene, FusionConfig())
    out = exp1.mot_metrics(scene, res)
    assert set(out) == {"0", "1", "2", "3", "global"}
    assert 0.5 < out["global"]["IDF1"] <= 1.0
    assert out["global"]["MOTA"] <= 1.0


def test_failures_count_every_wrong_joint_answer(scene) -> None:  # type: ignore[no-untyped-def]
    part = exp1.run_scene(scene, 150, FusionConfig(), seed=0, joint_only=True, failures=True)
    reasons = part["failures"]
    assert sum(reasons.values()) == int((~part["joint"]).sum())
    steps1, steps2 = {"none", "det_ok", "det_wrong", "proj"}, {"-", "det_ok", "det_wrong", "held", "proj", "dead"}
    for b, s1, s2, truly, det in reasons:
        assert 0 <= b <= 3
        assert s1 in steps1
        assert s2 in steps2
        assert truly in {"held", "free"}
        assert det in {"detected", "detected elsewhere", "not detected"}


def test_wrist_box_is_centred_on_the_holders_wrist(scene) -> None:  # type: ignore[no-untyped-def]
    res = exp1.fuse_scene(scene, FusionConfig())
    ix = exp1._Index(scene, res)
    if len(ix.a_frame) == 0 or len(ix.entity) == 0:
        pytest.skip("no person or object detected in this scene")
    j = len(ix.a_frame) // 2
    agent, t = int(ix.a_ent[j]), int(ix.a_frame[j])
    entity = int(ix.entity[len(ix.entity) // 2])
    view, box = exp1_held.wrist_box(ix, agent, t, entity)
    here = np.flatnonzero((ix.a_frame == t) & (ix.a_ent == agent) & (ix.a_view == view))
    person_h = scene.poses[view].box[ix.a_row[here[0]], 3]
    wrist = scene.poses[view].keypoints[ix.a_row[here[0]], exp1_held.CARRY_WRIST, :2]
    centre = box[:2] + box[2:] / 2
    assert np.linalg.norm(centre - wrist) < 0.1 * person_h
    own = (ix.entity == entity) & (ix.view == view) & (np.abs(ix.frame - t) <= exp1_held.SIZE_SPAN)
    if own.any():  # the size of the entity's own detections in that view
        assert ix.box[own, 3].min() <= box[3] <= ix.box[own, 3].max()
    else:
        assert box[3] == pytest.approx(exp1_held.CUP_TO_PERSON * person_h, rel=0.3)
    assert exp1_held.wrist_box(ix, 999, t, entity) is None  # no such agent
