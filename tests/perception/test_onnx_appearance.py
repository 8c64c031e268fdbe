"""Re-id embeddings (L2-normalised) and attribute heads (softmax) on box crops."""

from __future__ import annotations

import numpy as np
import pytest
from onnx_graphs import pooled_model, write_yaml

from perception.onnx import load_backend, with_appearance
from perception.records import Detection


def _two_colour_frame():
    image = np.zeros((240, 320, 3), np.uint8)
    image[:, :160] = (255, 0, 0)      # left half blue (BGR)
    image[:, 160:] = (0, 0, 255)      # right half red
    return image


EMBED = np.array([[1, 0, 2], [0, 3, 0], [0, 0, 2], [1, 1, 1]], np.float32)  # (D=4, RGB)


@pytest.mark.parametrize("batch", [1, "N"])
def test_reid_embedding_is_l2_normalised_crop_feature(tmp_path, batch):
    model = pooled_model(tmp_path / "m.onnx", 256, 128, {"embedding": EMBED}, batch)
    text = "task: reid\ninput: {size: [256, 128], channel_order: rgb, std: [255, 255, 255]}\n"
    reid = load_backend(write_yaml(tmp_path / "m.yaml", text), model)
    got = reid.embed(_two_colour_frame(), [(10, 10, 100, 200), (200, 20, 80, 200)])
    blue, red = EMBED[:, 2], EMBED[:, 0]      # crop means are (0, 0, 1) and (1, 0, 0) in RGB
    np.testing.assert_allclose(got, [blue / np.linalg.norm(blue), red / np.linalg.norm(red)], rtol=1e-5)
    assert got.dtype == np.float32


def test_reid_without_normalisation(tmp_path):
    model = pooled_model(tmp_path / "m.onnx", 16, 8, {"embedding": EMBED})
    text = "task: reid\ninput: {size: [16, 8], channel_order: rgb, std: [255, 255, 255]}\nnormalise: false\n"
    reid = load_backend(write_yaml(tmp_path / "m.yaml", text), model)
    np.testing.assert_allclose(reid.embed(_two_colour_frame(), [(200, 20, 80, 200)])[0], EMBED[:, 0], rtol=1e-5)


ATTRS = """\
task: attributes
input: {size: [32, 32], channel_order: rgb, std: [51, 51, 51]}
heads:
  colour: {output: colour_logits, labels: [red, green, blue]}
  material: {output: material_logits, labels: [plastic, paper]}
"""


def test_attribute_softmax_heads_and_with_appearance(tmp_path):
    heads = {"colour_logits": np.eye(3, dtype=np.float32),
             "material_logits": np.array([[1, 0, 0], [0, 0, 1]], np.float32)}
    model = pooled_model(tmp_path / "m.onnx", 32, 32, heads, "N")
    classifier = load_backend(write_yaml(tmp_path / "m.yaml", ATTRS), model)
    detections = [Detection(0, 4, (200, 20, 80, 80), 0.9, "cup", {"size": {"small": 1.0}})]
    [det] = with_appearance(detections, _two_colour_frame(), classifier=classifier)
    # red crop / std 51 -> RGB (5, 0, 0): colour logits (5, 0, 0), material logits (5, 0)
    e5 = np.exp(5.0)
    assert det.attributes["colour"] == pytest.approx({"red": e5 / (e5 + 2), "green": 1 / (e5 + 2),
                                                      "blue": 1 / (e5 + 2)})
    assert det.attributes["material"] == pytest.approx({"plastic": e5 / (e5 + 1), "paper": 1 / (e5 + 1)})
    assert det.attributes["size"] == {"small": 1.0}
    assert (det.view, det.frame, det.box, det.label) == (0, 4, (200, 20, 80, 80), "cup")


def test_label_count_mismatch(tmp_path):
    model = pooled_model(tmp_path / "m.onnx", 32, 32, {"colour_logits": np.eye(3), "material_logits": np.eye(3)})
    classifier = load_backend(write_yaml(tmp_path / "m.yaml", ATTRS), model)
    with pytest.raises(Exception, match=r"heads\.material\.labels: 2 labels but output 'material_logits' has 3"):
        classifier.classify(_two_colour_frame(), [(0, 0, 10, 10)])
