"""Matching and metric functions of perception.detect.evaluate, checked by hand."""

from __future__ import annotations

import math

import numpy as np
import pytest

from perception.detect.evaluate import (
    DetectionCounts,
    TruthBox,
    count_frame,
    match_frame,
    reach_angle_error,
)
from perception.records import Detection, Pose


def _det(box, score, label="cup", colour=None):
    attrs = {"colour": {"red": 0.7, "blue": 0.3}} if colour == "red" else (
        {"colour": {"red": 0.2, "blue": 0.8}} if colour == "blue" else {})
    return Detection(0, 0, box, score, label, attrs)


def test_greedy_match_by_score_and_label():
    truths = [TruthBox((0, 0, 10, 10), "cup"), TruthBox((100, 0, 10, 10), "person")]
    dets = [_det((1, 0, 10, 10), 0.5), _det((0, 0, 10, 10), 0.9), _det((100, 0, 10, 10), 0.8)]
    # the 0.9 detection takes the cup; the 0.5 one finds it taken; the cup-labelled box on the person is no match
    assert match_frame(dets, truths) == [(1, 0)]


def test_counts_precision_recall_attributes():
    counts = DetectionCounts()
    truths = [TruthBox((0, 0, 10, 10), "cup", {"colour": "red"}), TruthBox((50, 0, 10, 10), "cup", {"colour": "red"}),
              TruthBox((80, 0, 10, 10), "cup", {"colour": "blue"})]
    dets = [_det((0, 0, 10, 10), 0.9, colour="red"), _det((50, 1, 10, 10), 0.8, colour="blue"),
            _det((200, 200, 10, 10), 0.7)]
    count_frame(counts, dets, truths)
    assert (counts.tp, counts.fp, counts.fn) == (2, 1, 1)
    assert counts.precision == pytest.approx(2 / 3)
    assert counts.recall == pytest.approx(2 / 3)
    assert counts.attribute_accuracy("colour") == pytest.approx(1 / 2)
    assert math.isnan(counts.attribute_accuracy("material"))


def test_ignored_truth_is_neither_missed_nor_false():
    counts = DetectionCounts()
    truths = [TruthBox((0, 0, 10, 10), "cup", ignore=True), TruthBox((40, 0, 10, 10), "cup", ignore=True)]
    count_frame(counts, [_det((0, 0, 10, 10), 0.9)], truths)
    assert (counts.tp, counts.fp, counts.fn) == (0, 0, 0)
    assert math.isnan(counts.precision)


def test_reach_angle_error_side_agnostic():
    true = np.zeros((17, 3), np.float32)
    true[5, :2], true[9, :2] = (10, 10), (11, 30)      # left arm hangs
    true[6, :2], true[10, :2] = (0, 10), (-30, 10)     # right arm reaches image-left
    kp = np.zeros((17, 3), np.float32)
    kp[5, :2], kp[9, :2] = (10, 10), (10, 25)
    kp[6, :2], kp[10, :2] = (0, 10), (-30, 40)         # estimated 45 degrees down from the true direction
    pose = Pose(0, 0, (0, 0, 1, 1), 1.0, kp)
    assert reach_angle_error(pose, true) == pytest.approx(45.0)
