"""The held-by additions of kb.fusion.joint: occlusion, off-surface objects, merges of duplicates."""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from kb.fusion.batch import ViewBatch
from kb.fusion.config import FusionConfig
from kb.fusion.joint import JointFusion
from perception.calibration import look_at

CAM = look_at((1.0, -2.5, 2.2), (1.0, 0.5, 0.5))
TABLE = np.array([[0.0, 0.0, 2.0, 1.0, 0.75]])  # x0, y0, x1, y1, z


def _fusion(**kw) -> JointFusion:  # type: ignore[no-untyped-def]
    return JointFusion([CAM], replace(FusionConfig(surfaces=TABLE), **kw), n_attr=0)


def _agents(uv: list[tuple[float, float]], height: float) -> ViewBatch:
    n = len(uv)
    return ViewBatch(view=np.zeros(n, np.int64), uv=np.array(uv, np.float64).reshape(n, 2),
                     height=np.full(n, height), score=np.ones(n), feature=np.zeros((n, 0)),
                     attr_prob=(), index=np.arange(n))  # fmt: skip


def test_an_object_behind_a_person_is_not_in_clear_view() -> None:
    f = _fusion()
    f.objects.add(np.array([[1.0, 0.5, 0.75]]), np.zeros((1, 0)), np.zeros((1, 0), np.int64))
    uv, _ = CAM.project(np.array([[1.0, 0.5, 0.75]]))
    u, v = uv[0]
    assert f._in_clear_view(_agents([], 100.0)).tolist() == [True]
    assert f._in_clear_view(_agents([(u, v + 40.0)], 200.0)).tolist() == [False]  # box covers it
    assert f._in_clear_view(_agents([(u + 300.0, v + 40.0)], 200.0)).tolist() == [True]  # beside it
    g = _fusion(occlusion=False)
    g.objects.add(np.array([[1.0, 0.5, 0.75]]), np.zeros((1, 0)), np.zeros((1, 0), np.int64))
    assert g._in_clear_view(_agents([(u, v + 40.0)], 200.0)).tolist() == [True]  # reasoning off


def test_a_seen_object_off_every_surface_next_to_a_person_is_held() -> None:
    f = _fusion()
    f.objects.add(np.array([[1.0, 0.5, 0.75], [3.0, 0.5, 1.0], [6.0, 0.5, 1.0]]), np.zeros((3, 0)),
                  np.zeros((3, 0), np.int64))  # fmt: skip
    f.agents.add(np.array([[3.2, 0.6, 0.0]]), np.zeros((1, 0)), np.zeros((1, 0), np.int64))
    seen = np.array([True, True, True])
    f._take(seen, np.zeros(3, bool))
    # on the table: free; off the table by a person: held by agent 0 (s = 1); far from anyone: free
    assert f.objects.holder.tolist() == [0, 1, 0]


def test_a_young_duplicate_beside_an_object_is_merged_into_it() -> None:
    f = _fusion()
    f.objects.add(np.array([[1.0, 0.5, 0.75], [1.05, 0.5, 0.75], [1.5, 0.5, 0.75]]), np.zeros((3, 0)),
                  np.zeros((3, 0), np.int64))  # fmt: skip
    f.objects.hits[:] = [500, 5, 5]
    for _ in range(f.cfg.merge_after - 1):
        f._merge()
    assert f.objects.alive.tolist() == [True, True, True]  # not yet: close for too few frames
    f._merge()
    assert f.objects.alive.tolist() == [True, False, True]
    assert f._roots().tolist() == [0, 0, 2]


def test_an_old_object_is_not_merged() -> None:
    f = _fusion()
    f.objects.add(
        np.array([[1.0, 0.5, 0.75], [1.05, 0.5, 0.75]]),
        np.zeros((2, 0)),
        np.zeros((2, 0), np.int64),
    )
    f.objects.hits[:] = [500, 400]  # both with a history (e.g. a swap put one where the other was)
    for _ in range(3 * f.cfg.merge_after):
        f._merge()
    assert f.objects.alive.tolist() == [True, True]
