"""Held-by rules of the joint fusion: take, carry, put down, who holds what.

:class:`HeldByRules` is mixed into :class:`kb.fusion.joint.JointFusion` (it uses its
``objects``, ``agents``, ``rig`` and ``cfg``): an object that vanishes where it should be
visible next to a person becomes held (with occlusion reasoning: a person's box hiding it is
not a take), a cup seen off every surface next to a person is in that person's hand, unseen
held objects travel with their holder, a held object keeps its holder while the holder is in
reach, and a held, unseen object is re-identified where it is put down (``reclaim``).
"""

from __future__ import annotations

import logging

import numpy as np

from kb.fusion.assignment import resolve_identities
from kb.fusion.batch import ViewBatch
from kb.fusion.identity import appearance_gate
from kb.fusion.regions import on_surfaces, region_distance

log = logging.getLogger(__name__)

__all__ = ["HeldByRules", "free_rows_of_held"]


def free_rows_of_held(ent: np.ndarray, s_pair: np.ndarray, holder: np.ndarray) -> np.ndarray:
    """Indices of the free pairs (``s_pair == 0``) whose entity, already held, another pair holds.

    ``ent`` (P,) entity index of each matched pair, ``s_pair`` (P,) its state this frame (0 free,
    k > 0 held by agent k), ``holder`` (N,) each entity's holder before this frame (0 none).
    Such a row (``held_rows_held``) is placed along its ray like the held ones: averaging it
    with them as a free point on a surface put a carried cup on a table behind it. An object
    at rest keeps its own free rows: a look-alike's carried detection giving it one held pair
    lifted its table detection to hand height, and it was taken at once (the demo's twin cups
    swapped at h01's put).
    """
    if not np.count_nonzero(s_pair):  # no held pair
        return np.zeros(0, dtype=np.intp)
    state_of = np.zeros(len(holder), dtype=np.int64)
    np.maximum.at(state_of, ent, s_pair)
    return np.flatnonzero((s_pair == 0) & (state_of[ent] > 0) & (holder[ent] > 0))


class HeldByRules:
    """Held-by methods of :class:`kb.fusion.joint.JointFusion` (a mixin; no state of its own)."""

    def _sticky(self, ent: np.ndarray, s_pair: np.ndarray, hand: np.ndarray) -> np.ndarray:
        """A held object stays with its holder while the holder is within ``reach`` of it.

        The pair energy names the agent nearest the proposal; when two people stand close
        that flips from frame to frame, and a wrong holder drags the object's expected
        position away (its next detection then goes to another entity). A hand-over is
        rare (E_ST prices free/held only), so the current holder is kept when it can be.
        """
        if not np.count_nonzero(s_pair):  # no held pair
            return s_pair
        prev = self.objects.holder[ent]
        swap = np.flatnonzero((s_pair > 0) & (prev > 0) & (prev != s_pair))
        if len(swap) == 0:
            return s_pair
        d = np.linalg.norm(hand[swap, :2] - self.agents.pos[prev[swap] - 1, :2], axis=1)
        ok = (d <= self.cfg.reach) & self.agents.alive[prev[swap] - 1]
        out = s_pair.copy()
        out[swap[ok]] = prev[swap[ok]]
        return out

    def _reclaim(self, pairs: np.ndarray, cols: np.ndarray, world: np.ndarray, tolerance: np.ndarray,
                 feature: np.ndarray) -> tuple[np.ndarray, np.ndarray]:  # fmt: skip
        """Unmatched object proposals that re-identify held, unseen objects (put down).

        A proposal within ``tolerance`` of where a held object was taken from (it was only
        hidden, or put back), or within ``reach`` of its holder (put down nearby), is that
        object, now free: matched before any birth. Returns the extended pairs and the
        proposals still unmatched.
        """
        if len(cols) == 0:
            return pairs, cols
        objs = self.objects
        cand = (objs.holder > 0) & objs.alive
        cand[pairs[:, 0]] = False
        idx = np.flatnonzero(cand)
        if len(idx) == 0:
            return pairs, cols
        w = world[cols]
        d_origin = np.linalg.norm(objs.origin[idx, None, :2] - w[None, :, :2], axis=2)
        d_origin[~(d_origin <= tolerance[None, cols])] = np.inf
        hand = self.agents.pos[objs.holder[idx] - 1]
        d_hand = np.linalg.norm(hand[:, None, :2] - w[None, :, :2], axis=2)
        d_hand[~(d_hand <= self.cfg.reach)] = np.inf
        cost = np.minimum(d_origin, d_hand + self.cfg.reach)
        far = appearance_gate(None if objs.feat is None else objs.feat[idx], feature[cols], self.cfg.appearance_gate)
        if far is not None:
            cost[far] = np.inf
        result = resolve_identities(cost, 0.0, self.cfg.new_entity_cost)
        if len(result.pairs) == 0:
            return pairs, cols
        ent = idx[result.pairs[:, 0]]
        objs.holder[ent] = 0
        objs.origin[ent] = np.nan
        got = np.column_stack([ent, cols[result.pairs[:, 1]]]).astype(pairs.dtype)
        rest = np.setdiff1d(np.arange(len(cols)), result.pairs[:, 1])
        log.debug("held objects %s re-identified where put down", ent)
        return np.concatenate([pairs, got]), cols[rest]

    def _at_rest(self, ent: np.ndarray, s_pair: np.ndarray, held: np.ndarray, free: np.ndarray) -> np.ndarray:
        """(P,) states of the matched pairs, with held objects seen resting on a surface put down.

        A held pair whose position along the ray (``held``, (P, 3)) is within ``rest_metres`` of
        where the ray meets a support surface (``free``, (P, 3)) shows the object on that surface;
        after ``rest_after`` such frames in a row it is free, although its holder may still be
        within reach (otherwise an object put down next to a person stays held until the person
        walks off).
        """
        objs, sf = self.objects, self.cfg.surfaces
        if len(sf) == 0 or len(ent) == 0:
            return s_pair
        if not np.count_nonzero(s_pair > 0):  # no held pair: every seen object's count restarts
            objs.rest[ent] = 0
            return s_pair
        hp = np.flatnonzero(s_pair > 0)  # the tests of the held pairs only (row by row, the same values)
        rests = np.zeros(len(ent), dtype=bool)
        rests[hp] = on_surfaces(free[hp], sf, 1e-6) & (np.linalg.norm(held[hp] - free[hp], axis=1) <= self.cfg.rest_metres)
        any_rest = np.zeros(len(objs), dtype=bool)
        any_rest[ent[rests]] = True
        seen = np.zeros(len(objs), dtype=bool)
        seen[ent] = True
        objs.rest[seen] = np.where(any_rest[seen], objs.rest[seen] + 1, 0)
        down = rests & (objs.rest[ent] >= self.cfg.rest_after)
        if not np.count_nonzero(down):
            return s_pair
        out = s_pair.copy()
        out[(objs.rest[ent] >= self.cfg.rest_after) & (s_pair > 0)] = 0
        objs.rest[ent[down]] = 0
        log.debug("held objects %s seen at rest: put down", np.unique(ent[down]))
        return out

    def _stow(self, seen: np.ndarray) -> None:
        """Held objects last seen at a container and unseen since, while their holder is seen, are in it.

        A cup put into a closed box (or a basket whose walls hide it) is not seen again until
        someone takes it out; without this rule it stays held by its last holder and travels
        with them. An object held and unseen for ``stow_after`` frames, whose holder is seen
        this frame, and whose last seen position was within ``stow_metres`` of a place marked
        in ``hiding``, is free in that place (at its centre): re-identified by appearance when
        it shows again.
        """
        objs, agents, cfg = self.objects, self.agents, self.cfg
        cand = np.flatnonzero((objs.holder > 0) & ~seen & objs.alive & (objs.missing >= cfg.stow_after))
        if len(cand) == 0:
            return
        cand = cand[agents.missing[objs.holder[cand] - 1] == 0]
        places = np.flatnonzero(cfg.hiding)
        if len(cand) == 0 or len(places) == 0:
            return
        sf = cfg.surfaces[places]
        d = region_distance(objs.seen_at[cand], sf)
        best = d.argmin(axis=1)
        ok = d[np.arange(len(cand)), best] <= cfg.stow_metres
        if not ok.any():
            return
        ent, place = cand[ok], sf[best[ok]]
        objs.holder[ent] = 0
        objs.origin[ent] = np.nan
        objs.taker[ent] = 0
        objs.pos[ent] = np.column_stack([(place[:, 0] + place[:, 2]) / 2, (place[:, 1] + place[:, 3]) / 2, place[:, 4]])
        log.debug("held objects %s put into a hiding place, unseen", ent)

    def _carry(self, seen: np.ndarray) -> None:
        """Held objects not seen this frame travel with their holder."""
        objs, agents = self.objects, self.agents
        if not np.count_nonzero(objs.holder):
            return
        carried = np.flatnonzero((objs.holder > 0) & ~seen)
        if len(carried) == 0:
            return
        hand = agents.pos[objs.holder[carried] - 1] if len(agents) else objs.pos[carried]
        objs.pos[carried, :2] = hand[:, :2]
        objs.pos[carried, 2] = self.cfg.hand_z

    def _off_surface(self, seen: np.ndarray) -> np.ndarray:
        """(N,) bool: free objects seen this frame off every support surface, a person within reach.

        A cup does not float: seen where no table, shelf or container is, next to a person,
        it is in that person's hand (its taker is set to that person).
        """
        objs, agents, sf = self.objects, self.agents, self.cfg.surfaces
        pos = objs.pos
        on = on_surfaces(pos, sf, 0.05)
        cand = seen & ~on & (objs.holder == 0) & objs.alive
        if not np.count_nonzero(cand):  # every seen free object is on a surface
            return cand
        dist = np.linalg.norm(pos[:, None, :2] - agents.pos[None, :, :2], axis=2)
        dist[:, ~agents.alive] = np.inf
        near = dist.min(axis=1) <= self.cfg.reach
        out = cand & near
        objs.taker[out] = dist[out].argmin(axis=1) + 1
        return out

    def _in_clear_view(self, agents: ViewBatch) -> np.ndarray:
        """(N,) bool: each object projects into some view where no person's box covers it.

        A person's box is approximated from its proposal's ground point and height (width
        ``occluder_width`` x height): an object behind it is hidden, not gone.
        """
        return self._clear_and_visible(agents)[0]

    def _clear_and_visible(self, agents: ViewBatch, busy: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
        """(N,) bool :meth:`_in_clear_view`, and (N,) bool: in some view at all (one projection).

        ``busy`` (N,) bool: objects whose clear view is not needed (seen or held: :meth:`_take` reads
        neither flag of them); when every object is busy the occlusion test is skipped.
        """
        pos = self.objects.pos
        uv, vis = self.rig.project(pos)  # (V, 2, N), (V, N)
        self._projected = (pos.copy(), vis)  # for the next frame's missed prices, if no object moves
        in_view = vis.any(axis=0)
        if not self.cfg.occlusion or len(agents) == 0 or len(pos) == 0:
            return in_view, in_view
        if busy is not None and np.count_nonzero(busy) == len(busy):
            return in_view, in_view
        p_uv = uv[agents.view]  # (A, 2, N): each person against the objects in its own view
        half = (self.cfg.occluder_width / 2 * agents.height)[:, None]
        cover = ((np.abs(p_uv[:, 0] - agents.uv[:, 0:1]) <= half)
                 & (p_uv[:, 1] <= agents.uv[:, 1:2]) & (p_uv[:, 1] >= (agents.uv[:, 1] - agents.height)[:, None]))  # fmt: skip
        hidden = np.zeros(vis.shape, dtype=bool)
        np.logical_or.at(hidden, agents.view, cover)
        return (vis & ~hidden).any(axis=0), in_view

    def _take(self, seen: np.ndarray, clear: np.ndarray, in_view: np.ndarray | None = None) -> None:
        """An object that vanishes where it should be visible, next to an agent, becomes held.

        The agent within ``reach`` when the object first goes missing is its taker; if the
        object is still missing ``take_after`` frames later it is held by that agent (a
        person passing in front of it hides it only briefly). ``in_view`` (N,) bool: each
        object projects into some view (computed here when None).
        """
        objs, agents = self.objects, self.agents
        taker = objs.taker
        free = objs.holder == 0
        busy = seen | ~free  # seen or held: no taker, no clear misses
        taker[busy] = 0
        objs.clear_miss = np.where(busy, 0, objs.clear_miss + clear)
        vanished = ~busy & (objs.missing == 1) & objs.alive
        if len(agents) and np.count_nonzero(vanished):
            vanished &= self.rig.visible(objs.pos).any(axis=0) if in_view is None else in_view
            dist = np.linalg.norm(objs.pos[:, None, :2] - agents.pos[None, :, :2], axis=2)
            dist[:, ~agents.alive] = np.inf
            nearest = dist.argmin(axis=1)
            near = dist[np.arange(len(objs)), nearest] <= self.cfg.reach
            taker[vanished & near] = nearest[vanished & near] + 1
        take = (taker > 0) & (objs.missing >= self.cfg.take_after) & free
        take &= objs.clear_miss >= self.cfg.clear_after
        if self.cfg.off_surface_held and len(self.cfg.surfaces) and len(agents):
            take |= self._off_surface(seen)
        if not np.count_nonzero(take):
            return
        objs.holder[take] = taker[take]
        objs.origin[take] = objs.pos[take]
        objs.pos[take, :2] = agents.pos[taker[take] - 1, :2]
        objs.pos[take, 2] = self.cfg.hand_z
        log.debug("objects %s taken by agents %s", np.flatnonzero(take), taker[take] - 1)
