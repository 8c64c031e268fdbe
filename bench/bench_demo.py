"""Benchmark: wall seconds per step of ``beliefkb demo`` (target: under two minutes in total).

Usage (from the source tree)::

    python bench/bench_demo.py                      # default demo, once
    python bench/bench_demo.py --repeat 3 --stride 2

Prints one JSON object: the median seconds of each step over the repeats, the load average
before and after, and the answers of the last run. Results are recorded in docs/demo.md and
docs/performance.md.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import tempfile
from pathlib import Path


def main() -> None:
    from queries.demo_sim import DemoOptions, run_demo

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=1)
    ap.add_argument("--stride", type=int, default=3)
    ap.add_argument("--frames", type=int, default=0)
    ap.add_argument("--seed", type=int, default=0)
    args = ap.parse_args()
    load_before = os.getloadavg()[0]
    runs = []
    with tempfile.TemporaryDirectory() as tmp:
        for i in range(args.repeat):
            opt = DemoOptions(out=Path(tmp) / f"run{i}", seed=args.seed, stride=args.stride,
                              frames=args.frames, hide_progress=True)
            pipe = run_demo(opt)
            runs.append(pipe.timings.as_dict())
    steps = {k: statistics.median(r[k] for r in runs) for k in runs[0]}
    answers = {qa.question: {"answers": list(qa.answers), "truth": qa.truth, "correct": qa.correct}
               for qa in pipe.answers}
    out = {"repeat": args.repeat, "stride": args.stride, "frames": args.frames, "seconds": steps,
           "load_before": load_before, "load_after": os.getloadavg()[0], "answers": answers}
    print(json.dumps(out, sort_keys=True, indent=1))


if __name__ == "__main__":
    main()
