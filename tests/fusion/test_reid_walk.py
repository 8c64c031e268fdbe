"""Re-identification stays within walking distance of where an object was last seen."""

from __future__ import annotations

import numpy as np
import pytest

from kb.fusion.batch import ViewBatch
from kb.fusion.config import FusionConfig
from kb.fusion.joint import JointFusion

from .test_joint import CAMERAS


def _fusion(cfg, missing):
    """One confirmed held object (agent 0) last seen at the origin ``missing`` frames ago."""
    fusion = JointFusion(CAMERAS, cfg, n_attr=0)
    feat = np.array([[1.0, 0.0]])
    fusion.agents.add(np.array([[0.0, 0.5, 0.0]]), feat, np.zeros((1, 0), np.int64))
    fusion.objects.add(np.array([[0.0, 0.0, 1.0]]), feat, np.zeros((1, 0), np.int64))
    fusion.objects.hits[:] = 10
    fusion.objects.holder[:] = 1
    fusion.objects.missing[:] = missing
    return fusion


def _proposal_at(x):
    batch = ViewBatch(view=np.zeros(1, np.int64), uv=np.zeros((1, 2)), height=np.ones(1), score=np.ones(1),
                      feature=np.array([[1.0, 0.0]]), attr_prob=(), index=np.zeros(1, np.int64))  # fmt: skip
    return batch, np.array([[x, 0.0, 0.75]])


@pytest.mark.parametrize(("x", "missing", "walk", "found"), [
    (4.0, 0, 2.0, False),  # a look-alike across the room, one frame after the cup was seen
    (4.0, 0, 0.0, True),  # reid_walk 0: anywhere (the old rule)
    (1.0, 0, 2.0, True),  # put down within reach + gate + 2 x max_speed
    (4.0, 40, 2.0, True),  # 40 frames unseen: 1.1 + 2 x 0.06 x 41 = 6.0 m
])  # fmt: skip
def test_held_object_reid_distance(x, missing, walk, found):
    fusion = _fusion(FusionConfig(reid_walk=walk), missing)
    batch, world = _proposal_at(x)
    pairs, rest = fusion._reid(fusion.objects, 0, batch, np.zeros((0, 2), np.int64), np.array([0]), world)
    assert (len(pairs) == 1) == found
    assert len(rest) == (0 if found else 1)
