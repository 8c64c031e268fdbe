"""What the joint fusion holds: the entity arrays of one kind, and the fused result.

:class:`Entities` is the struct of arrays :class:`kb.fusion.joint.JointFusion` updates every
frame (one for objects, one for agents); :class:`FusionResult` is what it returns, the
boundary every reader of the joint parse graph uses.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = ["Entities", "FusionResult"]


class Entities:
    """Struct of arrays over the joint entities of one kind (objects or agents)."""

    def __init__(self, n_attr: int) -> None:
        self.pos = np.zeros((0, 3))
        self.feat: np.ndarray | None = None
        self.attr = np.zeros((0, n_attr), dtype=np.int64)
        self.holder = np.zeros(0, dtype=np.int64)
        self.missing = np.zeros(0, dtype=np.int64)
        self.hits = np.zeros(0, dtype=np.int64)  # frames with at least one proposal
        self.alive = np.zeros(0, dtype=bool)
        self.taker = np.zeros(0, dtype=np.int64)  # agent near when it vanished (+1), 0 none
        self.origin = np.zeros((0, 3))  # where a held object was taken from (NaN: unknown / free)
        self.clear_miss = np.zeros(0, dtype=np.int64)  # missing frames with a clear (unoccluded) view
        self.alias = np.zeros(0, dtype=np.int64)  # the entity each was merged into (itself if none)
        self.born = np.zeros(0, dtype=np.int64)  # frame of birth
        self.votes: np.ndarray | None = None  # (N, K, C) faded sums of attribute class probabilities
        self.rest = np.zeros(0, dtype=np.int64)  # consecutive frames a held object was seen at rest
        self.pick = np.zeros(0, dtype=np.int64)  # consecutive frames a free object's pairs voted held
        self.seen_at = np.zeros((0, 3))  # position when last seen
        self.first = np.zeros((0, 3))  # position at birth

    def __len__(self) -> int:
        return len(self.pos)

    def add(self, pos: np.ndarray, feat: np.ndarray, attr: np.ndarray, frame: int = 0) -> np.ndarray:
        first = len(self.pos)
        self.born = np.concatenate([self.born, np.full(len(pos), frame, dtype=np.int64)])
        self.rest = np.concatenate([self.rest, np.zeros(len(pos), dtype=np.int64)])
        self.pick = np.concatenate([self.pick, np.zeros(len(pos), dtype=np.int64)])
        self.seen_at = np.concatenate([self.seen_at, pos])
        self.first = np.concatenate([self.first, pos])
        self.pos = np.concatenate([self.pos, pos])
        self.feat = feat.copy() if self.feat is None else np.concatenate([self.feat, feat])
        self.attr = np.concatenate([self.attr, attr.reshape(len(pos), self.attr.shape[1])])
        self.holder = np.concatenate([self.holder, np.zeros(len(pos), dtype=np.int64)])
        self.missing = np.concatenate([self.missing, np.zeros(len(pos), dtype=np.int64)])
        self.hits = np.concatenate([self.hits, np.ones(len(pos), dtype=np.int64)])
        self.alive = np.concatenate([self.alive, np.ones(len(pos), dtype=bool)])
        self.taker = np.concatenate([self.taker, np.zeros(len(pos), dtype=np.int64)])
        self.origin = np.concatenate([self.origin, np.full((len(pos), 3), np.nan)])
        self.clear_miss = np.concatenate([self.clear_miss, np.zeros(len(pos), dtype=np.int64)])
        self.alias = np.concatenate([self.alias, first + np.arange(len(pos))])
        return first + np.arange(len(pos))

    def prune(self, confirm_hits: int) -> None:
        """An entity not yet seen in ``confirm_hits`` frames dies at its first miss."""
        young = self.hits < confirm_hits
        if np.count_nonzero(young):
            self.alive &= ~(young & (self.missing > 0))


@dataclass(frozen=True, slots=True)
class FusionResult:
    """Joint tracks and the per-view assignment of every proposal.

    Attributes
    ----------
    frame, entity : numpy.ndarray
        (R,) int64 frame and object index of each joint-track row (one per live object per
        frame; an object deleted as a spurious birth has rows only while it lived).
    position : numpy.ndarray
        (R, 3) float64 world position, metres.
    holder : numpy.ndarray
        (R,) int64 ``s``: 0 = free, ``j`` = held by agent ``j - 1``.
    agent_frame, agent, agent_position : numpy.ndarray
        The same for agents ((Q,), (Q,), (Q, 3)).
    assigned : numpy.ndarray
        (P, 5) int64 rows ``view, frame, kind (0 object, 1 agent), proposal, entity`` of
        the proposals given to confirmed entities.
    """

    frame: np.ndarray
    entity: np.ndarray
    position: np.ndarray
    holder: np.ndarray
    agent_frame: np.ndarray
    agent: np.ndarray
    agent_position: np.ndarray
    assigned: np.ndarray
