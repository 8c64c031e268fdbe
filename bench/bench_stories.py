"""Benchmark the story front ends: a whole ToMi (or Hi-ToM) file, parsing included.

    python bench/bench_stories.py tomi ../shared/data/tomi/fb_all_val.txt [--strict] [--repeat 3] [--batch 200]
    python bench/bench_stories.py hitom ../shared/data/hitom/hitom_dev.jsonl

Prints one JSON object: wall and CPU seconds for parsing and for solving (one solve per
story, every question of the story from it), milliseconds per story, the machine's load
average at the start, and the accuracy against the file's gold answers. The best of
``--repeat`` runs is reported (the machine is shared; the load average says how much).
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import time

from queries.stories.answer import answer_story, benchmark_rules, load_rules
from queries.stories.batch import answer_batches
from queries.stories.hitom import read_hitom
from queries.stories.scoring import is_correct
from queries.stories.tomi import read_tomi


def run_once(benchmark: str, path: str, strict: bool, batch: int) -> dict[str, float | int]:
    """Parse and answer ``path`` once; timings in seconds."""
    w0, c0 = time.perf_counter(), time.process_time()
    stories = read_tomi(path) if benchmark == "tomi" else read_hitom(path)
    paths = [] if strict else [benchmark_rules(benchmark)]
    rules = load_rules(paths)
    w1, c1 = time.perf_counter(), time.process_time()
    if batch > 1:
        per_story = answer_batches(stories, paths, batch)
    else:
        per_story = (answer_story(story, rules) for story in stories)
    correct = total = 0
    for answers in per_story:
        for answer in answers:
            total += 1
            correct += is_correct(answer.answer, answer.question.gold or "")
    w2, c2 = time.perf_counter(), time.process_time()
    return {
        "stories": len(stories),
        "questions": total,
        "correct": correct,
        "parse_wall_s": w1 - w0,
        "parse_cpu_s": c1 - c0,
        "solve_wall_s": w2 - w1,
        "solve_cpu_s": c2 - c1,
        "total_wall_s": w2 - w0,
        "total_cpu_s": c2 - c0,
    }


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("benchmark", choices=["tomi", "hitom"])
    parser.add_argument("path")
    parser.add_argument("--strict", action="store_true", help="core rules only")
    parser.add_argument("--repeat", type=int, default=1)
    parser.add_argument("--batch", type=int, default=1,
                        help="stories per clingo Control (1: each story through the engine)")
    args = parser.parse_args(argv)
    load = os.getloadavg()[0]
    runs = [run_once(args.benchmark, args.path, args.strict, args.batch)
            for _ in range(args.repeat)]
    best = min(runs, key=lambda r: r["total_wall_s"])
    best.update(
        {
            "benchmark": args.benchmark,
            "strict": args.strict,
            "repeat": args.repeat,
            "load_average_1min": load,
            "cpus": os.cpu_count() or 0,
            "ms_per_story": 1000.0 * best["solve_wall_s"] / max(best["stories"], 1),
            "accuracy": best["correct"] / max(best["questions"], 1),
        }
    )
    json.dump(
        {k: round(v, 4) if isinstance(v, float) else v for k, v in sorted(best.items())},
        sys.stdout,
        indent=1,
    )
    sys.stdout.write("\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
