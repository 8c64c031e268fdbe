"""Material probabilities (plastic, paper, ceramic) of a cup from its pixels.

Seven statistics of the cup's pixels (:func:`material_features`) and a
nearest-centroid softmax, with one set of centroids per detected colour (a
black ceramic cup and a white one shine differently). The centroids shipped in
``material_fit.json`` were fitted on the simulator's renders of two tuning
scenes (``bench/fit_material.py``); they mean nothing for other imagery, where
:meth:`MaterialModel.uniform` (no information) or a refit is the honest choice.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from importlib import resources

import cv2
import numpy as np

__all__ = ["MATERIALS", "MaterialModel", "material_features"]

MATERIALS: tuple[str, ...] = ("plastic", "paper", "ceramic")
N_FEATURES = 7


def material_features(hsv_roi: np.ndarray, mask: np.ndarray) -> np.ndarray:
    """(h, w, 3) HSV crop and its (h, w) uint8 mask -> (7,) float32 features, all about 0..1.

    [highlight fraction, texture std of V, mean saturation, V range (90th - 10th
    percentile: glossy shading is strong, matte flat), saturation std (a paper
    sleeve band of another tone), box aspect h / w / 3 (a ceramic handle widens
    the box), taper: mask width in the top third over the bottom third / 2
    (paper cups widen upwards)].
    """
    inside = mask > 0
    if not inside.any():
        return np.zeros(N_FEATURES, np.float32)
    v = hsv_roi[:, :, 2].astype(np.float32)
    smooth = cv2.blur(v, (3, 3))
    sat = hsv_roi[:, :, 1][inside].astype(np.float32)
    vals = v[inside]
    highlight = float(np.mean((vals > 0.92 * max(vals.max(), 1.0)) & (sat < 60)))
    texture = float(np.std((v - smooth)[inside])) / 255.0
    lo, hi = np.percentile(vals, [10, 90])
    rows = np.flatnonzero(inside.any(axis=1))
    cols = np.flatnonzero(inside.any(axis=0))
    h, w = rows[-1] - rows[0] + 1, cols[-1] - cols[0] + 1
    third = max(1, h // 3)
    top = inside[rows[0]:rows[0] + third].sum(axis=1).mean()
    bottom = inside[rows[-1] - third + 1:rows[-1] + 1].sum(axis=1).mean()
    return np.array([highlight, texture, float(sat.mean()) / 255.0, float(hi - lo) / 255.0,
                     float(sat.std()) / 255.0, h / w / 3.0, float(top / max(bottom, 1.0)) / 2.0], np.float32)


@dataclass(frozen=True, slots=True)
class MaterialModel:
    """Nearest-centroid classifier: per colour key an (M, F) centroid array; (F,) scales.

    Key ``"*"`` serves colours without their own centroids. No centroids at all
    means uniform probabilities.
    """

    centroids: dict[str, np.ndarray] = field(default_factory=dict)
    scales: np.ndarray = field(default_factory=lambda: np.ones(N_FEATURES, np.float32))
    temperature: float = 1.0
    source: str = "uniform"

    @classmethod
    def uniform(cls) -> MaterialModel:
        """The uninformative model."""
        return cls()

    @classmethod
    def default(cls) -> MaterialModel:
        """The centroids shipped with beliefkb (fitted on simulator renders, see module docstring)."""
        text = resources.files("perception.detect").joinpath("material_fit.json").read_text(encoding="utf-8")
        return cls.from_json(text)

    @classmethod
    def from_json(cls, text: str) -> MaterialModel:
        data = json.loads(text)
        return cls({k: np.asarray(v, np.float32) for k, v in data["centroids"].items()},
                   np.asarray(data["scales"], np.float32), float(data["temperature"]), data["source"])

    def to_json(self) -> str:
        return json.dumps({"source": self.source, "temperature": self.temperature,
                           "scales": [round(float(v), 6) for v in self.scales],
                           "centroids": {k: [[round(float(x), 6) for x in row] for row in v]
                                         for k, v in sorted(self.centroids.items())}}, indent=1, sort_keys=True)

    @classmethod
    def fit(cls, features: np.ndarray, labels: list[str], colours: list[str] | None = None,
            temperature: float = 1.0, source: str = "fit") -> MaterialModel:
        """Centroids from (N, F) features of cups labelled with :data:`MATERIALS` names.

        With ``colours``, one centroid set per colour (plus ``"*"`` over all).
        """
        labels_arr = np.asarray(labels)
        scales = features.std(axis=0) + 1e-6

        def centroids(rows: np.ndarray) -> np.ndarray:
            return np.stack([features[rows & (labels_arr == m)].mean(axis=0) if (rows & (labels_arr == m)).any()
                             else np.full(features.shape[1], np.inf) for m in MATERIALS]).astype(np.float32)

        out = {"*": centroids(np.ones(len(labels_arr), bool))}
        for colour in sorted(set(colours or [])):
            out[colour] = centroids(np.asarray(colours) == colour)
        return cls(out, scales.astype(np.float32), temperature, source)

    def probabilities(self, hsv_roi: np.ndarray, mask: np.ndarray, colour: str = "*") -> dict[str, float]:
        """Probability per material for one cup crop."""
        return self.from_features(material_features(hsv_roi, mask), colour)

    def from_features(self, f: np.ndarray, colour: str = "*") -> dict[str, float]:
        """Probability per material for one (F,) feature vector of a cup of ``colour``."""
        centroids = self.centroids.get(colour, self.centroids.get("*"))
        if centroids is None:
            return {m: 1.0 / len(MATERIALS) for m in MATERIALS}
        d2 = (((centroids - f) / self.scales) ** 2).sum(axis=1)
        logits = np.where(np.isfinite(d2), -d2 / (2.0 * self.temperature), -np.inf)
        e = np.exp(logits - logits.max())
        e /= e.sum()
        return {m: float(p) for m, p in zip(MATERIALS, e, strict=True)}
