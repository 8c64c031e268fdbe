"""Background model of one fixed camera: a Lab reference image and a foreground mask.

The reference is either a given empty-scene frame ("clean plate") or the
per-pixel median of frames sampled across the video, which removes anything
that moves (people, carried cups). Foreground is a weighted Lab distance above a
threshold after a global lightness gain correction (lighting variation), cleaned
by a morphological opening and closing. Work is done at ``scale`` of full size.
"""

from __future__ import annotations

import logging
from collections.abc import Sequence
from dataclasses import dataclass

import cv2
import numpy as np

from kb.errors import PerceptionInputError

log = logging.getLogger(__name__)

__all__ = ["BackgroundModel", "BackgroundParams"]


@dataclass(frozen=True, slots=True)
class BackgroundParams:
    """Scale of the foreground computation, Lab threshold, lightness weight, kernel sizes (px)."""

    scale: float = 0.5
    threshold: float = 22.0
    lightness_weight: float = 0.5
    open_px: int = 3
    close_px: int = 7


def _median_u8(lab: np.ndarray) -> float:
    """Median of channel 0 of an (h, w, 3) uint8 image, as ``np.median`` gives it, from a histogram."""
    hist = cv2.calcHist([lab], [0], None, [256], [0, 256]).ravel()
    cum = np.cumsum(hist)
    n = int(cum[-1])
    lo = int(np.searchsorted(cum, (n - 1) // 2 + 1))  # value of the sorted element (n - 1) // 2
    hi = int(np.searchsorted(cum, n // 2 + 1))  # and of element n // 2
    return (lo + hi) / 2.0


class BackgroundModel:
    """Reference Lab image at ``params.scale`` and the foreground test against it.

    ``is_plate`` says the reference is an empty-scene frame (no people, no
    objects), which lets the detector reject cup candidates that the empty scene
    already shows; a median of video frames keeps resting cups, so it is not a plate.
    """

    def __init__(self, reference_bgr: np.ndarray, params: BackgroundParams | None = None,
                 is_plate: bool = False) -> None:
        self.params = params or BackgroundParams()
        self.is_plate = is_plate  # an empty-scene frame: no cups in it either
        self.full_shape = reference_bgr.shape[:2]
        small = self._shrink(reference_bgr)
        self.lab = cv2.cvtColor(small, cv2.COLOR_BGR2Lab)
        self._lightness = _median_u8(self.lab) or 1.0
        p = self.params
        self._weights = np.array([[p.lightness_weight, 1.0, 1.0]], np.float32)
        self._open = cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (p.open_px, p.open_px))
        self._close = cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (p.close_px, p.close_px))

    @classmethod
    def from_frames(cls, frames: Sequence[np.ndarray], params: BackgroundParams | None = None) -> BackgroundModel:
        """Median of the given (H, W, 3) uint8 BGR frames (sample them across the video)."""
        if not frames:
            raise PerceptionInputError("background model: no frames given; expected at least one frame per view")
        shapes = {f.shape for f in frames}
        if len(shapes) != 1:
            raise PerceptionInputError(f"background model: frames of different shapes {sorted(shapes)}; "
                                       "expected one size per view")
        return cls(np.median(np.stack(frames), axis=0).astype(np.uint8), params)

    def _shrink(self, image: np.ndarray) -> np.ndarray:
        s = self.params.scale
        if s == 1.0:
            return image
        return cv2.resize(image, None, fx=s, fy=s, interpolation=cv2.INTER_AREA)

    def foreground(self, image: np.ndarray) -> np.ndarray:
        """(H, W, 3) uint8 BGR frame -> (h, w) uint8 0/255 mask at ``params.scale``."""
        if image.shape[:2] != self.full_shape:
            raise PerceptionInputError(f"background model: frame {image.shape[1]}x{image.shape[0]}; expected "
                                       f"{self.full_shape[1]}x{self.full_shape[0]} like the background")
        lab = cv2.cvtColor(self._shrink(image), cv2.COLOR_BGR2Lab)
        gain = self._lightness / (_median_u8(lab) or 1.0)
        if abs(gain - 1.0) > 0.02:
            lab = lab.copy()
            lab[:, :, 0] = cv2.convertScaleAbs(lab[:, :, 0], alpha=gain)
        diff = cv2.absdiff(lab, self.lab)
        dist = cv2.transform(diff, self._weights)  # weighted L1 distance, one channel
        mask = cv2.compare(dist, self.params.threshold, cv2.CMP_GT)
        mask = cv2.morphologyEx(mask, cv2.MORPH_OPEN, self._open)
        return cv2.morphologyEx(mask, cv2.MORPH_CLOSE, self._close)
