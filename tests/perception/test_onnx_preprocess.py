"""Pre-processing seen from inside the model: an Identity graph returns the tensor it received."""

from __future__ import annotations

import numpy as np
import pytest
from onnx_graphs import identity_model

from perception.onnx.config import InputSpec, ModelConfig
from perception.onnx.preprocess import (
    Letterbox,
    box_affine,
    image_to_tensor,
    stretch_affine,
    unmap_points,
)
from perception.onnx.session import ModelSession


def _received(tmp_path, image, spec):
    path = identity_model(tmp_path / "id.onnx", [1, 3, *spec.size])
    session = ModelSession(path, ModelConfig("test.yaml", "reid", "embedding", None, spec))
    tensor, box = image_to_tensor(image, spec)
    return session.run(tensor)[0], box


def test_channel_order_and_mean_std(tmp_path):
    image = np.full((4, 8, 3), (10, 20, 30), np.uint8)  # B, G, R
    spec = InputSpec(size=(8, 8), channel_order="rgb", mean=(1, 2, 3), std=(2, 4, 6))
    got, _ = _received(tmp_path, image, spec)
    assert got.shape == (1, 3, 8, 8)
    assert got.dtype == np.float32
    np.testing.assert_allclose(got[0, :, 0, 0], [(30 - 1) / 2, (20 - 2) / 4, (10 - 3) / 6], rtol=1e-6)
    bgr, _ = _received(tmp_path, image, InputSpec(size=(8, 8), channel_order="bgr"))
    np.testing.assert_allclose(bgr[0, :, 3, 3], [10, 20, 30])


def test_letterbox_centre_pads_top_and_bottom(tmp_path):
    image = np.full((100, 200, 3), 200, np.uint8)
    spec = InputSpec(size=(64, 64), resize="letterbox", pad_value=114, channel_order="bgr")
    got, box = _received(tmp_path, image, spec)
    # scale min(64/100, 64/200) = 0.32 -> 64 x 32 image; top pad round(16 - 0.1) = 16
    assert box == Letterbox(0.32, 0.32, 0.0, 16.0)
    column = got[0, 0, :, 10]
    assert (column[:16] == 114).all()
    assert (column[16:48] == 200).all()
    assert (column[48:] == 114).all()


def test_letterbox_top_left(tmp_path):
    image = np.full((100, 200, 3), 200, np.uint8)
    spec = InputSpec(size=(64, 64), resize="letterbox", align="top_left", pad_value=0)
    got, box = _received(tmp_path, image, spec)
    assert box == Letterbox(0.32, 0.32, 0.0, 0.0)
    assert (got[0, :, :32] == 200).all()
    assert (got[0, :, 32:] == 0).all()


def test_stretch_scales_axes_independently(tmp_path):
    image = np.zeros((40, 20, 3), np.uint8)
    image[:, :10] = 255
    got, box = _received(tmp_path, image, InputSpec(size=(10, 10)))
    assert box == Letterbox(0.5, 0.25, 0.0, 0.0)
    assert (got[0, :, :, :4] == 255).all()
    assert (got[0, :, :, 6:] == 0).all()


def test_letterbox_unmap_boxes():
    box = Letterbox(0.32, 0.32, 0.0, 16.0)
    got = box.unmap_boxes(np.array([[10, 20, 30, 40], [-5, 0, 70, 70]], np.float32), width=200, height=100)
    np.testing.assert_allclose(got[0], [10 / 0.32, 4 / 0.32, 30 / 0.32, 24 / 0.32], rtol=1e-6)
    np.testing.assert_allclose(got[1], [0, 0, 200, 100])  # clipped to the image


def test_box_affine_fixes_aspect_and_pads():
    # box 30 x 40 already has the 12:16 aspect; padded 1.25 -> 37.5 x 50, scale 12 / 37.5
    m = box_affine((100, 50, 30, 40), (16, 12), 1.25)
    np.testing.assert_allclose(m, [[0.32, 0, 6 - 0.32 * 115], [0, 0.32, 8 - 0.32 * 70]])
    # a thin box grows in width to the model aspect
    thin = box_affine((0, 0, 10, 40), (16, 12), 1.0)
    assert thin[0, 0] == pytest.approx(12 / 30)
    corners = unmap_points(np.array([[0.0, 0.0], [12.0, 16.0]]), thin)
    np.testing.assert_allclose(corners, [[5 - 15, 0], [5 + 15, 40]])


def test_stretch_affine_maps_box_onto_crop():
    m = stretch_affine((10, 20, 40, 80), (256, 128))
    np.testing.assert_allclose(m @ [10, 20, 1], [0, 0])
    np.testing.assert_allclose(m @ [50, 100, 1], [128, 256])
