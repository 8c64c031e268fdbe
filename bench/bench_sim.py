"""Simulator benchmarks: detections for the full multi-view set, and rendering speed.

Run on demand (not in the test suite)::

    python bench/bench_sim.py                 # full: 8 scenes x 4 views x 2272 frames
    python bench/bench_sim.py --quick         # 1 scene, 300 frames

Prints one JSON object; record the figures in docs/performance.md.
"""

from __future__ import annotations

import argparse
import json
import platform
import tempfile

from perception.sim.benchmark import run_detection_bench, run_render_bench


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--render-frames", type=int, default=600)
    args = ap.parse_args()
    scenes, frames = (1, 300) if args.quick else (8, 2272)
    res = {
        "machine": platform.processor() or platform.machine(),
        "python": platform.python_version(),
    }
    res["detections"] = run_detection_bench(scenes, frames, 4)
    with tempfile.TemporaryDirectory() as tmp:
        res["render"] = run_render_bench(
            frames=min(args.render_frames, frames), views=4, encode_dir=tmp
        )
        res["render_motion_blur"] = run_render_bench(
            frames=min(args.render_frames, frames), views=1, motion_blur=True
        )
    print(json.dumps(res, indent=1, sort_keys=True))


if __name__ == "__main__":
    main()
