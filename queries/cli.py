"""The ``beliefkb`` command line: one click group; results on stdout, logs and progress on stderr.

Exit codes: 0 ok, 1 suite failures, 2 bad input or usage (one message, no traceback).
Commands of other areas live in ``queries/cli_<area>.py`` and are attached in :func:`_attach`.
"""

from __future__ import annotations

import logging
import sys
from importlib.metadata import PackageNotFoundError, version

import click

from kb.errors import BeliefKBError

log = logging.getLogger(__name__)


def _version() -> str:
    try:
        return version("beliefkb")
    except PackageNotFoundError:  # running from a source tree
        return "0+unknown"


@click.group(context_settings={"help_option_names": ["-h", "--help"]})
@click.version_option(_version(), prog_name="beliefkb")
@click.option("-v", "--verbose", count=True, help="More log output on stderr (-v info, -vv debug).")
def cli(verbose: int) -> None:
    """Joint inference of states, robot knowledge and human (false-)beliefs."""
    level = logging.WARNING - 10 * min(verbose, 2)
    logging.basicConfig(level=level, format="%(levelname)s %(name)s: %(message)s", stream=sys.stderr)


@click.group()
def bench() -> None:
    """Benchmarks and experiment harnesses (results as JSON with --json)."""


def _attach() -> None:
    """Attach the command modules of each area to :data:`cli` (idempotent)."""
    from queries import cli_core, cli_demo, cli_exp2, cli_fusion, cli_perception, cli_sim, cli_stories

    for module in (cli_core, cli_stories, cli_sim, cli_fusion, cli_perception, cli_exp2, cli_demo):
        for command in module.COMMANDS:
            cli.add_command(command)
        for command in module.BENCH_COMMANDS:
            bench.add_command(command)
    cli.add_command(bench)


def main(argv: list[str] | None = None) -> int:
    """Entry point of the console script; user errors exit 2 with one line on stderr."""
    _attach()
    try:
        cli.main(args=argv, prog_name="beliefkb", standalone_mode=False)
    except BeliefKBError as err:
        click.echo(f"beliefkb: error: {err}", err=True)
        return 2
    except click.exceptions.Exit as ex:
        return int(ex.exit_code or 0)
    except click.ClickException as err:
        err.show()
        return 2
    except click.exceptions.Abort:
        click.echo("beliefkb: aborted", err=True)
        return 130
    except SuiteFailed as failed:
        return failed.code
    return 0


class SuiteFailed(Exception):
    """Raised by commands that finished but must exit 1 (failing test cases)."""

    def __init__(self, code: int = 1) -> None:
        super().__init__(code)
        self.code = code


if __name__ == "__main__":
    sys.exit(main())
