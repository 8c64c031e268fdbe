"""Reasoning benchmark: ground / solve / answer split and its growth with the number of events.

Runs ``beliefkb bench reasoning`` in a fresh process per run (so peak RSS is per size) and
prints a Markdown table for docs/performance.md: the median run by total time, with the CPU
seconds its whole process used (imports and scenario generation included), which a loaded
machine inflates far less than the wall-clock split.

    python bench/bench_reasoning.py --events 200 2000 20000 --queries 1000
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import subprocess
import sys


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--events", type=int, nargs="+", default=[200, 2000])
    ap.add_argument("--queries", type=int, default=1000)
    ap.add_argument("--repeat", type=int, default=3, help="runs per size; the median is shown")
    args = ap.parse_args()
    print(f"load average before: {os.getloadavg()[0]:.1f}")
    print("| events | queries | ground s | solve s | answer s | total s | process CPU s | peak RSS MiB |")
    print("|---|---|---|---|---|---|---|---|")
    for events in args.events:
        runs = []
        for _ in range(args.repeat):
            before = resource.getrusage(resource.RUSAGE_CHILDREN)
            out = subprocess.run(
                ["beliefkb", "bench", "reasoning", "--events", str(events), "--queries", str(args.queries)],
                check=True, capture_output=True, text=True).stdout
            after = resource.getrusage(resource.RUSAGE_CHILDREN)
            cpu = after.ru_utime + after.ru_stime - before.ru_utime - before.ru_stime
            runs.append({**json.loads(out), "cpu_s": cpu})
        runs.sort(key=lambda r: r["total_s"])
        r = runs[len(runs) // 2]
        print(f"| {events} | {r['queries']} | {r['ground_s']:.2f} | {r['solve_s']:.2f} | "
              f"{r['answer_s']:.2f} | {r['total_s']:.2f} | {r['cpu_s']:.2f} | {r['peak_rss_mb']:.0f} |")
    print(f"load average after: {os.getloadavg()[0]:.1f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
