"""Fusion: the paper's energy terms and the MAP identity assignment (Kuhn-Munkres).

- :mod:`kb.fusion.energies` — one function per energy term of Yuan et al., ICRA 2020;
- :mod:`kb.fusion.assignment` — padded assignment with priced "missed" / "new" choices;
- :mod:`kb.fusion.config` — frozen weights, thresholds and prices.
"""

from __future__ import annotations

from kb.fusion.assignment import Assignment, resolve_identities
from kb.fusion.config import EnergyWeights, FusionConfig, fit_transition_probabilities

__all__ = [
    "Assignment",
    "EnergyWeights",
    "FusionConfig",
    "fit_transition_probabilities",
    "resolve_identities",
]


def __dir__() -> list[str]:
    return list(__all__)
