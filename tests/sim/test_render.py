"""Renderer: deterministic pixels, objects drawn where the ground truth says, video output."""

from __future__ import annotations

from pathlib import Path

import cv2
import numpy as np
import pytest

from perception.sim import build_scene
from perception.sim.drawing import BGR
from perception.sim.groundtruth import VISIBLE
from perception.sim.render import RenderOptions, ViewRenderer, render_view


@pytest.fixture(scope="module")
def scene():
    return build_scene("fig3_twin_cups", seed=0, frames=260, views=2)


def test_rendering_is_deterministic(scene) -> None:
    a = ViewRenderer(scene.timeline, 0).frame(120)
    b = ViewRenderer(scene.timeline, 0).frame(120)
    assert a.shape == (480, 640, 3)
    assert a.dtype == np.uint8
    assert np.array_equal(a, b)


def test_visible_cups_show_their_colour(scene) -> None:
    r = ViewRenderer(scene.timeline, 1, RenderOptions(noise_sigma=0.0, light_amplitude=0.0))
    f = 250
    img = r.frame(f).astype(float)
    vt = scene.truths[1]
    checked = 0
    for o in np.flatnonzero((vt.obj_reason[f] == VISIBLE) & (vt.obj_vis[f] > 0.95)):
        x, y, w, h = vt.obj_box[f, o]
        patch = img[int(y + 0.3 * h):int(y + 0.8 * h), int(x + 0.25 * w):int(x + 0.75 * w)].reshape(-1, 3)
        want = np.array(BGR[scene.world.objects[o].attr("colour")], float)
        others = [np.array(c, float) for n, c in BGR.items() if n != scene.world.objects[o].attr("colour")]
        med = np.median(patch, axis=0)
        # the median pixel inside the box is nearer the cup's own colour than any other cup colour
        assert np.linalg.norm(med - want) < min(np.linalg.norm(med - c) for c in others)
        checked += 1
    assert checked >= 3


def test_video_file_is_written(tmp_path: Path, scene) -> None:
    path = render_view(scene.timeline, 0, tmp_path, "video", frames=range(10))
    cap = cv2.VideoCapture(str(path))
    n = int(cap.get(cv2.CAP_PROP_FRAME_COUNT))
    ok, frame = cap.read()
    cap.release()
    assert ok
    assert frame.shape == (480, 640, 3)
    assert n == 10


def test_png_folder(tmp_path: Path, scene) -> None:
    d = render_view(scene.timeline, 1, tmp_path, "png", frames=range(3))
    assert sorted(p.name for p in d.iterdir()) == ["000000.png", "000001.png", "000002.png"]


def test_instance_masks_match_the_picture(scene) -> None:
    from perception.sim.api import track_id
    from perception.sim.masks import label_frame

    r = ViewRenderer(scene.timeline, 1, RenderOptions(noise_sigma=0.0, light_amplitude=0.0))
    f = 250
    labels, img = label_frame(r, f), r.frame(f).astype(float)
    vt = scene.truths[1]
    checked = 0
    for o in np.flatnonzero((vt.obj_reason[f] == VISIBLE) & (vt.obj_vis[f] > 0.95)):
        mine = labels == track_id(scene.world, "object", int(o))
        x, y, w, h = vt.obj_box[f, o]
        assert mine[int(y + h / 2), int(x + w / 2)]
        want = np.array(BGR[scene.world.objects[o].attr("colour")], float)
        others = [np.array(c, float) for n, c in BGR.items() if n != scene.world.objects[o].attr("colour")]
        med = np.median(img[mine], axis=0)
        assert np.linalg.norm(med - want) < min(np.linalg.norm(med - c) for c in others)
        checked += 1
    assert checked >= 3
    assert labels.dtype == np.uint16
