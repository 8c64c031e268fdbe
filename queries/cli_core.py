"""Core commands: query, explain, suite, graph, demo.

Exports ``COMMANDS`` (top-level commands) and ``BENCH_COMMANDS`` (subcommands of
``beliefkb bench``), attached by :func:`queries.cli._attach`.
"""

from __future__ import annotations

import json
from importlib import resources

import click

from queries.engine import KB
from queries.suite import run_case, scenario_files

COMMANDS: list[click.Command] = []
BENCH_COMMANDS: list[click.Command] = []

rules_option = click.option("--rules", "rules", multiple=True, metavar="FILE",
                            help="Extra rule file (.lp) on top of the core rules; repeatable.")
scripts_option = click.option("--allow-scripts", is_flag=True,
                              help="Allow #script blocks in rule files (they run arbitrary code).")
timeout_option = click.option("--timeout", default=60.0, show_default=True, metavar="SECONDS",
                              help="Time limit for solving.")


def kb_options(command):  # type: ignore[no-untyped-def]
    """The options every command that builds a KB takes: --rules, --allow-scripts, --timeout."""
    return rules_option(scripts_option(timeout_option(command)))


def _print_answers(kb: KB, query: str, as_json: bool, explain: bool) -> None:
    answers = kb.ask(query)
    if as_json:
        rows = [{"bindings": a.bindings, "explanation": str(a.explanation)} for a in answers]
        click.echo(json.dumps({"query": query, "answers": rows}, sort_keys=True))
        return
    if not answers:
        click.echo("no")
    for answer in answers:
        text = ", ".join(f"{k} = {v}" for k, v in answer.bindings.items()) or "yes"
        click.echo(text)
        if explain and answer.explanation is not None:
            click.echo(f"  because: {answer.explanation}")
    for event, step, why in kb.failures:
        click.echo(f"warning: step {step}: {event} failed ({why})", err=True)


@click.command()
@click.argument("scenario", type=click.Path())
@click.argument("query")
@kb_options
@click.option("--json", "as_json", is_flag=True, help="Answers as one JSON object.")
def query(scenario: str, query: str, rules: tuple[str, ...], allow_scripts: bool, timeout: float,
          as_json: bool) -> None:
    """Answer QUERY over SCENARIO.

    \b
    $ beliefkb query scenarios/classic/sally_anne.yaml 'believes(sally, at(marble, P))'
    P = basket
    """
    kb = KB.from_scenario(scenario, rules, allow_scripts=allow_scripts, timeout=timeout)
    _print_answers(kb, query, as_json, explain=False)


@click.command()
@click.argument("scenario", type=click.Path())
@click.argument("query")
@kb_options
def explain(scenario: str, query: str, rules: tuple[str, ...], allow_scripts: bool, timeout: float) -> None:
    """Answer QUERY over SCENARIO with the observations each answer rests on.

    \b
    $ beliefkb explain scenarios/classic/sally_anne.yaml 'believes(sally, at(marble, P))'
    P = basket
      because: sally saw put(sally,marble,basket) at step 0. missed: ...
    """
    kb = KB.from_scenario(scenario, rules, allow_scripts=allow_scripts, timeout=timeout)
    _print_answers(kb, query, as_json=False, explain=True)


@click.command()
@click.argument("directory", type=click.Path())
@kb_options
def suite(directory: str, rules: tuple[str, ...], allow_scripts: bool, timeout: float) -> None:
    """Run every scenario file under DIRECTORY as a test case; exit 1 on any failure.

    \b
    $ beliefkb suite scenarios/
    PASS scenarios/classic/sally_anne.yaml (5 queries)
    ...
    31 passed, 0 failed
    """
    from queries.cli import SuiteFailed

    passed = failed = 0
    for path in scenario_files(directory):
        result = run_case(path, rules, allow_scripts=allow_scripts, timeout=timeout)
        click.echo(f"{'PASS' if result.passed else 'FAIL'} {path} ({result.queries} queries)")
        for diff in result.diffs:
            click.echo(f"  {diff}")
        for warning in result.warnings:
            click.echo(f"  warning: {warning}")
        passed += result.passed
        failed += not result.passed
    click.echo(f"{passed} passed, {failed} failed")
    if failed:
        raise SuiteFailed(1)


@click.command()
def demo() -> None:
    """Run the built-in classic Sally-Anne scenario and print its answers with explanations.

    \b
    $ beliefkb demo
    classic Sally-Anne (built-in demo)
    ? believes(sally, at(marble, P))
      P = basket   (expected: P = basket)
    ...
    """
    path = resources.files("queries").joinpath("data", "sally_anne.yaml")
    with resources.as_file(path) as scenario_path:
        kb = KB.from_scenario(scenario_path)
    click.echo(kb.scenario.name)
    for item in kb.scenario.queries:
        click.echo(f"? {item.text}")
        answers = kb.ask(item.text)
        if not answers:
            click.echo("  no")
        for answer in answers:
            click.echo(f"  {', '.join(f'{k} = {v}' for k, v in answer.bindings.items()) or 'yes'}")
            click.echo(f"    because: {answer.explanation}")


@click.command()
@click.argument("scenario", type=click.Path())
@click.option("--out", "out", required=True, type=click.Path(), help="HTML file to write.")
@click.option("--kb", "kb_file", type=click.Path(), help="Also save the KB as JSON to FILE.")
@kb_options
def graph(scenario: str, out: str, kb_file: str | None, rules: tuple[str, ...], allow_scripts: bool,
          timeout: float) -> None:
    """Draw reality and each agent's belief over time as an HTML page (and save the KB).

    \b
    $ beliefkb graph scenarios/classic/sally_anne.yaml --out sally.html --kb sally.json
    wrote sally.html
    """
    from kb.persist import write_atomic
    from queries.picture import timeline_html

    kb = KB.from_scenario(scenario, rules, allow_scripts=allow_scripts, timeout=timeout)
    events = [(e.time, str(e.term)) for e in kb.scenario.events]
    write_atomic(out, timeline_html(kb.graph(), events))
    click.echo(f"wrote {out}")
    if kb_file:
        kb.save(kb_file)
        click.echo(f"wrote {kb_file}")


@click.command("reasoning")
@click.option("--events", default=2000, show_default=True)
@click.option("--objects", default=16, show_default=True)
@click.option("--agents", default=3, show_default=True)
@click.option("--queries", "n_queries", default=1000, show_default=True)
@click.option("--seed", default=0, show_default=True)
@click.option("--json", "json_file", type=click.Path(), help="Write the result as JSON to FILE.")
def bench_reasoning(events: int, objects: int, agents: int, n_queries: int, seed: int,
                    json_file: str | None) -> None:
    """Time ground / solve / answer on a seeded random scenario (10 places, 3 rooms).

    \b
    $ beliefkb bench reasoning --events 200 --queries 100
    {"answer_s": ..., "events": 200, "ground_s": ..., ...}
    """
    from dataclasses import asdict

    from kb.persist import write_atomic
    from queries.bench_reasoning import run

    result = json.dumps(asdict(run(events, objects, agents, n_queries, seed)), sort_keys=True)
    if json_file:
        write_atomic(json_file, result + "\n")
    click.echo(result)


COMMANDS += [query, explain, suite, graph]  # demo: queries.cli_demo (video; --text runs this one)
BENCH_COMMANDS += [bench_reasoning]
