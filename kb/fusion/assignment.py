"""MAP identity resolution of one view and frame: a padded Kuhn-Munkres assignment.

The pairwise energy matrix (N entities x M proposals) is padded, the way
py-motmetrics' ``id_global_assignment`` does, so that "entity missed" and "proposal
is a new entity" are explicit, priced choices::

                 M proposals        N "missed" columns
    N entities [ cost (N, M)      | diag(missed_cost), inf off-diagonal ]
    M "new"    [ diag(new_cost),  | 0                                   ]
               [ inf off-diagonal |                                     ]

A forbidden pair is ``np.inf``; NaN is rejected. When no entity and no proposal has
two allowed partners the problem splits into independent 2-way choices, solved
directly (exactly the same optimum, without building the padded matrix). Infinite entries are replaced by a
finite "big" value larger than any feasible total before
``scipy.optimize.linear_sum_assignment`` runs, so an all-``inf`` row or column never
makes scipy raise; a solution that needs a big entry is infeasible and raises
:class:`kb.errors.IdentityResolutionError`.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass

import numpy as np
import scipy as sp

from kb.errors import IdentityResolutionError

log = logging.getLogger(__name__)

__all__ = ["Assignment", "resolve_identities", "resolve_views"]

#: Below this many entities + proposals a view is solved whole (splitting costs more).
SMALL_PROBLEM = 64


@dataclass(frozen=True, slots=True)
class Assignment:
    """The optimal assignment of one view and frame.

    Attributes
    ----------
    pairs : numpy.ndarray
        (K, 2) int64 ``(entity, proposal)`` index pairs, sorted by entity.
    cost : float
        Total energy: matched pairs + missed entities + new entities.
    unmatched_entities : numpy.ndarray
        (N - K,) int64 entity indices left without a proposal (missed).
    unmatched_proposals : numpy.ndarray
        (M - K,) int64 proposal indices explained by new entities.
    """

    pairs: np.ndarray
    cost: float
    unmatched_entities: np.ndarray
    unmatched_proposals: np.ndarray


def _as_prices(value: float | np.ndarray, n: int, name: str) -> np.ndarray:
    prices = np.asarray(value, dtype=np.float64)
    if prices.shape != (n,):
        prices = np.broadcast_to(prices, (n,)).copy()
    if np.count_nonzero(np.isnan(prices)):
        msg = f"resolve_identities: {name} contains NaN; expected finite prices or inf"
        raise IdentityResolutionError(msg)
    return prices


def _padded(cost: np.ndarray, missed: np.ndarray, new: np.ndarray) -> np.ndarray:
    n, m = cost.shape
    w = n + m
    padded = np.full((w, w), np.inf)
    padded[:n, :m] = cost
    flat = padded.reshape(-1)  # a view: diagonals as strided slices, no index arrays
    flat[m : n * (w + 1) : w + 1] = missed  # (i, m + i)
    flat[n * w : n * w + m * (w + 1) : w + 1] = new  # (n + j, j)
    padded[n:, m:] = 0.0
    return padded


def _describe(where: str, entity_ids: np.ndarray, proposal_ids: np.ndarray) -> str:
    return (
        f"{where}: no feasible assignment; entities {entity_ids.tolist()} cannot be missed "
        f"and proposals {proposal_ids.tolist()} cannot be new, yet every pair between them "
        "is forbidden (inf); expected a finite missed_cost or new_cost, or a finite pair"
    )


def resolve_identities(
    cost: np.ndarray,
    missed_cost: float | np.ndarray,
    new_cost: float | np.ndarray,
    *,
    view: int = 0,
    frame: int = 0,
    entity_ids: np.ndarray | None = None,
    proposal_ids: np.ndarray | None = None,
) -> Assignment:
    """Solve the padded assignment of N entities to M proposals of one view and frame.

    Parameters
    ----------
    cost : numpy.ndarray
        (N, M) float pairwise energies; ``np.inf`` forbids a pair; NaN is an error.
    missed_cost : float or numpy.ndarray
        Scalar or (N,) price of leaving each entity unmatched (``inf`` = must match).
    new_cost : float or numpy.ndarray
        Scalar or (M,) price of explaining each proposal by a new entity.
    view, frame : int
        Where the problem comes from, for error messages.
    entity_ids, proposal_ids : numpy.ndarray, optional
        (N,) and (M,) identifiers named in error messages (default: the indices).

    Returns
    -------
    Assignment

    Raises
    ------
    IdentityResolutionError
        If ``cost`` holds NaN or no assignment has finite total energy.

    Examples
    --------
    >>> a = resolve_identities(np.array([[1.0, np.inf], [np.inf, 9.0]]), 3.0, 2.0)
    >>> a.pairs.tolist(), a.cost, a.unmatched_entities.tolist(), a.unmatched_proposals.tolist()
    ([[0, 0]], 6.0, [1], [1])
    """
    cost = np.asarray(cost, dtype=np.float64)
    where = f"view {view} frame {frame}"
    if cost.ndim != 2:
        msg = f"{where}: cost matrix has shape {cost.shape}; expected (N, M)"
        raise IdentityResolutionError(msg)
    if np.count_nonzero(np.isnan(cost)):
        rows, cols = np.nonzero(np.isnan(cost))
        at = list(zip(rows.tolist(), cols.tolist(), strict=True))[:5]
        msg = f"{where}: cost matrix holds NaN at (entity, proposal) {at}; use inf to forbid a pair"
        raise IdentityResolutionError(msg)
    n, m = cost.shape
    missed = _as_prices(missed_cost, n, "missed_cost")
    new = _as_prices(new_cost, m, "new_cost")
    fast = _decomposed(cost, missed, new)
    if fast is not None:
        return fast
    padded = _padded(cost, missed, new)
    finite = np.isfinite(padded)
    big = 1.0 + 2.0 * float(np.abs(padded[finite]).sum())
    solve = padded.copy()
    np.copyto(solve, big, where=~finite)
    rows, cols = sp.optimize.linear_sum_assignment(solve)
    if np.count_nonzero(finite[rows, cols]) < len(rows):
        bad = ~finite[rows, cols]
        ent = rows[bad & (rows < n)]
        prop = cols[bad & (cols < m)]
        ent_ids = np.arange(n) if entity_ids is None else np.asarray(entity_ids)
        prop_ids = np.arange(m) if proposal_ids is None else np.asarray(proposal_ids)
        raise IdentityResolutionError(_describe(where, ent_ids[ent], prop_ids[prop]))
    return _collect(rows, cols, padded, n, m)


def _decomposed(cost: np.ndarray, missed: np.ndarray, new: np.ndarray) -> Assignment | None:
    """Exact shortcut when no entity and no proposal has two allowed partners.

    Then the problem splits into independent choices: take the pair ``(n, m)`` when it
    is cheaper than missing ``n`` and starting a new entity for ``m``. Returns None when
    the shortcut does not apply (then the padded matrix is solved).
    """
    finite = np.isfinite(cost)
    if np.count_nonzero(finite) > min(finite.shape):  # then some row or column has two
        return None
    if np.count_nonzero(np.isfinite(missed)) < len(missed) or np.count_nonzero(np.isfinite(new)) < len(new):
        return None
    if finite.sum(axis=0).max(initial=0) > 1 or finite.sum(axis=1).max(initial=0) > 1:
        return None
    rows, cols = np.nonzero(finite)
    take = cost[rows, cols] < missed[rows] + new[cols]
    rows, cols = rows[take], cols[take]
    matched_e = np.zeros(len(missed), dtype=bool)
    matched_e[rows] = True
    matched_p = np.zeros(len(new), dtype=bool)
    matched_p[cols] = True
    total = cost[rows, cols].sum() + missed[~matched_e].sum() + new[~matched_p].sum()
    return Assignment(
        pairs=_pairs(rows, cols),
        cost=float(total),
        unmatched_entities=(~matched_e).nonzero()[0],
        unmatched_proposals=(~matched_p).nonzero()[0],
    )


def _pairs(rows: np.ndarray, cols: np.ndarray) -> np.ndarray:
    """(K, 2) int64 ``(entity, proposal)`` from (K,) entity and (K,) proposal indices."""
    pairs = np.empty((len(rows), 2), dtype=np.int64)
    pairs[:, 0] = rows
    pairs[:, 1] = cols
    return pairs


def _collect(rows: np.ndarray, cols: np.ndarray, padded: np.ndarray, n: int, m: int) -> Assignment:
    """The assignment read off a feasible solution ``rows`` (= 0 .. n+m-1), ``cols`` of the padded matrix.

    Entity row ``i`` takes a proposal (``cols[i] < m``) or its "missed" column; "new" row
    ``n + j`` can take (finitely) only proposal ``j`` or the zero block, so proposal ``j`` is
    unmatched exactly when ``cols[n + j] < m``.
    """
    ent_cols = cols[:n]
    real = ent_cols < m
    return Assignment(
        pairs=_pairs(rows[:n][real], ent_cols[real]),
        cost=float(padded[rows, cols].sum()),
        unmatched_entities=(~real).nonzero()[0],
        unmatched_proposals=(cols[n:] < m).nonzero()[0],
    )


def resolve_views(
    cost: np.ndarray,
    view: np.ndarray,
    missed_cost: np.ndarray,
    new_cost: np.ndarray,
    *,
    frame: int = 0,
) -> tuple[np.ndarray, np.ndarray]:
    """Solve the assignments of all views of one frame at once (one per view).

    Parameters
    ----------
    cost : numpy.ndarray
        (N, M) energies of N entities against the M proposals of all views.
    view : numpy.ndarray
        (M,) int64 view of each proposal; each entity takes at most one proposal per view.
    missed_cost : numpy.ndarray
        (N, V) price of entity ``n`` having no proposal in view ``v``.
    new_cost : numpy.ndarray
        (M,) price of each proposal starting a new entity.
    frame : int
        For error messages.

    Returns
    -------
    pairs : numpy.ndarray
        (K, 2) int64 ``(entity, proposal)``.
    unmatched : numpy.ndarray
        (M - K,) int64 proposals left to new entities.

    Notes
    -----
    Exact shortcut: with ``r = cost - missed`` (what pairing saves), any assignment of a
    view costs at least ``sum(missed) + sum_m min(new_m, min_n r[n, m])``. When the
    column minima pick distinct entities within every view, that bound is reached and is
    the optimum. Views where they collide are solved by :func:`resolve_identities`.
    """
    n, m = cost.shape
    new_cost = np.asarray(new_cost, dtype=np.float64)
    if n == 0 or m == 0:
        return np.zeros((0, 2), dtype=np.int64), np.arange(m)
    if np.count_nonzero(np.isfinite(missed_cost)) < missed_cost.size:
        return _per_view(cost, view, missed_cost, new_cost, frame, np.unique(view))
    reduced = cost - missed_cost[:, view]
    best = reduced.argmin(axis=0)
    take = np.minimum.reduce(reduced, axis=0) < new_cost  # the value at ``best``
    counts = np.bincount(view[take] * n + best[take], minlength=1)
    if not np.count_nonzero(counts > 1):
        cols = take.nonzero()[0]
        return _pairs(best[cols], cols), (~take).nonzero()[0]
    is_bad = np.zeros(int(view.max()) + 1, dtype=bool)
    is_bad[(counts > 1).nonzero()[0] // n] = True
    bad_views = is_bad.nonzero()[0]  # sorted, distinct
    cols = (take & ~is_bad[view]).nonzero()[0]
    fast_pairs = _pairs(best[cols], cols)
    slow_pairs = _view_pairs(cost, view, missed_cost, new_cost, frame, bad_views)
    pairs = np.concatenate([fast_pairs, slow_pairs])
    matched = np.zeros(m, dtype=bool)
    matched[pairs[:, 1]] = True
    return pairs, (~matched).nonzero()[0]


def _view_pairs(cost, view, missed_cost, new_cost, frame, views) -> np.ndarray:  # type: ignore[no-untyped-def]
    """(K, 2) optimal pairs of the listed views, solved one by one (split into components)."""
    pairs = [np.zeros((0, 2), dtype=np.int64)]
    for v in views.tolist():
        cols = (view == v).nonzero()[0]
        local = _components(cost[:, cols], missed_cost[:, v], new_cost[cols], v, frame)
        pairs.append(_pairs(local[:, 0], cols[local[:, 1]]))
    return np.concatenate(pairs)


def _per_view(cost, view, missed_cost, new_cost, frame, views) -> tuple[np.ndarray, np.ndarray]:  # type: ignore[no-untyped-def]
    """Solve the listed views one by one; returns their pairs and their unmatched proposals."""
    out = _view_pairs(cost, view, missed_cost, new_cost, frame, views)
    matched = np.zeros(cost.shape[1], dtype=bool)
    matched[out[:, 1]] = True
    return out, (~matched & np.isin(view, views)).nonzero()[0]


def _components(
    cost: np.ndarray, missed: np.ndarray, new: np.ndarray, view: int, frame: int
) -> np.ndarray:
    """(K, 2) optimal pairs of one view, solving each connected component on its own.

    A pair that costs at least ``missed + new`` can be replaced by "missed" plus "new"
    at no loss, so only cheaper pairs link entities and proposals; the components of
    that bipartite graph are independent problems. With an unmissable entity
    (``missed = inf``) the whole view is solved at once, so infeasibility is reported;
    so are small views, where finding components costs more than it saves.
    """
    n, m = cost.shape
    if np.count_nonzero(np.isfinite(missed)) < n or n + m <= SMALL_PROBLEM:
        return resolve_identities(cost, missed, new, view=view, frame=frame).pairs
    compete = np.isfinite(cost) & (cost - missed[:, None] < new[None, :])
    rows, cols = np.nonzero(compete)
    if len(rows) == 0:
        return np.zeros((0, 2), dtype=np.int64)
    graph = sp.sparse.coo_matrix((np.ones(len(rows)), (rows, n + cols)), shape=(n + m, n + m))
    _, label = sp.sparse.csgraph.connected_components(graph, directed=False)
    out = [np.zeros((0, 2), dtype=np.int64)]
    for comp in np.unique(label[rows]).tolist():
        r, c = (label[:n] == comp).nonzero()[0], (label[n:] == comp).nonzero()[0]
        sub = np.where(compete[np.ix_(r, c)], cost[np.ix_(r, c)], np.inf)
        res = resolve_identities(sub, missed[r], new[c], view=view, frame=frame)
        out.append(np.column_stack([r[res.pairs[:, 0]], c[res.pairs[:, 1]]]))
    return np.concatenate(out)
