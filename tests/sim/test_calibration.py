"""Camera math: projection / back-projection round trips, homography, JSON round trip."""

from __future__ import annotations

import numpy as np
import pytest

from kb.errors import PerceptionInputError
from perception.calibration import Camera, look_at
from perception.sim.layout import default_world


@pytest.mark.parametrize("view", range(4))
def test_backprojection_round_trip_under_a_millimetre(view: int) -> None:
    cam = default_world().cameras[view]
    rng = np.random.default_rng(view)
    pts = np.column_stack([rng.uniform(0, 10, 2000), rng.uniform(0, 4, 2000), rng.choice([0.0, 0.75, 0.9], 2000)])
    uv, depth = cam.project(pts)
    front = depth > 0.1
    back = cam.backproject_to_plane(uv[front], pts[front, 2])
    err = np.linalg.norm(back - pts[front], axis=1)
    assert front.sum() > 100
    assert err.max() < 1e-3


def test_floor_homography_matches_backprojection() -> None:
    cam = default_world().cameras[1]
    uv = np.array([[10.0, 470.0], [320.0, 240.0], [600.0, 300.0]])
    H = cam.floor_homography()
    h = np.column_stack([uv, np.ones(3)]) @ H.T
    xy = h[:, :2] / h[:, 2:]
    np.testing.assert_allclose(xy, cam.backproject_to_plane(uv, 0.0)[:, :2], atol=1e-6)


def test_look_at_centres_the_target() -> None:
    cam = look_at((1.0, 2.0, 2.5), (4.0, 3.0, 0.5))
    uv, depth = cam.project(np.array([4.0, 3.0, 0.5]))
    np.testing.assert_allclose(uv, [319.5, 239.5], atol=1e-9)
    assert depth == pytest.approx(np.linalg.norm([3.0, 1.0, -2.0]))


def test_camera_dict_round_trip_is_exact() -> None:
    cam = default_world().cameras[2]
    back = Camera.from_dict(cam.to_dict())
    assert np.array_equal(back.K, cam.K)
    assert np.array_equal(back.R, cam.R)
    assert np.array_equal(back.t, cam.t)


def test_bad_camera_dict_names_the_field() -> None:
    d = default_world().cameras[0].to_dict()
    d["R"] = [[1, 0, 0], [0, 1, 0], [0, 0, 2]]
    with pytest.raises(PerceptionInputError, match="not a rotation"):
        Camera.from_dict(d, where="calib.json: views[0]")
