"""Held objects matched along their detection's ray, near their height (``held_z_speed``)."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from kb.fusion.costs import held_band, object_cost, ray_points

from .test_energies import _random_frame


def _brute(c, d, e, lo, hi, n=20001):
    """Nearest point to e on the ray segment between heights lo and hi, by dense sampling."""
    s_a, s_b = (lo - c[2]) / d[2], (hi - c[2]) / d[2]
    s0, s1 = max(min(s_a, s_b), 0.0), max(s_a, s_b)
    if not s1 > s0 or lo > hi:
        return np.full(3, np.nan)
    pts = c + np.linspace(s0, s1, n)[:, None] * d
    return pts[np.argmin(np.linalg.norm(pts - e, axis=1))]


@pytest.mark.parametrize("seed", range(20))
def test_ray_points_match_dense_sampling(seed):
    rng = np.random.default_rng(seed)
    m, n = 5, 4
    c = np.column_stack([rng.uniform(-2, 2, m), rng.uniform(-2, 2, m), rng.uniform(2, 3, m)])
    d = np.column_stack([rng.normal(size=m), rng.normal(size=m), -rng.uniform(0.2, 1.0, m)])
    e = np.column_stack([rng.uniform(-1, 1, n), rng.uniform(-1, 1, n), rng.uniform(0, 1.5, n)])
    lo, hi = rng.uniform(0.0, 0.8, n), rng.uniform(0.5, 1.4, n)  # lo > hi: an empty band
    got = ray_points(c, d, e, lo, hi)
    for i in range(n):
        for j in range(m):
            want = _brute(c[j], d[j], e[i], lo[i], hi[i])
            if np.isnan(want[0]):
                assert np.isnan(got[i, j, 0])
            else:
                assert np.linalg.norm(got[i, j] - want) < 2e-3 * np.linalg.norm(d[j]) * 10
                assert lo[i] - 1e-9 <= got[i, j, 2] <= hi[i] + 1e-9


def test_point_on_a_ray_inside_the_band_is_found_exactly():
    c, d = np.array([[0.0, 0.0, 2.5]]), np.array([[1.0, 0.5, -1.0]])
    e = c + 1.7 * d  # height 0.8
    got = ray_points(c, d, e, np.array([0.5]), np.array([1.2]))[0, 0]
    assert np.allclose(got, e[0])
    clamped = ray_points(c, d, e, np.array([0.9]), np.array([1.2]))[0, 0]
    assert clamped[2] == pytest.approx(0.9)


@pytest.mark.parametrize("seed", range(12))
def test_band_changes_only_held_rows(seed):
    """Free objects' pairs are priced as before; held ones never farther than at hand height."""
    x, cfg0 = _random_frame(seed)
    cfg = replace(cfg0, held_z_speed=0.1)
    old, new = object_cost(x, cfg0), object_cost(x, cfg)
    free = x.holder == 0
    assert np.array_equal(old.cost[free], new.cost[free])
    assert np.array_equal(old.state[free], new.state[free])
    assert np.array_equal(old.world_free, new.world_free, equal_nan=True)
    lo, hi = held_band(cfg, new.expected, x.missing)
    assert np.all(lo <= hi + 1e-12) or not len(lo)
    # held rows: the band's nearest point is at most as far as the hand-height point when that
    # point is inside the band, so a held pair that was allowed stays allowed with no higher E_S
    held_rows = np.flatnonzero(~free)
    for i in held_rows.tolist():
        for j in range(len(x.batch)):
            if np.isfinite(old.cost[i, j]) and lo[i] <= cfg.hand_z <= hi[i]:
                assert new.cost[i, j] <= old.cost[i, j] + 1e-9  # E_S and E_{L_o}'s distance only shrink


def test_held_points_of_free_objects_are_the_hand_plane_points():
    x, cfg0 = _random_frame(3)
    cfg = replace(cfg0, held_z_speed=0.1)
    oc = object_cost(x, cfg)
    free = np.flatnonzero(x.holder == 0)
    if len(free) == 0 or len(x.batch) == 0:
        pytest.skip("no free object in this frame")
    col = np.zeros(len(free), np.int64)
    assert np.array_equal(oc.held_points(free, col), oc.world_held[col], equal_nan=True)


@pytest.mark.parametrize("seed", range(10))
def test_pair_points_are_ray_points_on_the_diagonal(seed):
    from kb.fusion.costs import _pair_points

    rng = np.random.default_rng(seed)
    p = 6
    c = np.column_stack([rng.uniform(-2, 2, p), rng.uniform(-2, 2, p), rng.uniform(2, 3, p)])
    d = np.column_stack([rng.normal(size=p), rng.normal(size=p), -rng.uniform(0.2, 1.0, p)])
    e = np.column_stack([rng.uniform(-1, 1, p), rng.uniform(-1, 1, p), rng.uniform(0, 1.5, p)])
    lo, hi = rng.uniform(0.0, 0.8, p), rng.uniform(0.5, 1.4, p)
    full = ray_points(c, d, e, lo, hi)
    assert np.allclose(_pair_points(c, d, e, lo, hi), full[np.arange(p), np.arange(p)], equal_nan=True)
