"""Material probabilities (plastic, paper, ceramic) of a cup from its pixels.

Seven statistics of the cup's pixels (:func:`material_features`) and a Gaussian
classifier with one model per detected colour (a black ceramic cup and a white
one shine differently): class means and one covariance shared by the three
materials (linear discriminant analysis), probabilities = softmax of
``-d^2 / (2 temperature)`` with ``d`` the Mahalanobis distance. Without a
covariance the model is a nearest-centroid softmax on scaled features. The model
shipped in ``material_fit.json`` was fitted on the simulator's renders of eight
tuning scenes (``bench/fit_material.py``); it means nothing for other imagery,
where :meth:`MaterialModel.uniform` (no information) or a refit is the honest choice.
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


def _percentiles(ordered: np.ndarray, qs: tuple[float, ...]) -> list[float]:
    """Percentiles (fractions ``qs``) of sorted values, linear interpolation as ``np.percentile``."""
    out = []
    n = len(ordered)
    for q in qs:
        pos = q * (n - 1)
        i = int(pos)
        j = min(i + 1, n - 1)
        out.append(float(ordered[i]) + (float(ordered[j]) - float(ordered[i])) * (pos - i))
    return out


def material_features(hsv_roi: np.ndarray, mask: np.ndarray) -> np.ndarray:
    """(h, w, 3) HSV crop and its (h, w) uint8 mask -> (7,) float32 features, all about 0..1.

    [highlight fraction, texture std of V, mean saturation, V range (90th - 10th
    percentile: glossy shading is strong, matte flat), saturation std (a paper
    sleeve band of another tone), box aspect h / w / 3 (a ceramic handle widens
    the box), taper: mask width in the top third over the bottom third / 2
    (paper cups widen upwards)].
    """
    bx, by, bw, bh = cv2.boundingRect(mask)
    if bw == 0:
        return np.zeros(N_FEATURES, np.float32)
    # the mask's box and a 1 px margin: the 3 x 3 blur of every mask pixel sees the same neighbours
    x0, y0 = max(0, bx - 1), max(0, by - 1)
    hsv_roi, mask = hsv_roi[y0:by + bh + 1, x0:bx + bw + 1], mask[y0:by + bh + 1, x0:bx + bw + 1]
    inside = mask > 0
    v = hsv_roi[:, :, 2].astype(np.float32)
    smooth = cv2.blur(v, (3, 3))
    sat = hsv_roi[:, :, 1][inside].astype(np.float32)
    vals = v[inside]
    highlight = float(np.mean((vals > 0.92 * max(vals.max(), 1.0)) & (sat < 60)))
    texture = float(np.std((v - smooth)[inside])) / 255.0
    lo, hi = _percentiles(np.sort(vals), (0.1, 0.9))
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
    """Per colour key an (M, F) array of class means and optionally an (F, F) shared
    precision matrix (inverse covariance of the scaled features); (F,) scales.

    Key ``"*"`` serves colours without their own model. No centroids at all means
    uniform probabilities; a key without a precision matrix is nearest-centroid.
    """

    centroids: dict[str, np.ndarray] = field(default_factory=dict)
    scales: np.ndarray = field(default_factory=lambda: np.ones(N_FEATURES, np.float32))
    temperature: float = 1.0
    source: str = "uniform"
    precision: dict[str, np.ndarray] = field(default_factory=dict)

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
                   np.asarray(data["scales"], np.float32), float(data["temperature"]), data["source"],
                   {k: np.asarray(v, np.float64) for k, v in data.get("precision", {}).items()})

    def to_json(self) -> str:
        def rows(a: np.ndarray) -> list[list[float]]:
            return [[round(float(x), 6) for x in row] for row in a]

        return json.dumps({"source": self.source, "temperature": self.temperature,
                           "scales": [round(float(v), 6) for v in self.scales],
                           "centroids": {k: rows(v) for k, v in sorted(self.centroids.items())},
                           "precision": {k: rows(v) for k, v in sorted(self.precision.items())}},
                          indent=1, sort_keys=True)

    @classmethod
    def fit(cls, features: np.ndarray, labels: list[str], colours: list[str] | None = None,
            temperature: float = 1.0, source: str = "fit", covariance: bool = True) -> MaterialModel:
        """Class means (and shared covariances) from (N, F) features of cups labelled with
        :data:`MATERIALS` names.

        With ``colours``, one model per colour (plus ``"*"`` over all).
        """
        labels_arr = np.asarray(labels)
        scales = features.std(axis=0) + 1e-6
        z = features / scales
        centroids, precision = {}, {}
        keys = [("*", np.ones(len(labels_arr), bool))]
        keys += [(c, np.asarray(colours) == c) for c in sorted(set(colours or []))]
        for key, rows in keys:
            means = np.stack([features[rows & (labels_arr == m)].mean(axis=0) if (rows & (labels_arr == m)).any()
                              else np.full(features.shape[1], np.inf) for m in MATERIALS])
            centroids[key] = means.astype(np.float32)
            if covariance:
                resid = [z[rows & (labels_arr == m)] - means[i] / scales for i, m in enumerate(MATERIALS)
                         if (rows & (labels_arr == m)).sum() > 1]
                if resid and sum(len(r) for r in resid) > 2 * features.shape[1]:
                    cov = np.cov(np.concatenate(resid).T) + 1e-6 * np.eye(features.shape[1])
                    precision[key] = np.linalg.inv(cov)
        return cls(centroids, scales.astype(np.float32), temperature, source, precision)

    def probabilities(self, hsv_roi: np.ndarray, mask: np.ndarray, colour: str = "*") -> dict[str, float]:
        """Probability per material for one cup crop."""
        return self.from_features(material_features(hsv_roi, mask), colour)

    def from_features(self, f: np.ndarray, colour: str = "*") -> dict[str, float]:
        """Probability per material for one (F,) feature vector of a cup of ``colour``."""
        key = colour if colour in self.centroids else "*"
        centroids = self.centroids.get(key)
        if centroids is None:
            return {m: 1.0 / len(MATERIALS) for m in MATERIALS}
        diff = ((centroids - f) / self.scales).astype(np.float64)
        finite = np.isfinite(diff).all(axis=1)
        diff[~finite] = 0.0
        precision = self.precision.get(key)
        d2 = (diff @ precision * diff).sum(axis=1) if precision is not None else (diff * diff).sum(axis=1)
        d2[~finite] = np.inf
        logits = np.where(np.isfinite(d2), -d2 / (2.0 * self.temperature), -np.inf)
        e = np.exp(logits - logits.max())
        e /= e.sum()
        return {m: float(p) for m, p in zip(MATERIALS, e, strict=True)}
