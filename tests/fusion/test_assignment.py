"""Padded Kuhn-Munkres assignment: brute-force optimum, invariance, infeasibility."""

from __future__ import annotations

import itertools

import numpy as np
import pytest

from kb.errors import IdentityResolutionError
from kb.fusion.assignment import resolve_identities


def brute_force(cost, missed, new):
    """Best total over every partial injection entities -> proposals (the oracle)."""
    n, m = cost.shape
    best = np.inf
    for k in range(min(n, m) + 1):
        for ents in itertools.combinations(range(n), k):
            for props in itertools.permutations(range(m), k):
                total = sum(cost[e, p] for e, p in zip(ents, props, strict=True))
                total += sum(missed[e] for e in range(n) if e not in ents)
                total += sum(new[p] for p in range(m) if p not in props)
                best = min(best, total)
    return best


def random_problem(seed, forbidden=0.3):
    rng = np.random.default_rng(seed)
    n, m = rng.integers(0, 4, size=2) + rng.integers(0, 3, size=2)
    n, m = int(min(n, 6)), int(min(m, 6))
    cost = rng.normal(2.0, 1.5, size=(n, m))
    cost[rng.random((n, m)) < forbidden] = np.inf
    missed = rng.uniform(0.5, 4.0, size=n)
    new = rng.uniform(0.5, 4.0, size=m)
    return cost, missed, new


@pytest.mark.parametrize("seed", range(50))
def test_matches_brute_force_optimum(seed):
    cost, missed, new = random_problem(seed)
    result = resolve_identities(cost, missed, new)
    assert result.cost == pytest.approx(brute_force(cost, missed, new))
    # the reported cost is the cost of the reported pairs
    e, p = result.pairs.T if len(result.pairs) else (np.array([], int), np.array([], int))
    recomputed = cost[e, p].sum() + missed[result.unmatched_entities].sum()
    recomputed += new[result.unmatched_proposals].sum()
    assert result.cost == pytest.approx(recomputed)
    assert np.isfinite(cost[e, p]).all()


@pytest.mark.parametrize("seed", range(50))
def test_sparse_problems_match_brute_force(seed):
    """Mostly forbidden pairs: exercises the decomposed shortcut."""
    cost, missed, new = random_problem(seed, forbidden=0.85)
    result = resolve_identities(cost, missed, new)
    assert result.cost == pytest.approx(brute_force(cost, missed, new))
    assert len(result.unmatched_entities) + len(result.pairs) == cost.shape[0]
    assert len(result.unmatched_proposals) + len(result.pairs) == cost.shape[1]


@pytest.mark.parametrize("seed", range(50))
def test_permuting_entities_permutes_the_solution(seed):
    cost, missed, new = random_problem(seed)
    perm = np.random.default_rng(100 + seed).permutation(cost.shape[0])
    base = resolve_identities(cost, missed, new)
    permuted = resolve_identities(cost[perm], missed[perm], new)
    assert permuted.cost == pytest.approx(base.cost)


def test_all_inf_rows_and_columns_do_not_raise():
    cost = np.full((3, 2), np.inf)
    result = resolve_identities(cost, 1.0, 2.0)
    assert result.pairs.shape == (0, 2)
    assert result.cost == pytest.approx(3 * 1.0 + 2 * 2.0)
    assert result.unmatched_entities.tolist() == [0, 1, 2]


def test_empty_problem():
    result = resolve_identities(np.zeros((0, 0)), 1.0, 1.0)
    assert result.cost == 0.0
    assert result.pairs.shape == (0, 2)


def test_infeasible_names_view_frame_and_ids():
    cost = np.array([[np.inf, 1.0], [np.inf, np.inf]])
    with pytest.raises(IdentityResolutionError, match=r"view 3 frame 17: .*entities \[11\]"):
        resolve_identities(
            cost, np.array([1.0, np.inf]), 1.0, view=3, frame=17, entity_ids=np.array([10, 11])
        )


def test_nan_is_rejected():
    with pytest.raises(IdentityResolutionError, match=r"NaN at \(entity, proposal\) \[\(0, 1\)\]"):
        resolve_identities(np.array([[0.0, np.nan]]), 1.0, 1.0)


def test_prefers_new_entity_when_pair_too_expensive():
    result = resolve_identities(np.array([[10.0]]), 1.0, 2.0)
    assert result.pairs.shape == (0, 2)
    assert result.cost == pytest.approx(3.0)


def _views_total(cost, view, missed, new, pairs, unmatched):
    total = cost[pairs[:, 0], pairs[:, 1]].sum() + new[unmatched].sum()
    for v in range(missed.shape[1]):
        matched = pairs[view[pairs[:, 1]] == v, 0]
        total += missed[np.setdiff1d(np.arange(cost.shape[0]), matched), v].sum()
    return total


@pytest.mark.parametrize("seed", range(50))
@pytest.mark.parametrize("spread", [0.3, 3.0])
def test_resolve_views_matches_per_view_brute_force(seed, spread):
    """All views at once == each view's brute-force optimum (shortcut and fallback)."""
    from kb.fusion.assignment import resolve_views

    rng = np.random.default_rng(seed)
    n, n_views = int(rng.integers(1, 5)), int(rng.integers(1, 4))
    sizes = rng.integers(0, 4, n_views)
    view = np.repeat(np.arange(n_views), sizes)
    # small spread: well-separated minima (shortcut); large: collisions (fallback)
    cost = np.eye(n, len(view), k=0) * -1 + rng.normal(2.0, spread, (n, len(view)))
    cost[rng.random(cost.shape) < 0.2] = np.inf
    missed = rng.uniform(0.5, 3.0, (n, n_views))
    new = rng.uniform(0.5, 3.0, len(view))
    pairs, unmatched = resolve_views(cost, view, missed, new)
    expected = sum(
        brute_force(cost[:, view == v], missed[:, v], new[view == v]) for v in range(n_views)
    )
    assert _views_total(cost, view, missed, new, pairs, unmatched) == pytest.approx(expected)
    assert len(pairs) + len(unmatched) == len(view)
    for v in range(n_views):  # at most one proposal per entity and view
        ents = pairs[view[pairs[:, 1]] == v, 0]
        assert len(ents) == len(set(ents.tolist()))


@pytest.mark.parametrize("seed", range(10))
def test_resolve_views_large_sparse_matches_whole_view_solution(seed):
    """Large views (split into components) reach the cost of solving each view whole."""
    from kb.fusion.assignment import resolve_views

    rng = np.random.default_rng(seed)
    n, per_view = 40, 45
    view = np.repeat([0, 1], per_view)
    pos_e, pos_p = rng.uniform(0, 10, (n, 2)), rng.uniform(0, 10, (2 * per_view, 2))
    cost = np.linalg.norm(pos_e[:, None] - pos_p[None], axis=2)
    cost[cost > 1.5] = np.inf
    missed, new = np.full((n, 2), 0.6), np.full(2 * per_view, 0.6)
    pairs, unmatched = resolve_views(cost, view, missed, new)
    expected = sum(
        resolve_identities(cost[:, view == v], missed[:, v], new[view == v]).cost for v in (0, 1)
    )
    assert _views_total(cost, view, missed, new, pairs, unmatched) == pytest.approx(expected)


# --- the straightforward padded solve (the code before it was made faster) ---------------


def _reference_resolve(cost, missed_cost, new_cost):
    """resolve_identities as first written: dense padding, np.where, boolean bookkeeping."""
    import scipy as sp

    cost = np.asarray(cost, dtype=np.float64)
    n, m = cost.shape
    missed = np.broadcast_to(np.asarray(missed_cost, dtype=np.float64), (n,)).copy()
    new = np.broadcast_to(np.asarray(new_cost, dtype=np.float64), (m,)).copy()
    finite_c = np.isfinite(cost)
    if (np.isfinite(missed).all() and np.isfinite(new).all() and finite_c.sum(axis=0).max(initial=0) <= 1
            and finite_c.sum(axis=1).max(initial=0) <= 1):  # fmt: skip
        rows, cols = np.nonzero(finite_c)
        take = cost[rows, cols] < missed[rows] + new[cols]
        rows, cols = rows[take], cols[take]
        me, mp = np.zeros(n, bool), np.zeros(m, bool)
        me[rows], mp[cols] = True, True
        total = cost[rows, cols].sum() + missed[~me].sum() + new[~mp].sum()
        return np.column_stack([rows, cols]).astype(np.int64), float(total), np.flatnonzero(~me), np.flatnonzero(~mp)
    padded = np.full((n + m, m + n), np.inf)
    padded[:n, :m] = cost
    padded[np.arange(n), m + np.arange(n)] = missed
    padded[n + np.arange(m), np.arange(m)] = new
    padded[n:, m:] = 0.0
    finite = np.isfinite(padded)
    big = 1.0 + 2.0 * float(np.abs(padded[finite]).sum())
    rows, cols = sp.optimize.linear_sum_assignment(np.where(finite, padded, big))
    if not finite[rows, cols].all():
        return None
    real = (rows < n) & (cols < m)
    pairs = np.column_stack([rows[real], cols[real]]).astype(np.int64)
    me, mp = np.zeros(n, bool), np.zeros(m, bool)
    me[pairs[:, 0]], mp[pairs[:, 1]] = True, True
    return pairs, float(padded[rows, cols].sum()), np.flatnonzero(~me), np.flatnonzero(~mp)


@pytest.mark.parametrize("seed", range(200))
def test_identical_to_the_straightforward_padded_solve(seed):
    """Same pairs (ties included: integer costs tie often), cost and unmatched lists."""
    rng = np.random.default_rng(seed)
    n, m = int(rng.integers(0, 7)), int(rng.integers(0, 7))
    cost = rng.integers(0, 4, (n, m)).astype(np.float64) if seed % 2 else rng.normal(2, 1.5, (n, m))
    cost[rng.random((n, m)) < rng.choice([0.0, 0.3, 0.8])] = np.inf
    missed = rng.choice([0.0, 1.0, 2.0, np.inf], n, p=[0.3, 0.3, 0.3, 0.1]) if seed % 3 else 1.5
    new = rng.choice([1.0, 2.0, 3.0], m) if seed % 5 else 2.0
    want = _reference_resolve(cost, missed, new)
    if want is None:
        with pytest.raises(IdentityResolutionError):
            resolve_identities(cost, missed, new)
        return
    got = resolve_identities(cost, missed, new)
    assert got.pairs.dtype == np.int64 and np.array_equal(got.pairs, want[0])
    assert got.cost == want[1]
    assert np.array_equal(got.unmatched_entities, want[2])
    assert np.array_equal(got.unmatched_proposals, want[3])
