"""Text benchmark commands: tomi, hitom.

Exports ``COMMANDS`` (top-level commands) and ``BENCH_COMMANDS`` (subcommands of
``beliefkb bench``), attached by :func:`queries.cli._attach`.
"""

from __future__ import annotations

import click

COMMANDS: list[click.Command] = []
BENCH_COMMANDS: list[click.Command] = []
