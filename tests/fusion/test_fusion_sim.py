"""Fusion on a short simulator scene: the adapter keeps every detection, scores are sane."""

from __future__ import annotations

import numpy as np
import pytest

sim_api = pytest.importorskip("perception.sim.api")


@pytest.fixture(scope="module")
def scene():
    return sim_api.build_scene("fig3_twin_cups", seed=0, frames=90)


def test_scene_batches_keep_every_detection_in_place(scene):
    from kb.fusion.views import ground_points
    from queries.fusion_sim import scene_batches

    batches = scene_batches(scene)
    assert len(batches) == scene.n_frames
    n_obj = sum(len(t) for t in scene.objects)
    assert sum(len(o) for o, _ in batches) == n_obj
    assert sum(len(a) for _, a in batches) == sum(len(t) for t in scene.poses)
    t = 40
    objects, _ = batches[t]
    for k in range(len(objects)):
        table = scene.objects[objects.view[k]]
        rows = np.flatnonzero(table.frame == t)
        box = table.box[rows[objects.index[k]]].astype(np.float64)
        assert np.allclose(ground_points(box[None])[0], objects.uv[k])


def test_fusion_on_sim_scene_scores(scene):
    from kb.fusion.config import FusionConfig
    from kb.fusion.joint import JointFusion
    from queries.fusion_sim import scene_batches, score_fusion, surfaces_of

    cfg = FusionConfig(surfaces=surfaces_of(scene.world))
    fusion = JointFusion(scene.world.cameras, cfg, n_attr=2)
    for t, (objects, agents) in enumerate(scene_batches(scene)):
        fusion.step_batch(t, objects, agents)
    score = score_fusion(scene, fusion.result())
    assert 0.0 <= score["object_localisation"] <= 1.0
    assert score["true_objects"] == scene.timeline.obj_pos.shape[1]
    # most untouched objects in view are found where they are
    assert score["object_localisation"] > 0.5
