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

__all__ = ["CostInputs", "agent_cost", "object_cost"]


@dataclass(frozen=True, slots=True)
class CostInputs:
    """What the cost of one frame needs: the rig, the stacked proposals and the entities.

    ``pos`` (N, 3), ``feat`` (N, D) or None, ``attr`` (N, K) and ``holder`` (N,) describe
    the entities; ``kappa_prev`` (H', 3) and ``kappa`` (H, 3) are agent positions before
    and after this frame's agent update (H >= H': agents born this frame have no past).
    """

    rig: CameraRig
    batch: ViewBatch
    pos: np.ndarray
    feat: np.ndarray | None
    attr: np.ndarray
    holder: np.ndarray
    kappa_prev: np.ndarray
    kappa: np.ndarray


def _appearance(feat: np.ndarray | None, feat_tilde: np.ndarray, n: int) -> np.ndarray | None:
    if feat is None or feat_tilde.shape[1] == 0 or n == 0 or feat.shape[1] != feat_tilde.shape[1]:
        return None
    return appearance_energy(feat, feat_tilde)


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


def object_cost(x: CostInputs, cfg: FusionConfig):
    """Objects: E_{L_o} + E_ST + E_A + E_S + E_Attr + E_D + E_C. Returns as :func:`agent_cost`.

    The tolerance is the larger of ``gate`` and ``gate_box`` box heights, back-projected;
    a held object may be put down up to ``reach`` farther from its holder.
    """
    b = x.batch
    n, m = len(x.pos), len(b)
    held = x.holder > 0
    kappa_prev = np.concatenate([x.kappa_prev, x.kappa[len(x.kappa_prev) :]])
    expected = x.pos.copy()
    expected[held] += (x.kappa - kappa_prev)[x.holder[held] - 1]
    world = x.rig.backproject_surfaces(b.uv, b.view, cfg.surfaces, cfg.object_z)
    spatial = _finite(spatial_energy(expected, b.uv, lambda _uv: world))  # f applied once above
    e_d = detection_energy(b.score)
    attr = b.attr if x.attr.shape[1] else None
    e_c = (
        [classification_energy(p, x.attr[:, k]) for k, p in enumerate(b.attr_prob)]
        if attr is not None
        else []
    )
    terms = EnergyTerms(
        motion=motion_energy(world, x.pos, x.holder, x.kappa, kappa_prev, cfg.tau),
        transition=transition_energy(np.zeros(m), x.holder, cfg.transition),  # seen = free
        appearance=_appearance(x.feat, b.feature, n),
        spatial=spatial,
        attribute=attribute_energy(x.attr, attr) if attr is not None else None,
        detection=e_d,
        classification=np.sum(e_c, axis=0) if e_c else None,
    )
    cost = total_energy(terms, cfg.weights, (n, m))
    slack = _finite(
        cfg.gate_box * b.height * x.rig.metres_per_pixel(b.uv, b.view, cfg.object_z, world)
    )
    tolerance = np.maximum(cfg.gate, slack)
    gate = tolerance[None, :] + np.where(held, cfg.reach, 0.0)[:, None]
    cost[spatial > gate] = np.inf
    return cost, world, cfg.new_entity_cost + cfg.weights.detection * e_d, tolerance
