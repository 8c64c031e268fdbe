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
