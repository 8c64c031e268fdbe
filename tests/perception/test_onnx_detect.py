"""Detector layouts decoded end to end (tiny constant graphs) against hand-computed boxes."""

from __future__ import annotations

import math

import numpy as np
import pytest
from onnx_graphs import constant_model, write_yaml

from perception.onnx import load_backend
from perception.onnx.config import DetectorSpec
from perception.onnx.detect_layouts import retinanet_anchors
from perception.onnx.nms import class_nms, nms


def _detector(tmp_path, yaml_text, outputs, input_shape):
    model = constant_model(tmp_path / "m.onnx", input_shape, outputs)
    return load_backend(write_yaml(tmp_path / "m.yaml", yaml_text), model)


def _summary(detections):
    return [(d.label, round(d.score, 4), tuple(round(v, 3) for v in d.box)) for d in detections]


YOLOV8 = """\
task: detector
layout: yolov8
input: {size: [64, 64], resize: letterbox, channel_order: rgb, std: [255, 255, 255]}
classes: [person, cup]
"""


def test_yolov8_threshold_classwise_nms_and_letterbox_inverse(tmp_path):
    rows = np.array([  # cx, cy, w, h, p(person), p(cup), in letterboxed input pixels
        [32, 32, 20, 10, 0.9, 0.1],   # kept
        [33, 32, 20, 10, 0.8, 0.0],   # same class, IoU 0.90 with the first: suppressed
        [33, 32, 20, 10, 0.0, 0.7],   # other class: kept (NMS is class-wise)
        [10, 20, 4, 4, 0.19, 0.1],    # below 0.2: dropped
        [50, 40, 6, 6, 0.0, 0.2],     # exactly 0.2: kept
    ], np.float32)
    detector = _detector(tmp_path, YOLOV8, {"output0": rows.T[None]}, [1, 3, 64, 64])
    got = _summary(detector.detect(np.zeros((100, 200, 3), np.uint8), view=2, frame=7))
    # letterbox: scale 0.32, top pad 16; x = u / 0.32, y = (v - 16) / 0.32
    assert got == [
        ("person", 0.9, (22 / 0.32, 11 / 0.32, 20 / 0.32, 10 / 0.32)),
        ("cup", 0.7, (23 / 0.32, 11 / 0.32, 20 / 0.32, 10 / 0.32)),
        ("cup", 0.2, (47 / 0.32, 21 / 0.32, 6 / 0.32, 6 / 0.32)),
    ]


def test_yolov8_rows_layout_and_keep_filter(tmp_path):
    rows = np.array([[32, 32, 20, 10, 0.9, 0.1], [10, 10, 4, 4, 0.0, 0.5]], np.float32)
    detector = _detector(tmp_path, YOLOV8 + "keep: [cup]\n", {"output0": rows[None]}, [1, 3, 64, 64])
    dets = detector.detect(np.zeros((64, 64, 3), np.uint8), view=1, frame=3)
    assert [(d.label, d.view, d.frame, d.box) for d in dets] == [("cup", 1, 3, (8.0, 8.0, 4.0, 4.0))]


YOLOX = """\
task: detector
layout: yolox
input: {size: [64, 64], resize: letterbox, align: top_left, pad_value: 114, channel_order: bgr}
classes: [person, cup]
"""


def _yolox_rows():
    rows = np.zeros((64 + 16 + 4, 7), np.float32)  # strides 8, 16, 32 on a 64 x 64 input
    rows[2 * 8 + 3] = [0.5, 0.25, math.log(2), 0.0, 0.8, 0.5, 0.9]  # stride 8, cell (3, 2)
    rows[64 + 3 * 4 + 1] = [0, 0, 0, 0, 0.5, 0.3, 0.1]              # score 0.15: dropped
    rows[80 + 1] = [0.5, 0.5, math.log(3), math.log(2), 1.0, 0.6, 0.0]  # stride 32, cell (1, 0)
    return rows


EXPECTED_YOLOX = [  # image 128 x 64 -> scale 0.5, no padding on top/left
    ("cup", 0.72, (40.0, 28.0, 24.0, 16.0)),       # (28, 18, 16, 8) / 0.5, clipped at x = 64
    ("person", 0.6, (0.0, 0.0, 64.0, 96.0)),       # (48, 16, 96, 64) / 0.5, clipped
]


def test_yolox_raw_grid_decode(tmp_path):
    detector = _detector(tmp_path, YOLOX, {"output": _yolox_rows()[None]}, [1, 3, 64, 64])
    assert _summary(detector.detect(np.zeros((128, 64, 3), np.uint8))) == EXPECTED_YOLOX


def test_yolox_already_decoded(tmp_path):
    rows = _yolox_rows()
    rows[19, :4] = [28, 18, 16, 8]
    rows[81, :4] = [48, 16, 96, 64]
    rows[77, :4] = [16, 48, 16, 16]
    detector = _detector(tmp_path, YOLOX + "decoded: true\n", {"output": rows[None]}, [1, 3, 64, 64])
    assert _summary(detector.detect(np.zeros((128, 64, 3), np.uint8))) == EXPECTED_YOLOX


def test_yolox_wrong_cell_count(tmp_path):
    detector = _detector(tmp_path, YOLOX, {"output": np.zeros((1, 80, 7))}, [1, 3, 64, 64])
    with pytest.raises(Exception, match=r"expected N = 84 cells for input \(64, 64\)"):
        detector.detect(np.zeros((64, 64, 3), np.uint8))


RETINA = """\
task: detector
layout: retinanet
input: {size: [32, 32], resize: stretch, channel_order: rgb,
        mean: [123.675, 116.28, 103.53], std: [58.395, 57.12, 57.375]}
classes: [cup]
strides: [8, 16]
anchor_sizes: [[16], [32]]
aspect_ratios: [1.0]
"""


def _retina_levels():
    cls0, cls1 = np.full((1, 1, 4, 4), -10.0), np.full((1, 1, 2, 2), -10.0)
    box0, box1 = np.zeros((1, 4, 4, 4)), np.zeros((1, 4, 2, 2))
    cls0[0, 0, 1, 2] = 2.0                                # level 0, y=1, x=2: anchor [8, 0, 24, 16]
    box0[0, :, 1, 2] = [0.1, -0.2, math.log(2), 0.0]
    cls1[0, 0, 1, 0] = 0.0                                # level 1, y=1, x=0: anchor [-16, 0, 16, 32]
    return cls0, cls1, box0, box1


# anchor [8,0,24,16] + deltas -> centre (17.6, 4.8), size 32 x 16 -> [1.6, -3.2, 33.6, 12.8];
# times 2 (64 x 64 image), clipped: [3.2, 0, 64, 25.6].  Second: [-32, 0, 32, 64] -> [0, 0, 32, 64].
EXPECTED_RETINA = [("cup", round(1 / (1 + math.exp(-2)), 4), (3.2, 0.0, 60.8, 25.6)),
                   ("cup", 0.5, (0.0, 0.0, 32.0, 64.0))]


def test_retinanet_per_level_maps(tmp_path):
    cls0, cls1, box0, box1 = _retina_levels()
    outputs = {"cls0": cls0, "cls1": cls1, "box0": box0, "box1": box1}
    detector = _detector(tmp_path, RETINA, outputs, [1, 3, 32, 32])
    assert _summary(detector.detect(np.zeros((64, 64, 3), np.uint8))) == EXPECTED_RETINA


def test_retinanet_concatenated(tmp_path):
    cls0, cls1, box0, box1 = _retina_levels()
    logits = np.concatenate([cls0.reshape(1, -1), cls1.reshape(1, -1)], axis=1)[..., None]
    deltas = np.concatenate([box0.reshape(4, -1).T, box1.reshape(4, -1).T])[None]
    detector = _detector(tmp_path, RETINA, {"logits": logits, "deltas": deltas}, [1, 3, 32, 32])
    assert _summary(detector.detect(np.zeros((64, 64, 3), np.uint8))) == EXPECTED_RETINA


def test_retinanet_level_permutation_matches_torchvision_order(tmp_path):
    """(1, A*K, H, W) maps: row (y*W + x)*A + a, column k reads channel a*K + k."""
    rng = np.random.default_rng(0)
    spec_yaml = RETINA.replace("classes: [cup]", "classes: [cup, person]").replace(
        "aspect_ratios: [1.0]", "aspect_ratios: [0.5, 1.0, 2.0]")
    maps = [rng.normal(-3, 2, (1, 6, 4, 4)), rng.normal(-3, 2, (1, 6, 2, 2)),
            rng.normal(0, 0.3, (1, 12, 4, 4)), rng.normal(0, 0.3, (1, 12, 2, 2))]
    logits, deltas = [], []
    for cls, box in ((maps[0], maps[2]), (maps[1], maps[3])):
        for y in range(cls.shape[2]):
            for x in range(cls.shape[3]):
                for a in range(3):
                    logits.append([cls[0, a * 2 + k, y, x] for k in range(2)])
                    deltas.append([box[0, a * 4 + k, y, x] for k in range(4)])
    image = np.zeros((32, 32, 3), np.uint8)
    per_level = _detector(tmp_path, spec_yaml, dict(zip("abcd", maps, strict=True)), [1, 3, 32, 32])
    (tmp_path / "concat").mkdir()
    concat = _detector(tmp_path / "concat", spec_yaml, {"l": np.array([logits]), "d": np.array([deltas])},
                       [1, 3, 32, 32])
    a, b = _summary(per_level.detect(image)), _summary(concat.detect(image))
    assert a == b
    assert len(a) > 3


def test_torchvision_default_anchor():
    spec = DetectorSpec(classes=("cup",), strides=(8, 16, 32, 64, 128))
    anchors = retinanet_anchors((64, 64), spec, [(8, 8), (4, 4), (2, 2), (1, 1), (1, 1)])
    # torchvision AnchorGenerator, size 32, ratio 0.5: w = 32 * sqrt(2) = 45.25, h = 22.63, rounded halves
    np.testing.assert_array_equal(anchors[0], [-23, -11, 23, 11])
    np.testing.assert_array_equal(anchors[4], [-20, -20, 20, 20])  # ratio 1, size int(32 * 2 ** (1/3)) = 40
    np.testing.assert_array_equal(anchors[9], [-23 + 8, -11, 23 + 8, 11])  # next cell: x + stride
    assert len(anchors) == 9 * (64 + 16 + 4 + 1 + 1)


def test_nms_greedy_and_classwise():
    boxes = np.array([[0, 0, 10, 10], [1, 0, 11, 10], [20, 20, 30, 30], [0, 0, 10, 10]], np.float32)
    scores = np.array([0.9, 0.8, 0.7, 0.6], np.float32)
    assert nms(boxes, scores, 0.5).tolist() == [0, 2]  # IoU(0, 1) = 90 / 110 > 0.5
    assert nms(boxes, scores, 0.9).tolist() == [0, 1, 2]  # 0.818 <= 0.9; box 3 equals box 0
    assert class_nms(boxes, scores, np.array([0, 0, 0, 1]), 0.5).tolist() == [0, 2, 3]
    assert class_nms(boxes[:0], scores[:0], np.zeros(0, int), 0.5).tolist() == []
