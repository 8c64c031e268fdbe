"""Pairwise energy matrices of one view for the joint fusion (agents and objects).

Builds, for the entities of one kind and the proposals of one view, the (N, M) energy
of :func:`kb.fusion.energies.total_energy` with the forbidden pairs set to ``inf``, the
(N, M, 3) world position each pair implies, and the price of a new entity per
proposal. World positions come from back-projecting the bottom centre of each box onto
a horizontal plane: the floor for agents; for objects, the plane of the entity's
current height (``object_z`` for new, held or put-down objects). A carried object is
taken to be hidden in the hand, so a proposal matched to a held object means it was put
down: its E_ST is that of the transition held -> free.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass

import numpy as np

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
from kb.fusion.views import ViewCamera, ViewProposals

log = logging.getLogger(__name__)

__all__ = ["CostInputs", "agent_cost", "expected_visible", "object_cost"]


@dataclass(frozen=True, slots=True)
class CostInputs:
    """What the cost of one view needs: camera, proposals and the joint entities.

    ``uv`` (M, 2) are the proposals' ground points, pixels; ``pos`` (N, 3), ``feat``
    (N, D) or None, ``attr`` (N, K) and ``holder`` (N,) describe the entities;
    ``kappa_prev`` (H', 3) and ``kappa`` (H, 3) are agent positions before and after
    this frame's agent update (H >= H': agents born this frame have no past).
    """

    cam: ViewCamera
    uv: np.ndarray
    view: ViewProposals
    pos: np.ndarray
    feat: np.ndarray | None
    attr: np.ndarray
    holder: np.ndarray
    kappa_prev: np.ndarray
    kappa: np.ndarray


def expected_visible(cam: ViewCamera, pos: np.ndarray) -> np.ndarray:
    """(N,) bool: world points (N, 3) in front of the camera and inside its image."""
    if len(pos) == 0:
        return np.zeros(0, dtype=bool)
    uv, depth = cam.project(pos)
    return (
        (depth > 0)
        & (uv[:, 0] >= 0)
        & (uv[:, 0] < cam.width)
        & (uv[:, 1] >= 0)
        & (uv[:, 1] < cam.height)
    )


def _appearance(feat: np.ndarray | None, feat_tilde: np.ndarray, n: int) -> np.ndarray | None:
    if feat is None or feat_tilde.shape[1] == 0 or n == 0 or feat.shape[1] != feat_tilde.shape[1]:
        return None
    return appearance_energy(feat, feat_tilde)


def _finite(e: np.ndarray) -> np.ndarray:
    """Energies of pairs whose proposal has no world point (NaN) become inf (forbidden)."""
    return np.where(np.isnan(e), np.inf, e)


def agent_cost(x: CostInputs, cfg: FusionConfig):
    """Agents: E_{L_h} + E_A + E_S + E_D. Returns (cost, world (1, M, 3), world_new, new price)."""
    v = x.view
    world = x.cam.backproject_to_plane(x.uv, 0.0)
    n, m = len(x.pos), len(x.uv)
    e_d = detection_energy(v.agent_score)
    spatial = _finite(spatial_energy(x.pos, x.uv, lambda _uv: world))  # f applied once above
    terms = EnergyTerms(
        agent_motion=agent_motion_energy(world, x.pos, cfg.tau),
        appearance=_appearance(x.feat, v.agent_feature, n),
        spatial=spatial,
        detection=e_d,
    )
    cost = total_energy(terms, cfg.weights, (n, m))
    cost[spatial > cfg.agent_gate] = np.inf
    return cost, world[None], world, cfg.new_entity_cost + cfg.weights.detection * e_d


def _agent_shift(x: CostInputs) -> tuple[np.ndarray, np.ndarray]:
    """Agent positions before / after, padded so agents born this frame have zero motion."""
    prev = np.concatenate([x.kappa_prev, x.kappa[len(x.kappa_prev) :]]) if len(x.kappa) else x.kappa
    return prev, x.kappa


def _object_space(x: CostInputs, cfg: FusionConfig, expected: np.ndarray, kappa_prev: np.ndarray):
    """E_S and E_{L_o} per plane height, and the (N, M, 3) pair positions."""
    n, m = len(x.pos), len(x.uv)
    held = x.holder > 0
    z = np.round(np.where(held, cfg.object_z, x.pos[:, 2]), 3)
    world = np.full((n, m, 3), np.nan)
    spatial = np.zeros((n, m))
    motion = np.zeros((n, m))
    for plane in np.unique(z):
        rows = z == plane
        w = x.cam.backproject_to_plane(x.uv, float(plane))
        world[rows] = w
        spatial[rows] = spatial_energy(expected[rows], x.uv, lambda _uv, w=w: w)  # f applied above
        motion[rows] = motion_energy(w, x.pos[rows], x.holder[rows], x.kappa, kappa_prev, cfg.tau)
    return _finite(spatial), motion, world


def object_cost(x: CostInputs, cfg: FusionConfig):
    """Objects: E_{L_o} + E_ST + E_A + E_S + E_Attr + E_D + E_C. Same returns as :func:`agent_cost`."""
    v = x.view
    n, m = len(x.pos), len(x.uv)
    held = x.holder > 0
    kappa_prev, kappa = _agent_shift(x)
    expected = x.pos.copy()
    expected[held] += (kappa - kappa_prev)[x.holder[held] - 1]
    spatial, motion, world = _object_space(x, cfg, expected, kappa_prev)
    e_c = sum(
        (classification_energy(p, x.attr[:, k]) for k, p in enumerate(v.obj_attr_prob)),
        np.zeros((n, m)),
    )
    e_d = detection_energy(v.obj_score)
    terms = EnergyTerms(
        motion=motion,
        transition=transition_energy(np.zeros(m), x.holder, cfg.transition),  # seen = free
        appearance=_appearance(x.feat, v.obj_feature, n),
        spatial=spatial,
        attribute=attribute_energy(x.attr, v.obj_attr) if x.attr.shape[1] else None,
        detection=e_d,
        classification=e_c if v.obj_attr_prob else None,
    )
    cost = total_energy(terms, cfg.weights, (n, m))
    gate = np.where(held, cfg.gate + cfg.reach, cfg.gate)
    cost[spatial > gate[:, None]] = np.inf
    world_new = x.cam.backproject_to_plane(x.uv, cfg.object_z)
    return cost, world, world_new, cfg.new_entity_cost + cfg.weights.detection * e_d
