"""Person re-identification over a fused scene by appearance features (Experiment 2 parse).

The joint fusion can merge two people into one agent entity or split one person into
several (docs/fusion.md). Experiment 2 asks about *people*, so before events are extracted
the agents of a :class:`kb.fusion.FusionResult` are relabelled by identity: the appearance
features of the person detections assigned to agents are clustered (leader clustering,
radius ``RADIUS`` in feature space, clusters with fewer than ``MIN_SIZE`` detections dropped),
each (frame, agent) takes the majority identity of its detections, carried over frames where
the agent is unseen. Holders of objects follow. Only detection features are read (never the
tables' ``truth`` columns).
"""

from __future__ import annotations

import logging
from dataclasses import replace

import numpy as np

from kb.fusion import FusionResult

log = logging.getLogger(__name__)

__all__ = ["reidentify_agents"]

#: Feature distance joining a detection to a cluster: people's embeddings are unit vectors
#: about sqrt(2) apart, the detector adds noise of norm 0.15 (default preset).
RADIUS = 0.6
MIN_SIZE = 30


def _cluster(features: np.ndarray) -> np.ndarray:
    """(N,) cluster label of each (N, D) feature by leader clustering, -1 for small clusters."""
    centres: list[np.ndarray] = []
    sums: list[np.ndarray] = []
    counts: list[int] = []
    labels = np.empty(len(features), dtype=np.int64)
    for i, f in enumerate(features):
        if centres:
            d = np.linalg.norm(np.asarray(centres) - f, axis=1)
            c = int(d.argmin())
            if d[c] < RADIUS:
                sums[c] += f
                counts[c] += 1
                centres[c] = sums[c] / counts[c]
                labels[i] = c
                continue
        centres.append(f.copy())
        sums.append(f.copy())
        counts.append(1)
        labels[i] = len(centres) - 1
    big = np.flatnonzero(np.asarray(counts) >= MIN_SIZE)
    remap = np.full(len(counts), -1, dtype=np.int64)
    remap[big] = np.arange(len(big))
    return remap[labels]


def _identity_table(res: FusionResult, poses, n_frames: int) -> np.ndarray:  # type: ignore[no-untyped-def]
    """(T, J) identity of fusion agent j at each frame (-1 unknown), forward then back filled."""
    rows = res.assigned[res.assigned[:, 2] == 1]
    n_ag = int(res.agent.max()) + 1 if len(res.agent) else 0
    feats = []
    for v, table in enumerate(poses):
        r = rows[rows[:, 0] == v]
        feats.append(table.feature[np.searchsorted(table.frame, r[:, 1]) + r[:, 3]].astype(np.float64))
    rows = np.concatenate([rows[rows[:, 0] == v] for v in range(len(poses))])
    feat = np.concatenate(feats) if feats else np.zeros((0, 1))
    order = np.argsort(rows[:, 1], kind="stable")
    labels = _cluster(feat[order])
    rows = rows[order]
    n_id = int(labels.max()) + 1 if len(labels) else 0
    votes = np.zeros((n_frames, max(n_ag, 1), max(n_id, 1)), dtype=np.int64)
    ok = labels >= 0
    np.add.at(votes, (rows[ok, 1], rows[ok, 4], labels[ok]), 1)
    ident = np.where(votes.sum(axis=2) > 0, votes.argmax(axis=2), -1)
    for j in range(ident.shape[1]):
        col = ident[:, j]
        known = np.flatnonzero(col >= 0)
        if len(known) == 0:
            continue
        idx = np.maximum.accumulate(np.where(col >= 0, np.arange(n_frames), -1))
        col[:] = np.where(idx >= 0, col[np.maximum(idx, 0)], col[known[0]])
    return ident


def reidentify_agents(res: FusionResult, poses, n_frames: int) -> FusionResult:  # type: ignore[no-untyped-def]
    """``res`` with agent indices replaced by person identities (rows of unknown identity dropped)."""
    if len(res.agent) == 0:
        return res
    ident = _identity_table(res, poses, n_frames)
    a_id = ident[res.agent_frame, res.agent]
    keep = a_id >= 0
    held = res.holder > 0
    h_id = np.where(held, ident[res.frame, np.maximum(res.holder - 1, 0)], -1)
    holder = np.where(held & (h_id >= 0), h_id + 1, 0)
    asg = res.assigned.copy()
    ag_rows = asg[:, 2] == 1
    asg[ag_rows, 4] = ident[asg[ag_rows, 1], asg[ag_rows, 4]]
    asg = asg[~ag_rows | (asg[:, 4] >= 0)]
    log.info("re-identification: %d fusion agents -> %d people", ident.shape[1], int(ident.max()) + 1)
    return replace(res, agent_frame=res.agent_frame[keep], agent=a_id[keep],
                   agent_position=res.agent_position[keep], holder=holder, assigned=asg)  # fmt: skip
