"""Fitting the fusion's parameters on training scenes, and the ``params.json`` they live in.

:func:`fit_params` learns E_ST's transition probabilities from the true held-by
sequences of the training scenes (:func:`kb.fusion.config.fit_transition_probabilities`)
and the appearance gates of objects and agents from their training detections
(:func:`kb.fusion.identity.fit_appearance_gate`), then picks, by a small grid, the thresholds that matter most for held-by inference
(``take_after``: frames an object must stay missing at a hand before it is held;
``reach``: how near a person must be) by the score a caller supplies (Experiment 1
accuracy on the training scenes' queries, see ``queries/exp1.py``). Evaluation scenes
must never be passed here; the file records which scenes were used.

:func:`save_params` writes the parameters atomically (temp file + ``os.replace``);
:func:`load_params` reads them back into a :class:`kb.fusion.config.FusionConfig`.
"""

from __future__ import annotations

import json
import logging
import os
import tempfile
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

from kb.errors import BeliefKBError
from kb.fusion.config import FusionConfig, fit_transition_probabilities
from kb.fusion.identity import fit_appearance_gate

log = logging.getLogger(__name__)

__all__ = ["GRID", "Appearance", "FitResult", "fit_params", "load_params", "save_params"]

#: The thresholds searched by :func:`fit_params` (``take_after`` frames, ``reach`` metres).
GRID: tuple[tuple[int, float], ...] = ((8, 0.8), (15, 0.8), (25, 0.8), (15, 0.6), (15, 1.0))
#: FusionConfig fields stored in params.json (scalars) besides ``transition``.
FIELDS = (
    "take_after",
    "reach",
    "new_entity_cost",
    "missed_cost",
    "gate",
    "birth_score",
    "confirm_hits",
    "appearance_gate",
    "agent_appearance_gate",
)


@dataclass(frozen=True, slots=True)
class Appearance:
    """Training detections for the appearance gates: (K, D) features and (K,) int identities each."""

    object_feature: np.ndarray
    object_identity: np.ndarray
    agent_feature: np.ndarray
    agent_identity: np.ndarray


@dataclass(frozen=True, slots=True)
class FitResult:
    """Fitted configuration, the training scenes used and the score of every grid point."""

    config: FusionConfig
    train: tuple[str, ...]
    grid: tuple[tuple[int, float, float], ...]


def fit_params(held_by: Iterable[np.ndarray], evaluate: Callable[[FusionConfig], float],
               train: Sequence[str], grid: Sequence[tuple[int, float]] = GRID,
               base: FusionConfig | None = None,
               appearance: Appearance | None = None) -> FitResult:  # fmt: skip
    """Fit E_ST on ``held_by`` ((T, O) int, -1 = free, one per training scene), then the grid.

    ``appearance`` (optional) gives the training detections' features and true identities
    (objects: their look; agents: the person) from which the appearance gates are fitted
    before the grid. ``evaluate(config)`` scores a configuration on the training scenes
    (higher is better); the best grid point is kept (ties: the earlier point).
    """
    seqs = [col + 1 for hb in held_by for col in np.asarray(hb).T]
    if not seqs:
        raise BeliefKBError("fit: no training scenes given; expected at least one scene")
    cfg = replace(base or FusionConfig(), transition=fit_transition_probabilities(seqs))
    if appearance is not None:
        cfg = replace(cfg, appearance_gate=fit_appearance_gate(appearance.object_feature, appearance.object_identity),
                      agent_appearance_gate=fit_appearance_gate(appearance.agent_feature, appearance.agent_identity))  # fmt: skip
        log.info("fit: appearance gates objects %.3f, agents %.3f", cfg.appearance_gate, cfg.agent_appearance_gate)
    scores = []
    for take_after, reach in grid:
        s = float(evaluate(replace(cfg, take_after=int(take_after), reach=float(reach))))
        log.info("fit: take_after %d, reach %.2f -> %.4f", take_after, reach, s)
        scores.append((int(take_after), float(reach), s))
    best = max(range(len(scores)), key=lambda i: (scores[i][2], -i)) if scores else None
    if best is not None:
        cfg = replace(cfg, take_after=scores[best][0], reach=scores[best][1])
    return FitResult(config=cfg, train=tuple(train), grid=tuple(scores))


def save_params(path: str | Path, fit: FitResult) -> None:
    """Write ``fit`` as JSON to ``path`` atomically."""
    cfg = fit.config
    data = {f: getattr(cfg, f) for f in FIELDS}
    data["transition"] = np.asarray(cfg.transition).tolist()
    data["train"] = list(fit.train)
    data["grid"] = [{"take_after": a, "reach": r, "score": s} for a, r, s in fit.grid]
    target = Path(path)
    fd, tmp = tempfile.mkstemp(
        dir=target.parent if str(target.parent) else ".", prefix=f".{target.name}."
    )
    with os.fdopen(fd, "w", encoding="utf-8") as handle:
        json.dump(data, handle, indent=1, sort_keys=True)
    os.replace(tmp, target)


def load_params(path: str | Path, base: FusionConfig | None = None) -> FusionConfig:
    """A :class:`FusionConfig` with the fields of a params.json written by :func:`save_params`."""
    try:
        data = json.loads(Path(path).read_text(encoding="utf-8"))
    except (OSError, json.JSONDecodeError) as err:
        raise BeliefKBError(f"{path}: cannot read fusion parameters ({err}); expected a params.json "
                            "written by `beliefkb fit`") from err  # fmt: skip
    if not isinstance(data, dict):
        raise BeliefKBError(f"{path}: found {type(data).__name__}, expected a JSON object")
    cfg = base or FusionConfig()
    kwargs: dict[str, object] = {}
    for f in FIELDS:
        if f in data:
            kind = type(getattr(cfg, f))
            kwargs[f] = kind(data[f])
    if "transition" in data:
        p = np.asarray(data["transition"], dtype=np.float64)
        if p.shape != (2, 2) or not np.all(np.isfinite(p)) or np.any(p < 0):
            raise BeliefKBError(
                f"{path}: transition: found {p.tolist()}, expected 2x2 probabilities"
            )
        kwargs["transition"] = p
    return replace(cfg, **kwargs)  # type: ignore[arg-type]
