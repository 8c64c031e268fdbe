"""Benchmark: built-in detector throughput per 640x480 view (target >= 100 frames/s, one core).

Usage (from the source tree)::

    python bench/bench_detect.py                 # hand-drawn frames (tests/perception/synthetic.py)
    python bench/bench_detect.py --view cam0.avi # any video or image folder, e.g. rendered frames

Prints one JSON object; results are recorded in docs/performance.md.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import cv2
import numpy as np

ROOT = Path(__file__).resolve().parents[1]


def synthetic_frames(count: int) -> list[np.ndarray]:
    """A person walking past a table with six cups, lit a little differently every frame."""
    sys.path.insert(0, str(ROOT / "tests" / "perception"))
    from synthetic import background, draw_cup, draw_person

    frames = []
    for i in range(count):
        image = background()
        for k, colour in enumerate(["red", "blue", "white", "black", "red", "white"]):
            draw_cup(image, 230 + 40 * k, 262, colour)
        draw_person(image, 60 + (i * 3) % 500, 150, 220, reach=(i % 60))
        gain = 0.9 + 0.2 * ((i % 50) / 50)
        frames.append(np.clip(image * gain, 0, 255).astype(np.uint8))
    return frames


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--view", type=Path, help="video file or image folder (default: hand-drawn frames)")
    parser.add_argument("--frames", type=int, default=300)
    parser.add_argument("--threads", type=int, default=1, help="OpenCV threads (default 1: per-core figure)")
    args = parser.parse_args()
    cv2.setNumThreads(args.threads)

    from perception.detect import BackgroundModel, BuiltinDetector
    from perception.detect.timing import time_detector
    from perception.readers import open_view

    start = time.perf_counter()
    if args.view is None:
        frames, source = synthetic_frames(args.frames), "hand-drawn (tests/perception/synthetic.py)"
        read_s = 0.0
    else:
        view = open_view(args.view, 0)
        frames = [f.image for f, _ in zip(view, range(args.frames), strict=False)]
        source, read_s = str(args.view), time.perf_counter() - start
    step = max(1, len(frames) // 25)
    detector = BuiltinDetector(BackgroundModel.from_frames(frames[::step]))
    timing = time_detector(detector, frames, read_s=read_s)
    print(json.dumps({"source": source, "threads": args.threads, **timing.as_dict()}, sort_keys=True))


if __name__ == "__main__":
    main()
