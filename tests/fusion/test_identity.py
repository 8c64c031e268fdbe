"""Identity by appearance (kb.fusion.identity) and its use in the joint fusion."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from kb.errors import BeliefKBError
from kb.fusion.batch import ViewBatch
from kb.fusion.config import FusionConfig
from kb.fusion.identity import (
    appearance_gate,
    fit_appearance_gate,
    reidentification_energy,
    reidentify,
)
from kb.fusion.joint import JointFusion
from perception.calibration import look_at

CAM = look_at((1.0, -2.5, 2.2), (1.0, 0.5, 0.5))
TABLE = np.array([[0.0, 0.0, 2.0, 1.0, 0.75]])
RED, BLUE = np.eye(4)[0], np.eye(4)[1]
PERSON_A, PERSON_B = np.eye(4)[2], np.eye(4)[3]


def test_gate_forbids_pairs_that_look_different() -> None:
    far = appearance_gate(np.stack([RED, BLUE]), np.stack([RED + 0.05, BLUE]), 0.7)
    assert far.tolist() == [[False, True], [True, False]]
    assert appearance_gate(None, np.zeros((2, 4)), 0.7) is None  # no features: no gate
    assert appearance_gate(np.zeros((1, 4)), np.zeros((2, 0)), 0.7) is None
    assert appearance_gate(np.zeros((1, 4)), np.zeros((2, 4)), 0.0) is None  # gate off


def test_reidentification_prefers_the_nearest_look_alike() -> None:
    feat = np.stack([RED, RED, BLUE])
    pos = np.array([[0.0, 0.0, 0.0], [3.0, 0.0, 0.0], [0.1, 0.0, 0.0]])
    world = np.array([[2.9, 0.0, 0.75]])
    ent, col = reidentify(feat, pos, np.arange(3), np.zeros(3), RED[None], world, 0.7, 2.0, 12.0)
    assert ent.tolist() == [1]  # the blue one is nearer but looks different
    assert col.tolist() == [0]
    cost = reidentification_energy(feat, RED[None], np.array([[1.0], [1.0], [1.0]]), 0.7, 2.0)
    assert np.isinf(cost[2, 0])
    assert cost[0, 0] == pytest.approx(0.5)


def test_fitted_gate_lies_between_same_and_different_looks() -> None:
    rng = np.random.default_rng(0)
    base = np.eye(8)
    ident = rng.integers(0, 8, 2000)
    noise = rng.standard_normal((2000, 8))
    feat = base[ident] + 0.15 * noise / np.linalg.norm(noise, axis=1, keepdims=True)
    gate = fit_appearance_gate(feat, ident)
    assert 0.3 < gate < 1.1  # same look <= 0.3 apart, different looks about 1.41
    with pytest.raises(BeliefKBError, match="different-identity"):
        fit_appearance_gate(feat[ident == 0], ident[ident == 0])


def _batch(uv, height, feats) -> ViewBatch:  # type: ignore[no-untyped-def]
    n = len(uv)
    return ViewBatch(view=np.zeros(n, np.int64), uv=np.array(uv, np.float64).reshape(n, 2),
                     height=np.full(n, float(height)), score=np.full(n, 0.9),
                     feature=np.array(feats, np.float64).reshape(n, 4), attr_prob=(),
                     index=np.arange(n))  # fmt: skip


def _fusion(**kw) -> JointFusion:  # type: ignore[no-untyped-def]
    return JointFusion([CAM], replace(FusionConfig(surfaces=TABLE), **kw), n_attr=0)


def _person_uv(x: float, y: float) -> tuple[float, float]:
    uv, _ = CAM.project(np.array([[x, y, 0.0]]))
    return float(uv[0, 0]), float(uv[0, 1])


def test_two_people_crossing_stay_two_agents() -> None:
    """Person A walks right past person B, who stands: one agent each all along (default config)."""
    none = _batch([], 10, np.zeros((0, 4)))
    f = _fusion()
    for t in range(40):
        seen = [_person_uv(0.2 + 0.04 * t, 1.45), _person_uv(1.0, 1.5)]
        f.step_batch(t, none, _batch(seen, 200, [PERSON_A, PERSON_B]))
    res = f.result()
    rows = res.assigned[res.assigned[:, 2] == 1]
    ids = [set(rows[rows[:, 3] == p, 4].tolist()) for p in (0, 1)]
    assert len(ids[0]) == 1  # one agent each, all along
    assert len(ids[1]) == 1
    assert ids[0] != ids[1]


def test_a_person_who_leaves_and_returns_far_away_is_reidentified() -> None:
    none = _batch([], 10, np.zeros((0, 4)))
    f = _fusion()
    for t in range(10):
        f.step_batch(t, none, _batch([_person_uv(0.5, 1.4)], 200, [PERSON_A]))
    for t in range(10, 20):  # out of view
        f.step_batch(t, none, _batch([], 200, np.zeros((0, 4))))
    for t in range(20, 30):  # back, 1.5 m away, beyond the disc it could have walked
        f.step_batch(t, none, _batch([_person_uv(2.0, 2.4)], 200, [PERSON_A]))
    res = f.result()
    assert set(res.assigned[res.assigned[:, 2] == 1, 4].tolist()) == {0}


def test_held_object_keeps_its_holder_while_in_reach() -> None:
    f = _fusion()
    f.agents.add(np.array([[1.0, 1.2, 0.0], [1.3, 1.2, 0.0]]), np.stack([PERSON_A, PERSON_B]),
                 np.zeros((2, 0), np.int64))  # fmt: skip
    f.objects.add(np.array([[1.2, 1.2, 1.0]]), RED[None], np.zeros((1, 0), np.int64))
    f.objects.holder[:] = 1  # held by agent 0
    hand = np.array([[1.25, 1.2, 1.0]])  # nearer agent 1, but agent 0 is within reach
    assert f._sticky(np.array([0]), np.array([2]), hand).tolist() == [1]
    f.agents.pos[0] = [3.0, 1.2, 0.0]  # agent 0 walked away: the hand-over stands
    assert f._sticky(np.array([0]), np.array([2]), hand).tolist() == [2]


def test_two_young_look_alikes_in_one_hand_merge_but_different_looks_do_not() -> None:
    f = _fusion()
    f.objects.add(np.array([[1.0, 1.2, 1.0]] * 3), np.stack([RED, RED + 0.05, BLUE]),
                  np.zeros((3, 0), np.int64))  # fmt: skip
    f.objects.hits[:] = [300, 5, 5]
    f.objects.holder[:] = 1
    for _ in range(f.cfg.merge_after):
        f._merge()
    assert f.objects.alive.tolist() == [True, False, True]
    assert f._roots().tolist() == [0, 0, 2]


def test_views_that_disagree_keep_the_position_nearest_the_last() -> None:
    f = _fusion()
    f.objects.add(np.array([[1.0, 0.5, 0.75], [1.5, 0.5, 0.75]]), np.stack([RED, RED]), np.zeros((2, 0), np.int64))
    ids = np.array([0, 0, 1, 1])
    pos = np.array([[1.02, 0.5, 0.75], [1.5, 0.5, 0.75], [1.5, 0.5, 0.75], [1.52, 0.5, 0.75]])
    mean = np.array([pos[:2].mean(0), pos[2:].mean(0)])
    out = f._consistent(ids, pos, mean.copy())
    assert out[0].tolist() == [1.02, 0.5, 0.75]  # view 2 saw the twin: not the midpoint 1.26
    assert np.allclose(out[1], [1.51, 0.5, 0.75])  # views agree: the mean


def test_two_objects_detected_in_one_view_are_never_merged() -> None:
    f = _fusion()
    f.objects.add(np.array([[1.0, 0.5, 0.75], [1.05, 0.5, 0.75]]), np.stack([RED, RED]), np.zeros((2, 0), np.int64))
    f.objects.hits[:] = [500, 5]
    f._views_now = (np.array([0, 1]), np.array([0, 0]))  # both detected in view 0 this frame
    for _ in range(3 * f.cfg.merge_after):
        f._merge()
    assert f.objects.alive.tolist() == [True, True]
