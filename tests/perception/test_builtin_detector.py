"""The built-in OpenCV detector on hand-drawn frames (tests/perception/synthetic.py)."""

from __future__ import annotations

import numpy as np
import pytest
from synthetic import background, draw_cup, draw_person

from perception.detect import BackgroundModel, BuiltinDetector
from perception.detect.colour import colour_probabilities, hsv_histogram
from perception.detect.material import MaterialModel, material_features


def _iou(a, b):
    ax1, ay1, bx1, by1 = a[0] + a[2], a[1] + a[3], b[0] + b[2], b[1] + b[3]
    iw = max(0.0, min(ax1, bx1) - max(a[0], b[0]))
    ih = max(0.0, min(ay1, by1) - max(a[1], b[1]))
    inter = iw * ih
    return inter / (a[2] * a[3] + b[2] * b[3] - inter)


def _scene(reach=0):
    image = background()
    truth = [(draw_cup(image, 230 + 40 * i, 262, colour), colour)
             for i, colour in enumerate(["red", "blue", "white", "black", "red", "white"])]
    truth.append((draw_cup(image, 300, 120, "blue", 7, 9), "blue"))     # a small cup on the wall shelf
    pts = draw_person(image, 120, 150, 220, reach=reach)
    return image, truth, pts


def test_empty_background_has_no_detections():
    detector = BuiltinDetector(BackgroundModel(background()))
    result = detector.detect(background())
    assert result.detections == ()
    assert result.poses == ()


def test_every_cup_found_with_its_colour():
    image, truth, _ = _scene()
    detector = BuiltinDetector(BackgroundModel(background()))
    cups = [d for d in detector.detect(image, view=1, frame=5).detections if d.label == "cup"]
    assert len(cups) == len(truth)
    for box, colour in truth:
        best = max(cups, key=lambda d: _iou(d.box, box))
        assert _iou(best.box, box) > 0.7, (box, best.box)
        assert max(best.attributes["colour"], key=best.attributes["colour"].get) == colour
        assert sum(best.attributes["colour"].values()) == pytest.approx(1.0)
        assert 0.2 <= best.score <= 1.0
        assert best.feature.shape == (72,)
        assert np.linalg.norm(best.feature) == pytest.approx(1.0)
        assert (best.view, best.frame) == (1, 5)


def test_person_box_and_reaching_arm():
    image, _, pts = _scene(reach=50)
    detector = BuiltinDetector(BackgroundModel(background()))
    result = detector.detect(image)
    people = [d for d in result.detections if d.label == "person"]
    assert len(people) == 1
    _x, y, _w, h = people[0].box
    assert abs(y - 150) < 8                 # head circle top
    assert abs((y + h) - (150 + 220)) < 8
    [pose] = result.poses
    wrist = pose.keypoints[9]               # person's left = image right: the stretched arm
    assert np.hypot(*(wrist[:2] - pts["r_hand"])) < 10
    assert wrist[2] >= 0.8
    resting = pose.keypoints[10]
    assert resting[2] < 0.5                 # not stretched: low confidence
    direction = wrist[:2] - pose.keypoints[5, :2]
    assert direction[0] > 0                 # reaching toward image right


def test_people_need_a_background_model():
    image, _truth, _ = _scene()
    result = BuiltinDetector(None).detect(image)
    assert all(d.label == "cup" for d in result.detections)
    assert result.poses == ()


def test_lighting_change_does_not_make_foreground():
    dimmer = (background().astype(np.float32) * 0.85).astype(np.uint8)
    result = BuiltinDetector(BackgroundModel(background())).detect(dimmer)
    assert [d for d in result.detections if d.label == "person"] == []


def test_colour_probabilities_pure_prototypes():
    import cv2

    red = cv2.cvtColor(np.array([[(40, 40, 200)] * 5], np.uint8), cv2.COLOR_BGR2Lab)[0]
    probs = colour_probabilities(red, 18.0)
    assert max(probs, key=probs.get) == "red"
    assert probs["red"] > 0.95
    assert colour_probabilities(red[:0], 18.0) == {c: 0.25 for c in ("red", "blue", "white", "black")}


def test_hsv_histogram_is_normalised_and_mask_limited():
    hsv = np.zeros((4, 4, 3), np.uint8)
    hsv[:2] = (0, 255, 255)
    hsv[2:] = (120, 255, 255)
    mask = np.zeros((4, 4), np.uint8)
    mask[:2] = 255
    hist = hsv_histogram(hsv, mask)
    assert np.count_nonzero(hist) == 1
    assert np.linalg.norm(hist) == pytest.approx(1.0)


def _material_crop(material, seed):
    """12 x 12 HSV crop: plastic saturated + highlight, paper noisy matte, ceramic pale + highlight."""
    rng = np.random.default_rng(seed)
    hsv = np.zeros((12, 12, 3), np.uint8)
    if material == "plastic":
        hsv[:] = (0, 200, 180)
    elif material == "paper":
        hsv[:] = (0, 120, 150)
        hsv[:, :, 2] = np.clip(150 + rng.normal(0, 25, (12, 12)), 0, 255)
    else:
        hsv[:] = (0, 30, 200)
    if material != "paper":
        hsv[3:6, 4:7] = (0, 20, 250)
    hsv[:, :, 2] = np.clip(hsv[:, :, 2] + rng.normal(0, 2, (12, 12)), 0, 255)
    return hsv


def test_material_model_default_uniform_and_fit():
    mask = np.full((12, 12), 255, np.uint8)
    assert MaterialModel.uniform().probabilities(_material_crop("paper", 0), mask) == pytest.approx(
        {"plastic": 1 / 3, "paper": 1 / 3, "ceramic": 1 / 3})
    names = ["plastic", "paper", "ceramic"]
    train = [(m, seed) for seed in range(5) for m in names]
    feats = np.stack([material_features(_material_crop(m, seed), mask) for m, seed in train])
    model = MaterialModel.fit(feats, [m for m, _ in train])
    for seed in range(100, 105):          # held-out crops
        for m in names:
            probs = model.probabilities(_material_crop(m, seed), mask)
            assert max(probs, key=probs.get) == m
            assert sum(probs.values()) == pytest.approx(1.0)
