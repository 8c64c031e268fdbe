"""The joint parse graph over time: per-frame MAP assignment of every view's proposals.

Each frame, for each view in turn, the view's agent proposals and then its object
proposals are assigned to the joint entities by :func:`kb.fusion.assignment.resolve_identities`
on the energies of :mod:`kb.fusion.energies` (agents: E_{L_h}, E_A, E_S, E_D; objects:
E_{L_o}, E_ST, E_A, E_S, E_Attr, E_D, E_C). Proposals left unmatched start new entities,
which the next views can already match. Matched positions are back-projected to world
coordinates through the view's calibration and averaged over views; features are
mean-pooled over views, as in the paper.

Held-by states: an object that goes missing where it should be visible (its position
projects into a view) for ``take_after`` frames while an agent stands within ``reach``
becomes held by that agent (``s = j``); it then travels with the agent, in and out of
every view. A carried object is taken to be hidden in the hand: a detection matched to
it (within ``gate + reach`` of the holder) re-identifies it where it is put down
(``s = 0``), the state change priced by E_ST.

This is the fusion skeleton: no visibility reasoning beyond "projects into the image"
(occlusion by people or containers is not modelled), no smoothing over time.
"""

from __future__ import annotations

import logging
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from kb.fusion.assignment import resolve_identities
from kb.fusion.config import FusionConfig
from kb.fusion.costs import CostInputs, agent_cost, expected_visible, object_cost
from kb.fusion.views import ViewCamera, ViewProposals, ground_points

log = logging.getLogger(__name__)

__all__ = ["FusionResult", "JointFusion"]


class _Entities:
    """Struct of arrays over the joint entities of one kind (objects or agents)."""

    def __init__(self, n_attr: int) -> None:
        self.pos = np.zeros((0, 3))
        self.feat: np.ndarray | None = None
        self.attr = np.zeros((0, n_attr), dtype=np.int64)
        self.holder = np.zeros(0, dtype=np.int64)
        self.missing = np.zeros(0, dtype=np.int64)

    def __len__(self) -> int:
        return len(self.pos)

    def add(self, pos: np.ndarray, feat: np.ndarray, attr: np.ndarray) -> np.ndarray:
        first = len(self.pos)
        self.pos = np.concatenate([self.pos, pos])
        self.feat = feat.copy() if self.feat is None else np.concatenate([self.feat, feat])
        self.attr = np.concatenate([self.attr, attr.reshape(len(pos), self.attr.shape[1])])
        self.holder = np.concatenate([self.holder, np.zeros(len(pos), dtype=np.int64)])
        self.missing = np.concatenate([self.missing, np.zeros(len(pos), dtype=np.int64)])
        return first + np.arange(len(pos))


@dataclass(frozen=True, slots=True)
class FusionResult:
    """Joint tracks and the per-view assignment of every proposal.

    Attributes
    ----------
    frame, entity : numpy.ndarray
        (R,) int64 frame and object index of each joint-track row (one per object per frame).
    position : numpy.ndarray
        (R, 3) float64 world position, metres.
    holder : numpy.ndarray
        (R,) int64 ``s``: 0 = free, ``j`` = held by agent ``j - 1``.
    agent_frame, agent, agent_position : numpy.ndarray
        The same for agents ((Q,), (Q,), (Q, 3)).
    assigned : numpy.ndarray
        (P, 5) int64 rows ``view, frame, kind (0 object, 1 agent), proposal, entity``.
    """

    frame: np.ndarray
    entity: np.ndarray
    position: np.ndarray
    holder: np.ndarray
    agent_frame: np.ndarray
    agent: np.ndarray
    agent_position: np.ndarray
    assigned: np.ndarray


class JointFusion:
    """Incremental fusion of synchronised views; call :meth:`step` once per frame."""

    def __init__(
        self, cameras: Sequence[ViewCamera], config: FusionConfig, n_attr: int = 0
    ) -> None:
        self.cameras = list(cameras)
        self.cfg = config
        self.objects = _Entities(n_attr)
        self.agents = _Entities(0)
        self._rows: list[tuple[int, np.ndarray, np.ndarray]] = []
        self._agent_rows: list[tuple[int, np.ndarray]] = []
        self._assigned: list[np.ndarray] = []

    def step(self, frame: int, views: Sequence[ViewProposals]) -> None:
        """Fuse the proposals of all views at ``frame``."""
        kappa_prev = self.agents.pos.copy()
        agent_obs = [self._assign(frame, v, kind=1, kappa_prev=kappa_prev) for v in views]
        self._update(self.agents, agent_obs)
        object_obs = [self._assign(frame, v, kind=0, kappa_prev=kappa_prev) for v in views]
        seen = self._update(self.objects, object_obs)
        self._carry(kappa_prev, seen)
        self._take(seen)
        self._rows.append((frame, self.objects.pos.copy(), self.objects.holder.copy()))
        self._agent_rows.append((frame, self.agents.pos.copy()))

    def _assign(self, frame: int, v: ViewProposals, kind: int, kappa_prev: np.ndarray):
        """Assign one view's proposals of one kind; returns (entity, world, feature) arrays."""
        cam = self.cameras[v.view]
        ents = self.agents if kind else self.objects
        uv = ground_points(v.agent_box if kind else v.obj_box)
        inputs = CostInputs(cam, uv, v, ents.pos, ents.feat, ents.attr, ents.holder,
                            kappa_prev, self.agents.pos)  # fmt: skip
        cost, world, world_new, new = (agent_cost if kind else object_cost)(inputs, self.cfg)
        visible = expected_visible(cam, ents.pos) & (ents.holder == 0)
        missed = np.where(visible, self.cfg.missed_cost, 0.0)
        result = resolve_identities(cost, missed, new, view=v.view, frame=frame)
        ent, prop = result.pairs[:, 0], result.pairs[:, 1]
        pos = np.broadcast_to(world, (len(ents), len(uv), 3))[ent, prop]
        born = result.unmatched_proposals
        born = born[np.isfinite(world_new[born, 0])]
        feats = v.agent_feature if kind else v.obj_feature
        attr = np.zeros((len(born), 0), np.int64) if kind else v.obj_attr[born]
        new_ids = ents.add(world_new[born], feats[born], attr)
        ids = np.concatenate([ent, new_ids])
        props = np.concatenate([prop, born])
        rows = np.column_stack([np.full((len(ids), 3), [v.view, frame, kind]), props, ids])
        self._assigned.append(rows)
        return ids, np.concatenate([pos, world_new[born]]), feats[props]

    def _update(self, ents: _Entities, obs) -> np.ndarray:
        """Average matched positions and features over views; returns the (N,) seen mask."""
        ids = np.concatenate([o[0] for o in obs]) if obs else np.zeros(0, np.int64)
        seen = np.zeros(len(ents), dtype=bool)
        if len(ids) == 0:
            ents.missing += 1
            return seen
        pos = np.concatenate([o[1] for o in obs])
        count = np.bincount(ids, minlength=len(ents)).astype(np.float64)
        total = np.zeros((len(ents), 3))
        np.add.at(total, ids, pos)
        seen = count > 0
        ents.pos[seen] = total[seen] / count[seen, None]
        if ents.feat is not None and ents.feat.shape[1]:
            feat = np.concatenate([o[2] for o in obs])
            pooled = np.zeros_like(ents.feat)
            np.add.at(pooled, ids, feat)
            ents.feat[seen] = pooled[seen] / count[seen, None]
        ents.missing = np.where(seen, 0, ents.missing + 1)
        return seen

    def _carry(self, kappa_prev: np.ndarray, seen: np.ndarray) -> None:
        """Held objects travel with their holder; a held object seen again was put down."""
        objs, agents = self.objects, self.agents
        held = objs.holder > 0
        hand = agents.pos[np.maximum(objs.holder - 1, 0)] if len(agents) else objs.pos
        objs.holder[held & seen] = 0
        carried = held & ~seen
        objs.pos[carried, :2] = hand[carried, :2]
        objs.pos[carried, 2] = self.cfg.hand_z

    def _take(self, seen: np.ndarray) -> None:
        """A free object missing where it should be visible, next to an agent, becomes held."""
        objs, agents = self.objects, self.agents
        if len(agents) == 0 or len(objs) == 0:
            return
        visible = np.zeros(len(objs), dtype=bool)
        for cam in self.cameras:
            visible |= expected_visible(cam, objs.pos)
        cand = (objs.holder == 0) & ~seen & visible & (objs.missing >= self.cfg.take_after)
        dist = np.linalg.norm(objs.pos[:, None, :2] - agents.pos[None, :, :2], axis=2)
        nearest = dist.argmin(axis=1)
        take = cand & (dist[np.arange(len(objs)), nearest] <= self.cfg.reach)
        objs.holder[take] = nearest[take] + 1
        objs.pos[take, :2] = agents.pos[nearest[take], :2]
        objs.pos[take, 2] = self.cfg.hand_z
        if take.any():
            log.debug("objects %s taken by agents %s", np.flatnonzero(take), nearest[take])

    def result(self) -> FusionResult:
        """Joint tracks of every frame so far (objects born later are absent before)."""
        frame = np.concatenate([np.full(len(p), f) for f, p, _ in self._rows] or [np.zeros(0)])
        entity = np.concatenate([np.arange(len(p)) for _, p, _ in self._rows] or [np.zeros(0)])
        a_frame = np.concatenate([np.full(len(p), f) for f, p in self._agent_rows] or [np.zeros(0)])
        a_ent = np.concatenate([np.arange(len(p)) for _, p in self._agent_rows] or [np.zeros(0)])
        return FusionResult(
            frame=frame.astype(np.int64),
            entity=entity.astype(np.int64),
            position=np.concatenate([p for _, p, _ in self._rows] or [np.zeros((0, 3))]),
            holder=np.concatenate([h for _, _, h in self._rows] or [np.zeros(0)]).astype(np.int64),
            agent_frame=a_frame.astype(np.int64),
            agent=a_ent.astype(np.int64),
            agent_position=np.concatenate([p for _, p in self._agent_rows] or [np.zeros((0, 3))]),
            assigned=np.concatenate(self._assigned or [np.zeros((0, 5))]).astype(np.int64),
        )
