"""An unmatched detection whose ray passes an entity matched in another view joins it."""

from __future__ import annotations

from types import SimpleNamespace

import numpy as np
import pytest

from kb.fusion.batch import ViewBatch
from kb.fusion.config import FusionConfig
from kb.fusion.energies import appearance_energy
from kb.fusion.joint import JointFusion

from .test_joint import CAMERAS

CUP = np.array([1.0, 0.5, 0.75])
CAM = np.array([-1.5, 0.5, 2.2])


def _setup(feat_b=(1.0, 0.0), offset=0.0, view_b=1):
    """Entity 0 at CUP matched to proposal 0 (view 0); proposal 1 (view ``view_b``) aims past it by ``offset``."""
    fusion = JointFusion(CAMERAS, FusionConfig(), n_attr=0)
    fusion.objects.add(CUP[None, :], np.array([[1.0, 0.0]]), np.zeros((1, 0), np.int64))
    batch = ViewBatch(view=np.array([0, view_b]), uv=np.zeros((2, 2)), height=np.ones(2), score=np.ones(2),
                      feature=np.array([[1.0, 0.0], list(feat_b)]), attr_prob=(), index=np.arange(2))  # fmt: skip
    target = CUP + np.array([0.0, offset, 0.0])
    oc = SimpleNamespace(centre=np.array([[1.0, -2.5, 2.2], CAM]),
                         ray=np.array([CUP - [1.0, -2.5, 2.2], 2.0 * (target - CAM)]),
                         appearance=appearance_energy(fusion.objects.feat, batch.feature))  # E_A as object_cost gives it  # fmt: skip
    return fusion, batch, oc


@pytest.mark.parametrize(("kw", "joined"), [
    ({}, True),  # through the cup from another view
    ({"offset": 0.05}, True),
    ({"offset": 0.3}, False),  # passes 0.3 m away
    ({"view_b": 0}, False),  # the entity already has a detection of that view
    ({"feat_b": (0.0, 1.0)}, False),  # another look
])  # fmt: skip
def test_ray_join(kw, joined):
    fusion, batch, oc = _setup(**kw)
    got, rest = fusion._ray_join(np.array([[0, 0]]), np.array([1]), batch, oc)
    assert (len(got) == 1) == joined
    assert len(rest) == (0 if joined else 1)
    if joined:
        assert got.tolist() == [[0, 1]]
