"""Throughput of the built-in detector on given frames (used by ``beliefkb bench detect``).

Frames are decoded before timing, so the figure is detection alone; decoding is
timed separately (``read_s``). Wall time (``time.perf_counter``) and the process's
CPU time (``time.process_time``) are both kept: on a shared, loaded machine the
wall-clock rate understates what one free core does, and the CPU-time rate is
that per-core figure (OpenCV should run single-threaded for it to be one core).
"""

from __future__ import annotations

import logging
import time
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from perception.detect.builtin import BuiltinDetector

log = logging.getLogger(__name__)

__all__ = ["DetectTiming", "time_detector"]


@dataclass(frozen=True, slots=True)
class DetectTiming:
    """Frames processed, seconds spent detecting, and frames per second (one view, one core)."""

    frames: int
    width: int
    height: int
    detect_s: float
    read_s: float
    detect_cpu_s: float = 0.0

    @property
    def fps(self) -> float:
        """Detection frames per wall-clock second."""
        return self.frames / self.detect_s if self.detect_s > 0 else float("inf")

    @property
    def cpu_fps(self) -> float:
        """Detection frames per CPU second of this process."""
        return self.frames / self.detect_cpu_s if self.detect_cpu_s > 0 else float("inf")

    def as_dict(self) -> dict[str, float | int]:
        """JSON-ready figures."""
        return {"frames": self.frames, "width": self.width, "height": self.height,
                "detect_s": round(self.detect_s, 4), "read_s": round(self.read_s, 4),
                "detect_fps": round(self.fps, 1), "detect_cpu_s": round(self.detect_cpu_s, 4),
                "detect_cpu_fps": round(self.cpu_fps, 1),
                "read_fps": round(self.frames / self.read_s, 1) if self.read_s > 0 else None}


def time_detector(detector: BuiltinDetector, frames: Sequence[np.ndarray], repeats: int = 1,
                  read_s: float = 0.0, warmup: int = 3) -> DetectTiming:
    """Run ``detector`` over ``frames`` ``repeats`` times after ``warmup`` frames; time it."""
    for image in frames[:warmup]:
        detector.detect(image)
    start, cpu = time.perf_counter(), time.process_time()
    for _ in range(repeats):
        for i, image in enumerate(frames):
            detector.detect(image, 0, i)
    elapsed, cpu = time.perf_counter() - start, time.process_time() - cpu
    h, w = frames[0].shape[:2]
    return DetectTiming(len(frames) * repeats, w, h, elapsed, read_s, cpu)
