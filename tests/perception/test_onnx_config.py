"""Model YAML validation and model loading errors (PerceptionInputError naming file and field)."""

from __future__ import annotations

import numpy as np
import pytest
from onnx_graphs import constant_model, identity_model, write_yaml

from kb.errors import PerceptionInputError
from perception.onnx import load_backend, load_config

GOOD = """\
task: detector
layout: yolov8
input: {size: [32, 32], resize: letterbox, channel_order: rgb, mean: [0, 0, 0], std: [255, 255, 255]}
classes: [person, cup]
"""


def test_defaults_follow_the_paper(tmp_path):
    config = load_config(write_yaml(tmp_path / "m.yaml", GOOD))
    assert config.detector.score_threshold == 0.2
    assert config.detector.classes == ("person", "cup")
    assert config.input.size == (32, 32)
    assert config.input.pad_value == 114.0


@pytest.mark.parametrize(("text", "match"), [
    (GOOD + "score_treshold: 0.3\n", r"m\.yaml: .*unknown field 'score_treshold'.*did you mean 'score_threshold'"),
    (GOOD.replace("resize:", "rezise:"), r"m\.yaml: input: unknown field 'rezise'.*did you mean 'resize'"),
    (GOOD + "score_threshold: high\n", r"m\.yaml: score_threshold: found 'high'; expected a number"),
    (GOOD + "nms_iou: 1.5\n", r"nms_iou: found 1\.5; expected a number in \[0\.0, 1\.0\]"),
    (GOOD.replace("yolov8", "yolov9"), r"layout: found 'yolov9'; expected one of retinanet, yolox, yolov8"),
    (GOOD.replace("[32, 32]", "[32]"), r"input\.size: found \[32\]; expected a list of 2 numbers"),
    (GOOD.replace("classes: [person, cup]\n", ""), r"classes: missing; expected the class names"),
    (GOOD + "keep: [cupp]\n", r"keep: unknown class 'cupp'.*did you mean 'cup'"),
    ("task: tracker\n", r"task: found 'tracker'; expected one of detector, pose, reid, attributes"),
    (GOOD + "heads: {}\n", r"unknown field 'heads'"),
])
def test_bad_yaml_names_file_and_field(tmp_path, text, match):
    with pytest.raises(PerceptionInputError, match=match):
        load_config(write_yaml(tmp_path / "m.yaml", text))


def test_yaml_syntax_error_gives_line(tmp_path):
    with pytest.raises(PerceptionInputError, match=r"m\.yaml:2: YAML does not parse"):
        load_config(write_yaml(tmp_path / "m.yaml", "task: detector\nlayout: yolov8: x\n"))


def test_missing_yaml_file(tmp_path):
    with pytest.raises(PerceptionInputError, match=r"nope\.yaml: cannot read model config"):
        load_config(tmp_path / "nope.yaml")


def test_missing_model_file(tmp_path):
    config = write_yaml(tmp_path / "m.yaml", GOOD + "model: absent.onnx\n")
    with pytest.raises(PerceptionInputError, match=r"absent\.onnx: model file not found; expected an \.onnx file"):
        load_backend(config)


def test_model_path_is_relative_to_yaml(tmp_path):
    constant_model(tmp_path / "det.onnx", [1, 3, 32, 32], {"out": np.zeros((1, 6, 1))})
    backend = load_backend(write_yaml(tmp_path / "m.yaml", GOOD + "model: det.onnx\n"))
    assert backend.session.path == tmp_path / "det.onnx"


def test_wrong_input_shape(tmp_path):
    model = identity_model(tmp_path / "m.onnx", [1, 3, 64, 48])
    config = write_yaml(tmp_path / "m.yaml", GOOD)
    with pytest.raises(PerceptionInputError, match=r"m\.onnx: input 'images' has shape \[1, 3, 64, 48\]; "
                                                   r"expected \(N, 3, 32, 32\) NCHW"):
        load_backend(config, model)


def test_not_an_onnx_file(tmp_path):
    model = write_yaml(tmp_path / "m.onnx", "not a model")
    with pytest.raises(PerceptionInputError, match=r"m\.onnx: ONNX Runtime cannot load the model"):
        load_backend(write_yaml(tmp_path / "m.yaml", GOOD), model)


def test_wrong_output_layout_is_reported(tmp_path):
    model = constant_model(tmp_path / "m.onnx", [1, 3, 32, 32], {"out": np.zeros((1, 7, 5))})
    detector = load_backend(write_yaml(tmp_path / "m.yaml", GOOD), model)
    with pytest.raises(PerceptionInputError, match=r"output has shape \(1, 7, 5\); expected \(1, 6, N\) for 2 classes"):
        detector.detect(np.zeros((32, 32, 3), np.uint8))


def test_attribute_head_unknown_output(tmp_path):
    model = identity_model(tmp_path / "m.onnx", [1, 3, 8, 8])
    text = "task: attributes\ninput: {size: [8, 8]}\nheads: {colour: {output: logits, labels: [red]}}\n"
    classifier = load_backend(write_yaml(tmp_path / "a.yaml", text), model)
    with pytest.raises(PerceptionInputError, match=r"a\.yaml: heads: model .* has no output 'logits'; its outputs are tensor"):
        classifier.classify(np.zeros((8, 8, 3), np.uint8), [(0, 0, 4, 4)])
