"""Duplicate and consistency rules of the joint fusion: one entity per object.

:class:`DuplicateRules` is mixed into :class:`kb.fusion.joint.JointFusion` (it uses its
``objects``, ``cfg`` and per-frame bookkeeping): positions from views that disagree are not
averaged into a point between two objects, young look-alike duplicates (free and close, or in
one hand) are merged into the older entity and their rows reported under its id, and two
objects detected side by side in one view are never merged.
"""

from __future__ import annotations

import logging

import numpy as np

from kb.fusion.batch import norm
from kb.fusion.identity import appearance_gate

log = logging.getLogger(__name__)

__all__ = ["DuplicateRules"]


class DuplicateRules:
    """Duplicate-handling methods of :class:`kb.fusion.joint.JointFusion` (a mixin)."""

    def _consistent(self, ids: np.ndarray, pos: np.ndarray, mean: np.ndarray) -> np.ndarray:
        """(N, 3) new object positions: the mean over views, unless the views disagree.

        When an object's matched positions spread more than ``view_spread`` (metres,
        horizontally) around their mean, two views gave it detections of two different objects
        (look-alikes side by side); their mean would sit between the two, where next frame
        either view's detections fit it as well. The position nearest its previous one is kept.
        """
        # an entity's largest spread exceeds view_spread exactly when one of its rows does
        wide = norm(pos[:, :2] - mean[ids, :2], axis=1) > self.cfg.view_spread
        if not np.count_nonzero(wide):
            return mean
        d = np.linalg.norm(pos[:, :2] - self.objects.pos[ids, :2], axis=1)
        for e in np.unique(ids[wide]).tolist():
            rows = np.flatnonzero(ids == e)
            mean[e] = pos[rows[np.argmin(d[rows])]]
        return mean

    def _merge(self) -> None:
        """Two confirmed free objects seen closer than ``merge_dist`` for ``merge_after`` frames are one.

        So are two held by the same agent (``merge_held``); in both cases only if they pass
        the appearance gate.

        The younger joins the older, if it is itself new (seen in at most ``merge_after`` +
        ``confirm_hits`` + 20 frames): a duplicate just born beside an entity, not an object
        with a history that was put where another one's stale entity rests (a swap).

        The younger dies and its past rows are reported under the older's id
        (:meth:`result`), so a duplicate born beside an object's own entity (when a nearby
        detection took the entity's place for a frame) does not split its history.
        """
        objs = self.objects
        live = np.flatnonzero(objs.alive & (objs.hits >= self.cfg.confirm_hits))
        i, j = self._near_pairs(live)
        if len(i) == 0:  # no candidate pair: nothing stays close
            self._close = {}
            return
        a_idx, b_idx = live[i], live[j]
        if self.cfg.merge_apart:
            apart = ~self._seen_together(a_idx, b_idx)
            a_idx, b_idx = a_idx[apart], b_idx[apart]
        pairs = zip(a_idx.tolist(), b_idx.tolist(), strict=True)
        close = {(a, b): self._close.get((a, b), 0) + 1 for a, b in pairs}
        self._close = close
        for (a, b), n in close.items():
            young = objs.hits[b] <= self.cfg.merge_after + self.cfg.confirm_hits + 20
            if n >= self.cfg.merge_after and young and objs.alive[a] and objs.alive[b] and self._looks_alike(a, b):
                objs.alive[b] = False
                objs.alias[b] = a
                objs.hits[a] += objs.hits[b]
                log.debug("object %d merged into %d", b, a)

    def _takeover(self, frame: int) -> None:
        """An old entity that went unseen just before a young look-alike was born nearby takes it over.

        Entity ``b``, confirmed this frame (``hits == confirm_hits``) and born at most
        ``takeover_gap`` frames after the last sighting of an older entity ``a`` of the same look
        (the appearance gate) that has not been seen since ``b`` was born, within
        ``takeover_metres`` of where ``a`` was last: ``b`` is ``a`` (its detections during a
        lift or a put-down fit neither of ``a``'s state options, so ``b`` was born while ``a``
        was missing for fewer than ``reid_after`` frames, too few to re-identify it). ``a``
        takes ``b``'s state; ``b``'s rows are reported under ``a``'s id and ``a``'s own rows
        since ``b``'s birth (a stale position) are dropped. The nearest ``a`` wins.
        """
        objs, cfg = self.objects, self.cfg
        new = np.flatnonzero(objs.alive & (objs.hits == cfg.confirm_hits) & (objs.missing == 0))
        if len(new) == 0:
            return
        last = frame - objs.missing  # frame each entity was last seen
        for b in new.tolist():
            cand = np.flatnonzero(objs.alive[:b] & (objs.hits[:b] >= cfg.confirm_hits)
                                  & (last[:b] < objs.born[b]) & (last[:b] >= objs.born[b] - cfg.takeover_gap))  # fmt: skip
            if len(cand) == 0:
                continue
            d = np.linalg.norm(objs.pos[cand, :2] - objs.first[b, :2], axis=1)
            ok = d <= cfg.takeover_metres
            cand, d = cand[ok], d[ok]
            cand_ok = [a for a in cand[np.argsort(d)].tolist() if self._looks_alike(a, b)]
            if cand_ok:
                self._absorb(cand_ok[0], b, int(objs.born[b]))

    def _absorb(self, a: int, b: int, since: int) -> None:
        """Entity ``a`` takes over ``b``'s state; ``b`` dies, its rows reported as ``a``'s."""
        objs = self.objects
        for arr in (objs.pos, objs.holder, objs.missing, objs.taker, objs.origin, objs.clear_miss):
            arr[a] = arr[b]
        if objs.feat is not None:
            objs.feat[a] = objs.feat[b]
        objs.attr[a] = objs.attr[b]
        if objs.votes is not None and len(objs.votes) > max(a, b):
            objs.votes[a] = objs.votes[b]
        objs.hits[a] += objs.hits[b]
        objs.alive[b] = False
        objs.alias[b] = a
        for i in range(len(self._rows) - 1, -1, -1):
            f, live, pos, holder = self._rows[i]
            if f < since:
                break
            keep = live != a
            self._rows[i] = (f, live[keep], pos[keep], holder[keep])
        log.debug("object %d taken over by %d (unseen since before its birth)", b, a)

    def _near_pairs(self, live: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(P,), (P,) indices into ``live`` (i < j, in ``np.nonzero`` order) of merge candidates.

        Pairs closer than ``merge_dist`` (metres) and both free, or (``merge_held``) held by
        the same agent. Only pairs less than 2 ``merge_dist`` apart along x and along y get
        their exact distance (the same norm as of all pairs: a pair farther apart along one
        axis is farther than ``merge_dist``), so the cost is (N, N) comparisons, not norms.
        """
        pos, h, md = self.objects.pos[live], self.objects.holder[live], self.cfg.merge_dist
        x, y, free = pos[:, 0], pos[:, 1], h == 0
        box = (np.abs(x[:, None] - x[None, :]) < 2 * md) & (np.abs(y[:, None] - y[None, :]) < 2 * md)
        ci, cj = np.nonzero(box & free[:, None] & free[None, :])
        upper = ci < cj
        ci, cj = ci[upper], cj[upper]
        keep = norm(pos[ci] - pos[cj], axis=1) < md
        i, j = ci[keep], cj[keep]  # row-major, as np.nonzero of the upper triangle
        if self.cfg.merge_held and np.count_nonzero(h):  # two entities in one hand (never free: disjoint)
            k = np.flatnonzero(h > 0)  # held entities, ascending: their pairs in the all-pairs order
            a, b = np.nonzero(h[k][:, None] == h[k][None, :])
            hi, hj = k[a], k[b]
            upper = hi < hj
            i, j = np.concatenate([i, hi[upper]]), np.concatenate([j, hj[upper]])
            order = np.argsort(i * len(live) + j, kind="stable")
            i, j = i[order], j[order]
        return i, j

    def _seen_together(self, a: np.ndarray, b: np.ndarray) -> np.ndarray:
        """(P,) bool: objects ``a[p]`` and ``b[p]`` each given a detection of one view this frame.

        Two objects detected in the same view are two objects. ``seen`` (N, V) marks the
        views that gave each object a detection (``_views_now``); only the candidate pairs
        are looked up.
        """
        ids, views = self._views_now
        if len(ids) == 0:
            return np.zeros(len(a), dtype=bool)
        seen = np.zeros((len(self.objects), int(views.max()) + 1), dtype=bool)
        seen[ids, views] = True
        return (seen[a] & seen[b]).any(axis=1)

    def _looks_alike(self, a: int, b: int) -> bool:
        """Whether objects ``a`` and ``b`` pass the appearance gate (True without features)."""
        feat = self.objects.feat
        far = appearance_gate(None if feat is None else feat[[a]], feat[[b]] if feat is not None else np.zeros((1, 0)),
                              self.cfg.appearance_gate)  # fmt: skip
        return far is None or not bool(far[0, 0])

    def _roots(self) -> np.ndarray:
        """(N,) the entity each object's rows are reported under (merges followed to the end)."""
        root = self.objects.alias.copy()
        for _ in range(len(root)):
            nxt = root[root]
            if np.array_equal(nxt, root):
                break
            root = nxt
        return root
