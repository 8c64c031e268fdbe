"""Tiny ONNX graphs, built with ``onnx.helper``, that reproduce each model output layout.

No weights are downloaded: each graph either emits constant tensors with a given
layout (plus ``0 * mean(input)`` so the input is used) or computes a simple,
hand-predictable function of its input (identity, pooling, 1x1 convolutions).
IR version and opset are set explicitly for the installed onnxruntime.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import onnx
from onnx import TensorProto, helper, numpy_helper

IR_VERSION = 8
OPSET = 17


def _save(nodes, inputs, outputs, inits, path: Path) -> Path:
    graph = helper.make_graph(nodes, "tiny", inputs, outputs, initializer=inits)
    model = helper.make_model(graph, opset_imports=[helper.make_opsetid("", OPSET)],
                              ir_version=IR_VERSION, producer_name="beliefkb-tests")
    onnx.checker.check_model(model)
    onnx.save(model, str(path))
    return path


def _image_input(shape) -> onnx.ValueInfoProto:
    return helper.make_tensor_value_info("images", TensorProto.FLOAT, list(shape))


def constant_model(path: Path, input_shape, outputs: dict[str, np.ndarray]) -> Path:
    """Graph whose outputs are the given constants (input used through 0 * mean)."""
    nodes = [helper.make_node("ReduceMean", ["images"], ["mean"], keepdims=0),
             helper.make_node("Mul", ["mean", "zero"], ["nothing"])]
    inits = [numpy_helper.from_array(np.zeros((), np.float32), "zero")]
    values = []
    for name, array in outputs.items():
        inits.append(numpy_helper.from_array(array.astype(np.float32), f"{name}_const"))
        nodes.append(helper.make_node("Add", [f"{name}_const", "nothing"], [name]))
        values.append(helper.make_tensor_value_info(name, TensorProto.FLOAT, list(array.shape)))
    return _save(nodes, [_image_input(input_shape)], values, inits, path)


def identity_model(path: Path, input_shape) -> Path:
    """Graph returning its input tensor, to inspect pre-processing exactly."""
    nodes = [helper.make_node("Identity", ["images"], ["tensor"])]
    out = helper.make_tensor_value_info("tensor", TensorProto.FLOAT, list(input_shape))
    return _save(nodes, [_image_input(input_shape)], [out], [], path)


def _channel_conv(name: str, src: str, dst: str, channels: int) -> tuple[onnx.NodeProto, onnx.TensorProto]:
    """1x1 conv making output channel k a copy of input channel k % 3."""
    weight = np.zeros((channels, 3, 1, 1), np.float32)
    weight[np.arange(channels), np.arange(channels) % 3] = 1.0
    return helper.make_node("Conv", [src, name], [dst]), numpy_helper.from_array(weight, name)


def heatmap_model(path: Path, height: int, width: int, stride: int = 4, batch: int | str = 1) -> Path:
    """(B,3,H,W) -> (B,17,H/s,W/s): keypoint k's heatmap = mean of input channel k % 3.

    Cell (i, j) averages the (s+1) x (s+1) window centred on input pixel (s*i, s*j), the
    convention heatmap models are trained with (input u <-> heatmap u / s).
    """
    half = stride // 2
    pool = helper.make_node("AveragePool", ["images"], ["pooled"], kernel_shape=[stride + 1, stride + 1],
                            strides=[stride, stride], pads=[half, half, half, half])
    conv, weight = _channel_conv("w", "pooled", "heatmaps", 17)
    out = helper.make_tensor_value_info("heatmaps", TensorProto.FLOAT, [batch, 17, height // stride, width // stride])
    return _save([pool, conv], [_image_input([batch, 3, height, width])], [out], [weight], path)


def simcc_model(path: Path, height: int, width: int, batch: int | str = 1) -> Path:
    """(B,3,H,W) -> simcc_x (B,17,W) = column max of channel k % 3, simcc_y (B,17,H) = row max."""
    nodes, inits = [], [numpy_helper.from_array(np.array([2], np.int64), "ax2"),
                        numpy_helper.from_array(np.array([3], np.int64), "ax3")]
    for name, axis, squeeze, _length in (("simcc_x", 2, "ax2", width), ("simcc_y", 3, "ax3", height)):
        conv, weight = _channel_conv(f"w_{name}", f"max_{name}", f"conv_{name}", 17)
        nodes += [helper.make_node("ReduceMax", ["images"], [f"max_{name}"], axes=[axis], keepdims=1), conv,
                  helper.make_node("Squeeze", [f"conv_{name}", squeeze], [name])]
        inits.append(weight)
    outs = [helper.make_tensor_value_info("simcc_x", TensorProto.FLOAT, [batch, 17, width]),
            helper.make_tensor_value_info("simcc_y", TensorProto.FLOAT, [batch, 17, height])]
    return _save(nodes, [_image_input([batch, 3, height, width])], outs, inits, path)


def pooled_model(path: Path, height: int, width: int, heads: dict[str, np.ndarray], batch: int | str = 1) -> Path:
    """(B,3,H,W) -> per head: GlobalAveragePool then a linear map (D, 3) -> (B, D)."""
    nodes = [helper.make_node("GlobalAveragePool", ["images"], ["gap"]),
             helper.make_node("Flatten", ["gap"], ["flat"], axis=1)]
    inits, outs = [], []
    for name, matrix in heads.items():
        inits.append(numpy_helper.from_array(matrix.T.astype(np.float32), f"{name}_w"))
        nodes.append(helper.make_node("MatMul", ["flat", f"{name}_w"], [name]))
        outs.append(helper.make_tensor_value_info(name, TensorProto.FLOAT, [batch, matrix.shape[0]]))
    return _save(nodes, [_image_input([batch, 3, height, width])], outs, inits, path)


def write_yaml(path: Path, text: str) -> Path:
    path.write_text(text, encoding="utf-8")
    return path
