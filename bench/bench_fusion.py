"""Benchmark of multi-view fusion: view-frames per second as objects and views grow.

Run from the repository root::

    python bench/bench_fusion.py [--frames 200] [--full] [--repeat 3] [--json FILE]

Each configuration runs ``beliefkb bench fusion``'s harness (queries/bench_fusion.py:
its own synthetic proposals, not the simulator's detections) in a fresh process, so
peak RSS is per configuration. ``--full`` adds the 72,720-view-frame set (4 views x
18,180 frames, 16 cups, 3 agents), the size of the paper's multi-view subset.
``--repeat N`` runs every configuration N times and prints the medians (the JSON keeps
every run); the machine is shared, so quote the load average with the figures.
"""

from __future__ import annotations

import argparse
import json
import statistics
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


def _median(runs: list[dict], key: str) -> float:
    return statistics.median(r[key] for r in runs)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--frames", type=int, default=200)
    parser.add_argument("--full", action="store_true")
    parser.add_argument("--repeat", type=int, default=1)
    parser.add_argument("--json", type=Path)
    args = parser.parse_args()
    configs = [(v, o, a, args.frames) for v, o, a in GRID]
    if args.full:
        configs.append((4, 16, 3, 18180))
    results = []
    print("views objects agents frames | view-frames/s  per CPU-s  CPU s  wall s  peak RSS MiB"
          "  joint objects  (medians)")  # fmt: skip
    for v, o, a, f in configs:
        runs = [run(v, o, a, f) for _ in range(args.repeat)]
        results.append({"views": v, "objects": o, "agents": a, "frames": f, "runs": runs})
        print(f"{v:5d} {o:7d} {a:6d} {f:6d} | {_median(runs, 'view_frames_per_s'):13.0f} "
              f"{_median(runs, 'view_frames_per_cpu_s'):10.0f} {_median(runs, 'cpu_seconds'):6.2f} "
              f"{_median(runs, 'seconds'):7.2f} {_median(runs, 'peak_rss_mb'):13.0f}  "
              f"{runs[0]['joint_objects']}", flush=True)  # fmt: skip
    if args.json:
        args.json.write_text(json.dumps(results, indent=1, sort_keys=True))


if __name__ == "__main__":
    main()
