"""A young look-alike born just after an entity went unseen nearby is that entity (takeover)."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from kb.fusion.config import FusionConfig
from kb.fusion.joint import JointFusion

from .scene import proposals
from .test_joint import CAMERAS, COLOURS, CUPS, TABLE_Z


def _jump(n_frames=40, gap=2, to=(1.8, 0.6, TABLE_Z)):
    """Cup 1 vanishes at frame 10 and shows again ``gap`` frames later at ``to`` (no person)."""
    frames = []
    for t in range(n_frames):
        state = [np.array(c) for c in CUPS]
        if 10 <= t < 10 + gap:
            state[1] = None
        elif t >= 10 + gap:
            state[1] = np.array(to)
        frames.append(state)
    return frames


def _run(frames, cfg, seed=0):
    rng = np.random.default_rng(seed)
    fusion = JointFusion(CAMERAS, cfg, n_attr=1)
    for t, cups in enumerate(frames):
        fusion.step(t, [proposals(k, t, cam, cups, [], COLOURS, rng) for k, cam in enumerate(CAMERAS)])
    return fusion


@pytest.mark.parametrize("seed", range(3))
def test_jumped_cup_keeps_its_id_and_rows_are_not_doubled(seed):
    cfg = FusionConfig(object_z=TABLE_Z)
    res = _run(_jump(), cfg, seed).result()
    before = res.entity[(res.frame == 5)]
    pos5 = res.position[res.frame == 5]
    moved = int(before[np.argmin(np.linalg.norm(pos5[:, :2] - np.array(CUPS[1][:2]), axis=1))])
    last = res.frame == 39
    pos39, ent39 = res.position[last], res.entity[last]
    at_new = int(ent39[np.argmin(np.linalg.norm(pos39[:, :2] - np.array([1.8, 0.6]), axis=1))])
    assert at_new == moved
    for f in range(40):  # one row per entity per frame, also over the taken-over span
        e = res.entity[res.frame == f]
        assert len(np.unique(e)) == len(e)
    assert sorted(set(res.entity[last].tolist())) == sorted(set(before.tolist()))
    # the assigned detections of the new place carry the old id too
    a = res.assigned[(res.assigned[:, 1] >= 20) & (res.assigned[:, 2] == 0)]
    assert set(a[:, 4].tolist()) == set(before.tolist())


def test_without_takeover_the_cup_is_born_again():
    cfg = FusionConfig(object_z=TABLE_Z, takeover_metres=0.0)
    res = _run(_jump(), cfg).result()
    assert len(set(res.entity[res.frame == 39].tolist()) - set(res.entity[res.frame == 5].tolist())) == 1


def test_far_or_late_reappearance_is_not_taken_over():
    far = FusionConfig(object_z=TABLE_Z, takeover_metres=0.5)  # the jump is 0.8 m
    res = _run(_jump(), far).result()
    assert len(set(res.entity[res.frame == 39].tolist()) - set(res.entity[res.frame == 5].tolist())) == 1
    late = replace(far, takeover_metres=1.5, takeover_gap=1, reid=False)  # reborn 3 frames after
    res = _run(_jump(gap=3), late).result()
    assert len(set(res.entity[res.frame == 39].tolist()) - set(res.entity[res.frame == 5].tolist())) == 1
