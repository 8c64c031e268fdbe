"""Benchmark of multi-view fusion: view-frames per second as objects and views grow.

Run from the repository root::

    python bench/bench_fusion.py [--frames 200] [--full] [--json FILE]

Each configuration runs ``beliefkb bench fusion``'s harness (queries/bench_fusion.py:
its own synthetic proposals, not the simulator's detections) in a fresh process, so
peak RSS is per configuration. ``--full`` adds the 72,720-view-frame set (4 views x
18,180 frames, 16 cups, 3 agents), the size of the paper's multi-view subset.
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import tempfile
from pathlib import Path

GRID = [(4, 16, 3), (4, 64, 3), (4, 256, 3), (1, 16, 3), (16, 16, 3)]


def run(views: int, objects: int, agents: int, frames: int) -> dict:
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "fusion.json"
        cmd = [sys.executable, "-m", "queries.cli", "bench", "fusion", "--views", str(views),
               "--objects", str(objects), "--agents", str(agents), "--frames", str(frames),
               "--json", str(out)]  # fmt: skip
        subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
        return json.loads(out.read_text())


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--frames", type=int, default=200)
    parser.add_argument("--full", action="store_true")
    parser.add_argument("--json", type=Path)
    args = parser.parse_args()
    configs = [(v, o, a, args.frames) for v, o, a in GRID]
    if args.full:
        configs.append((4, 16, 3, 18180))
    results = []
    print(
        "views objects agents frames | view-frames/s  per CPU-s  seconds  peak RSS MiB  joint objects"
    )
    for v, o, a, f in configs:
        r = run(v, o, a, f)
        results.append(r)
        print(f"{v:5d} {o:7d} {a:6d} {f:6d} | {r['view_frames_per_s']:13.0f} "
              f"{r['view_frames_per_cpu_s']:10.0f} {r['seconds']:8.2f} "
              f"{r['peak_rss_mb']:13.0f}  {r['joint_objects']}", flush=True)  # fmt: skip
    if args.json:
        args.json.write_text(json.dumps(results, indent=1, sort_keys=True))


if __name__ == "__main__":
    main()
