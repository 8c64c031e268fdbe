"""The joint parse graph over time: per-frame MAP assignment of every view's proposals.

Each frame, the agent proposals of all views and then their object proposals are
assigned to the joint entities, one assignment per view, by
:func:`kb.fusion.assignment.resolve_views` on the energies of :mod:`kb.fusion.energies`
(agents: E_{L_h}, E_A, E_S, E_D; objects: E_{L_o}, E_ST, E_A, E_S, E_Attr, E_D, E_C),
computed for all views at once. Proposals left unmatched start new entities; those of
later views in the same frame may join an entity born from an earlier view. Matched positions are back-projected to world
coordinates through the view's calibration and averaged over views; features are
mean-pooled over views, as in the paper.

Held-by states: each object pair is scored in both states (free on its support surface,
or held by the agent nearest the proposal, at hand height), and the assignment keeps
the cheaper, so seen objects pick up, carry and put down through E_{L_o} and E_ST.
An object that vanishes where it should be visible (its position projects into a view)
while an agent stands within ``reach``, and stays missing for ``take_after`` frames,
becomes held by that agent (``s = j``), the paper's "vanishes at a hand" case; unseen held objects travel
with their holder, in and out of every view, until a proposal re-identifies them.

Identity by appearance (:mod:`kb.fusion.identity`): pairs whose E_A exceeds a gate are
forbidden, and unmatched proposals are re-identified by appearance as unseen entities before
any birth. The held-by rules live in :mod:`kb.fusion.heldby` (take with occlusion by people,
carry, put down, sticky holder), the duplicate rules in :mod:`kb.fusion.duplicates`; both are
mixed into :class:`JointFusion`. No occlusion by containers, no smoothing over time.
"""

from __future__ import annotations

import logging
from collections.abc import Sequence

import numpy as np

from kb.fusion.assignment import resolve_identities, resolve_views
from kb.fusion.batch import CameraRig, ViewBatch, stack_views
from kb.fusion.config import FusionConfig
from kb.fusion.costs import CostInputs, agent_cost, object_cost
from kb.fusion.duplicates import DuplicateRules
from kb.fusion.entities import Entities, FusionResult
from kb.fusion.heldby import HeldByRules, free_rows_of_held
from kb.fusion.identity import appearance_gate, reidentify
from kb.fusion.proposal_terms import ProposalTerms, chunk_terms
from kb.fusion.views import ViewProposals

log = logging.getLogger(__name__)

__all__ = ["FusionResult", "JointFusion"]


def _limited_step(prev: np.ndarray, new: np.ndarray, limit: np.ndarray) -> np.ndarray:
    """(N, 3) ``new`` moved back towards ``prev`` so that no entity moves more than ``limit`` (N,) metres.

    A person's floor point back-projected from one box jumps by half a metre when the box's
    bottom jitters by a few pixels far from the camera; nobody walks that fast, so the step
    is cut to ``limit`` (horizontally; heights are kept).
    """
    step = new[:, :2] - prev[:, :2]
    sq = np.einsum("ij,ij->i", step, step)
    if not np.count_nonzero(sq > limit * limit):
        return new
    length = np.sqrt(sq)
    scale = np.minimum(1.0, limit / np.maximum(length, 1e-12))
    out = new.copy()
    out[:, :2] = prev[:, :2] + step * scale[:, None]
    return out


def _too_different(e_a: np.ndarray | None, gate: float) -> np.ndarray | None:
    """:func:`kb.fusion.identity.appearance_gate`'s mask from the E_A (N, M) the cost already
    computed (no second cdist of the features); None without features or with ``gate <= 0``."""
    return None if e_a is None or gate <= 0 else e_a > gate


def _pooled_sums(like: np.ndarray, ids: np.ndarray, feat: np.ndarray) -> np.ndarray:
    """(N, D) sums of the feature rows ``feat`` (P, D) given to entities ``ids`` (P,), ``like`` (N, D).

    ``np.add.at`` on zeros, as one flat ``np.bincount`` (the same additions from 0.0 in the same
    order, about half the time for 32-dim features) when both are float64.
    """
    if like.dtype != np.float64 or feat.dtype != np.float64:
        pooled = np.zeros_like(like)
        np.add.at(pooled, ids, feat)
        return pooled
    n, width = like.shape
    flat = (ids[:, None] * width + np.arange(width)).reshape(-1)
    return np.bincount(flat, weights=feat.reshape(-1), minlength=n * width).reshape(n, width)


class JointFusion(HeldByRules, DuplicateRules):
    """Incremental fusion of synchronised views; call :meth:`step` once per frame.

    ``cameras`` need ``K``, ``R``, ``t``, ``width`` and ``height`` (pinhole model of
    ``perception/calibration.py``); view ``k`` of the proposals is ``cameras[k]``.
    """

    def __init__(self, cameras: Sequence[object], config: FusionConfig, n_attr: int = 0) -> None:
        self.rig = CameraRig(cameras)
        self.cfg = config
        self.objects = Entities(n_attr)
        self.agents = Entities(0)
        self._rows: list[tuple[int, np.ndarray, np.ndarray, np.ndarray]] = []
        self._agent_rows: list[tuple[int, np.ndarray, np.ndarray]] = []
        self._assigned: list[np.ndarray] = []
        self._close: dict[tuple[int, int], int] = {}  # object pairs close in consecutive frames
        self._views_now: tuple[np.ndarray, np.ndarray] = (np.zeros(0, np.int64), np.zeros(0, np.int64))
        self._projected: tuple[np.ndarray, np.ndarray] | None = None  # objects' (pos, visible) last projected
        self._frame = 0

    def step(self, frame: int, views: Sequence[ViewProposals]) -> None:
        """Fuse the proposals of all views at ``frame``."""
        self.step_batch(frame, stack_views(views, 0), stack_views(views, 1))

    def run(self, batches: Sequence[tuple[ViewBatch, ViewBatch]], first: int = 0, chunk: int = 256) -> None:
        """Fuse consecutive frames ``first``, ``first + 1``, ... given their (objects, agents) batches.

        The same as :meth:`step_batch` frame by frame; the proposals' entity-independent terms
        (:mod:`kb.fusion.proposal_terms`) are computed ``chunk`` frames at a time.
        """
        for lo in range(0, len(batches), chunk):
            part = batches[lo : lo + chunk]
            n_attr = self.objects.attr.shape[1]
            t_obj = chunk_terms(self.rig, self.cfg, [o for o, _ in part], 0, n_attr)
            t_agent = chunk_terms(self.rig, self.cfg, [a for _, a in part], 1, 0)
            for k, (objects, agents) in enumerate(part):
                self.step_batch(first + lo + k, objects, agents, (t_obj[k], t_agent[k]))

    def step_batch(self, frame: int, objects: ViewBatch, agents: ViewBatch,
                   terms: tuple[ProposalTerms, ProposalTerms] | None = None) -> None:  # fmt: skip
        """Fuse one frame given the stacked object and agent proposals of all views.

        ``terms``: the (objects, agents) proposals' entity-independent terms, if already computed.
        """
        self._frame = frame
        kappa_prev = self.agents.pos.copy()
        self._assign(frame, agents, 1, kappa_prev, None if terms is None else terms[1])
        seen = self._assign(frame, objects, 0, kappa_prev, None if terms is None else terms[0])
        self._carry(seen)
        if self.cfg.stow_after > 0 and len(self.cfg.hiding):
            self._stow(seen)
        self._take(seen, *self._clear_and_visible(agents, seen | (self.objects.holder != 0)))
        if self.cfg.merge_dist > 0:
            self._merge()
        if self.cfg.takeover_metres > 0:
            self._takeover(frame)
        live = np.flatnonzero(self.objects.alive)
        self._rows.append((frame, live, self.objects.pos[live], self.objects.holder[live]))
        live_a = np.flatnonzero(self.agents.alive)
        self._agent_rows.append((frame, live_a, self.agents.pos[live_a]))

    def _assign(self, frame: int, batch: ViewBatch, kind: int, kappa_prev: np.ndarray,
                terms: ProposalTerms | None = None) -> np.ndarray:  # fmt: skip
        """Assign one kind's proposals of all views, start new entities; returns the seen mask."""
        ents = self.agents if kind else self.objects
        inputs = CostInputs(self.rig, batch, ents.pos, ents.feat, ents.attr, ents.holder,
                            kappa_prev, self.agents.pos, ents.missing, self.agents.alive, terms)  # fmt: skip
        if kind:
            cost, world, new, tolerance, e_a = agent_cost(inputs, self.cfg)
            state = world_held = oc = None
            far = _too_different(e_a, self.cfg.agent_appearance_gate)
        else:
            oc = object_cost(inputs, self.cfg)
            cost, world, new, tolerance = oc.cost, oc.world_free, oc.new, oc.tolerance
            state, world_held = oc.state, oc.world_held
            far = _too_different(oc.appearance, self.cfg.appearance_gate)
        cost[~ents.alive] = np.inf
        if far is not None:
            cost[far] = np.inf
        visible = self._visible(ents).T & ((ents.holder == 0) & ents.alive)[:, None]
        missed = np.where(visible, self.cfg.missed_cost, 0.0)
        pairs, unmatched = resolve_views(cost, batch.view, missed, new, frame=frame)
        if len(unmatched):
            ok = np.isfinite(world[unmatched, 0]) & (batch.score[unmatched] >= self.cfg.birth_score)
            unmatched = unmatched[ok]
        joined = np.zeros((0, 2), np.int64)
        if not kind and self.cfg.ray_join > 0 and len(unmatched) and len(pairs) and oc is not None:
            joined, unmatched = self._ray_join(pairs, unmatched, batch, oc)
            pairs = np.concatenate([pairs, joined])
        n_matched = len(pairs)
        if not kind and self.cfg.reclaim:
            pairs, unmatched = self._reclaim(pairs, unmatched, world, tolerance, batch.feature)
        if self.cfg.reid:
            pairs, unmatched = self._reid(ents, kind, batch, pairs, unmatched, world)
        born = self._births(ents, batch, world, unmatched, tolerance)
        ids = np.concatenate([pairs[:, 0], born])
        props = np.concatenate([pairs[:, 1], unmatched])
        rows = np.empty((len(ids), 5), dtype=np.int64)  # view, frame, kind, proposal, entity
        rows[:, 0], rows[:, 1], rows[:, 2], rows[:, 3], rows[:, 4] = batch.view[props], frame, kind, batch.index[props], ids
        self._assigned.append(rows)
        pos = world[props]
        if state is not None and world_held is not None and len(pairs):
            s_pair = state[pairs[:, 0], pairs[:, 1]]
            s_pair[n_matched:] = 0  # reclaimed: put down, free
            held_any = np.count_nonzero(s_pair)  # no held pair: the rows stay at their surface points
            if self.cfg.sticky_holder and held_any:
                s_pair = self._sticky(pairs[:, 0], s_pair, world_held[pairs[:, 1]])
            hp = np.flatnonzero(s_pair > 0) if held_any else np.zeros(0, np.intp)
            if len(hp):
                pos[hp] = oc.held_points(pairs[hp, 0], pairs[hp, 1])
            if self.cfg.rest_after > 0:
                s_pair = self._at_rest(pairs[:, 0], s_pair, pos[: len(pairs)], world[pairs[:, 1]])
                if len(hp):
                    pos[: len(pairs)] = np.where(s_pair[:, None] > 0, pos[: len(pairs)], world[pairs[:, 1]])
            if self.cfg.held_rows_held:  # a held object held by its other views' pairs is not on a surface here
                mixed = free_rows_of_held(pairs[:, 0], s_pair, ents.holder)
                if len(mixed):
                    pos[mixed] = oc.held_points(pairs[mixed, 0], pairs[mixed, 1])
            self._states(pairs[:, 0], s_pair)
        if len(joined):  # a joined detection's world point is off: it takes its entity's other row's
            n0 = n_matched - len(joined)
            first = {e: i for i, e in reversed(list(enumerate(pairs[:n0, 0].tolist())))}
            pos[n0:n_matched] = pos[[first[e] for e in joined[:, 0].tolist()]]
        if not kind:
            self._views_now = (ids, batch.view[props])
            if self.cfg.attr_memory > 0 and ents.attr.shape[1] and len(ids):
                self._vote_attributes(ids, tuple(p[props] for p in batch.attr_prob))
        return self._update(ents, ids, pos, batch.feature[props])

    def _visible(self, ents: Entities) -> np.ndarray:
        """(V, N) :meth:`CameraRig.visible` of the entities; objects reuse the last projection if none moved."""
        if ents is self.objects and self._projected is not None:
            pos, vis = self._projected
            if pos.shape == ents.pos.shape and np.array_equal(pos, ents.pos):
                return vis
        return self.rig.visible(ents.pos)

    def _vote_attributes(self, ids: np.ndarray, probs: tuple[np.ndarray, ...]) -> None:
        """Objects' attribute classes: argmax of their detections' class probabilities, summed over time.

        ``probs`` holds one (P, C_k) array per attribute key for the proposals given to ``ids``
        (P,). Past frames' sums fade by ``attr_memory`` per frame seen, so one misclassified
        birth detection does not fix an object's class (and its E_Attr and E_C) for good.
        """
        objs = self.objects
        width = max(p.shape[1] for p in probs)
        votes = objs.votes
        if votes is None or votes.shape[2] < width or len(votes) < len(objs):
            grown = np.zeros((len(objs), len(probs), width))
            if votes is not None:
                grown[: len(votes), :, : votes.shape[2]] = votes
            objs.votes = votes = grown
        seen = np.zeros(len(votes), dtype=bool)
        seen[ids] = True
        np.multiply(votes, self.cfg.attr_memory, out=votes, where=seen[:, None, None])
        for k, p in enumerate(probs):
            np.add.at(votes[:, k, : p.shape[1]], ids, p)
        objs.attr[seen] = votes[seen].argmax(axis=2)

    def _ray_join(self, pairs: np.ndarray, cols: np.ndarray, batch: ViewBatch,
                  oc) -> tuple[np.ndarray, np.ndarray]:  # type: ignore[no-untyped-def]  # fmt: skip
        """Unmatched object proposals whose ray passes an entity matched in another view this frame.

        A detection's ray can meet the wrong surface first (a cup at a shelf's edge seen over a
        table), so its world point is far from the object although another view places it
        well: such a proposal is that entity's, if its ray passes within ``ray_join`` metres of
        the entity's position and the pair passes the appearance gate (one proposal per entity
        and view). Returns the (K, 2) joined pairs and the proposals still unmatched.
        """
        ent_m, view_m = pairs[:, 0], batch.view[pairs[:, 1]]
        cand = np.unique(ent_m)
        p = self.objects.pos[cand]  # (C, 3)
        c, d = oc.centre[cols], oc.ray[cols]  # (U, 3)
        rel = p[:, None, :] - c[None, :, :]
        s = np.einsum("cuk,uk->cu", rel, d) / np.einsum("uk,uk->u", d, d)[None, :]
        dist = np.linalg.norm(rel - np.maximum(s, 0.0)[:, :, None] * d[None, :, :], axis=2)
        in_view = np.zeros((len(cand), len(cols)), dtype=bool)  # already has a proposal of that view
        pos_of = {e: i for i, e in enumerate(cand.tolist())}
        for e, v in zip(ent_m.tolist(), view_m.tolist(), strict=True):
            in_view[pos_of[e]] |= batch.view[cols] == v
        dist[in_view | ~(dist <= self.cfg.ray_join)] = np.inf
        far = _too_different(None if oc.appearance is None else oc.appearance[np.ix_(cand, cols)],
                             self.cfg.appearance_gate)  # fmt: skip
        if far is not None:
            dist[far] = np.inf
        if not np.isfinite(dist).any():
            return np.zeros((0, 2), np.int64), cols
        got = resolve_identities(dist, 0.0, self.cfg.ray_join)
        if len(got.pairs) == 0:
            return np.zeros((0, 2), np.int64), cols
        joined = np.column_stack([cand[got.pairs[:, 0]], cols[got.pairs[:, 1]]]).astype(np.int64)
        log.debug("objects %s joined by their rays", joined[:, 0])
        return joined, np.delete(cols, got.pairs[:, 1])

    def _states(self, ent: np.ndarray, s_pair: np.ndarray) -> None:
        """Held-by state of each matched object: the state of its cheapest pair (any view)."""
        holder = self.objects.holder
        held_votes = np.zeros(len(holder), dtype=np.int64)
        np.maximum.at(held_votes, ent, s_pair)
        seen = np.zeros(len(holder), dtype=bool)
        seen[ent] = True
        if not np.count_nonzero(s_pair):  # no pair votes held: the seen objects are free, their counts restart
            if self.cfg.pick_after > 1:
                self.objects.pick[seen] = 0
            holder[seen] = 0
            return
        if self.cfg.pick_after > 1:  # free -> held only after pick_after frames in a row voting held
            objs = self.objects
            objs.pick = np.where(seen & (holder == 0) & (held_votes > 0), objs.pick + 1, np.where(seen, 0, objs.pick))
            held_votes[(holder == 0) & (objs.pick < self.cfg.pick_after)] = 0
        picked = seen & (holder == 0) & (held_votes > 0)
        self.objects.origin[picked] = self.objects.pos[picked]
        holder[seen] = held_votes[seen]

    def _reid(self, ents: Entities, kind: int, batch: ViewBatch, pairs: np.ndarray,
              cols: np.ndarray, world: np.ndarray) -> tuple[np.ndarray, np.ndarray]:  # fmt: skip
        """Unmatched proposals re-identified by appearance as unseen entities (before births).

        Agents: any live agent not matched this frame. Objects: held ones not matched (put
        down out of ``reach`` of where the fusion thinks the holder is), or free ones missing
        ``reid_after`` frames (taken unnoticed), the latter at ``reid_penalty`` more energy.
        A re-identified object is free.
        """
        if len(cols) == 0:
            return pairs, cols
        cand = ents.alive & (ents.hits >= self.cfg.confirm_hits)
        cand[pairs[:, 0]] = False
        idx = np.flatnonzero(cand)
        if len(idx) == 0:
            return pairs, cols
        penalty = np.zeros(len(idx))
        if not kind:  # free and recently seen: only lifted, within reach of where it rested
            cfg = self.cfg
            lost = (ents.holder[idx] > 0) | (ents.missing[idx] >= cfg.reid_after)
            d = np.linalg.norm(ents.pos[idx, None, :2] - world[None, cols, :2], axis=2)
            penalty = np.where(lost, np.where(ents.holder[idx] > 0, 0.0, cfg.reid_penalty), 0.0)[:, None]
            penalty = np.where(lost[:, None] | (d <= cfg.reach + cfg.gate), penalty, np.inf)
            if cfg.reid_walk > 0:  # no farther from where it was last seen than a person walks since
                far = cfg.reach + cfg.gate + cfg.reid_walk * cfg.max_speed * (1 + ents.missing[idx])
                d_seen = np.linalg.norm(ents.seen_at[idx, None, :2] - world[None, cols, :2], axis=2)
                penalty = np.where(d_seen <= far[:, None], penalty, np.inf)
        gate = self.cfg.agent_appearance_gate if kind else self.cfg.appearance_gate
        ent, col = reidentify(ents.feat, ents.pos, idx, penalty, batch.feature[cols], world[cols], gate,
                              self.cfg.reid_metres, self.cfg.new_entity_cost)  # fmt: skip
        if len(ent) == 0:
            return pairs, cols
        if not kind:
            ents.holder[ent] = 0
            ents.origin[ent] = np.nan
        log.debug("%s %s re-identified by appearance", "agents" if kind else "objects", ent)
        got = np.column_stack([ent, cols[col]]).astype(pairs.dtype)
        return np.concatenate([pairs, got]), np.delete(cols, col)

    def _births(
        self,
        ents: Entities,
        batch: ViewBatch,
        world: np.ndarray,
        cols: np.ndarray,
        tolerance: np.ndarray,
    ):
        """Entity of each unmatched proposal: one born in an earlier view of this frame, or new."""
        out = np.zeros(len(cols), dtype=np.int64)
        if len(cols) == 0:
            return out
        first = len(ents)
        for v in np.unique(batch.view[cols]).tolist():
            sel = np.flatnonzero(batch.view[cols] == v)
            c = cols[sel]
            earlier = np.arange(first, len(ents))[ents.alive[first:]]
            dist = np.linalg.norm(ents.pos[earlier, None, :] - world[None, c, :], axis=2)
            dist[dist > tolerance[None, c]] = np.inf
            gate = self.cfg.appearance_gate if ents is self.objects else self.cfg.agent_appearance_gate
            far = appearance_gate(None if ents.feat is None else ents.feat[earlier], batch.feature[c], gate)
            if far is not None:
                dist[far] = np.inf
            result = resolve_identities(dist, 0.0, self.cfg.new_entity_cost, view=v)
            out[sel[result.pairs[:, 1]]] = earlier[result.pairs[:, 0]]
            fresh = result.unmatched_proposals
            attr = (
                batch.attr[c[fresh]] if ents.attr.shape[1] else np.zeros((len(fresh), 0), np.int64)
            )
            out[sel[fresh]] = ents.add(world[c[fresh]], batch.feature[c[fresh]], attr, self._frame)
        return out

    def _update(
        self, ents: Entities, ids: np.ndarray, pos: np.ndarray, feat: np.ndarray
    ) -> np.ndarray:
        """Average positions and mean-pool features over views; returns the (N,) seen mask."""
        count = np.bincount(ids, minlength=len(ents)).astype(np.float64)
        seen = count > 0
        total = np.zeros((len(ents), 3))
        np.add.at(total, ids, pos)
        mean = total / np.maximum(count, 1.0)[:, None]
        if ents is self.objects and self.cfg.view_spread > 0 and len(ids):
            mean = self._consistent(ids, pos, mean)
        elif ents is self.agents and self.cfg.agent_step > 0 and len(ids):
            mean = _limited_step(ents.pos, mean, self.cfg.agent_step * (1 + ents.missing))
        np.copyto(ents.pos, mean, where=seen[:, None])
        np.copyto(ents.seen_at, mean, where=seen[:, None])
        if ents.feat is not None and ents.feat.shape[1] and len(ids):
            ents.feat[seen] = _pooled_sums(ents.feat, ids, feat)[seen] / count[seen, None]
        ents.missing = np.where(seen, 0, ents.missing + 1)
        ents.hits += seen
        ents.prune(self.cfg.confirm_hits)
        return seen

    def confirmed(self) -> tuple[int, int]:
        """Numbers of objects and agents seen in at least ``confirm_hits`` frames."""
        return (int((self.objects.hits >= self.cfg.confirm_hits).sum()),
                int((self.agents.hits >= self.cfg.confirm_hits).sum()))  # fmt: skip

    def result(self) -> FusionResult:
        """Joint tracks of every frame so far: live entities only (tentative ones included)."""
        rows, a_rows = self._rows, self._agent_rows
        assigned = np.concatenate(self._assigned or [np.zeros((0, 5))]).astype(np.int64)
        kind, ent = assigned[:, 2], assigned[:, 4]
        hits_o = (
            self.objects.hits[np.minimum(ent, max(len(self.objects) - 1, 0))]
            if len(self.objects)
            else 0
        )
        hits_a = (
            self.agents.hits[np.minimum(ent, max(len(self.agents) - 1, 0))]
            if len(self.agents)
            else 0
        )
        confirmed = np.where(kind == 0, hits_o, hits_a) >= self.cfg.confirm_hits
        root = self._roots()
        if len(root):
            assigned[:, 4] = np.where(kind == 0, root[np.minimum(ent, len(root) - 1)], ent)
        rows = [(f, root[i], p, h) for f, i, p, h in rows]
        return FusionResult(
            frame=np.concatenate(
                [np.full(len(i), f) for f, i, _, _ in rows] or [np.zeros(0)]
            ).astype(np.int64),
            entity=np.concatenate([i for _, i, _, _ in rows] or [np.zeros(0)]).astype(np.int64),
            position=np.concatenate([p for _, _, p, _ in rows] or [np.zeros((0, 3))]),
            holder=np.concatenate([h for _, _, _, h in rows] or [np.zeros(0)]).astype(np.int64),
            agent_frame=np.concatenate(
                [np.full(len(i), f) for f, i, _ in a_rows] or [np.zeros(0)]
            ).astype(np.int64),
            agent=np.concatenate([i for _, i, _ in a_rows] or [np.zeros(0)]).astype(np.int64),
            agent_position=np.concatenate([p for _, _, p in a_rows] or [np.zeros((0, 3))]),
            assigned=assigned[confirmed],
        )
