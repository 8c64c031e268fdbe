"""Colour segmentation and colour appearance of the built-in detector.

Masks are cut in HSV (OpenCV scale: H 0..180, S and V 0..255), a perceptual
space in which hue is stable under the shading of a cylinder and moderate
lighting changes; colour *probabilities* of a detection are computed in CIE Lab
(OpenCV 8-bit scale), where Euclidean distance approximates perceived
difference. The appearance feature is a hue-saturation-value histogram.

Colour names and their order follow the simulator vocabulary
(``perception.sim.world.COLOURS``): red, blue, white, black.
"""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np

__all__ = ["COLOURS", "ColourParams", "colour_masks", "colour_probabilities", "hsv_histogram"]

COLOURS: tuple[str, ...] = ("red", "blue", "white", "black")

#: Reference BGR of each colour; Lab prototypes are derived from these.
REFERENCE_BGR: dict[str, tuple[int, int, int]] = {
    "red": (40, 40, 200), "blue": (190, 80, 30), "white": (235, 235, 235), "black": (30, 30, 30),
}


@dataclass(frozen=True, slots=True)
class ColourParams:
    """HSV ranges of the four cup colours and the Lab softmax temperature.

    ``red_hue`` is the half-width of the red band around H = 0 (it wraps);
    ``blue_hue`` the band [lo, hi]; chromatic classes need S >= ``sat_min`` and
    V >= ``val_min``; white needs S <= ``grey_sat`` and V >= ``white_val``; black
    V <= ``black_val``. ``sigma`` (Lab units) sets how soft the probabilities are.
    """

    red_hue: int = 7
    blue_hue: tuple[int, int] = (100, 130)
    sat_min: int = 140
    val_min: int = 50
    grey_sat: int = 40
    white_val: int = 200
    black_val: int = 45
    sigma: float = 18.0


def colour_masks(hsv: np.ndarray, params: ColourParams) -> dict[str, np.ndarray]:
    """(H, W, 3) uint8 HSV -> one (H, W) uint8 0/255 mask per colour name.

    Thresholds are applied per channel (single-channel operations are several
    times faster than a three-channel ``inRange``) and combined.
    """
    p = params
    hue, sat, val = cv2.split(hsv)
    bright = cv2.compare(val, p.val_min, cv2.CMP_GE)
    red_hue = cv2.compare(hue, p.red_hue, cv2.CMP_LE) | cv2.compare(hue, 180 - p.red_hue, cv2.CMP_GE)
    blue_hue = cv2.inRange(hue, p.blue_hue[0], p.blue_hue[1])
    return {
        "red": red_hue & cv2.compare(sat, p.sat_min, cv2.CMP_GE) & bright,
        "blue": blue_hue & cv2.compare(sat, p.sat_min - 40, cv2.CMP_GE) & bright,
        "white": cv2.compare(sat, p.grey_sat, cv2.CMP_LE) & cv2.compare(val, p.white_val, cv2.CMP_GE),
        "black": cv2.compare(val, p.black_val, cv2.CMP_LE),
    }


def _prototypes() -> np.ndarray:
    bgr = np.array([[REFERENCE_BGR[c] for c in COLOURS]], np.uint8)
    return cv2.cvtColor(bgr, cv2.COLOR_BGR2Lab)[0].astype(np.float32)


_LAB_PROTOTYPES = _prototypes()
_LAB_WEIGHTS = np.array([0.5, 1.0, 1.0], np.float32)  # lightness counts half: shading varies it most


def colour_probabilities(lab_pixels: np.ndarray, sigma: float) -> dict[str, float]:
    """(N, 3) uint8 Lab pixels of one detection -> probability per colour name.

    Each pixel gets a softmax over ``-d_c^2 / (2 sigma^2)`` with ``d_c`` the
    weighted Lab distance to prototype ``c``; the detection's distribution is
    the mean over its pixels.
    """
    if len(lab_pixels) == 0:
        return {c: 1.0 / len(COLOURS) for c in COLOURS}
    diff = (lab_pixels.astype(np.float32)[:, None, :] - _LAB_PROTOTYPES[None]) * _LAB_WEIGHTS
    logits = (diff * diff).sum(axis=2) * np.float32(-0.5 / (sigma * sigma))
    probs = np.exp(logits - logits.max(axis=1, keepdims=True))
    mean = (probs / probs.sum(axis=1, keepdims=True)).mean(axis=0)
    return {c: float(p) for c, p in zip(COLOURS, mean, strict=True)}


def hsv_histogram(hsv_roi: np.ndarray, mask_roi: np.ndarray, bins: tuple[int, int, int] = (8, 3, 3)) -> np.ndarray:
    """(h, w, 3) HSV crop and (h, w) uint8 mask -> (prod(bins),) float32 L2-normalised histogram."""
    hist = cv2.calcHist([hsv_roi], [0, 1, 2], mask_roi, list(bins), [0, 180, 0, 256, 0, 256]).ravel()
    norm = float(np.linalg.norm(hist))
    return (hist / norm if norm > 0 else hist).astype(np.float32)
