"""The held-cup bridging of the built-in detector, the LDA material model, the histogram median.

Frames are hand-drawn (tests/perception/synthetic.py): a red cup held in a person's reaching
hand, a skin-coloured band drawn across its middle as a holding hand; without bridging it is two
flat halves (no cup shape), with it one cup whose box is the whole cup.
"""

from __future__ import annotations

import cv2
import numpy as np
import pytest
from synthetic import background, draw_cup, draw_person

from perception.detect import BackgroundModel, BuiltinDetector, BuiltinParams
from perception.detect.background import _median_u8
from perception.detect.material import MaterialModel

SKIN = (110, 140, 190)


def _held_cup_frame() -> tuple[np.ndarray, tuple[int, int, int, int]]:
    image = background()
    pts = draw_person(image, 120, 150, 220, reach=60)
    hx, hy = pts["r_hand"]
    box = draw_cup(image, hx + 2, hy - 10, "red", w=14, h=22)
    cv2.rectangle(image, (hx - 8, hy - 2), (hx + 18, hy + 5), SKIN, -1)  # fingers across the cup
    return image, box


def _cups(params: BuiltinParams | None = None) -> list:
    image, _ = _held_cup_frame()
    found = BuiltinDetector(BackgroundModel(background()), params).detect(image)
    return [d for d in found.detections if d.label == "cup"]


def test_a_cup_split_by_a_hand_is_found_whole():
    _, (x, y, w, h) = _held_cup_frame()
    cups = _cups()
    assert len(cups) == 1
    bx, by, bw, bh = cups[0].box
    assert abs(bx - x) <= 1 and abs(by - y) <= 1 and abs(bw - w) <= 1 and abs(bh - h) <= 1
    assert max(cups[0].attributes["colour"], key=cups[0].attributes["colour"].get) == "red"
    assert cups[0].attributes["material"] == pytest.approx({m: 1 / 3 for m in ("plastic", "paper", "ceramic")})
    assert cups[0].score <= 0.7  # found only across a hand: scaled by hand_score


def test_without_bridging_the_halves_are_no_cup():
    assert _cups(BuiltinParams(hand_share=99.0)) == []


def test_lda_separates_correlated_classes_that_nearest_centroid_confuses():
    # two features that vary together within a class (as size moves several statistics);
    # the classes differ along the direction of least within-class variance
    rng = np.random.default_rng(0)
    names = ("plastic", "paper", "ceramic")
    centres = {"plastic": (0.0, 0.0), "paper": (0.15, -0.15), "ceramic": (-0.15, 0.15)}
    common = rng.normal(0, 1.0, (600, 1))
    labels = [names[i % 3] for i in range(600)]
    feats = np.hstack([common, common]) + rng.normal(0, 0.05, (600, 2)) + np.array([centres[m] for m in labels])
    feats = np.hstack([feats, rng.normal(0, 1, (600, 5))]).astype(np.float32)
    lda = MaterialModel.fit(feats, labels)
    nearest = MaterialModel.fit(feats, labels, covariance=False)

    def accuracy(model: MaterialModel) -> float:
        hits = [max(p := model.from_features(f), key=p.get) == m for f, m in zip(feats, labels, strict=True)]
        return float(np.mean(hits))

    assert accuracy(lda) > 0.95
    assert accuracy(nearest) < 0.7
    again = MaterialModel.from_json(lda.to_json())
    assert again.from_features(feats[0]) == pytest.approx(lda.from_features(feats[0]), abs=1e-4)


def test_shipped_material_model_has_a_covariance_per_colour():
    model = MaterialModel.default()
    assert sorted(model.precision) == ["*", "black", "blue", "red", "white"]
    probs = model.from_features(np.zeros(7, np.float32), "red")
    assert sum(probs.values()) == pytest.approx(1.0)


@pytest.mark.parametrize("shape", [(1, 1), (1, 2), (3, 4), (240, 320)])
def test_histogram_median_equals_numpy_median(shape):
    rng = np.random.default_rng(1)
    for _ in range(20):
        image = rng.integers(0, 256, (*shape, 3), dtype=np.uint8)
        assert _median_u8(image) == float(np.median(image[:, :, 0]))
