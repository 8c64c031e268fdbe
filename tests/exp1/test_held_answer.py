"""The held, undetected object's answer (queries/exp1_held.py): torso test and wrist fit."""

from __future__ import annotations

from types import SimpleNamespace

import numpy as np

from queries import exp1_held
from queries.exp1_held import (
    CARRY_WRIST,
    L_HIP,
    L_SHOULDER,
    R_HIP,
    R_SHOULDER,
    behind_torso,
    wrist_point,
)

BOX = np.array([100.0, 100.0, 60.0, 170.0])  # person box x, y, w, h (px)


def _pose(back_to_view: bool, wrist: tuple[float, float]) -> np.ndarray:
    """(17, 3) keypoints of an upright person in BOX, seen from the front or from behind."""
    kp = np.zeros((17, 3))
    kp[:, 2] = 0.9
    left, right = (
        (110.0, 150.0) if back_to_view else (150.0, 110.0)
    )  # image x of the left / right side
    kp[L_SHOULDER, :2], kp[R_SHOULDER, :2] = (left, 130.0), (right, 130.0)
    kp[L_HIP, :2], kp[R_HIP, :2] = (
        (left + 5, 190.0),
        (right - 5 if back_to_view else right + 5, 190.0),
    )
    kp[CARRY_WRIST, :2] = wrist
    return kp


def test_cup_in_front_of_the_chest_is_hidden_only_from_behind() -> None:
    chest = (132.0, 165.0)  # on the neck-pelvis line
    assert behind_torso(_pose(True, chest), BOX)
    assert not behind_torso(_pose(False, chest), BOX)  # facing the view: the cup is in front
    beside = (180.0, 165.0)  # 0.29 box heights from the line: outside the torso's outline
    assert not behind_torso(_pose(True, beside), BOX)


def _index(track: np.ndarray, conf: np.ndarray) -> SimpleNamespace:
    """A minimal stand-in for queries.exp1._Index: one agent (0) seen in view 0 at frames 0..T-1."""
    n = len(track)
    kp = np.zeros((n, 17, 3), np.float32)
    kp[:, CARRY_WRIST, :2], kp[:, CARRY_WRIST, 2] = track, conf
    poses = [SimpleNamespace(keypoints=kp, box=np.tile(BOX, (n, 1)))]
    return SimpleNamespace(a_frame=np.arange(n), a_view=np.zeros(n, np.int64), a_ent=np.zeros(n, np.int64),
                           a_row=np.arange(n), poses=poses)  # fmt: skip


def test_wrist_line_ignores_unseen_keypoints_and_follows_a_jump() -> None:
    rng = np.random.default_rng(0)
    t = np.arange(20, dtype=np.float64)
    track = np.column_stack([200 + 2.0 * t, 150 - 1.0 * t]) + rng.normal(0, 0.5, (20, 2))
    conf = np.full(20, 0.9)
    clean = track.copy()
    track[9], conf[9] = track[9] + 40.0, 0.1  # an occluded, far-off keypoint next to t_q = 10
    got = wrist_point(_index(track, conf), 0, 0, 10, 10)
    assert np.linalg.norm(got - (200 + 2.0 * 10, 150 - 10.0)) < 2.0
    jumped = clean.copy()
    jumped[11:] += np.array([80.0, 0.0])  # the wrist's track jumps between frames 10 and 11
    got = wrist_point(_index(jumped, np.full(20, 0.9)), 0, 0, 10, 10)
    assert np.linalg.norm(got - (220.0, 140.0)) < 3.0  # the side before the jump, not a blend
    assert exp1_held.JUMP_FACTOR > 1


def test_boxes_are_clipped_to_the_image_like_the_truth() -> None:
    size = np.array([640.0, 480.0])
    got = exp1_held._clip(np.array([-9.0, 470.0, 20.0, 20.0]), size)
    assert np.allclose(got, [0.0, 470.0, 11.0, 10.0])
    inside = np.array([10.0, 20.0, 30.0, 40.0])
    assert np.array_equal(exp1_held._clip(inside, size), inside)


def test_triangulate_recovers_a_point_seen_by_two_cameras() -> None:
    k = np.array([[500.0, 0.0, 320.0], [0.0, 500.0, 240.0], [0.0, 0.0, 1.0]])
    cams = []
    for x in (0.0, 2.0):  # two cameras 2 m apart looking along +y
        r = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]])
        cams.append(k @ np.column_stack([r, -r @ np.array([x, 0.0, 1.5])]))
    point = np.array([0.7, 3.0, 1.1])
    uv = np.array([(c @ np.append(point, 1.0))[:2] / (c @ np.append(point, 1.0))[2] for c in cams])
    assert np.allclose(exp1_held.triangulate(np.array(cams), uv), point, atol=1e-9)


def test_wrist_box_uses_the_holders_detections_next_to_an_undetected_frame() -> None:
    t = np.arange(20, dtype=np.float64)
    track = np.column_stack([200 + 2.0 * t, 150 - 1.0 * t])
    ix = _index(track, np.full(20, 0.9))
    keep = ix.a_frame != 10  # the holder is not detected at t_q = 10
    for name in ("a_frame", "a_view", "a_ent", "a_row"):
        setattr(ix, name, getattr(ix, name)[keep])
    ix.rig = SimpleNamespace(size=np.array([[640.0, 480.0]]))
    ix.entity, ix.view, ix.frame = np.zeros(1, np.int64), np.zeros(1, np.int64), np.array([3])
    ix.box = np.array([[0.0, 0.0, 9.0, 12.0]])  # the entity's own detection, 7 frames earlier
    view, box = exp1_held.wrist_box(ix, 0, 10, 0)
    assert view == 0
    assert np.allclose(box[:2] + box[2:] / 2, (220.0, 140.0), atol=1e-6)
    assert np.allclose(box[2:], (9.0, 12.0))
    assert exp1_held.wrist_box(ix, 0, 40, 0) is None  # no detection of the holder within +-2 frames
