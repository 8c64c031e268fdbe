"""Energy terms: the formula in the assertion, limit cases, permutation invariance."""

from __future__ import annotations

import doctest

import numpy as np
import pytest

import kb.fusion.assignment
import kb.fusion.config
import kb.fusion.energies
import kb.tracking
from kb.fusion.config import EnergyWeights
from kb.fusion.energies import (
    EnergyTerms,
    agent_motion_energy,
    appearance_energy,
    attribute_energy,
    classification_energy,
    detection_energy,
    mean_pool_features,
    motion_energy,
    spatial_energy,
    total_energy,
    transition_energy,
)


@pytest.mark.parametrize(
    "module", [kb.fusion.energies, kb.fusion.assignment, kb.fusion.config, kb.tracking]
)
def test_doctests(module):
    result = doctest.testmod(module, optionflags=doctest.NORMALIZE_WHITESPACE)
    assert result.attempted > 0
    assert result.failed == 0


def test_appearance_identical_features_give_zero():
    phi = np.random.default_rng(0).normal(size=(5, 8))
    assert np.allclose(np.diag(appearance_energy(phi, phi)), 0.0)


def test_appearance_is_l2_norm():
    rng = np.random.default_rng(1)
    phi, phi_t = rng.normal(size=(3, 4)), rng.normal(size=(2, 4))
    e = appearance_energy(phi, phi_t)
    for n in range(3):
        for m in range(2):
            assert e[n, m] == pytest.approx(np.sqrt(((phi[n] - phi_t[m]) ** 2).sum()))


def test_mean_pool_is_mean_over_views():
    rng = np.random.default_rng(2)
    phi = rng.normal(size=(6, 3))
    entity = np.array([0, 1, 0, 1, 0, 2])
    pooled = mean_pool_features(phi, entity, 3)
    assert np.allclose(pooled[0], (phi[0] + phi[2] + phi[4]) / 3)
    assert np.allclose(pooled[2], phi[5])


def test_spatial_uses_backprojection():
    lam = np.array([[0.0, 0.0, 0.0], [1.0, 2.0, 0.0]])
    uv = np.array([[10.0, 20.0]])
    e = spatial_energy(lam, uv, lambda x: np.column_stack([x / 10.0, np.zeros(len(x))]))
    assert e[:, 0] == pytest.approx([np.sqrt(1 + 4), 0.0])


def test_motion_free_object_thresholds_distance():
    b = np.array([[0.0, 0.0]])
    cand = np.array([[0.3, 0.4], [0.6, 0.8]])  # distances 0.5 and 1.0
    no_agents = np.zeros((0, 2))
    e = motion_energy(cand, b, np.array([0]), no_agents, no_agents, tau=0.75)
    assert e.tolist() == [[float(0.5 > 0.75), float(1.0 > 0.75)]]


def test_held_object_moves_with_holder():
    b = np.array([[1.0, 1.0]])
    kappa, kappa_next = np.array([[0.0, 0.0], [1.0, 1.0]]), np.array([[0.0, 0.0], [4.0, 5.0]])
    carried = b + (kappa_next[1] - kappa[1])
    cand = np.vstack([carried, b])
    held = motion_energy(cand, b, np.array([2]), kappa_next, kappa, tau=0.5)
    free = motion_energy(cand, b, np.array([0]), kappa_next, kappa, tau=0.5)
    assert held.tolist() == [[0.0, 1.0]]
    assert free.tolist() == [[1.0, 0.0]]


def test_agent_motion():
    e = agent_motion_energy(np.array([[1.0, 0.0], [0.0, 0.0]]), np.array([[0.0, 0.0]]), tau=0.5)
    assert e.tolist() == [[1.0, 0.0]]


def test_transition_is_negative_log_probability():
    p = np.array([[0.7, 0.3], [0.05, 0.95]])
    e = transition_energy(np.array([0, 1]), np.array([0, 3]), p)
    # rows: free, held; columns: stays free (0), becomes held (1)
    expected = -np.log([[p[1, 1], p[1, 0]], [p[0, 1], p[0, 0]]])
    assert np.allclose(e, expected)


def test_attribute_counts_disagreement_and_ignores_unknown():
    a = np.array([[0, 1], [2, -1]])
    a_t = np.array([[0, 1], [0, 2], [-1, -1]])
    assert attribute_energy(a, a_t).tolist() == [[0.0, 1.0, 0.0], [1.0, 1.0, 0.0]]


def test_likelihood_terms():
    score = np.array([0.9, 0.2, 0.0])
    e = detection_energy(score)
    assert e[:2] == pytest.approx(-np.log(score[:2]))
    assert np.isfinite(e).all()
    probs = np.array([[0.1, 0.9], [0.6, 0.4]])
    c = classification_energy(probs, np.array([1, 0]))
    assert np.allclose(c, -np.log([[0.9, 0.4], [0.1, 0.6]]))


def test_total_energy_default_weights_are_plain_sum_and_weights_scale():
    rng = np.random.default_rng(3)
    terms = EnergyTerms(
        motion=rng.random((2, 3)),
        appearance=rng.random((2, 3)),
        spatial=rng.random((2, 3)),
        detection=rng.random(3),
    )
    plain = total_energy(terms, EnergyWeights(), (2, 3))
    assert np.allclose(plain, terms.motion + terms.appearance + terms.spatial + terms.detection)
    weighted = total_energy(terms, EnergyWeights(spatial=2.0, detection=0.0), (2, 3))
    assert np.allclose(weighted, terms.motion + terms.appearance + 2 * terms.spatial)


@pytest.mark.parametrize("seed", range(10))
def test_permuting_entities_permutes_the_cost(seed):
    rng = np.random.default_rng(seed)
    n, m = 5, 4
    phi, phi_t = rng.normal(size=(n, 6)), rng.normal(size=(m, 6))
    lam, uv = rng.normal(size=(n, 3)), rng.normal(size=(m, 2))
    a, a_t = rng.integers(-1, 3, size=(n, 2)), rng.integers(-1, 3, size=(m, 2))
    f = lambda x: np.column_stack([x, np.zeros(len(x))])  # noqa: E731
    perm_n, perm_m = rng.permutation(n), rng.permutation(m)
    for term, args, args_p in [
        (appearance_energy, (phi, phi_t), (phi[perm_n], phi_t[perm_m])),
        (attribute_energy, (a, a_t), (a[perm_n], a_t[perm_m])),
    ]:
        assert np.allclose(term(*args)[np.ix_(perm_n, perm_m)], term(*args_p))
    e = spatial_energy(lam, uv, f)
    assert np.allclose(e[np.ix_(perm_n, perm_m)], spatial_energy(lam[perm_n], uv[perm_m], f))


# --- kb.fusion.costs against the term-by-term computation --------------------------------
# The functions below are the straightforward computation of one frame's energies (the
# code kb/fusion/costs.py had before it was made faster): every term evaluated as an (N, M)
# matrix by its function in kb.fusion.energies and summed by total_energy. The fast
# versions must give exactly the same floats (np.array_equal, not allclose).


def _ref_backproject_surfaces(rig, uv, view, surfaces, default_z):
    world = rig.backproject(uv, view, default_z)
    if len(surfaces) == 0 or len(uv) == 0:
        return world
    c, d = rig.centre[view], rig.rays(uv, view)
    with np.errstate(divide="ignore", invalid="ignore"):
        s = (surfaces[:, 4:5] - c[None, :, 2]) / d[None, :, 2]
    hit = c[None] + s[:, :, None] * d[None]
    inside = ((s > 0) & (hit[:, :, 0] >= surfaces[:, 0:1]) & (hit[:, :, 0] <= surfaces[:, 2:3])
              & (hit[:, :, 1] >= surfaces[:, 1:2]) & (hit[:, :, 1] <= surfaces[:, 3:4]))  # fmt: skip
    s = np.where(inside, s, np.inf)
    first = s.argmin(axis=0)
    on = np.isfinite(s[first, np.arange(len(uv))])
    world[on] = hit[first[on], np.flatnonzero(on)]
    return world


def _ref_finite(e):
    e[np.isnan(e)] = np.inf
    return e


def _ref_appearance(feat, feat_tilde, n):
    if feat is None or feat_tilde.shape[1] == 0 or n == 0 or feat.shape[1] != feat_tilde.shape[1]:
        return None
    return appearance_energy(feat, feat_tilde)


def _ref_agent_cost(x, cfg):
    b = x.batch
    world = x.rig.backproject(b.uv, b.view, 0.0)
    n, m = len(x.pos), len(b)
    e_d = detection_energy(b.score)
    spatial = _ref_finite(spatial_energy(x.pos, b.uv, lambda _uv: world))
    spatial = np.maximum(spatial - np.where(np.ones(n, bool), cfg.max_speed * x.missing, 0.0)[:, None], 0.0)
    terms = EnergyTerms(agent_motion=agent_motion_energy(world, x.pos, cfg.tau),
                        appearance=_ref_appearance(x.feat, b.feature, n), spatial=spatial, detection=e_d)  # fmt: skip
    cost = total_energy(terms, cfg.weights, (n, m))
    slack = cfg.gate_box * b.height * x.rig.metres_per_pixel(b.uv, b.view, 0.0, world)
    tolerance = np.maximum(cfg.agent_gate, _ref_finite(slack))
    cost[spatial > tolerance[None, :]] = np.inf
    return cost, world, cfg.new_entity_cost + cfg.weights.detection * e_d, tolerance


def _ref_object_cost(x, cfg):
    b, m = x.batch, len(x.batch)
    held = x.holder > 0
    kappa_prev = np.concatenate([x.kappa_prev, x.kappa[len(x.kappa_prev) :]])
    expected = x.pos.copy()
    expected[held] += (x.kappa - kappa_prev)[x.holder[held] - 1]
    world_free = _ref_backproject_surfaces(x.rig, b.uv, b.view, cfg.surfaces, cfg.object_z)
    world_held = x.rig.backproject(b.uv, b.view, cfg.hand_z)
    has_attr = bool(x.attr.shape[1])
    e_c = [classification_energy(p, x.attr[:, k]) for k, p in enumerate(b.attr_prob)] if has_attr else []
    shared = dict(appearance=_ref_appearance(x.feat, b.feature, len(x.pos)),
                  attribute=attribute_energy(x.attr, b.attr) if has_attr else None,
                  detection=detection_energy(b.score), classification=np.sum(e_c, axis=0) if e_c else None)  # fmt: skip

    def option(world, s_next):
        spatial = _ref_finite(spatial_energy(expected, b.uv, lambda _uv: world))
        terms = EnergyTerms(motion=motion_energy(world, x.pos, x.holder, x.kappa, kappa_prev, cfg.tau_object),
                            transition=transition_energy(s_next, x.holder, cfg.transition), spatial=spatial, **shared)  # fmt: skip
        return total_energy(terms, cfg.weights, (len(x.pos), m)), spatial

    cost_free, s_free = option(world_free, np.zeros(m, np.int64))
    if len(x.kappa):
        reach = np.linalg.norm(world_held[:, None, :2] - x.kappa[None, :, :2], axis=2)
        reach[:, ~x.agent_alive] = np.inf
        holder_next, near = reach.argmin(axis=1) + 1, reach.min(axis=1) <= cfg.reach
    else:
        holder_next, near = np.zeros(m, np.int64), np.zeros(m, dtype=bool)
    cost_held, s_held = option(world_held, holder_next)
    z = np.where(np.isfinite(world_free[:, 2]), world_free[:, 2], cfg.object_z)
    slack = _ref_finite(cfg.gate_box * b.height * x.rig.metres_per_pixel(b.uv, b.view, z, world_free))
    tolerance = np.maximum(cfg.gate, slack)
    cost_free[s_free > (tolerance[None, :] + np.where(held, cfg.reach, 0.0)[:, None])] = np.inf
    cost_held[(s_held > tolerance[None, :] + cfg.reach) | ~near[None, :]] = np.inf
    take = cost_held < cost_free
    return (np.where(take, cost_held, cost_free), np.where(take, holder_next[None, :], 0), world_free,
            world_held, cfg.new_entity_cost + cfg.weights.detection * shared["detection"], tolerance)  # fmt: skip


def _random_frame(seed):
    """CostInputs of a random frame: 3 views of a table and a shelf, held and unseen entities."""
    from kb.fusion.batch import CameraRig, ViewBatch
    from kb.fusion.costs import CostInputs
    from kb.fusion.config import FusionConfig

    from .scene import PinholeCamera

    rng = np.random.default_rng(seed)
    cams = [PinholeCamera.look_at((1.0, -2.5, 2.2), (1.0, 0.5, 0.5)),
            PinholeCamera.look_at((-1.5, 0.5, 2.2), (1.0, 0.5, 0.5)),
            PinholeCamera.look_at((4.0, 3.0, 3.0), (1.0, 0.5, 0.0))]  # fmt: skip
    rig = CameraRig(cams)
    n, m, h = int(rng.integers(0, 40)), int(rng.integers(0, 60)), int(rng.integers(0, 4))
    d, k = int(rng.choice([0, 0, 5])), int(rng.integers(0, 3))
    truth = np.column_stack([rng.uniform(0, 2, n), rng.uniform(0, 1.5, n), rng.choice([0.75, 1.0], n)])
    view = np.sort(rng.integers(0, 3, m))
    uv = np.column_stack([rng.uniform(0, 640, m), rng.uniform(-300, 480, m)])  # rays above the horizon miss the planes
    kappa = np.column_stack([rng.uniform(0, 2, h), rng.uniform(0, 1.5, h), np.zeros(h)])
    h_prev = int(rng.integers(0, h + 1))
    holder = np.where(rng.random(n) < 0.3, rng.integers(0, h + 1, n), 0) if h else np.zeros(n, np.int64)
    probs = tuple(rng.dirichlet(np.ones(3), m) * (rng.random((m, 1)) > 0.1) for _ in range(k))
    batch = ViewBatch(view=view, uv=uv, height=rng.uniform(5, 80, m), score=rng.choice([0.3, 0.9, 1.0], m),
                      feature=rng.normal(size=(m, d)), attr_prob=probs, index=np.arange(m))  # fmt: skip
    x = CostInputs(rig, batch, truth + rng.normal(0, 0.2, (n, 3)), rng.normal(size=(n, d)) if d else None,
                   rng.integers(-1, 3, (n, k)), holder.astype(np.int64), kappa[:h_prev] - 0.05,
                   kappa, rng.integers(0, 4, n), rng.random(h) < 0.8)  # fmt: skip
    surfaces = np.array([(0.0, 0.0, 2.0, 1.5, 0.75), (0.5, 0.8, 1.5, 1.2, 1.0)])[: int(rng.integers(0, 3))]
    trans = np.array([[0.7, 0.3], [0.01, 0.99]]) if seed % 2 else np.array([[0.5, 0.5], [0.0, 1.0]])
    weights = EnergyWeights() if seed % 3 else EnergyWeights(spatial=2.0, attribute=0.0, classification=0.5)
    # held_z_speed 0: held pairs measured where the ray meets hand_z, the model written out above
    # (the height band along the ray is tested in test_held_ray.py)
    return x, FusionConfig(surfaces=surfaces, transition=trans, weights=weights, held_z_speed=0.0)


@pytest.mark.parametrize("sparse", [False, True])
@pytest.mark.parametrize("seed", range(40))
def test_costs_equal_the_term_by_term_computation(seed, sparse, monkeypatch):
    import kb.fusion.costs as costs

    if sparse:
        monkeypatch.setattr(costs, "SPARSE_PAIRS", 0)
    x, cfg = _random_frame(seed)
    fast = costs.object_cost(x, cfg)
    ref = _ref_object_cost(x, cfg)
    for got, want in zip((fast.cost, fast.state, fast.world_free, fast.world_held, fast.new,
                          fast.tolerance), ref, strict=True):  # fmt: skip
        assert got.shape == want.shape and got.dtype == want.dtype
        assert np.array_equal(got, want, equal_nan=True)
    for got, want in zip(costs.agent_cost(x, cfg)[:4], _ref_agent_cost(x, cfg), strict=True):
        assert got.shape == want.shape and np.array_equal(got, want, equal_nan=True)


def test_random_frames_exercise_gates_held_states_and_missing_world_points():
    import kb.fusion.costs as costs

    seen = {"inf": 0, "finite": 0, "held": 0, "nan_world": 0, "unknown_attr": 0}
    for seed in range(40):
        x, cfg = _random_frame(seed)
        oc = costs.object_cost(x, cfg)
        seen["inf"] += int(np.isinf(oc.cost).sum())
        seen["finite"] += int(np.isfinite(oc.cost).sum())
        seen["held"] += int((oc.state[np.isfinite(oc.cost)] > 0).sum())
        seen["nan_world"] += int(np.isnan(oc.world_free[:, 0]).sum())
        seen["unknown_attr"] += int((x.attr < 0).sum())
    assert all(v > 0 for v in seen.values()), seen
