"""Detector noise: presets behave as documented (rates, confusion, shared look-alike features, bursts)."""

from __future__ import annotations

import numpy as np
import pytest

from kb.errors import ScenarioError
from perception.sim import build_scene, preset
from perception.sim.groundtruth import VISIBLE
from perception.sim.noise import NoiseModel


@pytest.fixture(scope="module")
def scenes():
    return {p: build_scene("fig3_twin_cups", seed=2, views=2, noise=p) for p in ("clean", "default", "bursty")}


def _miss_runs(scene) -> tuple[float, float]:
    """(miss rate, mean length of miss runs) of well-visible objects over both views."""
    runs, miss_n, vis_n = [], 0, 0
    for v in range(2):
        vt, tab = scene.truths[v], scene.objects[v]
        for o in range(len(scene.world.objects)):
            det = np.zeros(scene.n_frames, bool)
            det[tab.frame[tab.truth == o]] = True
            vis = (vt.obj_reason[:, o] == VISIBLE) & (vt.obj_vis[:, o] > 0.9)
            miss = vis & ~det
            edges = np.diff(np.concatenate([[0], miss.astype(int), [0]]))
            runs += list(np.flatnonzero(edges == -1) - np.flatnonzero(edges == 1))
            miss_n += int(miss.sum())
            vis_n += int(vis.sum())
    return miss_n / vis_n, float(np.mean(runs)) if runs else 0.0


def test_clean_detects_every_visible_object_exactly(scenes) -> None:
    s = scenes["clean"]
    vt, tab = s.truths[0], s.objects[0]
    assert len(tab) == int(np.sum(vt.obj_reason == VISIBLE))
    assert np.all(tab.truth >= 0)
    assert np.array_equal(tab.box, vt.obj_box[tab.frame, tab.truth])


def test_default_has_misses_false_positives_and_confusion(scenes) -> None:
    tab = scenes["default"].objects[0]
    rate, _ = _miss_runs(scenes["default"])
    assert 0.002 < rate < 0.1
    assert np.sum(tab.truth < 0) > 0
    colours = [scenes["default"].world.objects[o].attr("colour") for o in tab.truth[tab.truth >= 0]]
    pred = np.array(["red", "blue", "white", "black"])[np.argmax(tab.colour[tab.truth >= 0], axis=1)]
    acc = float(np.mean(pred == np.array(colours)))
    assert 0.85 < acc < 0.99


def test_look_alike_cups_share_their_feature_and_people_differ(scenes) -> None:
    s = scenes["clean"]
    tab = s.objects[0]
    f0 = tab.feature[tab.truth == s.world.object_index("c00")][0]
    f1 = tab.feature[tab.truth == s.world.object_index("c01")][0]
    f4 = tab.feature[tab.truth == s.world.object_index("c04")][0]
    assert np.allclose(f0, f1)
    assert not np.allclose(f0, f4)
    poses = s.poses[0]
    a = poses.feature[poses.truth == 0][0]
    b = poses.feature[poses.truth == 1][0]
    assert float(a @ b) < 0.9


def test_bursty_misses_come_in_runs(scenes) -> None:
    _, run_default = _miss_runs(scenes["default"])
    _, run_bursty = _miss_runs(scenes["bursty"])
    assert run_bursty > 1.3 * run_default


def test_bad_parameters_are_refused() -> None:
    with pytest.raises(ScenarioError, match=r"miss_base=1\.5"):
        build_scene("fig3_twin_cups", noise=NoiseModel(miss_base=1.5), frames=10, views=1)
    with pytest.raises(ScenarioError, match="unknown noise preset 'loud'"):
        preset("loud")


def test_content_readings_follow_the_milk_box_state() -> None:
    """Milk boxes get a full/empty reading right at ~content_confusion's rate, emptied from
    the set event's frame on; cups and false positives get none; clean is exact."""
    from perception.sim.tables import CONTENTS

    for name, lo, hi in (("default", 0.80, 0.90), ("clean", 1.0, 1.0)):
        scene = build_scene("fig5_milk_unseen", seed=5, views=1, noise=name)
        (f, o, _, value), = scene.timeline.attr_changes
        t = scene.objects[0]
        milk = np.isin(t.truth, [i for i, s in enumerate(scene.world.objects) if s.kind == "milk"])
        assert t.content[milk].any(axis=1).all()
        assert not t.content[~milk].any()
        true = np.where((t.truth == o) & (t.frame >= f), CONTENTS.index(value), CONTENTS.index("full"))[milk]
        acc = float(np.mean(t.content[milk].argmax(axis=1) == true))
        assert lo <= acc <= hi, (name, acc)


def test_content_readings_leave_the_other_columns_unchanged() -> None:
    """The state readings come from their own generator: without them (a model whose
    content confusion differs) every other column is the same."""
    from dataclasses import replace

    from perception.sim.noise import _confusion

    a = build_scene("fig5_milk_unseen", seed=6, views=1, frames=200)
    b = build_scene("fig5_milk_unseen", seed=6, views=1, frames=200,
                    noise=replace(preset("default"), content_confusion=_confusion(2, 0.5, ())))
    for k in ("frame", "box", "score", "label", "colour", "material", "feature", "truth"):
        assert np.array_equal(getattr(a.objects[0], k), getattr(b.objects[0], k)), k
    assert not np.array_equal(a.objects[0].content, b.objects[0].content)
