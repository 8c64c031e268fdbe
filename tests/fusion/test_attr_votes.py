"""Objects' attribute classes follow their detections over time, not the first one alone."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from kb.fusion.config import FusionConfig
from kb.fusion.joint import JointFusion

from .scene import proposals
from .test_joint import CAMERAS, CUPS, TABLE_Z


def _run(cfg, n=30, seed=0):
    """Three cups; cup 1's first detections (frames 0-1) say colour 2, every later one colour 0."""
    rng = np.random.default_rng(seed)
    fusion = JointFusion(CAMERAS, cfg, n_attr=1)
    cups = [np.array(c) for c in CUPS]
    for t in range(n):
        colours = [0, 2 if t < 2 else 0, 1]
        fusion.step(t, [proposals(k, t, cam, cups, [], colours, rng) for k, cam in enumerate(CAMERAS)])
    return fusion


def _cup1(fusion):
    return int(np.argmin(np.linalg.norm(fusion.objects.pos[:, :2] - np.array(CUPS[1][:2]), axis=1)))


@pytest.mark.parametrize("seed", range(3))
def test_a_misclassified_birth_is_outvoted(seed):
    fusion = _run(FusionConfig(object_z=TABLE_Z), seed=seed)
    assert fusion.objects.attr[_cup1(fusion), 0] == 0
    assert sorted(fusion.objects.attr[fusion.objects.alive, 0].tolist()) == [0, 0, 1]


def test_without_memory_the_birth_class_stays():
    fusion = _run(FusionConfig(object_z=TABLE_Z, attr_memory=0.0))
    assert fusion.objects.attr[_cup1(fusion), 0] == 2


def test_votes_fade():
    cfg = replace(FusionConfig(object_z=TABLE_Z), attr_memory=0.5)
    fusion = _run(cfg, n=6)
    v = fusion.objects.votes[_cup1(fusion), 0]
    # colour 2 got 4 x 0.9 in frames 0-1 (two views), then faded by 0.5 for four frames
    # (plus 0.05 per detection since): about 0.4; colour 0 leads
    assert v.argmax() == 0
    assert v[2] < 0.5
