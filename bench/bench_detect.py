"""Benchmark: built-in detector throughput per 640x480 view (target >= 100 frames/s, one core).

Usage (from the source tree)::

    python bench/bench_detect.py                 # hand-drawn frames (tests/perception/synthetic.py)
    python bench/bench_detect.py --view cam0.avi # any video or image folder, e.g. rendered frames
    python bench/bench_detect.py --sim           # speed on rendered simulator frames
    python bench/bench_detect.py --quality       # precision / recall / attributes on the test scenes
    python bench/bench_detect.py --quality --seeds 600-607   # ... on other scenes (fresh evaluation set)

Prints one JSON object; results are recorded in docs/performance.md.
"""

from __future__ import annotations

import argparse
import json
import os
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


def sim_frames(count: int) -> list[np.ndarray]:
    """Rendered 640x480 frames of view 0 of test scene 0 (script seed 0), every 5th frame."""
    from perception.sim.api import build_scene
    from perception.sim.randomscript import random_script
    from perception.sim.render import ViewRenderer

    scene = build_scene(random_script(0, frames=2272, name="scene_00"), seed=0)
    renderer = ViewRenderer(scene.timeline, 0)
    return [renderer.frame(f) for f in range(0, 5 * count, 5)]


def quality(scenes: list[int], step: int) -> dict:
    """Detector figures on random scripts ``scenes`` (default 0-7: the dataset scenes of seed 0), both backgrounds."""
    from perception.detect.simeval import evaluate_scene
    from perception.sim.api import build_scene
    from perception.sim.randomscript import random_script

    out = {}
    built = [build_scene(random_script(i, frames=2272, name=f"scene_{i:02d}"), seed=i) for i in scenes]
    for mode in ("plate", "median"):
        result = None
        for scene in built:
            result = evaluate_scene(scene, step=step, result=result, plate=mode == "plate")
        out[mode] = result.as_dict()
    return {"scenes": scenes, "step": step, "views": 4, **out}


def seed_list(text: str | None, count: int) -> list[int]:
    """``"600-607"`` or ``"1,5,9"`` -> seeds; None -> ``range(count)``."""
    if not text:
        return list(range(count))
    if "-" in text:
        lo, hi = text.split("-")
        return list(range(int(lo), int(hi) + 1))
    return [int(v) for v in text.split(",")]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument(
        "--view", type=Path, help="video file or image folder (default: hand-drawn frames)"
    )
    parser.add_argument("--frames", type=int, default=300)
    parser.add_argument(
        "--threads", type=int, default=1, help="OpenCV threads (default 1: per-core figure)"
    )
    parser.add_argument("--sim", action="store_true", help="time on rendered simulator frames")
    parser.add_argument("--quality", action="store_true", help="measure against the simulator ground truth")
    parser.add_argument("--scenes", type=int, default=8)
    parser.add_argument("--seeds", help="script seeds for --quality, e.g. 600-607 (default: 0..scenes-1)")
    parser.add_argument("--repeat", type=int, default=1, help="timing runs (the median is printed)")
    parser.add_argument("--step", type=int, default=20)
    args = parser.parse_args()
    cv2.setNumThreads(args.threads)
    if args.quality:
        print(json.dumps(quality(seed_list(args.seeds, args.scenes), args.step), sort_keys=True))
        return

    from perception.detect import BackgroundModel, BuiltinDetector
    from perception.detect.timing import time_detector
    from perception.readers import open_view

    start = time.perf_counter()
    if args.sim:
        frames, source, read_s = sim_frames(args.frames), "simulator render, scene_00 view 0", 0.0
    elif args.view is None:
        frames, source = synthetic_frames(args.frames), "hand-drawn (tests/perception/synthetic.py)"
        read_s = 0.0
    else:
        view = open_view(args.view, 0)
        frames = [f.image for f, _ in zip(view, range(args.frames), strict=False)]
        source, read_s = str(args.view), time.perf_counter() - start
    step = max(1, len(frames) // 25)
    detector = BuiltinDetector(BackgroundModel.from_frames(frames[::step]))
    load_before = os.getloadavg()[0]
    runs = [time_detector(detector, frames, read_s=read_s) for _ in range(args.repeat)]
    timing = sorted(runs, key=lambda t: t.detect_s)[len(runs) // 2]  # the median run by wall time
    out = {"source": source, "threads": args.threads, "repeat": args.repeat, **timing.as_dict(),
           "wall_fps_runs": [round(t.fps, 1) for t in runs], "cpu_fps_runs": [round(t.cpu_fps, 1) for t in runs],
           "load_before": load_before, "load_after": os.getloadavg()[0]}
    print(json.dumps(out, sort_keys=True))


if __name__ == "__main__":
    main()
