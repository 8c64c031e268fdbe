"""Pairwise energy matrices of one frame for the joint fusion (agents and objects).

Builds, for the entities of one kind and the proposals of all views, the (N, M) energy
of :func:`kb.fusion.energies.total_energy` with the forbidden pairs set to ``inf``, the
(M, 3) world position of each proposal, and the price of a new entity per proposal.
World positions come from back-projecting the bottom centre of each box onto a
horizontal plane: the floor for agents; for objects, the first support surface of the
place map (``FusionConfig.surfaces``) the ray meets, else the plane ``object_z``. A carried object is
taken to be hidden in the hand, so a proposal matched to a held object means it was put
down: its E_ST is that of the transition held -> free.

Speed without changing any value (``tests/fusion/test_energies.py`` compares every entry
with the term-by-term computation through :func:`kb.fusion.energies.total_energy`): each
pair's energy adds the same terms in the same order, so every float is the same. The
proposals' rays are built once per frame and cut with every plane; one distance matrix
per state option serves both E_S and E_{L_o} (the motion term measures the same
distance); E_ST depends only on the entity's and the option's state, so it is a vector;
E_C takes its logarithms per proposal and class, not per pair. Above ``SPARSE_PAIRS``
pairs the terms are summed only over the pairs the gates allow (the others are ``inf``
whatever their energy).
"""

from __future__ import annotations

import logging
from dataclasses import dataclass

import numpy as np
import scipy as sp

from kb.fusion.batch import CameraRig, ViewBatch, _quiet_divide, norm
from kb.fusion.config import EnergyWeights, FusionConfig
from kb.fusion.energies import P_FLOOR, appearance_energy, attribute_energy
from kb.fusion.proposal_terms import ProposalTerms, proposal_terms

log = logging.getLogger(__name__)

__all__ = ["SPARSE_PAIRS", "CostInputs", "ObjectCost", "agent_cost", "object_cost", "ray_points"]

#: Above this many (entity, proposal) pairs only the pairs within the gates are summed.
SPARSE_PAIRS = 6000


@dataclass(frozen=True, slots=True)
class CostInputs:
    """What the cost of one frame needs: the rig, the stacked proposals and the entities.

    ``pos`` (N, 3), ``feat`` (N, D) or None, ``attr`` (N, K), ``holder`` (N,) and
    ``missing`` (N,) (frames since last seen) describe the entities; ``kappa_prev`` (H', 3)
    and ``kappa`` (H, 3) are agent positions before and after this frame's agent update
    (H >= H': agents born this frame have no past); ``agent_alive`` (H,) marks the agents
    that may hold objects (deleted spurious agents may not). ``terms`` are the proposals'
    entity-independent terms (:mod:`kb.fusion.proposal_terms`), computed here when None.
    """

    rig: CameraRig
    batch: ViewBatch
    pos: np.ndarray
    feat: np.ndarray | None
    attr: np.ndarray
    holder: np.ndarray
    kappa_prev: np.ndarray
    kappa: np.ndarray
    missing: np.ndarray
    agent_alive: np.ndarray
    terms: ProposalTerms | None = None

    def proposal_terms(self, cfg: FusionConfig, kind: int) -> ProposalTerms:
        """``terms``, or those of ``batch`` computed now (objects ``kind`` 0, agents 1)."""
        if self.terms is not None:
            return self.terms
        return proposal_terms(self.rig, cfg, self.batch, kind, self.attr.shape[1] if kind == 0 else 0)


def _appearance(feat: np.ndarray | None, feat_tilde: np.ndarray, n: int) -> np.ndarray | None:
    if feat is None or feat_tilde.shape[1] == 0 or n == 0 or feat.shape[1] != feat_tilde.shape[1]:
        return None
    return appearance_energy(feat, feat_tilde)


def _finite(e: np.ndarray) -> np.ndarray:
    """Energies of pairs whose proposal has no world point (NaN) become inf (forbidden), in place."""
    nan = np.isnan(e)
    if np.count_nonzero(nan):
        e[nan] = np.inf
    return e


def _total(w: EnergyWeights, terms: tuple, shape: tuple[int, ...]) -> np.ndarray:  # type: ignore[type-arg]
    """Weighted sum in :func:`kb.fusion.energies.total_energy`'s order and arithmetic.

    ``terms`` = (motion, transition, appearance, spatial, attribute, detection,
    classification), each None or broadcastable to ``shape``: starting from 0, each
    ``weight * term`` is added in turn (``weight`` 1 adds the term itself, the same float).
    """
    weights = (w.motion, w.transition, w.appearance, w.spatial, w.attribute, w.detection,
               w.classification)  # fmt: skip
    energy = None
    for weight, term in zip(weights, terms, strict=True):
        if term is not None and weight != 0.0:
            t = term if weight == 1.0 else weight * term
            if energy is not None:
                energy += t
            elif np.shape(t) == shape:  # 0.0 + t, without the zeros (x + 0.0 == 0.0 + x, -0.0 included)
                energy = np.add(t, 0.0, dtype=np.float64)
            else:
                energy = np.zeros(shape, dtype=np.float64)
                energy += t
    return np.zeros(shape, dtype=np.float64) if energy is None else energy


def agent_cost(x: CostInputs, cfg: FusionConfig):  # type: ignore[no-untyped-def]
    """Agents: E_{L_h} + E_A + E_S + E_D.

    Returns (cost (N, M), world (M, 3), new price (M,), tolerance (M,) metres, E_A (N, M) or
    None without features): a pair farther apart than the tolerance, the larger of
    ``agent_gate`` and ``gate_box`` box heights of back-projection at that proposal, is forbidden.
    """
    b = x.batch
    p = x.proposal_terms(cfg, 1)
    world, e_d, tolerance = p.world, p.detection, p.tolerance
    n, m = len(x.pos), len(b)
    dist = sp.spatial.distance.cdist(x.pos, world)  # E_S before the slack, and E_{L_h}'s distance
    motion = dist > cfg.tau
    slack = cfg.max_speed * x.missing  # _beyond_reach: the disc an unseen agent could have walked
    spatial = np.maximum(_finite(dist) - slack[:, None], 0.0)
    appearance = _appearance(x.feat, b.feature, n)
    terms = (motion, None, appearance, spatial, None, e_d, None)
    cost = _total(cfg.weights, terms, (n, m))
    cost[spatial > tolerance[None, :]] = np.inf
    return cost, world, p.new, tolerance, appearance


def _within_band(s: np.ndarray, cz: np.ndarray, dz: np.ndarray, z_lo: np.ndarray, z_hi: np.ndarray) -> np.ndarray:
    """Ray parameters ``s`` clipped to where the ray (height ``cz + s dz``) is between ``z_lo`` and
    ``z_hi`` in front of the camera (``s >= 0``); NaN where it never is or the band is empty.
    Every argument broadcasts against ``s``."""
    s_a = _quiet_divide(z_lo - cz, dz)
    s_b = _quiet_divide(z_hi - cz, dz)
    lo = np.maximum(np.fmin(s_a, s_b), 0.0)
    hi = np.fmax(s_a, s_b)
    return np.where((hi > lo) & (z_lo <= z_hi), np.clip(s, lo, hi), np.nan)


def ray_points(c: np.ndarray, d: np.ndarray, e: np.ndarray, z_lo: np.ndarray, z_hi: np.ndarray) -> np.ndarray:
    """(N, M, 3) the point of each ray nearest each expected position, within a height band.

    Rays from centres ``c`` (M, 3) along ``d`` (M, 3) (not normalised), expected positions
    ``e`` (N, 3), metres; the band of entity n is ``z_lo[n]`` to ``z_hi[n]`` (N,). A held cup
    is at hand height while carried but between the surface and the hand while it is lifted
    or put down (down to the floor for a basket), so its detection's ray is compared with
    where the object is expected near its current height, not cut at one plane. Pairs whose
    ray misses the band in front of the camera, or whose band is empty (``z_lo > z_hi``), are NaN.
    """
    dd = np.einsum("ij,ij->i", d, d)
    s = (e @ d.T - np.einsum("ij,ij->i", c, d)[None, :]) / np.maximum(dd, 1e-12)[None, :]
    s = _within_band(s, c[None, :, 2], d[None, :, 2], z_lo[:, None], z_hi[:, None])
    return c[None, :, :] + s[:, :, None] * d[None, :, :]


def _pair_points(c: np.ndarray, d: np.ndarray, e: np.ndarray, z_lo: np.ndarray, z_hi: np.ndarray) -> np.ndarray:
    """(P, 3) :func:`ray_points` of pairs: ray p (``c``, ``d`` (P, 3)) against position ``e[p]`` and band p."""
    dd = np.einsum("ij,ij->i", d, d)
    s = np.einsum("ij,ij->i", e - c, d) / np.maximum(dd, 1e-12)
    return c + _within_band(s, c[:, 2], d[:, 2], z_lo, z_hi)[:, None] * d


def held_band(cfg: FusionConfig, expected: np.ndarray, missing: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(N,), (N,) heights (metres) a held detection of each object may be at: its expected height
    give or take ``held_z_speed`` per frame since it was last seen, at most ``held_z_step``,
    within ``held_z_low`` .. ``held_z_high`` (an object carried unseen is at hand height: when it
    shows again far below, it was put down, which the free option prices)."""
    dz = np.minimum(cfg.held_z_speed * (1 + missing), cfg.held_z_step)
    return (np.maximum(cfg.held_z_low, expected[:, 2] - dz), np.minimum(cfg.held_z_high, expected[:, 2] + dz))


@dataclass(frozen=True, slots=True)
class ObjectCost:
    """Energies of one frame's object pairs, with the state each pair implies.

    ``cost`` (N, M) is the smaller of the two state options, ``state`` (N, M) the chosen
    ``s_{t+1}`` (0 = free, ``j`` = held by agent ``j - 1``); ``world_free`` / ``world_held``
    (M, 3) are each proposal's position on its support surface / at hand height;
    ``appearance`` (N, M) is E_A of every pair (None without features), as computed for the cost.
    ``centre`` / ``ray`` (M, 3) and ``expected`` (N, 3) give :meth:`held_points`, the held
    position of chosen pairs when ``held_band`` (the :func:`ray_points` height band) is set.
    """

    cost: np.ndarray
    state: np.ndarray
    world_free: np.ndarray
    world_held: np.ndarray
    new: np.ndarray
    tolerance: np.ndarray
    appearance: np.ndarray | None = None
    centre: np.ndarray | None = None
    ray: np.ndarray | None = None
    expected: np.ndarray | None = None
    held_band: tuple[np.ndarray, np.ndarray] | None = None
    was_held: np.ndarray | None = None

    def held_points(self, ent: np.ndarray, col: np.ndarray) -> np.ndarray:
        """(P, 3) held position of pairs (``ent``, ``col``): the ray point nearest the expected one.

        Without a height band (or rays), the proposals' points at hand height ``world_held``.
        """
        out = self.world_held[col]
        if self.held_band is None or self.centre is None or self.ray is None or self.expected is None:
            return out
        lo, hi = self.held_band
        rows = np.flatnonzero(self.was_held[ent])
        if len(rows):  # pair by pair: ray_points' (N, M) computation on the diagonal
            e, c = ent[rows], col[rows]
            out[rows] = _pair_points(self.centre[c], self.ray[c], self.expected[e], lo[e], hi[e])
        bad = ~np.isfinite(out[:, 0])
        out[bad] = self.world_held[col[bad]]
        return out


@dataclass(frozen=True, slots=True)
class _Shared:
    """The terms that do not depend on the object's state, for all pairs or chosen ones.

    ``appearance`` (N, M) or None; ``attr`` / ``attr_tilde`` (N, K) / (M, K) classes;
    ``log_prob`` one (M, C_k) array of ``-log p`` per attribute key (E_C per class);
    ``detection`` (M,).
    """

    appearance: np.ndarray | None
    attr: np.ndarray
    attr_tilde: np.ndarray
    log_prob: tuple[np.ndarray, ...]
    detection: np.ndarray

    def attribute(self, r: np.ndarray | None = None, c: np.ndarray | None = None):  # type: ignore[no-untyped-def]
        """E_Attr, (N, M), or (P,) for pairs ``r``, ``c`` (as :func:`attribute_energy`)."""
        if not self.attr.shape[1]:
            return None
        if r is None:
            return attribute_energy(self.attr, self.attr_tilde)
        a, a_t = self.attr[r], self.attr_tilde[c]
        return ((a != a_t) & (a >= 0) & (a_t >= 0)).any(axis=1).astype(np.float64)

    def classification(self, r: np.ndarray | None = None, c: np.ndarray | None = None):  # type: ignore[no-untyped-def]
        """E_C summed over keys, (N, M), or (P,) for pairs (as :func:`classification_energy`).

        The keys are added one after the other, as ``np.sum(..., axis=0)`` of the stacked
        per-key energies adds them (the same floats).
        """
        if not self.attr.shape[1]:
            return None
        total = None
        for k, neg_log in enumerate(self.log_prob):
            a = self.attr[:, k] if r is None else self.attr[r, k]
            e = neg_log[:, np.maximum(a, 0)].T if r is None else neg_log[c, np.maximum(a, 0)]
            e[a < 0] = 0.0
            total = e if total is None else total + e
        return total

    def columns(self, cols: np.ndarray) -> _Shared:
        """The same terms for the proposals ``cols`` only."""
        return _Shared(
            appearance=None if self.appearance is None else self.appearance[:, cols],
            attr=self.attr, attr_tilde=self.attr_tilde[cols],
            log_prob=tuple(p[cols] for p in self.log_prob), detection=self.detection[cols],
        )  # fmt: skip

    def appearance_at(self, r: np.ndarray, c: np.ndarray) -> np.ndarray | None:
        return None if self.appearance is None else self.appearance[r, c]


def _shared_terms(x: CostInputs, p: ProposalTerms) -> _Shared:
    return _Shared(appearance=_appearance(x.feat, x.batch.feature, len(x.pos)), attr=x.attr, attr_tilde=p.attr,
                   log_prob=p.log_prob, detection=p.detection)  # fmt: skip


def _option_cost(cfg: FusionConfig, dist: np.ndarray, trans: np.ndarray, forbid: np.ndarray,
                 shared: _Shared, dense: tuple | None) -> np.ndarray:  # type: ignore[type-arg]  # fmt: skip
    """(N, M) energy of one state option; ``dist`` its E_S (inf = no world point), forbidden = inf.

    ``trans`` is the option's E_ST, (N, 1) or (N, M); ``forbid`` (N, M) bool the gate;
    ``dense`` the shared (E_A, E_Attr, E_C) of all pairs, or None: only allowed pairs summed.
    """
    n, m = dist.shape
    motion = dist > cfg.tau_object  # E_{L_o} (inf = no world point: forbidden anyway)
    if dense is not None:
        app, attr, cls = dense
        terms = (motion, trans, app, dist, attr, shared.detection, cls)
        cost = _total(cfg.weights, terms, (n, m))
        cost[forbid] = np.inf
        return cost
    r, c = np.nonzero(~forbid)
    t = trans[r, 0] if trans.shape[1] == 1 else trans[r, c]
    terms = (motion[r, c], t, shared.appearance_at(r, c), dist[r, c], shared.attribute(r, c),
             shared.detection[c], shared.classification(r, c))  # fmt: skip
    cost = np.full((n, m), np.inf)
    cost[r, c] = _total(cfg.weights, terms, (len(r),))
    return cost


def _dense(x: CostInputs, m: int) -> bool:
    """Whether to sum every pair's terms (few pairs) rather than only the gated ones."""
    return len(x.pos) * m <= SPARSE_PAIRS


def _holder_next(x: CostInputs, cfg: FusionConfig, world_held: np.ndarray):  # type: ignore[no-untyped-def]
    """(M,) the agent nearest each proposal (+1) and (M,) whether it is within ``reach``."""
    m = len(world_held)
    if not len(x.kappa):
        return np.zeros(m, np.int64), np.zeros(m, dtype=bool)
    reach = norm(world_held[:, None, :2] - x.kappa[None, :, :2], axis=2)
    if np.count_nonzero(x.agent_alive) < len(x.agent_alive):
        reach[:, ~x.agent_alive] = np.inf
    return reach.argmin(axis=1) + 1, np.minimum.reduce(reach, axis=1) <= cfg.reach


def _transition(cfg: FusionConfig, holder: np.ndarray, any_agent: bool) -> tuple[np.ndarray, np.ndarray]:
    """E_ST (:func:`kb.fusion.energies.transition_energy`) of the free and the held option, (N, 1) each.

    The held option's ``s_{t+1}`` is an agent whenever there is one (else it is free too).
    """
    neg_log = -np.log(np.maximum(np.asarray(cfg.transition, dtype=np.float64), P_FLOOR))
    rows = neg_log[(holder == 0).astype(np.int64)]  # (N, 2): columns free_next = 0, 1
    return rows[:, 1:2], rows[:, 0:1] if any_agent else rows[:, 1:2]


def _held_option(cfg: FusionConfig, x: CostInputs, p: ProposalTerms, cost: np.ndarray, near: np.ndarray,
                 expected: np.ndarray, band, holder_next: np.ndarray, trans_held: np.ndarray, shared: _Shared,
                 dense) -> tuple[np.ndarray, np.ndarray]:  # type: ignore[no-untyped-def]  # fmt: skip
    """(N, M) cost, the cheaper of the free option ``cost`` and the held one, and (N, M) the state chosen.

    The held option is forbidden wherever no agent is within reach (``near`` (M,) bool). Few
    pairs (``dense``): computed on every column with the others forbidden (element-wise terms,
    the same floats as on the near columns alone, fewer array operations); many pairs: on the
    near columns only (fewer elements).
    """
    near_cols = near.nonzero()[0]
    cols = slice(None) if dense is not None else near_cols
    d_held = _finite(sp.spatial.distance.cdist(expected, p.world_held[cols]))
    rows = np.flatnonzero(x.holder > 0) if band is not None else np.zeros(0, np.int64)
    if len(rows):  # held objects: along the ray near their height (lifted, put down)
        pts = ray_points(p.centre[near_cols], p.ray[near_cols], expected[rows], band[0][rows], band[1][rows])
        at = np.ix_(rows, near_cols) if dense is not None else rows
        d_held[at] = _finite(norm(pts - expected[rows, None, :], axis=2))
    if dense is not None:
        forbid_held = (d_held > p.tolerance[None, :] + cfg.reach) | ~near[None, :]
        cost_held = _option_cost(cfg, d_held, trans_held, forbid_held, shared, dense)
        take_held = cost_held < cost
        return np.where(take_held, cost_held, cost), np.where(take_held, holder_next[None, :], 0)
    forbid_held = d_held > p.tolerance[near_cols][None, :] + cfg.reach
    cost_held = _option_cost(cfg, d_held, trans_held, forbid_held, shared.columns(near_cols), None)
    cost_free = cost[:, near_cols]
    take_held = cost_held < cost_free
    state = np.zeros(cost.shape, dtype=np.int64)
    cost[:, near_cols] = np.where(take_held, cost_held, cost_free)
    state[:, near_cols] = np.where(take_held, holder_next[near_cols][None, :], 0)
    return cost, state


def object_cost(x: CostInputs, cfg: FusionConfig) -> ObjectCost:
    """Objects: E_{L_o} + E_ST + E_A + E_S + E_Attr + E_D + E_C, minimised over the state.

    Each pair has two state options, as the paper's prior (Eq. 10) has s_{t+1} in it:
    free, at the support surface the proposal's ray meets; or held by the agent nearest
    the proposal (within ``reach``), at hand height ``hand_z``. E_{L_o} follows s_t (a held
    object is expected where its holder carried it), E_ST prices s_t -> s_{t+1}.
    Tolerance: the larger of ``gate`` and ``gate_box`` box heights back-projected, plus
    ``reach`` for any pair involving a held state.
    """
    b = x.batch
    m = len(b)
    held = x.holder > 0
    expected = x.pos.copy()  # a held object moves with its holder (E_{L_o} and E_S)
    n_held = np.count_nonzero(held)
    if n_held:
        kappa_prev = np.concatenate([x.kappa_prev, x.kappa[len(x.kappa_prev) :]])
        expected[held] += (x.kappa - kappa_prev)[x.holder[held] - 1]
    p = x.proposal_terms(cfg, 0)
    c, d, world_free, world_held, tolerance = p.centre, p.ray, p.world, p.world_held, p.tolerance
    holder_next, near = _holder_next(x, cfg, world_held)
    shared = _shared_terms(x, p)
    dense = (shared.appearance, shared.attribute(), shared.classification()) if _dense(x, m) else None
    d_free = _finite(sp.spatial.distance.cdist(expected, world_free))
    forbid_free = d_free > (tolerance[None, :] + np.where(held, cfg.reach, 0.0)[:, None])
    trans_free, trans_held = _transition(cfg, x.holder, bool(len(x.kappa)))
    cost = _option_cost(cfg, d_free, trans_free, forbid_free, shared, dense)
    band = held_band(cfg, expected, x.missing) if cfg.held_z_speed > 0 and n_held else None
    if np.count_nonzero(near):
        cost, state = _held_option(cfg, x, p, cost, near, expected, band, holder_next, trans_held, shared, dense)
    else:
        state = np.zeros(cost.shape, dtype=np.int64)
    return ObjectCost(
        cost=cost,
        state=state,
        world_free=world_free, world_held=world_held,
        new=p.new,
        tolerance=tolerance, appearance=shared.appearance,
        centre=c, ray=d, expected=expected, held_band=band, was_held=held,
    )  # fmt: skip
