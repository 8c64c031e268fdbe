"""The proposals' entity-independent terms computed for many frames at once equal the per-frame ones."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from kb.fusion.batch import CameraRig, stack_views
from kb.fusion.config import FusionConfig
from kb.fusion.joint import JointFusion
from kb.fusion.proposal_terms import chunk_terms, proposal_terms
from queries.bench_fusion import TABLE_Z, synthetic_views


def _same(a: object, b: object) -> bool:
    if isinstance(a, tuple):
        return isinstance(b, tuple) and len(a) == len(b) and all(_same(x, y) for x, y in zip(a, b, strict=True))
    if a is None or b is None:
        return a is b
    assert isinstance(a, np.ndarray)
    assert isinstance(b, np.ndarray)
    return a.dtype == b.dtype and a.shape == b.shape and bool(np.array_equal(a, b, equal_nan=True))


@pytest.mark.parametrize(("views", "objects", "agents"), [(4, 16, 3), (1, 9, 1), (2, 4, 0)])
def test_chunk_terms_equal_per_frame(views: int, objects: int, agents: int) -> None:
    cams, frames, _ = synthetic_views(views, objects, agents, 30, seed=views)
    rig = CameraRig(cams)
    surfaces = np.array([[-0.2, -0.2, 0.8, 0.8, TABLE_Z], [0.8, 0.8, 1.4, 1.4, 0.4]])
    cfg = FusionConfig(object_z=TABLE_Z, surfaces=surfaces)
    for kind, n_attr in ((0, 1), (0, 0), (1, 0)):
        batches = [stack_views(f, kind) for f in frames]
        together = chunk_terms(rig, cfg, batches, kind, n_attr)
        for b, t in zip(batches, together, strict=True):
            alone = proposal_terms(rig, cfg, b, kind, n_attr)
            for field in dataclasses.fields(alone):
                assert _same(getattr(t, field.name), getattr(alone, field.name)), field.name


def test_run_equals_step_batch() -> None:
    cams, frames, _ = synthetic_views(4, 16, 3, 60, seed=3)
    batches = [(stack_views(f, 0), stack_views(f, 1)) for f in frames]
    one = JointFusion(cams, FusionConfig(object_z=TABLE_Z), n_attr=1)
    for t, (o, a) in enumerate(batches):
        one.step_batch(t, o, a)
    many = JointFusion(cams, FusionConfig(object_z=TABLE_Z), n_attr=1)
    many.run(batches, chunk=7)
    r1, r2 = one.result(), many.result()
    for field in dataclasses.fields(r1):
        assert _same(getattr(r1, field.name), getattr(r2, field.name)), field.name


def test_rays_of_many_pixels_equal_all_views_product() -> None:
    cams, _, _ = synthetic_views(16, 4, 1, 1, seed=5)
    rig = CameraRig(cams)
    rng = np.random.default_rng(5)
    uv = rng.uniform([0.0, 0.0], [640.0, 480.0], (3000, 2))
    view = np.sort(rng.integers(0, 16, 3000))
    many = rig.rays(uv, view)  # 48,000 products: view by view
    every = (uv @ rig._ray_uv + rig._ray_1)[view, np.arange(len(uv))]
    assert many.dtype == every.dtype
    assert np.array_equal(many, every)
