"""Material probabilities (plastic, paper, ceramic) of a cup from its pixels.

Three statistics of the cup's pixels, all in HSV: the fraction of specular
highlights (bright, unsaturated pixels: glazed ceramic and glossy plastic shine),
the texture energy (standard deviation of V after removing the smooth shading:
paper is fibrous), and the mean saturation. A nearest-centroid model with a
softmax turns them into probabilities. Without fitted centroids the model is
uninformative (uniform probabilities): :meth:`MaterialModel.fit` learns the
centroids from labelled cups.
"""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np

__all__ = ["MATERIALS", "MaterialModel", "material_features"]

MATERIALS: tuple[str, ...] = ("plastic", "paper", "ceramic")


def material_features(hsv_roi: np.ndarray, mask: np.ndarray) -> np.ndarray:
    """(h, w, 3) HSV crop and its (h, w) uint8 mask -> (3,) float32 features.

    [highlight fraction, texture std of V (0..1), mean saturation (0..1)].
    """
    inside = mask > 0
    if not inside.any():
        return np.zeros(3, np.float32)
    v = hsv_roi[:, :, 2].astype(np.float32)
    smooth = cv2.blur(v, (3, 3))
    sat = hsv_roi[:, :, 1][inside].astype(np.float32)
    vals = v[inside]
    highlight = float(np.mean((vals > 0.92 * max(vals.max(), 1.0)) & (sat < 60)))
    texture = float(np.std((v - smooth)[inside])) / 255.0
    return np.array([highlight, texture, float(sat.mean()) / 255.0], np.float32)


@dataclass(frozen=True, slots=True)
class MaterialModel:
    """Nearest-centroid material classifier: (M, 3) centroids, (3,) feature scales, temperature."""

    centroids: np.ndarray | None
    scales: np.ndarray
    temperature: float = 1.0

    @classmethod
    def default(cls) -> MaterialModel:
        """The uninformative model (uniform probabilities)."""
        return cls(None, np.ones(3, np.float32))

    @classmethod
    def fit(cls, features: np.ndarray, labels: list[str], temperature: float = 1.0) -> MaterialModel:
        """Centroids from (N, 3) features of cups labelled with :data:`MATERIALS` names."""
        labels_arr = np.asarray(labels)
        scales = features.std(axis=0) + 1e-6
        centroids = np.stack([features[labels_arr == m].mean(axis=0) if (labels_arr == m).any()
                              else np.full(3, np.inf) for m in MATERIALS])
        return cls(centroids.astype(np.float32), scales.astype(np.float32), temperature)

    def probabilities(self, hsv_roi: np.ndarray, mask: np.ndarray) -> dict[str, float]:
        """Probability per material for one cup crop."""
        if self.centroids is None:
            return {m: 1.0 / len(MATERIALS) for m in MATERIALS}
        f = material_features(hsv_roi, mask)
        d2 = (((self.centroids - f) / self.scales) ** 2).sum(axis=1)
        logits = -d2 / (2.0 * self.temperature)
        logits = np.where(np.isfinite(logits), logits, -np.inf)
        e = np.exp(logits - logits.max())
        e /= e.sum()
        return {m: float(p) for m, p in zip(MATERIALS, e, strict=True)}
