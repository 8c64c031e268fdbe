"""Joint fusion over two views: cross-view identity, take, carry out of view, put down."""

from __future__ import annotations

import numpy as np
import pytest

from kb.fusion.config import FusionConfig
from kb.fusion.joint import JointFusion

from .scene import PinholeCamera, proposals

# two views of the same table region (x in [0, 2], y in [0, 1]); the corridor y < -3 is unseen
CAMERAS = [
    PinholeCamera.look_at((1.0, -2.5, 2.2), (1.0, 0.5, 0.5)),
    PinholeCamera.look_at((-1.5, 0.5, 2.2), (1.0, 0.5, 0.5)),
]
TABLE_Z = 0.75
CUPS = [(0.5, 0.3, TABLE_Z), (1.0, 0.6, TABLE_Z), (1.5, 0.3, TABLE_Z)]
COLOURS = [0, 0, 1]  # two look-alike cups


def scenario(n_frames=120):
    """Agent walks to cup 1, takes it, carries it out of every view and back, puts it at x=1.8."""
    out_of_view = np.array([1.0, -4.5, 0.0])
    cups = [np.array(c) for c in CUPS]
    frames = []
    for t in range(n_frames):
        if t < 30:
            agent = np.array([-0.2 + 0.04 * t, 1.1, 0.0])
        elif t < 60:  # walks out of every view
            agent = np.array([1.0, 1.1, 0.0]) + (t - 30) / 29 * (out_of_view - [1.0, 1.1, 0.0])
        elif t < 90:  # and back to (1.8, 1.1)
            agent = out_of_view + (t - 60) / 29 * (np.array([1.8, 1.1, 0.0]) - out_of_view)
        else:
            agent = np.array([1.8, 1.1, 0.0])
        state = [c.copy() for c in cups]
        if 30 <= t < 95:
            state[1] = None  # held (hidden in the hand)
        elif t >= 95:
            state[1] = np.array([1.8, 0.6, TABLE_Z])
        frames.append((state, [agent]))
    return frames


def run(frames, seed=0):
    rng = np.random.default_rng(seed)
    # the scripted agent walks up to 0.19 m per frame, faster than the default agent_step
    fusion = JointFusion(CAMERAS, FusionConfig(object_z=TABLE_Z, agent_step=0.25), n_attr=1)
    for t, (cups, agents) in enumerate(frames):
        views = [proposals(k, t, cam, cups, agents, COLOURS, rng) for k, cam in enumerate(CAMERAS)]
        fusion.step(t, views)
    return fusion


def test_every_cup_visible_in_both_views():
    rng = np.random.default_rng(0)
    for k, cam in enumerate(CAMERAS):
        p = proposals(k, 0, cam, [np.array(c) for c in CUPS], [], COLOURS, rng)
        assert len(p.obj_box) == 3


@pytest.mark.parametrize("seed", range(3))
def test_one_entity_per_cup_across_views(seed):
    fusion = run(scenario(10), seed)
    assert len(fusion.objects) == 3
    assert len(fusion.agents) == 1
    res = fusion.result()
    last = res.position[res.frame == 9]
    assert np.linalg.norm(last - np.array(CUPS), axis=1).max() < 0.05


@pytest.mark.parametrize("seed", range(3))
def test_take_carry_out_of_view_and_put_down_keeps_identity(seed):
    fusion = run(scenario(), seed)
    res = fusion.result()
    # no spurious entities: the put-down cup is re-identified, not born again
    assert len(fusion.objects) == 3
    holder = res.holder.reshape(-1, 3)
    pos = res.position.reshape(-1, 3, 3)
    assert holder[20].tolist() == [0, 0, 0]
    assert holder[55].tolist() == [0, 1, 0]  # cup 1 held by agent 0 while out of every view
    # it travelled with the agent as far as the agent was seen (the agent is out of every
    # view from about frame 47, where its last position is kept)
    agent_at_55 = res.agent_position[res.agent_frame == 55][0]
    assert np.allclose(pos[55, 1, :2], agent_at_55[:2])
    assert pos[55, 1, 1] < -1.0
    assert len(fusion.agents) == 1  # the agent is re-identified when it comes back
    assert holder[119].tolist() == [0, 0, 0]
    assert np.linalg.norm(pos[119, 1] - [1.8, 0.6, TABLE_Z]) < 0.05
    assert np.linalg.norm(pos[119, [0, 2]] - np.array(CUPS)[[0, 2]], axis=1).max() < 0.05
