"""The built-in detector measured on the simulator's rendered frames against its ground truth.

For each scene and view: the renderer draws the frames; the view's background is
the median of ``background_frames`` frames sampled over the scene; every
``step``-th frame is detected and compared with the ground truth
(:mod:`perception.detect.evaluate`). Ground truth per frame:

- cups (kind ``cup``) whose visibility reason is *visible* and visible fraction
  >= ``min_vis`` must be found (label ``cup``, true colour and material);
  visible cups below ``min_vis`` and visible objects of other kinds are ignore
  regions;
- people likewise (label ``person``, visible fraction >= ``min_vis``).

Reaching: for each matched person whose true arm sticks out sideways in the
image (true wrist farther than 0.17 box heights from the true hip centre), the
angle between the true and estimated shoulder -> wrist directions is recorded.
The simulator modules are imported only when a function here is called.
"""

from __future__ import annotations

import logging
from collections.abc import Iterable, Iterator
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from perception.detect.builtin import BuiltinDetector, BuiltinParams
from perception.detect.evaluate import DetectionCounts, TruthBox, count_frame, reach_angle_error
from perception.records import Pose

log = logging.getLogger(__name__)

__all__ = ["SimEvaluation", "evaluate_scene", "truth_boxes"]

VISIBLE = 0  # perception.sim.groundtruth.REASONS[0]


@dataclass(slots=True)
class SimEvaluation:
    """Counts over all evaluated frames: cups, people, reach angle errors (degrees)."""

    cups: DetectionCounts = field(default_factory=DetectionCounts)
    held: DetectionCounts = field(default_factory=DetectionCounts)  # the cups held by a person (tp, fn)
    people: DetectionCounts = field(default_factory=DetectionCounts)
    reach_errors: list[float] = field(default_factory=list)
    frames: int = 0

    def as_dict(self) -> dict[str, Any]:
        """Figures for JSON and docs."""
        errors = np.asarray(self.reach_errors)
        c, p = self.cups, self.people
        return {
            "frames": self.frames,
            "cup": {"tp": c.tp, "fp": c.fp, "fn": c.fn, "precision": c.precision, "recall": c.recall,
                    "colour_accuracy": c.attribute_accuracy("colour"),
                    "material_accuracy": c.attribute_accuracy("material")},
            "held_cup": {"tp": self.held.tp, "fn": self.held.fn, "recall": self.held.recall},
            "person": {"tp": p.tp, "fp": p.fp, "fn": p.fn, "precision": p.precision, "recall": p.recall},
            "reach": {"cases": len(errors),
                      "median_deg": float(np.median(errors)) if len(errors) else None,
                      "within_30deg": float(np.mean(errors < 30)) if len(errors) else None},
        }


def truth_boxes(scene: Any, view: int, frame: int, min_vis: float = 0.5) -> tuple[list[TruthBox], list[TruthBox]]:
    """(cup truths, person truths) of one frame of one view of a simulator ``Scene``."""
    vt, world = scene.truths[view], scene.world
    cups, people = [], []
    for o in np.flatnonzero(vt.obj_reason[frame] == VISIBLE):
        obj = world.objects[o]
        ignore = obj.kind != "cup" or vt.obj_vis[frame, o] < min_vis
        attrs = {"colour": obj.attr("colour"), "material": obj.attr("material")} if obj.kind == "cup" else {}
        cups.append(TruthBox(tuple(map(float, vt.obj_box[frame, o])), "cup", attrs, bool(ignore)))
    for a in np.flatnonzero(vt.agent_reason[frame] == VISIBLE):
        people.append(TruthBox(tuple(map(float, vt.agent_box[frame, a])), "person", {},
                               bool(vt.agent_vis[frame, a] < min_vis)))
    return cups, people


def _true_reach(keypoints: np.ndarray, box: tuple[float, ...]) -> bool:
    hip = keypoints[[11, 12], :2].mean(axis=0)
    return bool(np.abs(keypoints[[9, 10], 0] - hip[0]).max() > 0.17 * box[3])


def _frames(scene: Any, view: int, step: int, background_frames: int, params: BuiltinParams | None,
            plate: bool = False, material: Any = None) -> Iterator[tuple[int, np.ndarray, BuiltinDetector]]:
    from perception.detect.background import BackgroundModel
    from perception.sim.render import ViewRenderer

    renderer = ViewRenderer(scene.timeline, view)
    n = scene.n_frames
    bg_params = params.background if params else None
    if plate:  # the empty room as the renderer draws it before any person or object
        background = BackgroundModel(renderer.background, bg_params, is_plate=True)
    else:
        samples = np.unique(np.linspace(0, n - 1, min(background_frames, n)).round().astype(int))
        background = BackgroundModel.from_frames([renderer.frame(int(f)) for f in samples], bg_params)
    detector = BuiltinDetector(background, params, material)
    for f in range(0, n, step):
        yield f, renderer.frame(f), detector


def evaluate_scene(scene: Any, views: Iterable[int] | None = None, step: int = 10, min_vis: float = 0.5,
                   background_frames: int = 25, params: BuiltinParams | None = None,
                   result: SimEvaluation | None = None, plate: bool = False,
                   material: Any = None) -> SimEvaluation:
    """Detect every ``step``-th rendered frame of ``scene`` and add the counts to ``result``.

    ``plate`` uses the renderer's empty-room image as the background (a clean
    plate, as one would record of a real empty room) instead of the median of
    ``background_frames`` sampled frames; ``material`` replaces the default
    :class:`~perception.detect.material.MaterialModel`.
    """
    result = result or SimEvaluation()
    vt_views = range(len(scene.truths)) if views is None else views
    for view in vt_views:
        for f, image, detector in _frames(scene, view, step, background_frames, params, plate, material):
            found = detector.detect(image, view, f)
            cups_true, people_true = truth_boxes(scene, view, f, min_vis)
            pairs = count_frame(result.cups, [d for d in found.detections if d.label == "cup"], cups_true)
            _add_held(result.held, scene, view, f, cups_true, {g for _, g in pairs})
            people = [d for d in found.detections if d.label == "person"]
            pairs = count_frame(result.people, people, people_true)
            _add_reach(result, scene, view, f, found.poses, people, people_true, pairs)
            result.frames += 1
    return result


def _add_held(counts: DetectionCounts, scene: Any, view: int, f: int, truths: list[TruthBox],
              matched: set[int]) -> None:
    """Recall of the cups held by someone in frame ``f`` (truths in :func:`truth_boxes` order)."""
    visible = np.flatnonzero(scene.truths[view].obj_reason[f] == VISIBLE)
    held = scene.timeline.held_by[f, visible] >= 0
    for g, t in enumerate(truths):
        if held[g] and not t.ignore:
            counts.tp += int(g in matched)
            counts.fn += int(g not in matched)


def _add_reach(result: SimEvaluation, scene: Any, view: int, f: int, poses: tuple[Pose, ...], people: list,
               truths: list[TruthBox], pairs: list[tuple[int, int]]) -> None:
    vt = scene.truths[view]
    visible = np.flatnonzero(vt.agent_reason[f] == VISIBLE)
    for d, g in pairs:
        keypoints = vt.keypoints[f, visible[g]]
        if not truths[g].ignore and _true_reach(keypoints, truths[g].box):
            pose = next(p for p in poses if p.box == people[d].box)
            result.reach_errors.append(reach_angle_error(pose, keypoints))


def material_samples(scene: Any, step: int = 20, min_vis: float = 0.5,
                     params: BuiltinParams | None = None) -> tuple[np.ndarray, list[str], list[str]]:
    """Material features of detected cups matched to true cups, with true material and colour.

    Renders with the empty-room plate; used to fit :class:`MaterialModel` on tuning scenes.
    The candidates are the detector's accepted cups (:meth:`BuiltinDetector.candidates`).
    """
    from perception.detect.evaluate import match_frame
    from perception.records import Detection

    feats, materials, colours = [], [], []
    for view in range(len(scene.truths)):
        for f, image, detector in _frames(scene, view, step, 0, params, plate=True):
            candidates = detector.candidates(image)
            cups = [Detection(view, f, tuple(map(float, c.box)), c.score, "cup") for c in candidates]
            truths, _ = truth_boxes(scene, view, f, min_vis)
            for d, g in match_frame(cups, truths):
                if not truths[g].ignore:
                    feats.append(candidates[d].material_features)
                    materials.append(truths[g].attributes["material"])
                    colours.append(max(candidates[d].colour, key=candidates[d].colour.get))
    return np.asarray(feats, np.float32).reshape(-1, 7), materials, colours
