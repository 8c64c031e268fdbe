"""Regenerate the golden JSON Lines of tests/stories/fixtures (review the diff afterwards).

    python tests/stories/regen_golden.py
"""

from __future__ import annotations

from pathlib import Path

from queries.cli import main

FIXTURES = Path(__file__).parent / "fixtures"

#: (golden file, beliefkb arguments)
RUNS: tuple[tuple[str, list[str]], ...] = (
    ("tomi_sample.golden.jsonl", ["tomi", "tomi_sample.txt"]),
    ("tomi_sample.strict.golden.jsonl", ["tomi", "tomi_sample.txt", "--strict"]),
    ("hitom_sample.golden.jsonl", ["hitom", "hitom_sample.jsonl"]),
    ("hitom_sample.strict.golden.jsonl", ["hitom", "hitom_sample.jsonl", "--strict"]),
)


def regenerate() -> None:
    for golden, args in RUNS:
        command, name, *rest = args
        code = main([command, str(FIXTURES / name), *rest, "--hide-progress",
                     "--output-file", str(FIXTURES / golden)])
        if code:
            raise SystemExit(f"beliefkb {' '.join(args)} exited {code}")


if __name__ == "__main__":
    regenerate()
