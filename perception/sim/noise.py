"""Detector noise model: configurable parameters and the named presets.

A :class:`NoiseModel` says how a simulated detector departs from ground truth:
missed detections (likelier for small and partly occluded boxes), false positives,
box jitter proportional to box size, detection scores, attribute confusion (row-
stochastic matrices over :data:`COLOURS` and :data:`MATERIALS`; for objects with a mutable
``content``, a 2 x 2 confusion over :data:`CONTENTS`, an assumed state classifier, see
``docs/simulator.md``), appearance features
(an identity embedding per person, one per appearance class of objects, so look-alike
cups share theirs, plus per-frame noise) and keypoint jitter. The generator itself is
in :mod:`perception.sim.detect`.

Presets: ``clean`` (every visible thing detected exactly: for debugging), ``default``
(calibrated, see ``docs/simulator.md``), ``hard`` (twice the default's difficulty),
``bursty`` (errors correlated over time: an object is missed for runs of frames and its box
offset persists; calibrated to the same single-view difficulty as ``default``).
"""

from __future__ import annotations

import logging
from dataclasses import dataclass, replace

import numpy as np

from kb.errors import ScenarioError, did_you_mean

log = logging.getLogger(__name__)

__all__ = ["PRESETS", "NoiseModel", "preset"]


def _confusion(n: int, accuracy: float, pairs: tuple[tuple[int, int, float], ...]) -> tuple[tuple[float, ...], ...]:
    """Row-stochastic n x n matrix: ``accuracy`` on the diagonal, the rest spread evenly,
    except extra weight ``w`` moved onto each listed (true, confused) pair."""
    m = np.full((n, n), (1.0 - accuracy) / (n - 1))
    np.fill_diagonal(m, accuracy)
    for i, j, w in pairs:
        take = min(w, 1.0 - accuracy)
        m[i] -= take / (n - 1) * (np.arange(n) != i)
        m[i, j] += take
    m = np.clip(m, 0.0, None)
    m /= m.sum(1, keepdims=True)
    return tuple(tuple(float(v) for v in row) for row in m)


@dataclass(frozen=True, slots=True)
class NoiseModel:
    """Parameters of the simulated detector (pixels are of the 640x480 image).

    Detection probability of a visible object with box height ``h`` px and visible
    fraction ``v``: ``(1 - miss_base) * sigmoid((h - size_mid) / size_scale) *
    clip((v - vis_min) / (1 - vis_min), 0, 1) ** vis_power``. People use the
    ``person_*`` values in place of ``miss_base`` and ``size_mid``.
    """

    miss_base: float = 0.004
    size_mid: float = 6.0
    size_scale: float = 1.5
    vis_min: float = 0.05
    vis_power: float = 0.5
    person_miss_base: float = 0.01
    person_size_mid: float = 40.0
    fp_rate: float = 0.3  # false positives per frame and view (Poisson mean)
    jitter_centre: float = 0.05  # sigma of the centre offset, fraction of box size
    jitter_scale: float = 0.06  # sigma of log box size
    score_mean: float = 0.85
    score_sigma: float = 0.07
    score_threshold: float = 0.2  # the paper keeps RetinaNet boxes scoring above 0.2
    fp_score: tuple[float, float] = (0.2, 0.5)
    colour_confusion: tuple[tuple[float, ...], ...] = _confusion(4, 0.93, ((3, 1, 0.04), (1, 3, 0.04), (2, 0, 0.01)))
    material_confusion: tuple[tuple[float, ...], ...] = _confusion(3, 0.88, ((0, 2, 0.05), (2, 0, 0.05)))
    attr_confidence: tuple[float, float] = (0.55, 0.95)
    #: Assumed state classifier (full / empty) on detections of objects with a ``content``.
    content_confusion: tuple[tuple[float, ...], ...] = _confusion(2, 0.85, ())
    feature_dim: int = 32
    feature_noise: float = 0.15  # L2 norm of the per-frame noise added to the unit embedding
    keypoint_sigma: float = 0.015  # fraction of the person box height
    burst_fraction: float = 0.0  # share of frames an object spends in a "bad spell" (0: independent misses)
    burst_length: float = 20.0  # mean length of a bad spell, frames
    burst_miss: float = 0.9  # extra miss probability during a bad spell
    jitter_persistence: float = 0.0  # share of the jitter variance that persists over frames
    jitter_corr: float = 0.97  # frame-to-frame correlation of the persistent jitter
    clean: bool = False

    def scaled(self, k: float) -> NoiseModel:
        """The same model with every error rate and spread multiplied by ``k``."""
        return replace(
            self,
            miss_base=min(self.miss_base * k, 0.9),
            person_miss_base=min(self.person_miss_base * k, 0.9),
            size_mid=self.size_mid * k,
            fp_rate=self.fp_rate * k,
            jitter_centre=self.jitter_centre * k,
            jitter_scale=self.jitter_scale * k,
            feature_noise=self.feature_noise * k,
            keypoint_sigma=self.keypoint_sigma * k,
        )

    def check(self, where: str = "noise model") -> None:
        """Raise ScenarioError for out-of-range parameters."""
        for name in ("miss_base", "person_miss_base", "vis_min", "score_threshold", "burst_fraction", "burst_miss",
                     "jitter_persistence", "jitter_corr"):
            v = getattr(self, name)
            if not 0.0 <= v < 1.0:
                msg = f"{where}: {name}={v}; expected a value in [0, 1)"
                raise ScenarioError(msg)
        for name, mat, n in (("colour_confusion", self.colour_confusion, 4),
                             ("material_confusion", self.material_confusion, 3),
                             ("content_confusion", self.content_confusion, 2)):
            m = np.asarray(mat)
            if m.shape != (n, n) or np.any(m < 0) or not np.allclose(m.sum(1), 1.0):
                msg = f"{where}: {name} must be a {n}x{n} row-stochastic matrix, found shape {m.shape}"
                raise ScenarioError(msg)


#: Calibration factor of the default preset (``docs/simulator.md``, "Calibration").
DEFAULT_SCALE = 1.01

#: Shape and calibration factor of the ``bursty`` preset.
BURSTY_BASE = NoiseModel(burst_fraction=0.008, burst_length=25.0, burst_miss=0.9, jitter_persistence=0.6)
BURSTY_SCALE = 0.27

PRESETS: dict[str, NoiseModel] = {
    "clean": NoiseModel(miss_base=0.0, size_mid=-1e9, vis_min=0.0, vis_power=0.0, person_miss_base=0.0,
                        person_size_mid=-1e9, fp_rate=0.0, jitter_centre=0.0, jitter_scale=0.0,
                        score_sigma=0.0, colour_confusion=_confusion(4, 1.0, ()),
                        material_confusion=_confusion(3, 1.0, ()), content_confusion=_confusion(2, 1.0, ()),
                        attr_confidence=(1.0, 1.0),
                        feature_noise=0.0, keypoint_sigma=0.0, clean=True),
    "default": NoiseModel().scaled(DEFAULT_SCALE),
    "hard": NoiseModel().scaled(2.0 * DEFAULT_SCALE),
    "bursty": BURSTY_BASE.scaled(BURSTY_SCALE),
}


def preset(name: str) -> NoiseModel:
    """A named preset (``clean``, ``default``, ``hard``)."""
    if name not in PRESETS:
        raise ScenarioError(did_you_mean(name, list(PRESETS), "noise preset"))
    return PRESETS[name]
