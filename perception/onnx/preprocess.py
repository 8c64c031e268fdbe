"""Image -> model tensor: resize or letterbox, channel order, mean/std, NCHW float32.

Also the top-down crop used by pose, re-id and attribute models: an affine warp
of a (padded, aspect-fixed) person box to the model input, and its inverse.

Every forward mapping returns the transform needed to bring model-space
coordinates back to the original image, so decoding never guesses.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass

import cv2
import numpy as np

from perception.onnx.config import InputSpec

log = logging.getLogger(__name__)

__all__ = ["Letterbox", "box_affine", "crop_to_tensor", "image_to_tensor", "normalise", "stretch_affine",
           "unmap_points"]


@dataclass(frozen=True, slots=True)
class Letterbox:
    """Scale and padding from the original image to model input pixels.

    Model coordinate ``u = x * scale_x + pad_x`` (likewise y); for a letterbox
    ``scale_x == scale_y``.
    """

    scale_x: float
    scale_y: float
    pad_x: float
    pad_y: float

    def unmap_boxes(self, boxes: np.ndarray, width: int, height: int) -> np.ndarray:
        """(N, 4) xyxy model pixels -> (N, 4) xyxy original pixels, clipped to the image."""
        out = np.empty_like(boxes, dtype=np.float32)
        out[:, [0, 2]] = (boxes[:, [0, 2]] - self.pad_x) / self.scale_x
        out[:, [1, 3]] = (boxes[:, [1, 3]] - self.pad_y) / self.scale_y
        out[:, [0, 2]] = np.clip(out[:, [0, 2]], 0, width)
        out[:, [1, 3]] = np.clip(out[:, [1, 3]], 0, height)
        return out


def normalise(image: np.ndarray, spec: InputSpec) -> np.ndarray:
    """(H, W, 3) uint8 BGR -> (3, H, W) float32 ``(pixel - mean) / std`` in model order."""
    pixels = image[:, :, ::-1] if spec.channel_order == "rgb" else image
    mean = np.asarray(spec.mean, np.float32)
    inv_std = 1.0 / np.asarray(spec.std, np.float32)
    out = (pixels.astype(np.float32) - mean) * inv_std
    return np.ascontiguousarray(out.transpose(2, 0, 1))


def image_to_tensor(image: np.ndarray, spec: InputSpec) -> tuple[np.ndarray, Letterbox]:
    """(H, W, 3) uint8 BGR frame -> ((1, 3, h, w) float32 tensor, its :class:`Letterbox`).

    ``stretch`` resizes each axis independently; ``letterbox`` scales by
    ``min(h / H, w / W)`` and pads with ``spec.pad_value``, the image centred
    (padding split as ``round(pad / 2 - 0.1)`` on the top/left, Ultralytics'
    rule) or at the top-left corner (YOLOX).
    """
    height, width = image.shape[:2]
    out_h, out_w = spec.size
    if spec.resize == "stretch":
        resized = cv2.resize(image, (out_w, out_h), interpolation=cv2.INTER_LINEAR)
        box = Letterbox(out_w / width, out_h / height, 0.0, 0.0)
        return normalise(resized, spec)[None], box
    scale = min(out_h / height, out_w / width)
    new_w, new_h = round(width * scale), round(height * scale)
    resized = image if (new_w, new_h) == (width, height) else cv2.resize(
        image, (new_w, new_h), interpolation=cv2.INTER_LINEAR)
    if spec.align == "center":
        left, top = round((out_w - new_w) / 2 - 0.1), round((out_h - new_h) / 2 - 0.1)
    else:
        left, top = 0, 0
    canvas = np.full((out_h, out_w, 3), spec.pad_value, np.uint8)
    canvas[top:top + new_h, left:left + new_w] = resized
    box = Letterbox(new_w / width, new_h / height, float(left), float(top))
    return normalise(canvas, spec)[None], box


def box_affine(box: tuple[float, float, float, float], size: tuple[int, int], padding: float) -> np.ndarray:
    """(2, 3) affine matrix taking a padded, aspect-fixed box to a ``size`` = (h, w) crop.

    The box ``(x, y, w, h)`` is enlarged about its centre to the model's aspect
    ratio (the short side grows), then by ``padding`` (1.25 in MMPose and
    AlphaPose top-down), and mapped so that its centre lands at the crop centre.
    """
    x, y, w, h = box
    out_h, out_w = size
    cx, cy = x + w / 2.0, y + h / 2.0
    aspect = out_w / out_h
    w, h = max(w, 1e-3), max(h, 1e-3)
    if w > aspect * h:
        h = w / aspect
    else:
        w = h * aspect
    scale = out_w / (w * padding)
    return np.array([[scale, 0.0, out_w / 2.0 - scale * cx],
                     [0.0, scale, out_h / 2.0 - scale * cy]], np.float64)


def stretch_affine(box: tuple[float, float, float, float], size: tuple[int, int]) -> np.ndarray:
    """(2, 3) affine matrix taking the box ``(x, y, w, h)`` onto the whole ``size`` crop.

    Each axis is scaled independently (the usual re-id / classifier crop).
    """
    x, y, w, h = box
    out_h, out_w = size
    sx, sy = out_w / max(w, 1e-3), out_h / max(h, 1e-3)
    return np.array([[sx, 0.0, -sx * x], [0.0, sy, -sy * y]], np.float64)


def unmap_points(points: np.ndarray, matrix: np.ndarray) -> np.ndarray:
    """(K, 2) crop pixels -> (K, 2) image pixels, inverting a :func:`box_affine` matrix."""
    inverse = cv2.invertAffineTransform(matrix)
    return points @ inverse[:, :2].T + inverse[:, 2]


def crop_to_tensor(image: np.ndarray, matrix: np.ndarray, spec: InputSpec) -> np.ndarray:
    """Warp a BGR frame by ``matrix`` to ``spec.size``; return the (3, h, w) float32 tensor.

    Pixels outside the frame take ``spec.pad_value``.
    """
    out_h, out_w = spec.size
    crop = cv2.warpAffine(image, matrix, (out_w, out_h), flags=cv2.INTER_LINEAR,
                          borderMode=cv2.BORDER_CONSTANT, borderValue=(spec.pad_value,) * 3)
    return normalise(crop, spec)
