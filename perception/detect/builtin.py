"""The built-in OpenCV detector: cups by colour segmentation, people by background subtraction.

Per frame and view (a fixed camera):

1. **Cups.** The frame is converted to HSV and cut into one mask per cup colour
   (:mod:`perception.detect.colour`); connected components of cup size and
   shape whose Lab colour differs from a ring around them (a cup stands out
   from what it stands on) become ``cup`` detections. Score, colour
   probabilities (Lab), material probabilities and an HSV-histogram feature are
   computed from the component's pixels; overlapping candidates of different
   colours are resolved by NMS.
2. **People.** Foreground against the view's :class:`BackgroundModel`;
   components of person size become ``person`` detections with a silhouette
   pose (:mod:`perception.detect.people`) and an HSV-histogram feature.

No learned weights are used. Thresholds are in :class:`BuiltinParams`; how they
were set is in ``docs/perception.md``.
"""

from __future__ import annotations

import logging
from collections.abc import Sequence
from dataclasses import dataclass, field

import cv2
import numpy as np

from perception.detect.background import BackgroundModel, BackgroundParams
from perception.detect.colour import (
    ColourParams,
    colour_masks,
    colour_probabilities,
    hsv_histogram,
    weak_mask,
)
from perception.detect.material import MATERIALS, MaterialModel, material_features
from perception.detect.people import silhouette_keypoints, split_people
from perception.onnx.nms import nms
from perception.records import Detection, Pose

log = logging.getLogger(__name__)

_SPECK = cv2.getStructuringElement(cv2.MORPH_RECT, (2, 2))

__all__ = ["BuiltinDetector", "BuiltinParams", "FrameResult"]


@dataclass(frozen=True, slots=True)
class BuiltinParams:
    """Thresholds of the built-in detector (pixel units at full resolution)."""

    colour: ColourParams = field(default_factory=ColourParams)
    background: BackgroundParams = field(default_factory=BackgroundParams)
    cup_area: tuple[float, float] = (30.0, 1200.0)
    cup_aspect: tuple[float, float] = (0.9, 2.5)
    contain: float = 0.4
    colour_agree: bool = True
    hand_radius: float = 0.25
    open_specks: bool = False
    plate_fg: float = 0.3
    head_zone: float = 0.22
    seed_area: int = 8
    seed_fill: float = 0.3
    grow_max: float = 2.5
    min_contrast: float = 9.0
    cup_nms_iou: float = 0.3
    person_area: float = 1200.0
    person_height: float = 50.0
    hist_bins: tuple[int, int, int] = (8, 3, 3)
    skin_hsv: tuple[tuple[int, int, int], tuple[int, int, int]] = ((3, 40, 50), (25, 175, 255))
    bridge_px: int = 13
    hand_share: float = 0.05
    hand_score: float = 0.7


@dataclass(frozen=True, slots=True)
class FrameResult:
    """What the built-in detector found in one frame of one view."""

    detections: tuple[Detection, ...]
    poses: tuple[Pose, ...]


@dataclass(frozen=True, slots=True)
class _Candidate:
    """A cup candidate; ``hsv_roi`` and ``blob`` are kept for the attributes computed last."""

    box: tuple[int, int, int, int]
    score: float
    colour: dict[str, float]
    name: str
    hsv_roi: np.ndarray
    blob: np.ndarray
    in_hand: bool = False  # found across a holding hand: its shape statistics (material) are unreliable

    @property
    def material_features(self) -> np.ndarray:
        return material_features(self.hsv_roi, self.blob)


def _drop_contained(cups: list[_Candidate], share: float) -> list[_Candidate]:
    """Drop candidates (given best first) lying more than ``share`` inside a better one padded by 25%.

    Handles, ribs and rim shadows of a cup make small candidates beside or inside it.
    """
    kept: list[_Candidate] = []
    for c in cups:
        x, y, w, h = c.box
        for k in kept:
            kx, ky, kw, kh = k.box
            px, py = 0.25 * kw, 0.25 * kh
            iw = min(x + w, kx + kw + px) - max(x, kx - px)
            ih = min(y + h, ky + kh + py) - max(y, ky - py)
            if iw > 0 and ih > 0 and iw * ih > share * w * h:
                break
        else:
            kept.append(c)
    return kept


class BuiltinDetector:
    """Detector for one view; ``background`` is needed for people (cups work without it)."""

    def __init__(self, background: BackgroundModel | None = None, params: BuiltinParams | None = None,
                 material: MaterialModel | None = None) -> None:
        self.params = params or BuiltinParams()
        self.background = background
        self.material = material or MaterialModel.default()
        k = self.params.bridge_px
        self._bridge_kernel = cv2.getStructuringElement(cv2.MORPH_RECT, (k, k))

    def detect(self, image: np.ndarray, view: int = 0, frame: int = 0) -> FrameResult:
        """Cups and people in one (H, W, 3) uint8 BGR frame."""
        cups, people = self._frame(image, view, frame)
        detections = [self._cup_detection(c, view, frame) for c in cups]
        detections += [d for d, _ in people]
        return FrameResult(tuple(detections), tuple(p for _, p in people))

    def candidates(self, image: np.ndarray) -> list[_Candidate]:
        """The accepted cups of one frame before their records are built (material fitting)."""
        return self._frame(image, 0, 0)[0]

    def _frame(self, image: np.ndarray, view: int, frame: int) -> tuple[list[_Candidate], list[tuple[Detection, Pose]]]:
        hsv = cv2.cvtColor(image, cv2.COLOR_BGR2HSV)
        fg = self.background.foreground(image) if self.background is not None else None
        people = self._people(fg, hsv, view, frame) if fg is not None else []
        hands = self._hands(hsv, fg, people) if people else None
        cups = [c for c in self._cups(image, hsv, hands) if self._plausible_cup(c, people, fg)]
        return cups, people

    def _hands(self, hsv: np.ndarray, fg: np.ndarray | None,
               people: list[tuple[Detection, Pose]]) -> np.ndarray | None:
        """(H, W) uint8 mask of skin-coloured foreground pixels in people's boxes below the head, or None.

        A hand holding a cup covers its middle and splits its colour mask in two; the
        cup masks are bridged across these pixels (:meth:`_bridged`).
        """
        if fg is None:
            return None
        lo, hi = self.params.skin_hsv
        s = self.background.params.scale  # type: ignore[union-attr]
        out = np.zeros(hsv.shape[:2], np.uint8)
        found = False
        for det, _ in people:
            x, y, w, h = det.box
            x0, y0 = max(0, int(x)), max(0, int(y + self.params.head_zone * h))
            x1, y1 = min(hsv.shape[1], int(x + w) + 1), min(hsv.shape[0], int(y + h) + 1)
            if x1 <= x0 or y1 <= y0:
                continue
            skin = cv2.inRange(hsv[y0:y1, x0:x1], lo, hi)
            small = fg[int(y0 * s):int(y1 * s) + 1, int(x0 * s):int(x1 * s) + 1]
            skin &= cv2.resize(small, (x1 - x0, y1 - y0), interpolation=cv2.INTER_NEAREST)
            out[y0:y1, x0:x1] |= skin
            found = found or bool(cv2.countNonZero(skin))
        return out if found else None

    def _bridged(self, mask: np.ndarray, hands: np.ndarray, roi: tuple[int, int, int, int]) -> list[np.ndarray]:
        """Outer contours (frame coordinates) of ``mask`` bridged across hand pixels, near the hands.

        The mask is closed inside the box ``roi`` ``(x, y, w, h)`` around the hand pixels and
        the closing kept only on hand pixels; components that gained at least
        ``hand_share`` of their box that way are returned (the others are found unbridged).
        """
        k = self.params.bridge_px
        x0, y0 = max(0, roi[0] - k), max(0, roi[1] - k)
        x1, y1 = min(mask.shape[1], roi[0] + roi[2] + k), min(mask.shape[0], roi[1] + roi[3] + k)
        part, hand = mask[y0:y1, x0:x1], hands[y0:y1, x0:x1]
        if not cv2.countNonZero(part):
            return []
        added = cv2.morphologyEx(part, cv2.MORPH_CLOSE, self._bridge_kernel) & hand
        if not cv2.countNonZero(added):
            return []
        contours, _ = cv2.findContours(part | added, cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_SIMPLE)
        out = []
        for contour in contours:
            x, y, w, h = cv2.boundingRect(contour)
            if cv2.countNonZero(added[y:y + h, x:x + w]) >= self.params.hand_share * w * h:
                out.append(contour + np.array([x0, y0], np.int32))
        return out

    def _cups(self, image: np.ndarray, hsv: np.ndarray, hands: np.ndarray | None = None) -> list[_Candidate]:
        """Cup candidates of every colour mask, and near ``hands`` of the masks bridged across them."""
        p = self.params
        found: list[_Candidate] = []
        hand_box = cv2.boundingRect(hands) if hands is not None else (0, 0, 0, 0)
        for name, mask in colour_masks(hsv, p.colour).items():
            if p.open_specks:
                mask = cv2.morphologyEx(mask, cv2.MORPH_OPEN, _SPECK)  # sensor-noise specks, 1 px outlines
            contours, _ = cv2.findContours(mask, cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_SIMPLE)
            self._add_candidates(found, image, hsv, mask, contours, name, None)
            if hands is not None:
                self._add_candidates(found, image, hsv, mask, self._bridged(mask, hands, hand_box), name, hands)
        if not found:
            return []
        boxes = np.array([[c.box[0], c.box[1], c.box[0] + c.box[2], c.box[1] + c.box[3]] for c in found], np.float32)
        keep = nms(boxes, np.array([c.score for c in found], np.float32), p.cup_nms_iou)
        return _drop_contained([found[i] for i in keep], p.contain)

    def _add_candidates(self, found: list[_Candidate], image: np.ndarray, hsv: np.ndarray, mask: np.ndarray,
                        contours: Sequence[np.ndarray], name: str, hands: np.ndarray | None) -> None:
        """Append the cups among ``contours`` of colour ``name`` (box size and shape first: cheap)."""
        p = self.params
        lo, hi = p.cup_aspect
        for contour in contours:
            x, y, w, h = cv2.boundingRect(contour)
            if w * h < p.cup_area[0] or not lo * w <= h <= hi * w:
                continue
            # the filled contour has at most area + perimeter + 4 pixels: too few fails the fill test
            most = cv2.contourArea(contour) + cv2.arcLength(contour, True) + 4.0
            if most < p.seed_area or most < p.seed_fill * w * h:
                continue
            candidate = self._describe_cup(image, hsv, mask, contour, (x, y, w, h), name, hands)
            if candidate is not None:
                found.append(candidate)

    def _describe_cup(self, image: np.ndarray, hsv: np.ndarray, mask: np.ndarray, contour: np.ndarray,
                      box: tuple[int, int, int, int], name: str, hands: np.ndarray | None = None) -> _Candidate | None:
        """Area and contrast tests, score, attributes and feature of one colour component.

        The component is the filled outer contour (holes such as a highlight are
        kept inside the cup); the ring is the rest of a box padded by half its size.
        Hand pixels inside it (``hands``) count for its extent but not for its colour.
        """
        x, y, w, h = box
        pad = max(2, (max(w, h) + 1) // 2)
        x0, y0 = max(0, x - pad), max(0, y - pad)
        x1, y1 = min(image.shape[1], x + w + pad), min(image.shape[0], y + h + pad)
        blob = np.zeros((y1 - y0, x1 - x0), np.uint8)
        cv2.drawContours(blob, [contour], -1, 255, -1, offset=(-x0, -y0))
        seed_area = cv2.countNonZero(blob & mask[y0:y1, x0:x1])
        filled = seed_area if hands is None else cv2.countNonZero(blob & (mask[y0:y1, x0:x1] | hands[y0:y1, x0:x1]))
        if seed_area < self.params.seed_area or filled < self.params.seed_fill * w * h:
            return None  # specks and thin lines (edges, outlines) are no cups (a holding hand fills a cup)
        hsv_roi = hsv[y0:y1, x0:x1]
        blob = self._grow(blob, hsv_roi, name, seed_area)
        bx, by, w, h = cv2.boundingRect(blob)
        area = cv2.countNonZero(blob)
        p = self.params
        if not (p.cup_area[0] <= area <= p.cup_area[1] and p.cup_aspect[0] <= h / w <= p.cup_aspect[1]):
            return None
        box = (x0 + bx, y0 + by, w, h)
        if hands is not None:
            blob = cv2.bitwise_and(blob, cv2.bitwise_not(hands[y0:y1, x0:x1]))  # the cup's own pixels
        lab = cv2.cvtColor(image[y0:y1, x0:x1], cv2.COLOR_BGR2Lab)
        ring_mask = cv2.bitwise_not(blob)
        if not cv2.countNonZero(ring_mask):
            return None
        inner = np.array(cv2.mean(lab, mask=blob)[:3])
        contrast = float(np.linalg.norm(inner - np.array(cv2.mean(lab, mask=ring_mask)[:3])))
        if contrast < self.params.min_contrast:
            return None
        inside = lab[blob > 0]
        colour = colour_probabilities(inside[:: max(1, len(inside) // 96)], self.params.colour.sigma)
        if self.params.colour_agree and max(colour, key=colour.get) != name:
            return None  # the pixels as a whole are closer to another colour (shadows, dark clothes)
        score = float(np.clip(0.25 + 0.45 * colour[name] + 0.3 * min(1.0, contrast / 40.0), 0.0, 1.0))
        if hands is not None:
            score *= self.params.hand_score  # a cup seen only across a hand is less certain
        return _Candidate(box, score, colour, name, hsv_roi, blob, hands is not None)

    def _cup_detection(self, c: _Candidate, view: int, frame: int) -> Detection:
        """The record of an accepted candidate: material probabilities and feature computed here."""
        material = (self.material.from_features(c.material_features, c.name) if not c.in_hand
                    else {m: 1.0 / len(MATERIALS) for m in MATERIALS})
        feature = hsv_histogram(c.hsv_roi, c.blob, self.params.hist_bins)
        return Detection(view, frame, tuple(map(float, c.box)), c.score, "cup",
                         {"colour": c.colour, "material": material}, feature)

    def _grow(self, seed: np.ndarray, hsv_roi: np.ndarray, name: str, seed_area: int) -> np.ndarray:
        """Hysteresis: the seed plus weak-colour pixels connected to it, unless that is > ``grow_max`` x the seed."""
        weak = weak_mask(hsv_roi, name, self.params.colour) | seed
        n, labels = cv2.connectedComponents(weak, connectivity=8)
        lut = np.zeros(n, np.uint8)
        lut[labels[seed > 0]] = 255
        lut[0] = 0
        grown = lut[labels]
        return seed if cv2.countNonZero(grown) > self.params.grow_max * seed_area else grown

    def _plausible_cup(self, cup: _Candidate, people: list[tuple[Detection, Pose]], fg: np.ndarray | None) -> bool:
        """Context tests of a cup candidate against the people and the background.

        Inside a person's box a cup must be near a wrist (a held cup; hair, dark or
        grey clothes are not cups), and never in the head zone. Against an empty-room
        plate (``BackgroundModel.is_plate``) at least ``plate_fg`` of the box must be
        foreground: what the empty room already shows is furniture.
        """
        p = self.params
        x, y, w, h = cup.box
        cx, cy = x + w / 2.0, y + h / 2.0
        for det, pose in people:
            px, py, pw, ph = det.box
            if not (px <= cx <= px + pw and py <= cy <= py + ph):
                continue
            if cy <= py + p.head_zone * ph:
                return False
            wrists = pose.keypoints[[9, 10], :2]
            if np.hypot(wrists[:, 0] - cx, wrists[:, 1] - cy).min() > p.hand_radius * ph:
                return False
        if fg is not None and self.background is not None and self.background.is_plate:
            s = self.background.params.scale
            roi = fg[int(y * s):int((y + h) * s) + 1, int(x * s):int((x + w) * s) + 1]
            if roi.size and cv2.countNonZero(roi) < p.plate_fg * roi.size:
                return False
        return True

    def _people(self, mask: np.ndarray, hsv: np.ndarray, view: int, frame: int) -> list[tuple[Detection, Pose]]:
        assert self.background is not None  # checked by the caller
        p, s = self.params, self.background.params.scale
        contours, _ = cv2.findContours(mask, cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_SIMPLE)
        out = []
        for contour in contours:
            x, y, w, h = cv2.boundingRect(contour)
            if w * h < p.person_area * s * s or h < p.person_height * s:
                continue
            blob = np.zeros((h, w), np.uint8)
            cv2.drawContours(blob, [contour], -1, 255, -1, offset=(-x, -y))
            blob &= mask[y:y + h, x:x + w]
            for c0, c1 in split_people(blob):
                person = self._person(blob[:, c0:c1], (x + c0, y), hsv, view, frame)
                if person is not None:
                    out.append(person)
        return out

    def _person(self, blob: np.ndarray, origin: tuple[int, int], hsv: np.ndarray, view: int,
                frame: int) -> tuple[Detection, Pose] | None:
        """Detection and silhouette pose of one person's part of a blob (background scale)."""
        p, s = self.params, self.background.params.scale  # type: ignore[union-attr]
        rows = np.flatnonzero(blob.any(axis=1))
        cols = np.flatnonzero(blob.any(axis=0))
        if len(rows) == 0:
            return None
        blob = blob[rows[0]:rows[-1] + 1, cols[0]:cols[-1] + 1]
        h, w = blob.shape
        area = cv2.countNonZero(blob)
        if area < p.person_area * s * s or h < p.person_height * s:
            return None
        box = ((origin[0] + cols[0]) / s, (origin[1] + rows[0]) / s, w / s, h / s)
        score = float(np.clip(0.5 + 0.5 * area / (w * h), 0.0, 1.0))
        x0, y0, x1, y1 = (round(v) for v in (box[0], box[1], box[0] + box[2], box[1] + box[3]))
        full = cv2.resize(blob, (x1 - x0, y1 - y0), interpolation=cv2.INTER_NEAREST)
        feature = hsv_histogram(hsv[y0:y1, x0:x1], full, p.hist_bins)
        det = Detection(view, frame, box, score, "person", {}, feature)
        return det, Pose(view, frame, box, score, silhouette_keypoints(blob, box), feature)
