"""Put-down rules: a held cup seen resting on a surface is free; one gone into a container is in it."""

from __future__ import annotations

import numpy as np
import pytest

from kb.fusion.config import FusionConfig
from kb.fusion.heldby import free_rows_of_held
from kb.fusion.joint import JointFusion

from .scene import proposals
from .test_joint import CAMERAS, COLOURS, CUPS, TABLE_Z

TABLE = (0.0, 0.0, 2.0, 1.5, TABLE_Z)
BOX = (0.9, 0.9, 1.3, 1.2, 0.03)  # under the table's edge region, as a floor box beside it
AGENT = np.array([1.0, 1.1, 0.0])


def _run(frames, cfg, seed=0, walk=False):
    """Fuse ``frames`` (cup positions per frame) with the person at AGENT (``walk``: leaving it
    from frame 30 for (1.9, 1.3), 0.046 m per frame, and staying there, always in view)."""
    rng = np.random.default_rng(seed)
    fusion = JointFusion(CAMERAS, cfg, n_attr=1)
    for t, cups in enumerate(frames):
        agent = AGENT + min(max(t - 30, 0), 20) / 20 * (np.array([1.9, 1.3, 0.0]) - AGENT) if walk else AGENT
        fusion.step(t, [proposals(k, t, cam, cups, [agent], COLOURS, rng) for k, cam in enumerate(CAMERAS)])
    return fusion


def _lift_and_put(n=80):
    """Cup 1 rests, is lifted into the hand (seen at 1 m) at 20, and from 40 to 50 lowered onto
    the table beside the person, who stays within reach."""
    frames = []
    hand, put = np.array([1.0, 0.9, 1.0]), np.array([1.3, 0.8, TABLE_Z])
    for t in range(n):
        cups = [np.array(c) for c in CUPS]
        if 20 <= t < 40:
            cups[1] = hand
        elif t >= 40:
            cups[1] = hand + min(t - 40, 10) / 10 * (put - hand)
        frames.append(cups)
    return frames


def _cup1_id(res):
    rows = np.flatnonzero(res.frame == 5)
    return int(res.entity[rows][np.argmin(np.linalg.norm(res.position[rows, :2] - CUPS[1][:2], axis=1))])


@pytest.mark.parametrize("seed", range(3))
def test_put_down_beside_the_person_is_free_soon(seed):
    cfg = FusionConfig(object_z=TABLE_Z, surfaces=np.array([TABLE]))
    res = _run(_lift_and_put(), cfg, seed).result()
    cup = _cup1_id(res)
    held_at = {int(f): int(h) for f, e, h in zip(res.frame, res.entity, res.holder, strict=True) if e == cup}
    assert held_at[35] > 0  # in the hand
    assert held_at[56] == 0
    assert held_at[79] == 0
    last = np.flatnonzero((res.frame == 79) & (res.entity == cup))[0]
    assert np.linalg.norm(res.position[last] - [1.3, 0.8, TABLE_Z]) < 0.1


def test_without_the_rest_rule_the_holder_keeps_it():
    cfg = FusionConfig(object_z=TABLE_Z, surfaces=np.array([TABLE]), rest_after=0)
    res = _run(_lift_and_put(), cfg).result()
    cup = _cup1_id(res)
    held_at = {int(f): int(h) for f, e, h in zip(res.frame, res.entity, res.holder, strict=True) if e == cup}
    assert held_at[35] > 0
    assert held_at[79] > 0


def _into_box(n=100):
    """Cup 1 vanishes at 30 into the hand of the person beside it, never to be seen again."""
    return [[np.array(c) for c in CUPS[:1]] + [None if t >= 30 else np.array(CUPS[1])] + [np.array(CUPS[2])]
            for t in range(n)]  # fmt: skip


@pytest.mark.parametrize("seed", range(3))
def test_unseen_held_cup_last_seen_at_a_container_goes_into_it(seed):
    cfg = FusionConfig(object_z=TABLE_Z, surfaces=np.array([TABLE, BOX]), hiding=np.array([False, True]))
    res = _run(_into_box(), cfg, seed, walk=True).result()
    cup = _cup1_id(res)
    rows = {int(f): i for i, (f, e) in enumerate(zip(res.frame, res.entity, strict=True)) if e == cup}
    assert res.holder[rows[50]] > 0  # taken, carried (unseen) by the person who stays in view
    assert res.holder[rows[99]] == 0  # 30 frames unseen while the holder is seen: in the box
    assert np.allclose(res.position[rows[99]], [1.1, 1.05, 0.03])


def test_no_hiding_place_keeps_it_held():
    cfg = FusionConfig(object_z=TABLE_Z, surfaces=np.array([TABLE, BOX]))  # hiding unknown
    res = _run(_into_box(), cfg, walk=True).result()
    cup = _cup1_id(res)
    rows = {int(f): i for i, (f, e) in enumerate(zip(res.frame, res.entity, strict=True)) if e == cup}
    assert res.holder[rows[99]] > 0


def test_pick_needs_pick_after_frames_in_a_row():
    fusion = JointFusion(CAMERAS, FusionConfig(pick_after=3), n_attr=0)
    fusion.objects.add(np.array([[1.0, 0.6, TABLE_Z]]), np.zeros((1, 0)), np.zeros((1, 0), np.int64))
    one, held, free = np.array([0]), np.array([1]), np.array([0])
    for s in (held, held, free, held, held):  # a person passing: two frames, a break, two more
        fusion._states(one, s)
        assert fusion.objects.holder[0] == 0
    fusion._states(one, held)  # the third in a row
    assert fusion.objects.holder[0] == 1


def test_free_rows_of_an_entity_held_in_another_view_are_picked():
    ent = np.array([0, 0, 1, 2, 2, 3])
    s_pair = np.array([2, 0, 0, 0, 0, 1])  # entity 0 held in one view, free in another; 3 held alone
    held_before = np.array([2, 0, 0, 1])
    assert free_rows_of_held(ent, s_pair, held_before).tolist() == [1]
    assert free_rows_of_held(ent, np.zeros(6, np.int64), held_before).tolist() == []
    assert free_rows_of_held(np.zeros(0, np.int64), np.zeros(0, np.int64), held_before).tolist() == []


def test_free_rows_of_an_object_at_rest_stay_on_its_surface():
    # entity 0 rests (not held before this frame); a look-alike's carried detection gives it
    # one held pair: its own free row is not lifted to the hand
    ent = np.array([0, 0, 1])
    s_pair = np.array([1, 0, 0])
    assert free_rows_of_held(ent, s_pair, np.array([0, 0])).tolist() == []
    assert free_rows_of_held(ent, s_pair, np.array([1, 0])).tolist() == [1]
