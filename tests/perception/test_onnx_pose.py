"""Top-down pose: heatmap and SimCC decoding, affine crop and its inverse, end to end."""

from __future__ import annotations

import numpy as np
import pytest
from onnx_graphs import constant_model, heatmap_model, simcc_model, write_yaml

from kb.errors import PerceptionInputError
from perception.onnx import load_backend

HEATMAP = """\
task: pose
layout: heatmap
input: {size: [16, 12], channel_order: rgb, std: [255, 255, 255]}
"""


def test_heatmap_quarter_offset_and_inverse_affine(tmp_path):
    heatmaps = np.zeros((1, 17, 4, 3), np.float32)
    heatmaps[0, 5, 2, 1] = 0.9          # peak at x=1, y=2
    heatmaps[0, 5, 2, 2] = 0.5          # right neighbour higher than left: x + 0.25
    heatmaps[0, 5, 1, 1] = 0.4          # upper neighbour higher than lower: y - 0.25
    model = constant_model(tmp_path / "m.onnx", [1, 3, 16, 12], {"heatmaps": heatmaps})
    pose = load_backend(write_yaml(tmp_path / "m.yaml", HEATMAP), model)
    [got] = pose.estimate(np.zeros((200, 200, 3), np.uint8), [(100, 50, 30, 40)], view=3, frame=9)
    # input point (1.25 * 4, 1.75 * 4) = (5, 7); crop scale 12 / (30 * 1.25) = 0.32, centre (115, 70)
    np.testing.assert_allclose(got.keypoints[5], [(5 - 6) / 0.32 + 115, (7 - 8) / 0.32 + 70, 0.9], rtol=1e-6)
    assert got.keypoints.shape == (17, 3)
    assert got.keypoints.dtype == np.float32
    assert (got.view, got.frame, got.box) == (3, 9, (100.0, 50.0, 30.0, 40.0))
    assert got.keypoints[0, 2] == 0.0   # flat map: no confidence


def test_simcc_split_ratio_and_min_score(tmp_path):
    x, y = np.zeros((1, 17, 12), np.float32), np.zeros((1, 17, 16), np.float32)
    x[0, :, 5], y[0, :, 9] = 0.7, 0.6
    model = constant_model(tmp_path / "m.onnx", [1, 3, 8, 6], {"simcc_x": x, "simcc_y": y})
    text = "task: pose\nlayout: simcc\ninput: {size: [8, 6]}\nbox_padding: 1.0\n"
    pose = load_backend(write_yaml(tmp_path / "m.yaml", text), model)
    [got] = pose.estimate(np.zeros((64, 64, 3), np.uint8), [(10, 20, 12, 16)], scores=[0.8])
    # (5 / 2, 9 / 2) = (2.5, 4.5) in input; scale 6 / 12 = 0.5, centre (16, 28)
    np.testing.assert_allclose(got.keypoints[:, :2], np.tile([15.0, 29.0], (17, 1)), rtol=1e-6)
    np.testing.assert_allclose(got.keypoints[:, 2], 0.6)
    assert got.score == pytest.approx(0.8)


def test_simcc_wrong_length(tmp_path):
    model = constant_model(tmp_path / "m.onnx", [1, 3, 8, 6],
                           {"simcc_x": np.zeros((1, 17, 6)), "simcc_y": np.zeros((1, 17, 16))})
    pose = load_backend(write_yaml(tmp_path / "m.yaml", "task: pose\nlayout: simcc\ninput: {size: [8, 6]}\n"), model)
    with pytest.raises(PerceptionInputError, match=r"lengths 6 \(x\) and 16 \(y\); expected 12 and 16"):
        pose.estimate(np.zeros((64, 64, 3), np.uint8), [(0, 0, 6, 8)])


def _dotted_frame():
    """Black 240 x 320 BGR frame with a red, a green and a blue Gaussian spot (sigma 5 px)."""
    image = np.zeros((240, 320, 3), np.uint8)
    centres = {2: (130, 80), 1: (150, 130), 0: (110, 60)}   # BGR channel -> (x, y)
    ys, xs = np.mgrid[0:240, 0:320]
    for channel, (cx, cy) in centres.items():
        image[:, :, channel] = np.round(255 * np.exp(-((xs - cx) ** 2 + (ys - cy) ** 2) / (2 * 5.0**2)))
    return image, centres


@pytest.mark.parametrize(("layout", "batch", "tolerance"), [("heatmap", 1, 4.0), ("heatmap", "N", 4.0),
                                                           ("simcc", "N", 2.0)])
def test_end_to_end_crop_finds_coloured_squares(tmp_path, layout, batch, tolerance):
    """Keypoint k reads model channel k % 3 (R, G, B in RGB order): it must land on that square."""
    if layout == "heatmap":
        model = heatmap_model(tmp_path / "m.onnx", 64, 48, 4, batch)
        extra = ""
    else:
        model = simcc_model(tmp_path / "m.onnx", 64, 48, batch)
        extra = "simcc_split_ratio: 1.0\n"
    text = f"task: pose\nlayout: {layout}\ninput: {{size: [64, 48], channel_order: rgb, std: [255, 255, 255]}}\n"
    pose = load_backend(write_yaml(tmp_path / "m.yaml", text + extra), model)
    image, centres = _dotted_frame()
    boxes = [(100, 40, 60, 120), (95, 45, 70, 110)]
    for got in pose.estimate(image, boxes):
        for k in range(17):
            expected = centres[2 - k % 3]    # model channel 0 = R = BGR channel 2
            assert np.hypot(*(got.keypoints[k, :2] - expected)) < tolerance, (k, got.keypoints[k])
            assert got.keypoints[k, 2] > 0.4


def test_no_boxes_no_poses(tmp_path):
    model = heatmap_model(tmp_path / "m.onnx", 16, 12)
    pose = load_backend(write_yaml(tmp_path / "m.yaml", HEATMAP), model)
    assert pose.estimate(np.zeros((20, 20, 3), np.uint8), []) == []


def test_wrong_keypoint_count(tmp_path):
    model = constant_model(tmp_path / "m.onnx", [1, 3, 16, 12], {"heatmaps": np.zeros((1, 16, 4, 3))})
    pose = load_backend(write_yaml(tmp_path / "m.yaml", HEATMAP), model)
    with pytest.raises(PerceptionInputError, match=r"16 keypoint channels .*expected 17 in COCO order"):
        pose.estimate(np.zeros((20, 20, 3), np.uint8), [(0, 0, 10, 10)])
