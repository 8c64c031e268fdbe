"""The ``beliefkb perception`` commands, run as the installed console script."""

from __future__ import annotations

import json

import cv2
import numpy as np
from onnx_graphs import constant_model, heatmap_model, write_yaml

DETECTOR = """\
task: detector
layout: yolov8
model: det.onnx
input: {size: [64, 64], resize: letterbox, channel_order: rgb, std: [255, 255, 255]}
classes: [person, cup]
"""
POSE = "task: pose\nlayout: heatmap\nmodel: pose.onnx\ninput: {size: [64, 48], std: [255, 255, 255]}\n"


def _setup(tmp_path, lengths=(3, 3)):
    rows = np.array([[32, 32, 20, 30, 0.9, 0.0], [10, 10, 4, 4, 0.0, 0.5]], np.float32)
    constant_model(tmp_path / "det.onnx", [1, 3, 64, 64], {"output0": rows.T[None]})
    heatmap_model(tmp_path / "pose.onnx", 64, 48)
    write_yaml(tmp_path / "det.yaml", DETECTOR)
    write_yaml(tmp_path / "pose.yaml", POSE)
    views = []
    for v, n in enumerate(lengths):
        folder = tmp_path / f"view{v}"
        folder.mkdir()
        for i in range(n):
            cv2.imwrite(str(folder / f"{i:04d}.png"), np.zeros((64, 64, 3), np.uint8))
        views.append(str(folder))
    return views


def test_check_model(script_runner, tmp_path):
    _setup(tmp_path)
    result = script_runner.run(["beliefkb", "perception", "check-model", str(tmp_path / "det.yaml")])
    assert result.returncode == 0, result.stderr
    assert result.stdout == ("task detector, layout yolov8, input images (1, 3, 64, 64), letterbox rgb\n"
                             "outputs: output0\n")


def test_detect_writes_detections_and_poses(script_runner, tmp_path):
    views = _setup(tmp_path)
    out = tmp_path / "dets.jsonl"
    result = script_runner.run(["beliefkb", "perception", "detect", *views, "--detector", str(tmp_path / "det.yaml"),
                                "--pose", str(tmp_path / "pose.yaml"), "-o", str(out)])
    assert result.returncode == 0, result.stderr
    assert result.stdout.splitlines()[-1] == f"18 records written to {out}"  # 2 views x 3 frames x (2 boxes + 1 pose)
    rows = [json.loads(line) for line in out.read_text().splitlines()]
    assert [(r["view"], r["frame"], r["kind"]) for r in rows[:3]] == [(0, 0, "detection"), (0, 0, "detection"),
                                                                     (0, 0, "pose")]
    assert rows[0]["label"] == "person"
    assert rows[0]["box"] == [22.0, 17.0, 20.0, 30.0]
    assert len(rows[2]["keypoints"]) == 17


def test_detect_strict_refuses_unequal_views(script_runner, tmp_path):
    views = _setup(tmp_path, lengths=(3, 2))
    result = script_runner.run(["beliefkb", "perception", "detect", *views, "--detector", str(tmp_path / "det.yaml"),
                                "--strict", "-o", str(tmp_path / "d.jsonl")])
    assert result.returncode == 2
    assert "different frame counts (view 0 (view0): 3, view 1 (view1): 2)" in result.stderr
    assert "Traceback" not in result.stderr
    assert not (tmp_path / "d.jsonl").exists()


def test_detect_refuses_yaml_of_other_task(script_runner, tmp_path):
    views = _setup(tmp_path)
    result = script_runner.run(["beliefkb", "perception", "detect", *views, "--detector", str(tmp_path / "pose.yaml"),
                                "-o", str(tmp_path / "d.jsonl")])
    assert result.returncode == 2
    assert "pose.yaml: task: found 'pose'; expected 'detector' here" in result.stderr


def test_detect_builtin_by_default(script_runner, tmp_path):
    from synthetic import background, draw_cup, draw_person

    folder = tmp_path / "cam"
    folder.mkdir()
    for i in range(7):
        image = background()
        draw_cup(image, 250, 262, "red")
        if i >= 5:      # the person walks in late: the median background stays empty
            draw_person(image, 100 + 10 * i, 150, 220)
        cv2.imwrite(str(folder / f"{i}.png"), image)
    out = tmp_path / "dets.jsonl"
    result = script_runner.run(["beliefkb", "perception", "detect", str(folder), "-o", str(out), "--hide-progress"])
    assert result.returncode == 0, result.stderr
    rows = [json.loads(line) for line in out.read_text().splitlines()]
    cups = [r for r in rows if r.get("label") == "cup"]
    people = [r for r in rows if r.get("label") == "person"]
    poses = [r for r in rows if r["kind"] == "pose"]
    assert [r["frame"] for r in cups] == list(range(7))
    assert all(max(r["attributes"]["colour"], key=r["attributes"]["colour"].get) == "red" for r in cups)
    assert [r["frame"] for r in people] == [5, 6]
    assert [r["frame"] for r in poses] == [5, 6]


def test_detect_builtin_with_plate(script_runner, tmp_path):
    from synthetic import background, draw_cup, draw_person

    folder = tmp_path / "cam"
    folder.mkdir()
    for i in range(3):      # the person never moves: a median background would swallow them
        image = background()
        draw_cup(image, 250, 262, "red")
        draw_person(image, 120, 150, 220)
        cv2.imwrite(str(folder / f"{i}.png"), image)
    cv2.imwrite(str(tmp_path / "plate.png"), background())
    out = tmp_path / "dets.jsonl"
    args = ["beliefkb", "perception", "detect", str(folder), "-o", str(out), "--hide-progress"]
    result = script_runner.run([*args, "--plate", str(tmp_path / "plate.png")])
    assert result.returncode == 0, result.stderr
    rows = [json.loads(line) for line in out.read_text().splitlines()]
    assert [r["frame"] for r in rows if r.get("label") == "person"] == [0, 1, 2]
    assert [r["frame"] for r in rows if r.get("label") == "cup"] == [0, 1, 2]
    bad = script_runner.run([*args, "--plate", str(tmp_path / "plate.png"), "--plate", str(tmp_path / "x.png")])
    assert bad.returncode == 2
    assert "--plate: 2 images for 1 views; expected one empty-room image per view" in bad.stderr


def test_builtin_detector_with_user_pose_model(script_runner, tmp_path):
    from synthetic import background, draw_person

    _setup(tmp_path)        # writes pose.yaml + pose.onnx (a 64 x 48 heatmap graph)
    folder = tmp_path / "cam"
    folder.mkdir()
    image = background()
    draw_person(image, 120, 150, 220)
    cv2.imwrite(str(folder / "0.png"), image)
    cv2.imwrite(str(tmp_path / "plate.png"), background())
    out = tmp_path / "dets.jsonl"
    result = script_runner.run(["beliefkb", "perception", "detect", str(folder), "--plate", str(tmp_path / "plate.png"),
                                "--pose", str(tmp_path / "pose.yaml"), "-o", str(out), "--hide-progress"])
    assert result.returncode == 0, result.stderr
    rows = [json.loads(line) for line in out.read_text().splitlines()]
    [person] = [r for r in rows if r.get("label") == "person"]
    [pose] = [r for r in rows if r["kind"] == "pose"]
    assert pose["box"] == person["box"]
    from perception.onnx import load_backend

    expected = load_backend(tmp_path / "pose.yaml").estimate(image, [tuple(person["box"])])[0].keypoints
    np.testing.assert_allclose(pose["keypoints"], expected, atol=2e-3)   # the user model's keypoints, not the silhouette's
