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

__all__ = ["COLOURS", "ColourParams", "colour_masks", "colour_probabilities", "hsv_histogram", "weak_mask"]

COLOURS: tuple[str, ...] = ("red", "blue", "white", "black")

#: Reference BGR of each colour, lit and in shade (a cylinder shows both); Lab prototypes
#: are derived from these, and a pixel's distance to a colour is to its nearer prototype.
REFERENCE_BGR: dict[str, tuple[tuple[int, int, int], ...]] = {
    "red": ((40, 40, 200), (22, 20, 105)),
    "blue": ((180, 84, 30), (95, 45, 15)),
    "white": ((235, 235, 235), (150, 150, 150)),
    "black": ((30, 30, 30), (60, 58, 56)),
}


@dataclass(frozen=True, slots=True)
class ColourParams:
    """HSV ranges of the four cup colours and the Lab softmax temperature.

    ``red_hue`` is the half-width of the red band around H = 0 (it wraps);
    ``blue_hue`` the band [lo, hi]; chromatic classes need S >= ``sat_min`` and
    V >= ``val_min``; white needs S <= ``grey_sat`` and V in ``white_val`` (white
cups are shaded grey; brighter unsaturated areas are walls); black
    V <= ``black_val``. ``sigma`` (Lab units) sets how soft the probabilities are.
    The ``weak_*`` thresholds are the looser second level of a hysteresis: a cup
    found with the strict ones grows over connected pixels passing the weak ones
    (its shaded side and rim).
    """

    red_hue: int = 7
    blue_hue: tuple[int, int] = (100, 130)
    sat_min: int = 140
    val_min: int = 50
    grey_sat: int = 15
    white_val: tuple[int, int] = (110, 195)
    black_val: int = 45
    sigma: float = 18.0
    weak_sat: int = 80
    weak_grey_sat: int = 35
    weak_white_val: int = 85
    weak_black_val: int = 75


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
        "white": cv2.compare(sat, p.grey_sat, cv2.CMP_LE) & cv2.inRange(val, p.white_val[0], p.white_val[1]),
        "black": cv2.compare(val, p.black_val, cv2.CMP_LE),
    }


def weak_mask(hsv: np.ndarray, name: str, params: ColourParams) -> np.ndarray:
    """(h, w, 3) uint8 HSV crop -> (h, w) uint8 mask of colour ``name`` under the weak thresholds."""
    p = params
    if name == "white":
        return cv2.inRange(hsv, (0, 0, p.weak_white_val), (180, p.weak_grey_sat, 255))
    if name == "black":
        return cv2.inRange(hsv, (0, 0, 0), (180, 255, p.weak_black_val))
    if name == "red":
        low = cv2.inRange(hsv, (0, p.weak_sat, 25), (p.red_hue + 3, 255, 255))
        return low | cv2.inRange(hsv, (177 - p.red_hue, p.weak_sat, 25), (180, 255, 255))
    return cv2.inRange(hsv, (p.blue_hue[0] - 5, p.weak_sat - 20, 25), (p.blue_hue[1] + 5, 255, 255))


def _prototypes() -> np.ndarray:
    """(C, 2, 3) float32 Lab prototypes, lit then shaded, in :data:`COLOURS` order."""
    bgr = np.array([[REFERENCE_BGR[c] for c in COLOURS]], np.uint8).reshape(1, -1, 3)
    return cv2.cvtColor(bgr, cv2.COLOR_BGR2Lab).reshape(len(COLOURS), 2, 3).astype(np.float32)


_LAB_PROTOTYPES = _prototypes()
_LAB_WEIGHTS = np.array([0.5, 1.0, 1.0], np.float32)  # lightness counts half: shading varies it most
_PROTO_W = (_LAB_PROTOTYPES * _LAB_WEIGHTS).reshape(-1, 3)  # (C * 2, 3), colour-major
_PROTO_SQ = (_PROTO_W * _PROTO_W).sum(axis=1)[None, :]


def colour_probabilities(lab_pixels: np.ndarray, sigma: float) -> dict[str, float]:
    """(N, 3) uint8 Lab pixels of one detection -> probability per colour name.

    Each pixel gets a softmax over ``-d_c^2 / (2 sigma^2)`` with ``d_c`` the
    weighted Lab distance to the nearer prototype (lit or shaded) of colour
    ``c``; the detection's distribution is the mean over its pixels.
    """
    if len(lab_pixels) == 0:
        return {c: 1.0 / len(COLOURS) for c in COLOURS}
    x = lab_pixels.astype(np.float32) * _LAB_WEIGHTS
    # squared distances to the (C * 2) weighted prototypes as |x|^2 - 2 x.p + |p|^2 (one matrix product)
    d2 = (x * x).sum(axis=1, keepdims=True) - 2.0 * (x @ _PROTO_W.T) + _PROTO_SQ
    logits = d2.reshape(len(x), len(COLOURS), 2).min(axis=2) * np.float32(-0.5 / (sigma * sigma))
    probs = np.exp(logits - logits.max(axis=1, keepdims=True))
    mean = (probs / probs.sum(axis=1, keepdims=True)).mean(axis=0)
    return dict(zip(COLOURS, mean.tolist(), strict=True))


def hsv_histogram(hsv_roi: np.ndarray, mask_roi: np.ndarray, bins: tuple[int, int, int] = (8, 3, 3)) -> np.ndarray:
    """(h, w, 3) HSV crop and (h, w) uint8 mask -> (prod(bins),) float32 L2-normalised histogram."""
    hist = cv2.calcHist([hsv_roi], [0, 1, 2], mask_roi, list(bins), [0, 180, 0, 256, 0, 256]).ravel()
    norm = float(np.linalg.norm(hist))
    return (hist / norm if norm > 0 else hist).astype(np.float32)
