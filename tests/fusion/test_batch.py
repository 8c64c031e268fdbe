"""Camera rig as arrays and stacked proposals agree with the per-view computations."""

from __future__ import annotations

import numpy as np
import pytest

from kb.fusion.batch import CameraRig, stack_views
from kb.fusion.views import ViewProposals

from .scene import PinholeCamera

CAMS = [
    PinholeCamera.look_at((1.0, -2.5, 2.2), (1.0, 0.5, 0.5)),
    PinholeCamera.look_at((-1.5, 0.5, 2.2), (1.0, 0.5, 0.5)),
    PinholeCamera.look_at((4.0, 3.0, 3.0), (1.0, 0.5, 0.0)),
]


@pytest.mark.parametrize("seed", range(5))
def test_backproject_matches_each_camera_and_round_trips(seed):
    rng = np.random.default_rng(seed)
    rig = CameraRig(CAMS)
    view = np.sort(rng.integers(0, len(CAMS), 30))
    uv = rng.uniform([0, 240], [640, 480], (30, 2))
    world = rig.backproject(uv, view, 0.75)
    for k, cam in enumerate(CAMS):
        sel = view == k
        assert np.allclose(world[sel], cam.backproject_to_plane(uv[sel], 0.75), equal_nan=True)
        ok = sel & np.isfinite(world[:, 0])
        back, _ = cam.project(world[ok])
        assert np.abs(back - uv[ok]).max() < 1e-6
    assert np.allclose(world[np.isfinite(world[:, 2]), 2], 0.75)


def test_visible_agrees_with_projection():
    rng = np.random.default_rng(7)
    pts = np.column_stack(
        [rng.uniform(-3, 5, 200), rng.uniform(-4, 4, 200), rng.uniform(0, 2, 200)]
    )
    vis = CameraRig(CAMS).visible(pts)
    for k, cam in enumerate(CAMS):
        uv, depth = cam.project(pts)
        inside = (
            (depth > 0) & (uv[:, 0] >= 0) & (uv[:, 0] < 640) & (uv[:, 1] >= 0) & (uv[:, 1] < 480)
        )
        assert (vis[k] == inside).all()
    assert vis.any()
    assert not vis.all()


def test_metres_per_pixel_grows_with_distance():
    rig = CameraRig(CAMS[:1])
    uv = np.array([[320.0, 470.0], [320.0, 260.0]])  # near (bottom of image) and far
    world = rig.backproject(uv, np.zeros(2, dtype=np.int64), 0.0)
    mpp = rig.metres_per_pixel(uv, np.zeros(2, dtype=np.int64), 0.0, world)
    assert 0 < mpp[0] < mpp[1]


def _view(k, n_obj, n_agent):
    return ViewProposals(
        view=k, frame=0,
        obj_box=np.full((n_obj, 4), float(k + 1)), obj_score=np.full(n_obj, 0.5),
        obj_feature=np.zeros((n_obj, 0)), obj_attr_prob=(np.full((n_obj, 2), 0.5),),
        agent_box=np.full((n_agent, 4), 10.0 * (k + 1)), agent_score=np.ones(n_agent),
        agent_feature=np.zeros((n_agent, 0)),
    )  # fmt: skip


def test_stack_views_sorts_by_view_and_keeps_indices():
    views = [_view(2, 1, 0), _view(0, 2, 1), _view(1, 0, 2)]
    obj = stack_views(views, 0)
    assert obj.view.tolist() == [0, 0, 2]
    assert obj.index.tolist() == [0, 1, 0]
    assert obj.height.tolist() == [1.0, 1.0, 3.0]
    assert obj.attr_prob[0].shape == (3, 2)
    agents = stack_views(views, 1)
    assert agents.view.tolist() == [0, 1, 1]
    assert agents.uv[0].tolist() == [10.0 + 5.0, 20.0]


def test_proposals_from_records_builds_arrays():
    from kb.errors import PerceptionInputError
    from kb.fusion.views import proposals_from_records
    from perception.records import Detection, Pose

    feat = np.array([1.0, 0.0], dtype=np.float32)
    dets = [
        Detection(
            0, 3, (10.0, 20.0, 4.0, 8.0), 0.9, "cup", {"colour": {"red": 0.8, "blue": 0.2}}, feat
        ),
        Detection(0, 3, (50.0, 20.0, 4.0, 8.0), 0.7, "cup", {}, feat),
    ]
    pose = Pose(0, 3, (100.0, 50.0, 40.0, 160.0), 0.95, np.zeros((17, 3), np.float32))
    p = proposals_from_records(0, 3, dets, [pose], {"colour": ("red", "blue", "white")})
    assert p.obj_box.shape == (2, 4)
    assert p.obj_attr_prob[0].tolist() == [[0.8, 0.2, 0.0], [1 / 3, 1 / 3, 1 / 3]]
    assert p.obj_attr.tolist() == [[0], [0]]
    assert p.obj_feature.shape == (2, 2)
    assert p.agent_box.tolist() == [[100.0, 50.0, 40.0, 160.0]]
    assert p.agent_feature.shape == (1, 0)
    mixed = [dets[0], Detection(0, 3, (1.0, 1.0, 1.0, 1.0), 0.5)]
    with pytest.raises(
        PerceptionInputError, match="view 0 frame 3: some proposals have appearance"
    ):
        proposals_from_records(0, 3, mixed, [], {})


def test_rig_accepts_the_calibration_camera():
    """The pinhole camera of perception/calibration.py plugs into the rig (when present)."""
    calibration = pytest.importorskip("perception.calibration")
    cam = calibration.look_at((0.0, -3.0, 2.0), (0.0, 0.0, 0.5))
    rig = CameraRig([cam])
    uv = np.array([[300.0, 400.0], [100.0, 300.0]])
    assert np.allclose(rig.backproject(uv, np.zeros(2, dtype=np.int64), 0.75),
                       cam.backproject_to_plane(uv, 0.75))  # fmt: skip
    pts = np.array([[0.0, 0.0, 0.5], [0.0, -5.0, 0.5]])
    assert rig.visible(pts)[0].tolist() == [True, False]


def test_backproject_surfaces_finds_the_first_surface_hit():
    rig = CameraRig(CAMS[:1])
    shelf = (0.5, 0.8, 1.5, 1.2, 1.0)  # x0, y0, x1, y1, z
    table = (0.0, 0.0, 2.0, 2.0, 0.75)  # larger, lower: under the shelf too
    surfaces = np.array([table, shelf])
    on_shelf, on_table, off = [1.0, 1.0, 1.0], [1.0, 0.3, 0.75], [3.5, 3.0, 0.0]
    uv, _ = CAMS[0].project(np.array([on_shelf, on_table, off]))
    world = rig.backproject_surfaces(uv, np.zeros(3, dtype=np.int64), surfaces, default_z=0.0)
    assert np.allclose(world[0], on_shelf)
    assert np.allclose(world[1], on_table)
    assert np.allclose(world[2], off)  # no surface: the default plane


@pytest.mark.parametrize("seed", range(5))
def test_project_gives_the_pixels_and_visibility_of_separate_computations(seed):
    rng = np.random.default_rng(seed)
    rig = CameraRig(CAMS)
    pts = np.column_stack([rng.uniform(-3, 5, 60), rng.uniform(-4, 4, 60), rng.uniform(0, 2, 60)])
    pts[0] = 2 * rig.centre[0] - np.array([1.0, 0.5, 0.5])  # behind camera 0
    uv, vis = rig.project(pts)
    assert np.array_equal(vis, rig.visible(pts))
    uvw = rig.P[:, :, :3] @ pts.T + rig.P[:, :, 3:]
    with np.errstate(divide="ignore", invalid="ignore"):
        assert np.array_equal(uv, uvw[:, :2] / uvw[:, 2:3], equal_nan=True)
    assert not vis[0, 0] and vis.any()


def test_backprojection_of_a_ray_parallel_to_the_plane_is_nan_without_warnings():
    import warnings

    rig = CameraRig(CAMS[:1])
    c = rig.centre[:1]
    d = np.array([[1.0, 0.0, 0.0]])  # horizontal ray: never meets z = 0.75
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert np.isnan(rig.on_plane(c, d, 0.75)).all()
