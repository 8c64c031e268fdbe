"""The four user-model backends: object detector, pose estimator, re-id embedder, attributes.

Each is built from a checked :class:`~perception.onnx.session.ModelSession` and a
:class:`~perception.onnx.config.ModelConfig`, takes BGR ``uint8`` frames as
OpenCV reads them, and returns the record types of :mod:`perception.records`.
:func:`load_backend` picks the class from the YAML's ``task``.
"""

from __future__ import annotations

import logging
from collections.abc import Sequence
from dataclasses import replace
from pathlib import Path

import numpy as np

from kb.errors import PerceptionInputError
from perception.onnx.config import ModelConfig, load_config
from perception.onnx.detect_layouts import decode_retinanet, decode_yolov8, decode_yolox
from perception.onnx.nms import class_nms
from perception.onnx.pose_layouts import decode_heatmaps, decode_simcc
from perception.onnx.preprocess import (
    box_affine,
    crop_to_tensor,
    image_to_tensor,
    stretch_affine,
    unmap_points,
)
from perception.records import COCO17_KEYPOINTS, Detection, Pose

log = logging.getLogger(__name__)

__all__ = ["AttributeClassifier", "ObjectDetector", "PoseEstimator", "ReidEmbedder", "load_backend",
           "with_appearance"]

Box = tuple[float, float, float, float]


def _check_image(image: np.ndarray, where: str) -> None:
    if not isinstance(image, np.ndarray) or image.ndim != 3 or image.shape[2] != 3 or image.dtype != np.uint8:
        found = getattr(image, "shape", type(image).__name__), getattr(image, "dtype", "")
        raise PerceptionInputError(f"{where}: image {found}; expected (H, W, 3) uint8 BGR")


class _Backend:
    """Shared construction and crop batching."""

    def __init__(self, config: ModelConfig, model: str | Path | None = None, threads: int = 1) -> None:
        from perception.onnx.session import ModelSession

        path = model if model is not None else config.model
        if path is None:
            raise PerceptionInputError(f"{config.source}: model: missing; give --model or 'model:' in the YAML")
        self.config = config
        self.session = ModelSession(path, config, threads)

    def _crops(self, image: np.ndarray, matrices: list[np.ndarray], names: list[str] | None) -> list[np.ndarray]:
        """Run the model on one warped crop per matrix; outputs stacked over crops (B, ...)."""
        tensors = np.stack([crop_to_tensor(image, m, self.config.input) for m in matrices])
        if self.session.dynamic_batch:
            return self.session.run(tensors, names)
        runs = [self.session.run(t[None], names) for t in tensors]
        return [np.concatenate([r[i] for r in runs]) for i in range(len(runs[0]))]

    def _matrices(self, boxes: Sequence[Box], padding: float | None = None) -> list[np.ndarray]:
        size = self.config.input.size
        if padding is None and self.config.input.resize == "stretch":
            return [stretch_affine(b, size) for b in boxes]
        return [box_affine(b, size, 1.0 if padding is None else padding) for b in boxes]


class ObjectDetector(_Backend):
    """Whole-frame detector (RetinaNet, YOLOX or YOLOv8 layout) -> :class:`Detection` list."""

    def detect(self, image: np.ndarray, view: int = 0, frame: int = 0) -> list[Detection]:
        """Detections in one frame, boxes in image pixels, after class-wise NMS."""
        _check_image(image, f"{self.session.path}: detect(view={view}, frame={frame})")
        spec, size = self.config.detector, self.config.input.size
        assert spec is not None  # set by parse_config for task 'detector'
        tensor, letterbox = image_to_tensor(image, self.config.input)
        outputs = self.session.run(tensor)
        where = str(self.session.path)
        if self.config.layout == "yolov8":
            boxes, scores, classes = decode_yolov8(outputs[0], spec, where)
        elif self.config.layout == "yolox":
            boxes, scores, classes = decode_yolox(outputs[0], spec, size, where)
        else:
            boxes, scores, classes = decode_retinanet(outputs, spec, size, where)
        if spec.keep:
            wanted = np.isin(classes, [spec.classes.index(k) for k in spec.keep])
            boxes, scores, classes = boxes[wanted], scores[wanted], classes[wanted]
        order = class_nms(boxes, scores, classes, spec.nms_iou)[: spec.max_detections]
        height, width = image.shape[:2]
        mapped = letterbox.unmap_boxes(boxes[order], width, height)
        return [Detection(view, frame, (float(x1), float(y1), float(x2 - x1), float(y2 - y1)),
                          float(scores[i]), spec.classes[classes[i]])
                for (x1, y1, x2, y2), i in zip(mapped, order, strict=True) if x2 > x1 and y2 > y1]


class PoseEstimator(_Backend):
    """Top-down COCO-17 pose over person boxes (heatmap or SimCC layout)."""

    def estimate(self, image: np.ndarray, boxes: Sequence[Box], view: int = 0, frame: int = 0,
                 scores: Sequence[float] | None = None) -> list[Pose]:
        """One :class:`Pose` per box; keypoints (17, 3) in image pixels with confidences."""
        _check_image(image, f"{self.session.path}: estimate(view={view}, frame={frame})")
        if not boxes:
            return []
        spec, size = self.config.pose, self.config.input.size
        assert spec is not None  # set by parse_config for task 'pose'
        matrices = self._matrices(boxes, spec.box_padding)
        names = list(spec.outputs) or None
        outputs = self._crops(image, matrices, names)
        where = str(self.session.path)
        poses = []
        for i, (box, matrix) in enumerate(zip(boxes, matrices, strict=True)):
            if self.config.layout == "heatmap":
                xy, conf = decode_heatmaps(self._keypoint_rows(outputs[0][i], where), size)
            else:
                x, y = (self._keypoint_rows(outputs[j][i], where) for j in (0, 1))
                xy, conf = decode_simcc(x, y, size, spec.simcc_split_ratio, spec.score, where)
            keypoints = np.column_stack([unmap_points(xy, matrix), conf]).astype(np.float32)
            score = float(scores[i]) if scores is not None else float(conf.mean())
            poses.append(Pose(view, frame, tuple(map(float, box)), score, keypoints))
        return poses

    @staticmethod
    def _keypoint_rows(rows: np.ndarray, where: str) -> np.ndarray:
        if rows.shape[0] != len(COCO17_KEYPOINTS):
            raise PerceptionInputError(f"{where}: pose output has {rows.shape[0]} keypoint channels "
                                       f"(shape {rows.shape}); expected 17 in COCO order")
        return rows


class ReidEmbedder(_Backend):
    """OSNet-style re-id: box crop -> (D,) embedding, L2-normalised unless ``normalise: false``."""

    def embed(self, image: np.ndarray, boxes: Sequence[Box]) -> np.ndarray:
        """(N, D) float32 embeddings, one row per box."""
        _check_image(image, f"{self.session.path}: embed")
        if not boxes:
            return np.zeros((0, 0), np.float32)
        features = self._crops(image, self._matrices(boxes), None)[0].reshape(len(boxes), -1)
        features = features.astype(np.float32)
        if self.config.normalise:
            norms = np.linalg.norm(features, axis=1, keepdims=True)
            features = features / np.maximum(norms, 1e-12)
        return features


class AttributeClassifier(_Backend):
    """Box crop -> attribute probabilities per head (e.g. colour, material)."""

    def classify(self, image: np.ndarray, boxes: Sequence[Box]) -> list[dict[str, dict[str, float]]]:
        """One ``{key: {label: probability}}`` per box."""
        _check_image(image, f"{self.session.path}: classify")
        if not boxes:
            return []
        heads = self.config.heads
        self.session.require_outputs(tuple(h.output for h in heads), "heads", self.config.source)
        outputs = self._crops(image, self._matrices(boxes), [h.output for h in heads])
        result: list[dict[str, dict[str, float]]] = [{} for _ in boxes]
        for head, out in zip(heads, outputs, strict=True):
            logits = out.reshape(len(boxes), -1).astype(np.float64)
            if logits.shape[1] != len(head.labels):
                raise PerceptionInputError(f"{self.config.source}: heads.{head.key}.labels: {len(head.labels)} "
                                           f"labels but output '{head.output}' has {logits.shape[1]} values")
            probs = _activate(logits, head.activation)
            for row, attrs in zip(probs, result, strict=True):
                attrs[head.key] = {label: float(p) for label, p in zip(head.labels, row, strict=True)}
        return result


def _activate(logits: np.ndarray, activation: str) -> np.ndarray:
    if activation == "softmax":
        e = np.exp(logits - logits.max(axis=1, keepdims=True))
        return e / e.sum(axis=1, keepdims=True)
    if activation == "sigmoid":
        return 1.0 / (1.0 + np.exp(-logits))
    return logits


_CLASSES = {"detector": ObjectDetector, "pose": PoseEstimator, "reid": ReidEmbedder,
            "attributes": AttributeClassifier}


def load_backend(config: str | Path | ModelConfig, model: str | Path | None = None, threads: int = 1,
                 task: str | None = None) -> ObjectDetector | PoseEstimator | ReidEmbedder | AttributeClassifier:
    """Build the backend a model YAML describes; ``model`` overrides its ``model:`` path.

    With ``task`` given, a YAML for another task is refused (e.g. a pose YAML
    passed where a detector is expected).
    """
    if not isinstance(config, ModelConfig):
        config = load_config(config)
    if task is not None and config.task != task:
        raise PerceptionInputError(f"{config.source}: task: found {config.task!r}; expected {task!r} here")
    return _CLASSES[config.task](config, model, threads)


def with_appearance(detections: list[Detection], image: np.ndarray, embedder: ReidEmbedder | None = None,
                    classifier: AttributeClassifier | None = None) -> list[Detection]:
    """Copies of ``detections`` with ``feature`` and/or ``attributes`` filled from crops."""
    boxes = [d.box for d in detections]
    if not boxes:
        return []
    features = embedder.embed(image, boxes) if embedder else [d.feature for d in detections]
    attrs = classifier.classify(image, boxes) if classifier else [d.attributes for d in detections]
    return [replace(d, feature=f, attributes={**d.attributes, **a})
            for d, f, a in zip(detections, features, attrs, strict=True)]
