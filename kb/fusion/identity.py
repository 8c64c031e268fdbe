"""Identity by appearance: the gate on E_A and the re-identification of unseen entities.

The detectors' appearance features separate people (one embedding per person) and
objects of different looks (one embedding per colour and material) by far more than
their noise, so a pair whose appearance energy E_A (Eq. 14) exceeds a gate is not the
same entity: :func:`appearance_gate` forbids it. The summed energy alone cannot do this:
E_A of two different people (about 1.4) is far cheaper than a birth (``new_entity_cost``),
so without the gate the assignment hands one person's track to another.

:func:`reidentification_energy` prices an unmatched proposal against the entities that
are not seen this frame (people who left and come back, objects put down where no rule
of :mod:`kb.fusion.joint` looked for them): E_A within the gate plus a distance term,
solved as one assignment before any birth. :func:`fit_appearance_gate` learns the gate
on training detections.
"""

from __future__ import annotations

import logging

import numpy as np

from kb.errors import BeliefKBError
from kb.fusion.energies import appearance_energy

log = logging.getLogger(__name__)

__all__ = ["appearance_gate", "fit_appearance_gate", "reidentification_energy"]


def appearance_gate(feat: np.ndarray | None, feat_tilde: np.ndarray, gate: float) -> np.ndarray | None:
    """(N, M) bool: pairs whose E_A (Eq. 14, ``‖φ^e - φ^ẽ‖₂``) exceeds ``gate`` (forbidden).

    ``feat`` (N, D) are the entities' pooled features, ``feat_tilde`` (M, D) the proposals'.
    None when there is nothing to gate (no features, ``gate <= 0``, mismatched widths).

    >>> appearance_gate(np.eye(2), np.eye(2), 0.7).tolist()
    [[False, True], [True, False]]
    """
    if gate <= 0 or feat is None or feat_tilde.shape[1] == 0 or feat.shape[1] != feat_tilde.shape[1]:
        return None
    if len(feat) == 0 or len(feat_tilde) == 0:
        return np.zeros((len(feat), len(feat_tilde)), dtype=bool)
    return appearance_energy(feat, feat_tilde) > gate


def reidentification_energy(feat: np.ndarray | None, feat_tilde: np.ndarray, distance: np.ndarray,
                            gate: float, metres: float) -> np.ndarray:  # fmt: skip
    """(N, M) energy of re-identifying unseen entity n in unmatched proposal m.

    E_A (Eq. 14) of the pair plus ``distance / metres`` (the horizontal distance, metres,
    between the entity's last known position and the proposal, so that among look-alikes
    the nearest wins); ``inf`` where E_A exceeds ``gate`` or either side has no features
    (identity by appearance only: no features, no re-identification).
    """
    n, m = distance.shape
    if gate <= 0 or feat is None or feat_tilde.shape[1] == 0 or feat.shape[1] != feat_tilde.shape[1]:
        return np.full((n, m), np.inf)
    if n == 0 or m == 0:
        return np.zeros((n, m))
    e_a = appearance_energy(feat, feat_tilde)
    cost = e_a + distance / metres
    cost[(e_a > gate) | ~np.isfinite(distance)] = np.inf
    return cost


def fit_appearance_gate(features: np.ndarray, identity: np.ndarray, n_pairs: int = 50_000,
                        seed: int = 0) -> float:  # fmt: skip
    """Gate on E_A halfway between same-look and different-look detection pairs of training scenes.

    ``features`` (K, D) and ``identity`` (K,) int (the true look of each training detection,
    -1 = false positive, ignored). Random pairs (``n_pairs``, seeded) give the 99.9th
    percentile of same-identity distances and the 0.1th of different-identity ones; the gate
    is their midpoint. Raises :class:`kb.errors.BeliefKBError` when either kind of pair is missing.
    """
    keep = identity >= 0
    f, ident = np.asarray(features, np.float64)[keep], np.asarray(identity)[keep]
    if len(f) < 2 or f.shape[1] == 0:
        raise BeliefKBError(f"fit_appearance_gate: found {len(f)} detections with features; expected at least 2")
    rng = np.random.default_rng(seed)
    i, j = rng.integers(len(f), size=n_pairs), rng.integers(len(f), size=n_pairs)
    d = np.linalg.norm(f[i] - f[j], axis=1)
    same = ident[i] == ident[j]
    if same.sum() < 10 or (~same).sum() < 10:
        msg = (f"fit_appearance_gate: found {int(same.sum())} same-identity and {int((~same).sum())} "
               "different-identity pairs; expected at least 10 of each")  # fmt: skip
        raise BeliefKBError(msg)
    hi_same, lo_diff = np.percentile(d[same], 99.9), np.percentile(d[~same], 0.1)
    log.info("appearance gate: same-identity 99.9%% %.3f, different 0.1%% %.3f", hi_same, lo_diff)
    return float((hi_same + lo_diff) / 2)


def reidentify(feat: np.ndarray | None, pos: np.ndarray, candidates: np.ndarray, penalty: np.ndarray,
               feat_tilde: np.ndarray, world: np.ndarray, gate: float, metres: float,
               new_cost: float) -> tuple[np.ndarray, np.ndarray]:  # fmt: skip
    """Unmatched proposals that are unseen entities coming back: (entities (P,), proposals (P,)).

    ``candidates`` (C,) index the entities that may come back, ``penalty`` (C,) or (C, M)
    is added to their energy (``inf``: not this pair) (e.g. to prefer objects known to be carried over resting ones that went
    missing); ``feat_tilde`` (M, D) and ``world`` (M, 3) describe the unmatched proposals.
    One assignment of :func:`reidentification_energy` against ``new_cost`` (a birth);
    returned proposal indices are into the M unmatched proposals.
    """
    from kb.fusion.assignment import resolve_identities

    none = np.zeros(0, dtype=np.int64)
    if len(candidates) == 0 or len(world) == 0 or feat is None:
        return none, none
    d = np.linalg.norm(pos[candidates, None, :2] - world[None, :, :2], axis=2)
    pen = penalty[:, None] if penalty.ndim == 1 else penalty
    cost = reidentification_energy(feat[candidates], feat_tilde, d, gate, metres) + pen
    if not np.isfinite(cost).any():
        return none, none
    result = resolve_identities(cost, 0.0, new_cost)
    return candidates[result.pairs[:, 0]].astype(np.int64), result.pairs[:, 1].astype(np.int64)
