"""The YAML that states a user model's export convention, parsed into frozen specs.

A model is configured by its ``.onnx`` file plus a small YAML file. Every key is
checked: an unknown key, a wrong type or an out-of-range value raises
:class:`~kb.errors.PerceptionInputError` naming the file, the field path and
what was expected. Documented in ``docs/perception.md``.

Example (an Ultralytics YOLOv8 export)::

    task: detector
    layout: yolov8
    input: {size: [640, 640], resize: letterbox, pad_value: 114,
            channel_order: rgb, mean: [0, 0, 0], std: [255, 255, 255]}
    classes: [person, bicycle, ...]
"""

from __future__ import annotations

import logging
from collections.abc import Callable, Mapping
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

import yaml

from kb.errors import PerceptionInputError, did_you_mean

log = logging.getLogger(__name__)

__all__ = [
    "AttributeHead",
    "DetectorSpec",
    "InputSpec",
    "ModelConfig",
    "PoseSpec",
    "load_config",
    "parse_config",
]

TASK_LAYOUTS: dict[str, tuple[str, ...]] = {
    "detector": ("retinanet", "yolox", "yolov8"),
    "pose": ("heatmap", "simcc"),
    "reid": ("embedding",),
    "attributes": ("softmax",),
}

#: torchvision ``retinanet_resnet50_fpn`` anchor sizes, one tuple per FPN level.
TORCHVISION_RETINA_SIZES = tuple(
    (float(x), float(int(x * 2 ** (1 / 3))), float(int(x * 2 ** (2 / 3))))
    for x in (32, 64, 128, 256, 512)
)


@dataclass(frozen=True, slots=True)
class InputSpec:
    """How an image becomes the model's NCHW float32 tensor.

    ``size`` is ``(height, width)`` in pixels; ``resize`` is ``"letterbox"``
    (keep aspect, pad with ``pad_value``) or ``"stretch"``; ``align`` places the
    letterboxed image (``"center"`` as Ultralytics, ``"top_left"`` as YOLOX);
    the tensor is ``(pixel - mean) / std`` per channel, pixels in 0..255, in
    ``channel_order`` (``"rgb"`` or ``"bgr"``).
    """

    size: tuple[int, int]
    resize: str = "stretch"
    align: str = "center"
    pad_value: float = 114.0
    channel_order: str = "rgb"
    mean: tuple[float, float, float] = (0.0, 0.0, 0.0)
    std: tuple[float, float, float] = (1.0, 1.0, 1.0)


@dataclass(frozen=True, slots=True)
class DetectorSpec:
    """Decoding of an object detector's outputs (see ``perception.onnx.detect_layouts``)."""

    classes: tuple[str, ...]
    score_threshold: float = 0.2
    nms_iou: float = 0.5
    max_detections: int = 100
    keep: tuple[str, ...] = ()
    strides: tuple[int, ...] = (8, 16, 32)
    decoded: bool = False
    anchor_sizes: tuple[tuple[float, ...], ...] = TORCHVISION_RETINA_SIZES
    aspect_ratios: tuple[float, ...] = (0.5, 1.0, 2.0)
    anchor_offset: float = 0.0
    box_weights: tuple[float, float, float, float] = (1.0, 1.0, 1.0, 1.0)


@dataclass(frozen=True, slots=True)
class PoseSpec:
    """Top-down pose decoding: box padding, SimCC split ratio, score handling."""

    box_padding: float = 1.25
    simcc_split_ratio: float = 2.0
    score: str = "raw"
    outputs: tuple[str, ...] = ()


@dataclass(frozen=True, slots=True)
class AttributeHead:
    """One classifier head: output tensor name, labels in index order, activation."""

    key: str
    output: str
    labels: tuple[str, ...]
    activation: str = "softmax"


@dataclass(frozen=True, slots=True)
class ModelConfig:
    """A parsed model YAML: task, layout, model path and the task's spec."""

    source: str
    task: str
    layout: str
    model: Path | None
    input: InputSpec
    detector: DetectorSpec | None = None
    pose: PoseSpec | None = None
    heads: tuple[AttributeHead, ...] = ()
    normalise: bool = True


def _fail(where: str, found: object, expected: str) -> PerceptionInputError:
    return PerceptionInputError(f"{where}: found {found!r}; expected {expected}")


def _check_keys(data: Mapping[str, Any], known: set[str], where: str) -> None:
    for key in data:
        if key not in known:
            raise PerceptionInputError(f"{where}: {did_you_mean(str(key), known, 'field')}")


def _number(value: Any, where: str, low: float | None = None, high: float | None = None) -> float:
    if isinstance(value, bool) or not isinstance(value, int | float):
        raise _fail(where, value, "a number")
    if (low is not None and value < low) or (high is not None and value > high):
        raise _fail(where, value, f"a number in [{low}, {high}]")
    return float(value)


def _choice(value: Any, options: tuple[str, ...], where: str) -> str:
    if value not in options:
        raise _fail(where, value, "one of " + ", ".join(options))
    return str(value)


def _numbers(value: Any, where: str, length: int | None = None) -> tuple[float, ...]:
    if not isinstance(value, list | tuple) or (length is not None and len(value) != length):
        expected = f"a list of {length} numbers" if length else "a list of numbers"
        raise _fail(where, value, expected)
    return tuple(_number(v, f"{where}[{i}]") for i, v in enumerate(value))


def _strings(value: Any, where: str) -> tuple[str, ...]:
    if not isinstance(value, list | tuple) or not all(isinstance(v, str) for v in value):
        raise _fail(where, value, "a list of strings")
    return tuple(value)


def _mapping(value: Any, where: str) -> Mapping[str, Any]:
    if not isinstance(value, Mapping):
        raise _fail(where, value, "a mapping of fields")
    return value


def _parse_input(data: Any, where: str) -> InputSpec:
    data = _mapping(data, where)
    _check_keys(data, set(InputSpec.__slots__), where)
    if "size" not in data:
        raise PerceptionInputError(f"{where}.size: missing; expected [height, width] in pixels")
    size = _numbers(data["size"], f"{where}.size", 2)
    if min(size) < 1 or any(s != int(s) for s in size):
        raise _fail(f"{where}.size", data["size"], "two positive integers [height, width]")
    std = _numbers(data.get("std", [1, 1, 1]), f"{where}.std", 3)
    if min(std) <= 0:
        raise _fail(f"{where}.std", data["std"], "three positive numbers")
    return InputSpec(
        size=(int(size[0]), int(size[1])),
        resize=_choice(data.get("resize", "stretch"), ("letterbox", "stretch"), f"{where}.resize"),
        align=_choice(data.get("align", "center"), ("center", "top_left"), f"{where}.align"),
        pad_value=_number(data.get("pad_value", 114), f"{where}.pad_value", 0, 255),
        channel_order=_choice(data.get("channel_order", "rgb"), ("rgb", "bgr"), f"{where}.channel_order"),
        mean=_numbers(data.get("mean", [0, 0, 0]), f"{where}.mean", 3),  # type: ignore[arg-type]
        std=std,  # type: ignore[arg-type]
    )


_DETECTOR_FIELDS: dict[str, Callable[[Any, str], Any]] = {
    "classes": _strings,
    "score_threshold": lambda v, w: _number(v, w, 0.0, 1.0),
    "nms_iou": lambda v, w: _number(v, w, 0.0, 1.0),
    "max_detections": lambda v, w: int(_number(v, w, 1, 100000)),
    "keep": _strings,
    "strides": lambda v, w: tuple(int(_number(s, f"{w}[{i}]", 1)) for i, s in enumerate(_numbers(v, w))),
    "anchor_sizes": lambda v, w: tuple(_numbers(s, f"{w}[{i}]") for i, s in enumerate(v if isinstance(v, list) else [v])),
    "aspect_ratios": _numbers,
    "anchor_offset": lambda v, w: _number(v, w, 0.0, 1.0),
    "box_weights": lambda v, w: _numbers(v, w, 4),
}


def _parse_detector(data: Mapping[str, Any], where: str) -> DetectorSpec:
    values = {k: _DETECTOR_FIELDS[k](data[k], f"{where}{k}") for k in _DETECTOR_FIELDS if k in data}
    if "decoded" in data:
        if not isinstance(data["decoded"], bool):
            raise _fail(f"{where}decoded", data["decoded"], "true or false")
        values["decoded"] = data["decoded"]
    if not values.get("classes"):
        raise PerceptionInputError(f"{where}classes: missing; expected the class names in output index order")
    unknown = set(values.get("keep", ())) - set(values["classes"])
    if unknown:
        raise PerceptionInputError(f"{where}keep: {did_you_mean(sorted(unknown)[0], set(values['classes']), 'class')}")
    return DetectorSpec(**values)


def _parse_pose(data: Mapping[str, Any], where: str) -> PoseSpec:
    values: dict[str, Any] = {}
    if "box_padding" in data:
        values["box_padding"] = _number(data["box_padding"], f"{where}box_padding", 1.0, 4.0)
    if "simcc_split_ratio" in data:
        values["simcc_split_ratio"] = _number(data["simcc_split_ratio"], f"{where}simcc_split_ratio", 0.1, 16)
    if "score" in data:
        values["score"] = _choice(data["score"], ("raw", "softmax"), f"{where}score")
    if "outputs" in data:
        values["outputs"] = _strings(data["outputs"], f"{where}outputs")
    return PoseSpec(**values)


def _parse_heads(data: Any, where: str) -> tuple[AttributeHead, ...]:
    heads = []
    for key, head in _mapping(data, where).items():
        at = f"{where}.{key}"
        head = _mapping(head, at)
        _check_keys(head, {"output", "labels", "activation"}, at)
        for required in ("output", "labels"):
            if required not in head:
                raise PerceptionInputError(f"{at}.{required}: missing; expected the output tensor name and its labels")
        if not isinstance(head["output"], str):
            raise _fail(f"{at}.output", head["output"], "an output tensor name")
        activation = _choice(head.get("activation", "softmax"), ("softmax", "sigmoid", "none"), f"{at}.activation")
        heads.append(AttributeHead(str(key), head["output"], _strings(head["labels"], f"{at}.labels"), activation))
    if not heads:
        raise PerceptionInputError(f"{where}: empty; expected at least one head")
    return tuple(heads)


_COMMON = {"task", "layout", "model", "input"}
_TASK_FIELDS: dict[str, set[str]] = {
    "detector": set(_DETECTOR_FIELDS) | {"decoded"},
    "pose": {"box_padding", "simcc_split_ratio", "score", "outputs"},
    "reid": {"normalise"},
    "attributes": {"heads"},
}


def parse_config(data: Any, source: str, base: Path | None = None) -> ModelConfig:
    """Validate a loaded YAML mapping and return its :class:`ModelConfig`.

    ``source`` names the file in messages; a relative ``model`` path is
    resolved against ``base`` (the YAML's folder).
    """
    data = _mapping(data, source)
    task = _choice(data.get("task"), tuple(TASK_LAYOUTS), f"{source}: task")
    _check_keys(data, _COMMON | _TASK_FIELDS[task], f"{source}: (task {task})")
    layouts = TASK_LAYOUTS[task]
    layout = _choice(data.get("layout", layouts[0] if len(layouts) == 1 else None), layouts, f"{source}: layout")
    if "input" not in data:
        raise PerceptionInputError(f"{source}: input: missing; expected a mapping with at least size: [height, width]")
    model = data.get("model")
    if model is not None and not isinstance(model, str):
        raise _fail(f"{source}: model", model, "a path to an .onnx file")
    model_path = None if model is None else (base or Path()) / model
    config = ModelConfig(source, task, layout, model_path, _parse_input(data["input"], f"{source}: input"))
    where = f"{source}: "
    if task == "detector":
        return _replace(config, detector=_parse_detector(data, where))
    if task == "pose":
        return _replace(config, pose=_parse_pose(data, where))
    if task == "attributes":
        if "heads" not in data:
            raise PerceptionInputError(f"{source}: heads: missing; expected a mapping key -> {{output, labels}}")
        return _replace(config, heads=_parse_heads(data["heads"], f"{source}: heads"))
    normalise = data.get("normalise", True)
    if not isinstance(normalise, bool):
        raise _fail(f"{source}: normalise", normalise, "true or false")
    return _replace(config, normalise=normalise)


def _replace(config: ModelConfig, **changes: Any) -> ModelConfig:
    return replace(config, **changes)


def load_config(path: str | Path) -> ModelConfig:
    """Read and validate a model YAML file; errors name the file and field."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except OSError as err:
        raise PerceptionInputError(f"{path}: cannot read model config ({err.strerror}); expected a YAML file") from err
    try:
        data = yaml.safe_load(text)
    except yaml.YAMLError as err:
        mark = getattr(err, "problem_mark", None)
        line = f":{mark.line + 1}" if mark is not None else ""
        raise PerceptionInputError(f"{path}{line}: YAML does not parse ({getattr(err, 'problem', err)})") from err
    return parse_config(data, str(path), path.parent)
