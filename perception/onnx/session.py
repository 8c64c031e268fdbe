"""One ONNX Runtime session per user model: loading, input-shape checks, running.

Checks happen once, at load: the file exists and parses, the model has one image
input of rank 4 with 3 channels (NCHW), and any static height/width equals the
YAML's ``input.size``. Failures raise :class:`~kb.errors.PerceptionInputError`.
"""

from __future__ import annotations

import logging
from pathlib import Path

import numpy as np
import onnxruntime as ort

from kb.errors import PerceptionInputError
from perception.onnx.config import ModelConfig

log = logging.getLogger(__name__)

__all__ = ["ModelSession"]


class ModelSession:
    """A checked ``onnxruntime.InferenceSession`` for one model file.

    Attributes
    ----------
    path : Path
        The ``.onnx`` file.
    input_name : str
        The image input.
    output_names : list[str]
        Outputs in graph order.
    dynamic_batch : bool
        Whether the batch dimension is symbolic (crops can be batched).
    """

    def __init__(self, path: str | Path, config: ModelConfig, threads: int = 1) -> None:
        self.path = Path(path)
        if not self.path.is_file():
            raise PerceptionInputError(f"{self.path}: model file not found; expected an .onnx file "
                                       f"(given by --model or 'model:' in {config.source})")
        options = ort.SessionOptions()
        options.intra_op_num_threads = threads
        options.inter_op_num_threads = 1
        options.log_severity_level = 3
        try:
            self.session = ort.InferenceSession(str(self.path), options, providers=["CPUExecutionProvider"])
        except Exception as err:  # onnxruntime raises several untyped exception kinds
            raise PerceptionInputError(f"{self.path}: ONNX Runtime cannot load the model ({err}); "
                                       "expected a valid .onnx file") from err
        inputs = self.session.get_inputs()
        if len(inputs) != 1:
            raise PerceptionInputError(f"{self.path}: model has {len(inputs)} inputs "
                                       f"({', '.join(i.name for i in inputs)}); expected one image input")
        self.input_name = inputs[0].name
        self.output_names = [o.name for o in self.session.get_outputs()]
        self.dynamic_batch = self._check_shape(inputs[0].shape, config)
        log.debug("loaded %s: input %s %s, outputs %s", self.path, self.input_name, inputs[0].shape,
                  self.output_names)

    def _check_shape(self, shape: list[int | str | None], config: ModelConfig) -> bool:
        h, w = config.input.size
        expected = f"(N, 3, {h}, {w}) NCHW as stated by input.size in {config.source}"
        where = f"{self.path}: input '{self.input_name}'"
        if len(shape) != 4:
            raise PerceptionInputError(f"{where} has shape {shape}; expected {expected}")
        for axis, want in ((1, 3), (2, h), (3, w)):
            if isinstance(shape[axis], int) and shape[axis] != want:
                raise PerceptionInputError(f"{where} has shape {shape}; expected {expected}")
        return not isinstance(shape[0], int)

    def run(self, batch: np.ndarray, names: list[str] | None = None) -> list[np.ndarray]:
        """Run on (B, 3, h, w) float32; return the requested outputs (all by default)."""
        try:
            return self.session.run(names, {self.input_name: batch.astype(np.float32, copy=False)})
        except Exception as err:  # onnxruntime.capi exceptions are not exported as a stable type
            raise PerceptionInputError(f"{self.path}: inference failed on input {batch.shape} ({err})") from err

    def require_outputs(self, names: tuple[str, ...], field: str, source: str) -> None:
        """Check that every name in ``names`` is a graph output, else name the YAML field."""
        for name in names:
            if name not in self.output_names:
                raise PerceptionInputError(f"{source}: {field}: model {self.path} has no output '{name}'; "
                                           f"its outputs are {', '.join(self.output_names)}")
