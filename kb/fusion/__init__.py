"""Fusion: the paper's energy terms, the MAP identity assignment and the joint parse graph.

- :mod:`kb.fusion.energies` — one function per energy term of Yuan et al., ICRA 2020;
- :mod:`kb.fusion.assignment` — padded Kuhn-Munkres with priced "missed" / "new" choices;
- :mod:`kb.fusion.config` — frozen weights, thresholds and prices;
- :mod:`kb.fusion.views`, :mod:`kb.fusion.batch` — proposals per view and stacked per frame,
  the camera rig;
- :mod:`kb.fusion.costs`, :mod:`kb.fusion.joint` — per-frame energies and the joint parse graph
  over time (held-by states); :mod:`kb.fusion.heldby`, :mod:`kb.fusion.duplicates` — its
  held-by and duplicate rules; :mod:`kb.fusion.identity` — the appearance gate and
  re-identification; :mod:`kb.fusion.states` — its runs of unchanged state;
- :mod:`kb.fusion.kalman`, :mod:`kb.fusion.motfile` — the single-view tracker's filter and
  MOTChallenge files (the tracker itself is :mod:`kb.tracking`).
"""

from __future__ import annotations

from kb.fusion.assignment import Assignment, resolve_identities, resolve_views
from kb.fusion.batch import CameraRig, ViewBatch, stack_views
from kb.fusion.config import EnergyWeights, FusionConfig, fit_transition_probabilities
from kb.fusion.joint import FusionResult, JointFusion
from kb.fusion.states import Place, StateRun, state_runs
from kb.fusion.views import ViewProposals, proposals_from_records

__all__ = [
    "Assignment",
    "CameraRig",
    "EnergyWeights",
    "FusionConfig",
    "FusionResult",
    "JointFusion",
    "Place",
    "StateRun",
    "ViewBatch",
    "ViewProposals",
    "fit_transition_probabilities",
    "proposals_from_records",
    "resolve_identities",
    "resolve_views",
    "stack_views",
    "state_runs",
]


def __dir__() -> list[str]:
    return list(__all__)
