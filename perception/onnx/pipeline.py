"""Run user-model backends over synchronised views and write the records as JSON Lines.

One line per record, sorted keys: ``{"kind": "detection", "view", "frame", "box",
"score", "label", "attributes", "feature"}`` or ``{"kind": "pose", ..., "keypoints"}``
(boxes ``[x, y, w, h]`` in pixels, keypoints ``[[x, y, conf] x 17]``). The file is
written to a temporary name and renamed, so a failed run leaves nothing half-written.
"""

from __future__ import annotations

import json
import logging
from collections.abc import Iterable, Iterator, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any, TypeVar

from perception.fileio import atomic_open
from perception.onnx.backends import (
    AttributeClassifier,
    ObjectDetector,
    PoseEstimator,
    ReidEmbedder,
    with_appearance,
)
from perception.readers import Frame
from perception.records import Detection, Pose

log = logging.getLogger(__name__)

_B = TypeVar("_B")

__all__ = ["Models", "load_models", "process_frame", "record_to_json", "refine", "run_models", "write_jsonl"]


@dataclass(frozen=True, slots=True)
class Models:
    """The backends of one run; only ``detector`` is required."""

    detector: ObjectDetector
    pose: PoseEstimator | None = None
    reid: ReidEmbedder | None = None
    attributes: AttributeClassifier | None = None
    person_label: str = "person"


def load_models(detector: Path | None, pose: Path | None = None, reid: Path | None = None,
                attributes: Path | None = None) -> tuple[ObjectDetector | None, PoseEstimator | None,
                                                         ReidEmbedder | None, AttributeClassifier | None]:
    """The backends of the given model YAMLs (None where none is given), each checked for its task."""
    from perception.onnx.backends import load_backend

    def one(path: Path | None, task: str, cls: type[_B]) -> _B | None:
        if path is None:
            return None
        backend = load_backend(path, task=task)
        assert isinstance(backend, cls)  # load_backend(task=...) guarantees the class
        return backend

    return (one(detector, "detector", ObjectDetector), one(pose, "pose", PoseEstimator),
            one(reid, "reid", ReidEmbedder), one(attributes, "attributes", AttributeClassifier))


def process_frame(frame: Frame, models: Models) -> list[Detection | Pose]:
    """Detections (with features and attributes if configured) and poses for one frame."""
    detections = models.detector.detect(frame.image, frame.view, frame.index)
    if models.reid or models.attributes:
        detections = with_appearance(detections, frame.image, models.reid, models.attributes)
    records: list[Detection | Pose] = list(detections)
    people = [d for d in detections if d.label == models.person_label]
    if models.pose and people:
        records += models.pose.estimate(frame.image, [d.box for d in people], frame.view, frame.index,
                                        [d.score for d in people])
    return records


def refine(frame: Frame, detections: Sequence[Detection], poses: Sequence[Pose], pose: PoseEstimator | None = None,
           reid: ReidEmbedder | None = None, attributes: AttributeClassifier | None = None,
           person_label: str = "person") -> list[Detection | Pose]:
    """Another detector's records with user models applied on top (for the built-in detector).

    ``reid`` / ``attributes`` replace features / add attributes of every detection;
    ``pose`` replaces the poses by top-down estimates over the person boxes.
    """
    out = list(detections)
    if reid or attributes:
        out = with_appearance(out, frame.image, reid, attributes)
    if pose is not None:
        people = [d for d in out if d.label == person_label]
        poses = pose.estimate(frame.image, [d.box for d in people], frame.view, frame.index,
                              [d.score for d in people])
    return [*out, *poses]


def run_models(steps: Iterable[list[Frame]], models: Models) -> Iterator[Detection | Pose]:
    """All records of all views, step by step."""
    for frames in steps:
        for frame in frames:
            yield from process_frame(frame, models)


def record_to_json(record: Detection | Pose) -> dict[str, Any]:
    """A JSON-safe dict of a :class:`Detection` or :class:`Pose`."""
    out: dict[str, Any] = {"view": record.view, "frame": record.frame, "box": [round(v, 3) for v in record.box],
                           "score": round(record.score, 6)}
    if record.feature is not None:
        out["feature"] = [round(float(v), 6) for v in record.feature]
    if isinstance(record, Pose):
        out["kind"] = "pose"
        out["keypoints"] = [[round(float(v), 3) for v in row] for row in record.keypoints]
    else:
        out["kind"] = "detection"
        out["label"] = record.label
        out["attributes"] = {k: {label: round(p, 6) for label, p in v.items()} for k, v in record.attributes.items()}
    return out


def write_jsonl(path: str | Path, records: Iterable[Detection | Pose]) -> int:
    """Write records as JSON Lines atomically; return the number written."""
    path = Path(path)
    count = 0
    with atomic_open(path) as handle:
        for record in records:
            handle.write(json.dumps(record_to_json(record), sort_keys=True) + "\n")
            count += 1
    return count
