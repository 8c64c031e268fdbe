"""ONNX Runtime backends for user models (detectors, pose, re-id, attributes).

A model is an ``.onnx`` file plus a YAML stating its export convention; see
``docs/perception.md``. Importing this package loads nothing; sessions are
created by :func:`load_backend`.
"""

from perception.onnx.backends import (
    AttributeClassifier,
    ObjectDetector,
    PoseEstimator,
    ReidEmbedder,
    load_backend,
    with_appearance,
)
from perception.onnx.config import ModelConfig, load_config, parse_config

__all__ = [
    "AttributeClassifier",
    "ModelConfig",
    "ObjectDetector",
    "PoseEstimator",
    "ReidEmbedder",
    "load_backend",
    "load_config",
    "parse_config",
    "with_appearance",
]


def __dir__() -> list[str]:
    return list(__all__)
