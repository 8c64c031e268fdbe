"""Where ``held_rows_held`` puts a held cup that one view sees held and another sees as a free row.

A person stands at the edge of a table holding a cup out at 0.9 m, off the table. View 0 looks
down on it from the side: its pair is a held one. View 1 looks at it almost level from across
the table's far side: its ray passes the cup and meets the table 0.75 m behind it, and the point
where it crosses hand height is out of the person's reach, so that pair's cheapest state is
free (a point on the table). ``free_rows_of_held`` selects that row and the fusion places it
along its ray near where the cup is expected (``ObjectCost.held_points``), so the mean of the
two views is a hand position, which converges on the cup; without the rule the row is either
dropped by ``view_spread`` (the cup stays where one view put it) or, averaged, drags the cup
towards the table behind it.
"""

from __future__ import annotations

import numpy as np
import pytest

import kb.fusion.joint as joint
from kb.fusion.config import FusionConfig
from kb.fusion.joint import JointFusion

from .scene import CUP_H, CUP_R, PinholeCamera, box_of, proposals

TABLE = (0.0, 0.0, 2.0, 1.5, 0.75)  # x0, y0, x1, y1, z (metres)
AGENT = np.array([1.0, 1.5, 0.0])  # at the table's far edge
CUP = np.array([1.0, 1.9, 0.9])  # in the hand, 0.4 m beyond the edge, off every surface
CAMERAS = [
    PinholeCamera.look_at((3.5, 1.9, 3.0), (1.0, 1.9, 0.9)),  # from the side, looking down
    PinholeCamera.look_at((1.0, 4.9, 1.5), (1.0, 1.9, 0.9)),  # nearly level, towards the table
]
BOTH_FROM = 12  # view 1 sees the cup from this frame on


def _fuse(cfg: FusionConfig, n: int = 16, seed: int = 0, jitter: float = 0.0):
    """Fuse ``n`` frames; returns the fusion and each frame's (position, holder) of entity 0."""
    rng = np.random.default_rng(seed)
    fusion = JointFusion(CAMERAS, cfg, n_attr=1)
    track = []
    for t in range(n):
        views = [proposals(0, t, CAMERAS[0], [CUP], [AGENT], [0], rng, jitter),
                 proposals(1, t, CAMERAS[1], [CUP if t >= BOTH_FROM else None], [AGENT], [0], rng, jitter)]
        fusion.step(t, views)
        track.append((fusion.objects.pos[0].copy(), int(fusion.objects.holder[0])))
    return fusion, track


def _config(**kw) -> FusionConfig:
    return FusionConfig(object_z=TABLE[4], surfaces=np.array([TABLE]), **kw)


def _ray(cam: PinholeCamera, point: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Camera centre and direction of the ray through the bottom centre of ``point``'s cup box."""
    x, y, w, h = box_of(cam, point, CUP_H, CUP_R)
    uv1 = np.array([x + w / 2, y + h, 1.0])
    return -cam.R.T @ cam.t, cam.R.T @ np.linalg.inv(cam.K) @ uv1


def _nearest_in_band(c: np.ndarray, d: np.ndarray, e: np.ndarray, lo: float, hi: float) -> np.ndarray:
    """The point of the ray ``c + s d`` (s >= 0) nearest ``e`` among heights ``lo``..``hi``."""
    s = float((e - c) @ d / (d @ d))
    s_lo, s_hi = sorted(((lo - c[2]) / d[2], (hi - c[2]) / d[2]))
    return c + min(max(s, s_lo, 0.0), s_hi) * d


def test_the_input_has_one_held_row_and_one_free_row(monkeypatch):
    """The frame where view 1 first sees the cup exercises the rule: view 1's row is the one
    free row of an entity held in the other view."""
    picked = []
    original = joint.free_rows_of_held

    def spy(ent, s_pair, n):
        out = original(ent, s_pair, n)
        picked.append((ent.tolist(), s_pair.tolist(), out.tolist()))
        return out

    monkeypatch.setattr(joint, "free_rows_of_held", spy)
    fusion, track = _fuse(_config(), n=BOTH_FROM + 1)
    assert all(h == 1 for _, h in track[1:])  # held by the person (agent 0) all along
    ent, s_pair, rows = picked[-1]  # frame BOTH_FROM: one pair per view
    assert ent == [0, 0]
    views = fusion._assigned[-1]
    views = views[views[:, 2] == 0][:, 0].tolist()
    assert sorted(zip(views, s_pair, strict=True)) == [(0, 1), (1, 0)]  # view 0 held, view 1 free
    assert [views[r] for r in rows] == [1]


def test_free_row_is_placed_on_its_ray_near_the_expected_position():
    """Frame BOTH_FROM: the fused position is the mean of the two views' held points, each the
    point of its ray nearest the expected position within the height band (held_z_speed)."""
    cfg = _config()
    _, track = _fuse(cfg, n=BOTH_FROM + 1)
    e = track[BOTH_FROM - 1][0]  # expected: last position (the holder did not move)
    dz = min(cfg.held_z_speed, cfg.held_z_step)
    lo, hi = max(cfg.held_z_low, e[2] - dz), min(cfg.held_z_high, e[2] + dz)
    p0 = _nearest_in_band(*_ray(CAMERAS[0], CUP), e, lo, hi)
    p1 = _nearest_in_band(*_ray(CAMERAS[1], CUP), e, lo, hi)
    got, holder = track[BOTH_FROM]
    assert holder == 1
    assert np.allclose(got, (p0 + p1) / 2, atol=1e-6)
    table_point = _nearest_in_band(*_ray(CAMERAS[1], CUP), e, TABLE[4], TABLE[4])
    assert table_point[1] < TABLE[3]  # view 1's free point is on the table, 0.75 m behind the cup
    assert np.linalg.norm(got - table_point) > 0.7


@pytest.mark.parametrize("seed", range(3))
def test_two_views_bring_the_held_cup_to_its_place(seed):
    """Seeded box noise (0.5 px): after a few frames of both views the cup is within 2 cm of
    where it is held, closer than one view alone put it."""
    _, track = _fuse(_config(), seed=seed, jitter=0.5)
    one_view = np.linalg.norm(track[BOTH_FROM - 1][0] - CUP)
    both = np.linalg.norm(track[-1][0] - CUP)
    assert track[-1][1] == 1
    assert both < 0.02
    assert both < one_view


def test_without_the_rule_the_free_row_is_dropped_or_drags_the_cup_to_the_table():
    _, on = _fuse(_config())
    _, dropped = _fuse(_config(held_rows_held=False))
    _, averaged = _fuse(_config(held_rows_held=False, view_spread=0.0))
    assert np.linalg.norm(on[-1][0] - CUP) < 0.01
    # view_spread keeps the row nearest the last position: view 1 changes nothing
    assert np.allclose(dropped[-1][0], dropped[BOTH_FROM - 1][0])
    assert np.linalg.norm(dropped[-1][0] - CUP) > 0.05
    # averaged with its point on the table, the cup moves towards the table and down
    moved = averaged[-1][0] - averaged[BOTH_FROM - 1][0]
    assert moved[1] < -0.3
    assert moved[2] < -0.1
    assert np.linalg.norm(averaged[-1][0] - CUP) > 0.3
