"""What a frame's proposals give the energies before any entity is looked at, for many frames at once.

The rays through each box's ground point, its back-projection (the floor for agents; the
first support surface and the hand plane for objects), the gate tolerance, E_D, the price of
a new entity and, for objects, the attribute classes and their ``-log p`` (E_C per class)
depend on the proposals, the camera rig and the configuration only, not on the fusion's
state. :func:`proposal_terms` computes them for one stacked batch; :func:`chunk_terms` for
the batches of several frames concatenated into one batch (one array operation per
quantity instead of one per frame), cut back into one :class:`ProposalTerms` per frame.

Every quantity is element-wise or a reduction within one proposal's row (the rays' matmul
has an inner dimension of 2 per row), so each float is the one the per-frame computation of
:mod:`kb.fusion.costs` gives (checked exactly in ``tests/fusion/test_proposal_terms.py``).
"""

from __future__ import annotations

import logging
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from kb.fusion.batch import ONE_PIXEL_DOWN, CameraRig, ViewBatch, norm
from kb.fusion.config import FusionConfig
from kb.fusion.energies import P_FLOOR, detection_energy

log = logging.getLogger(__name__)

__all__ = ["ProposalTerms", "chunk_terms", "concat_batches", "proposal_terms"]


@dataclass(frozen=True, slots=True)
class ProposalTerms:
    """Entity-independent terms of the M proposals of one kind and frame.

    ``centre`` / ``ray`` / ``down`` (M, 3): camera centre, ray through the ground point and
    through the pixel below (metres, directions not normalised); ``world`` (M, 3) the
    back-projection (agents: floor; objects: first support surface, else ``object_z``),
    ``world_held`` (M, 3) objects' point at ``hand_z`` (None for agents); ``tolerance`` (M,)
    metres; ``detection`` (M,) E_D; ``new`` (M,) price of a new entity; ``attr`` (M, K) int64
    most likely classes and ``log_prob`` one (M, C_k) ``-log p`` per key (objects with
    attributes; else (M, 0) and ()).
    """

    centre: np.ndarray
    ray: np.ndarray
    down: np.ndarray
    world: np.ndarray
    world_held: np.ndarray | None
    tolerance: np.ndarray
    detection: np.ndarray
    new: np.ndarray
    attr: np.ndarray
    log_prob: tuple[np.ndarray, ...]

    def rows(self, lo: int, hi: int) -> ProposalTerms:
        """The terms of proposals ``lo`` .. ``hi - 1`` (views into these arrays)."""
        return ProposalTerms(
            centre=self.centre[lo:hi], ray=self.ray[lo:hi], down=self.down[lo:hi], world=self.world[lo:hi],
            world_held=None if self.world_held is None else self.world_held[lo:hi],
            tolerance=self.tolerance[lo:hi], detection=self.detection[lo:hi], new=self.new[lo:hi],
            attr=self.attr[lo:hi], log_prob=tuple(p[lo:hi] for p in self.log_prob),
        )  # fmt: skip


def _finite(e: np.ndarray) -> np.ndarray:
    e[np.isnan(e)] = np.inf
    return e


def proposal_terms(rig: CameraRig, cfg: FusionConfig, batch: ViewBatch, kind: int, n_attr: int) -> ProposalTerms:
    """:class:`ProposalTerms` of one batch: objects (``kind`` 0, ``n_attr`` attribute keys) or agents (1).

    The same expressions, in the same order, as the per-frame energies used to evaluate.
    """
    b = batch
    c = rig.centre[b.view]
    d = rig.rays(b.uv, b.view)
    down = rig.rays(b.uv + ONE_PIXEL_DOWN, b.view)
    detection = detection_energy(b.score)
    new = cfg.new_entity_cost + cfg.weights.detection * detection
    if kind:
        world = rig.on_plane(c, d, 0.0)
        mpp = norm(rig.on_plane(c, down, 0.0) - world, axis=1)
        tolerance = np.maximum(cfg.agent_gate, _finite(cfg.gate_box * b.height * mpp))
        return ProposalTerms(c, d, down, world, None, tolerance, detection, new, np.zeros((len(b), 0), np.int64), ())
    world = rig.surfaces_hit(c, d, cfg.surfaces, cfg.object_z)
    world_held = rig.on_plane(c, d, cfg.hand_z)
    z = np.where(np.isfinite(world[:, 2]), world[:, 2], cfg.object_z)
    mpp = norm(rig.on_plane(c, down, z) - world, axis=1)
    tolerance = np.maximum(cfg.gate, _finite(cfg.gate_box * b.height * mpp))
    if n_attr:
        attr = b.attr
        log_prob = tuple(-np.log(np.maximum(p, P_FLOOR)) for p in b.attr_prob)
    else:
        attr, log_prob = np.zeros((len(b), 0), np.int64), ()
    return ProposalTerms(c, d, down, world, world_held, tolerance, detection, new, attr, log_prob)


def concat_batches(batches: Sequence[ViewBatch]) -> ViewBatch:
    """One batch holding the proposals of ``batches`` one after the other (views no longer sorted)."""
    n_keys = len(batches[0].attr_prob) if batches else 0
    return ViewBatch(
        view=np.concatenate([b.view for b in batches]), uv=np.concatenate([b.uv for b in batches]),
        height=np.concatenate([b.height for b in batches]), score=np.concatenate([b.score for b in batches]),
        feature=np.zeros((0, 0)),  # not used by the terms
        attr_prob=tuple(np.concatenate([b.attr_prob[k] for b in batches]) for k in range(n_keys)),
        index=np.zeros(0, np.int64),
    )  # fmt: skip


def chunk_terms(rig: CameraRig, cfg: FusionConfig, batches: Sequence[ViewBatch], kind: int,
                n_attr: int) -> list[ProposalTerms]:  # fmt: skip
    """One :class:`ProposalTerms` per batch, computed on all of them concatenated."""
    if not batches:
        return []
    widths = {tuple(p.shape[1] for p in b.attr_prob) for b in batches}
    if len(widths) > 1 or any(len(b.uv) != len(b.view) for b in batches):  # ragged: frame by frame
        return [proposal_terms(rig, cfg, b, kind, n_attr) for b in batches]
    whole = proposal_terms(rig, cfg, concat_batches(batches), kind, n_attr)
    ends = np.cumsum([len(b) for b in batches]).tolist()
    return [whole.rows(lo, hi) for lo, hi in zip([0, *ends[:-1]], ends, strict=True)]
