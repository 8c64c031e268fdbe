"""Pairwise energy matrices of one frame for the joint fusion (agents and objects).

Builds, for the entities of one kind and the proposals of all views, the (N, M) energy
of :func:`kb.fusion.energies.total_energy` with the forbidden pairs set to ``inf``, the
(M, 3) world position of each proposal, and the price of a new entity per proposal.
World positions come from back-projecting the bottom centre of each box onto a
horizontal plane: the floor for agents; for objects, the first support surface of the
place map (``FusionConfig.surfaces``) the ray meets, else the plane ``object_z``. A carried object is
taken to be hidden in the hand, so a proposal matched to a held object means it was put
down: its E_ST is that of the transition held -> free.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass

import numpy as np

from kb.fusion.batch import CameraRig, ViewBatch
from kb.fusion.config import FusionConfig
from kb.fusion.energies import (
    EnergyTerms,
    agent_motion_energy,
    appearance_energy,
    attribute_energy,
    classification_energy,
    detection_energy,
    motion_energy,
    spatial_energy,
    total_energy,
    transition_energy,
)

log = logging.getLogger(__name__)

__all__ = ["CostInputs", "ObjectCost", "agent_cost", "object_cost"]


@dataclass(frozen=True, slots=True)
class CostInputs:
    """What the cost of one frame needs: the rig, the stacked proposals and the entities.

    ``pos`` (N, 3), ``feat`` (N, D) or None, ``attr`` (N, K), ``holder`` (N,) and
    ``missing`` (N,) (frames since last seen) describe the entities; ``kappa_prev`` (H', 3)
    and ``kappa`` (H, 3) are agent positions before and after this frame's agent update
    (H >= H': agents born this frame have no past); ``agent_alive`` (H,) marks the agents
    that may hold objects (deleted spurious agents may not).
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


def _appearance(feat: np.ndarray | None, feat_tilde: np.ndarray, n: int) -> np.ndarray | None:
    if feat is None or feat_tilde.shape[1] == 0 or n == 0 or feat.shape[1] != feat_tilde.shape[1]:
        return None
    return appearance_energy(feat, feat_tilde)


def _beyond_reach(spatial: np.ndarray, missing: np.ndarray, moving: np.ndarray, cfg: FusionConfig):
    """E_S of entities unseen for k frames, measured to the disc they could have walked.

    Notes
    -----
    Deviation from Eq. (15): the last position of an agent (or of an object it carries)
    unseen for ``k`` frames is stale; it may be anywhere within ``max_speed * k``, so the
    distance counts only beyond that disc. Seen entities (k = 0) get the paper's E_S.
    """
    slack = np.where(moving, cfg.max_speed * missing, 0.0)
    return np.maximum(spatial - slack[:, None], 0.0)


def _finite(e: np.ndarray) -> np.ndarray:
    """Energies of pairs whose proposal has no world point (NaN) become inf (forbidden)."""
    e[np.isnan(e)] = np.inf
    return e


def agent_cost(x: CostInputs, cfg: FusionConfig):
    """Agents: E_{L_h} + E_A + E_S + E_D.

    Returns (cost (N, M), world (M, 3), new price (M,), tolerance (M,) metres): a pair
    farther apart than the tolerance, the larger of ``agent_gate`` and ``gate_box`` box
    heights of back-projection at that proposal, is forbidden.
    """
    b = x.batch
    world = x.rig.backproject(b.uv, b.view, 0.0)
    n, m = len(x.pos), len(b)
    e_d = detection_energy(b.score)
    spatial = _finite(spatial_energy(x.pos, b.uv, lambda _uv: world))  # f applied once above
    spatial = _beyond_reach(spatial, x.missing, np.ones(n, dtype=bool), cfg)
    terms = EnergyTerms(
        agent_motion=agent_motion_energy(world, x.pos, cfg.tau),
        appearance=_appearance(x.feat, b.feature, n),
        spatial=spatial,
        detection=e_d,
    )
    cost = total_energy(terms, cfg.weights, (n, m))
    slack = cfg.gate_box * b.height * x.rig.metres_per_pixel(b.uv, b.view, 0.0, world)
    tolerance = np.maximum(cfg.agent_gate, _finite(slack))
    cost[spatial > tolerance[None, :]] = np.inf
    return cost, world, cfg.new_entity_cost + cfg.weights.detection * e_d, tolerance


@dataclass(frozen=True, slots=True)
class ObjectCost:
    """Energies of one frame's object pairs, with the state each pair implies.

    ``cost`` (N, M) is the smaller of the two state options, ``state`` (N, M) the chosen
    ``s_{t+1}`` (0 = free, ``j`` = held by agent ``j - 1``); ``world_free`` / ``world_held``
    (M, 3) are each proposal's position on its support surface / at hand height.
    """

    cost: np.ndarray
    state: np.ndarray
    world_free: np.ndarray
    world_held: np.ndarray
    new: np.ndarray
    tolerance: np.ndarray


def _option(x: CostInputs, cfg: FusionConfig, world: np.ndarray, s_next: np.ndarray,
            expected: np.ndarray, kappa_prev: np.ndarray, shared: EnergyTerms) -> tuple[np.ndarray, np.ndarray]:  # fmt: skip
    """(cost, E_S) of every pair if the object is at ``world`` in state ``s_next`` (M,)."""
    n, m = len(x.pos), len(world)
    spatial = _finite(
        spatial_energy(expected, x.batch.uv, lambda _uv: world)
    )  # f applied by caller
    terms = EnergyTerms(
        motion=motion_energy(world, x.pos, x.holder, x.kappa, kappa_prev, cfg.tau_object),
        transition=transition_energy(s_next, x.holder, cfg.transition),
        appearance=shared.appearance, spatial=spatial, attribute=shared.attribute,
        detection=shared.detection, classification=shared.classification,
    )  # fmt: skip
    return total_energy(terms, cfg.weights, (n, m)), spatial


def _shared_terms(x: CostInputs, cfg: FusionConfig) -> EnergyTerms:
    """The terms that do not depend on the object's state: E_A, E_Attr, E_D, E_C."""
    b = x.batch
    has_attr = bool(x.attr.shape[1])
    e_c = (
        [classification_energy(p, x.attr[:, k]) for k, p in enumerate(b.attr_prob)]
        if has_attr
        else []
    )
    return EnergyTerms(
        appearance=_appearance(x.feat, b.feature, len(x.pos)),
        attribute=attribute_energy(x.attr, b.attr) if has_attr else None,
        detection=detection_energy(b.score),
        classification=np.sum(e_c, axis=0) if e_c else None,
    )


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
    kappa_prev = np.concatenate([x.kappa_prev, x.kappa[len(x.kappa_prev) :]])
    expected = x.pos.copy()
    expected[held] += (x.kappa - kappa_prev)[x.holder[held] - 1]
    world_free = x.rig.backproject_surfaces(b.uv, b.view, cfg.surfaces, cfg.object_z)
    world_held = x.rig.backproject(b.uv, b.view, cfg.hand_z)
    shared = _shared_terms(x, cfg)
    cost_free, s_free = _option(
        x, cfg, world_free, np.zeros(m, np.int64), expected, kappa_prev, shared
    )
    if len(x.kappa):
        reach = np.linalg.norm(world_held[:, None, :2] - x.kappa[None, :, :2], axis=2)
        reach[:, ~x.agent_alive] = np.inf
        holder_next = reach.argmin(axis=1) + 1
        near = reach.min(axis=1) <= cfg.reach
    else:
        holder_next, near = np.zeros(m, np.int64), np.zeros(m, dtype=bool)
    cost_held, s_held = _option(x, cfg, world_held, holder_next, expected, kappa_prev, shared)
    z = np.where(np.isfinite(world_free[:, 2]), world_free[:, 2], cfg.object_z)
    slack = _finite(cfg.gate_box * b.height * x.rig.metres_per_pixel(b.uv, b.view, z, world_free))
    tolerance = np.maximum(cfg.gate, slack)
    cost_free[s_free > (tolerance[None, :] + np.where(held, cfg.reach, 0.0)[:, None])] = np.inf
    cost_held[(s_held > tolerance[None, :] + cfg.reach) | ~near[None, :]] = np.inf
    take_held = cost_held < cost_free
    return ObjectCost(
        cost=np.where(take_held, cost_held, cost_free),
        state=np.where(take_held, holder_next[None, :], 0),
        world_free=world_free, world_held=world_held,
        new=cfg.new_entity_cost + cfg.weights.detection * shared.detection,
        tolerance=tolerance,
    )  # fmt: skip
