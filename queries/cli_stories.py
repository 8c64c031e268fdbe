"""Text benchmark commands: tomi, hitom.

Exports ``COMMANDS`` (top-level commands) and ``BENCH_COMMANDS`` (subcommands of
``beliefkb bench``), attached by :func:`queries.cli._attach`. Both commands write one JSON
line per question to stdout, in input order, and accuracy breakdowns to stderr.
"""

from __future__ import annotations

import json
import logging
import sys
import time
from collections.abc import Iterable, Sequence

import click

from perception.fileio import atomic_write_text
from queries.stories.answer import (
    StoryAnswer,
    answer_parallel,
    answer_story,
    benchmark_rules,
    load_rules,
)
from queries.stories.batch import answer_batches
from queries.stories.model import Story
from queries.stories.scoring import accuracy_by, format_breakdown, is_correct

log = logging.getLogger(__name__)

_FILE = click.Path(exists=True, dir_okay=False)
_INPUT = click.Path(exists=True, dir_okay=False, allow_dash=True)


def _solve(stories: Sequence[Story], paths: Sequence[str], hide_progress: bool,
           explain: str | int | None, jobs: int, batch: int) -> list[StoryAnswer]:
    """Answer every story (one solve each), with a progress bar on a TTY.

    Only the story holding question ``explain`` is solved with explanations (in this
    process, through the engine); with ``batch`` > 1 the others are grounded ``batch``
    stories per Control (:mod:`queries.stories.batch`); with ``jobs`` > 1 they are solved by
    that many worker processes.
    """
    rules = load_rules(paths)
    marked = [any(q.key == explain for q in s.questions) for s in stories]
    if explain is not None and not any(marked):
        raise click.BadParameter(f"no question {explain!r} in the file", param_hint="--explain")
    show = not hide_progress and sys.stderr.isatty()
    plain = [s for s, m in zip(stories, marked, strict=True) if not m]
    if batch > 1:
        solved = answer_batches(plain, paths, batch, jobs)
    elif jobs > 1:
        solved = answer_parallel(plain, paths, jobs)
    else:
        solved = (answer_story(s, rules) for s in plain)
    answers: list[StoryAnswer] = []
    with click.progressbar(list(zip(stories, marked, strict=True)), label="stories",
                           file=sys.stderr, hidden=not show) as bar:
        for story, wanted in bar:
            answers.extend(answer_story(story, rules, explain=True) if wanted else next(solved))
    return answers


def _write(lines: Iterable[str], output_file: str | None) -> None:
    """JSON Lines to stdout, or atomically to ``output_file`` (temp file + rename)."""
    text = "".join(line + "\n" for line in lines)
    if output_file is None:
        click.echo(text, nl=False)
        return
    atomic_write_text(output_file, text)


def _report(answers: Sequence[StoryAnswer], keys: Sequence[str], seconds: float) -> None:
    """Accuracy overall and by each label key, on stderr (questions with a gold answer)."""
    rows = [(a.question.labels, is_correct(a.answer, a.question.gold))
            for a in answers if a.question.gold is not None]
    if not rows:
        return
    correct = sum(ok for _, ok in rows)
    click.echo(f"accuracy: {correct}/{len(rows)} = {100.0 * correct / len(rows):.2f} % "
               f"({len(answers)} questions in {seconds:.2f} s)", err=True)
    for key in keys:
        for line in format_breakdown(key, accuracy_by(rows, key)):
            click.echo(line, err=True)


def _explain(stories: Sequence[Story], answers: Sequence[StoryAnswer], key: str | int) -> None:
    """Print the explanation of the question named ``key``, then its story's events, on stderr."""
    a = next(a for a in answers if a.question.key == key)
    story = next(s for s in stories if a.question in s.questions)
    click.echo(f"question {key}: {a.question.text}  ->  {a.answer}", err=True)
    click.echo(f"query: {a.question.query}", err=True)
    if a.explanation is None:
        click.echo("no belief: nothing the chain saw or heard places the object", err=True)
    else:
        render = getattr(a.explanation, "render", None)
        click.echo(render() if callable(render) else str(a.explanation), err=True)
    click.echo("events (step, source line, event):", err=True)
    for event in story.scenario.events:
        click.echo(f"  {event.time:>3}  {event.where}  {event.term}", err=True)


def _rules(benchmark: str, strict: bool, extra: Sequence[str]) -> list[str]:
    return ([] if strict else [benchmark_rules(benchmark)]) + list(extra)


@click.command("tomi")
@click.argument("file", type=_INPUT)
@click.option("--trace", type=_FILE, help="ToMi .trace file: accuracy by question and story type.")
@click.option("--rules", "extra", multiple=True, type=_FILE, help="Extra rule file (repeatable).")
@click.option("--strict", is_flag=True, help="Core rules only, without rules/scenarios/tomi.lp.")
@click.option("--skip-unknown", is_flag=True, help="Warn about unknown sentences, skip them.")
@click.option("--explain", "explain", type=int, help="Explain question N (0-based) on stderr.")
@click.option("--output-file", type=click.Path(dir_okay=False), help="Write JSON Lines here.")
@click.option("--hide-progress", is_flag=True, help="No progress bar.")
@click.option("--jobs", type=click.IntRange(min=1), default=1, show_default=True,
              help="Worker processes solving stories (output order unchanged).")
@click.option("--batch", type=click.IntRange(min=1), default=200, show_default=True,
              help="Stories grounded per clingo Control (same answers as one by one; "
                   "1: each story through the engine's KB).")
def tomi(file: str, trace: str | None, extra: tuple[str, ...], strict: bool, skip_unknown: bool,
         explain: int | None, output_file: str | None, hide_progress: bool, jobs: int,
         batch: int) -> None:
    """Answer ToMi questions: one JSON line per question block, in file order (FILE - is stdin).

    \b
    $ beliefkb tomi tests/stories/fixtures/tomi_sample.txt | head -1
    {"answer": "green_crate", "question": "Where was the spinach at the beginning?", "story": 0}
    """
    from queries.stories.tomi import parse_tomi, read_tomi, read_trace

    start = time.perf_counter()
    if file == "-":
        stories = parse_tomi(sys.stdin, "<stdin>", skip_unknown=skip_unknown,
                             traces=read_trace(trace) if trace else None)
    else:
        stories = read_tomi(file, skip_unknown=skip_unknown, trace=trace)
    answers = _solve(stories, _rules("tomi", strict, extra), hide_progress, explain, jobs,
                     batch)
    _write((json.dumps({"story": a.question.key, "question": a.question.text,
                        "answer": a.answer}, sort_keys=True) for a in answers), output_file)
    _report(answers, ["qtype", "story_type"] if trace else ["qtype"],
            time.perf_counter() - start)
    if explain is not None:
        _explain(stories, answers, explain)


@click.command("hitom")
@click.argument("file", type=_INPUT)
@click.option("--rules", "extra", multiple=True, type=_FILE, help="Extra rule file (repeatable).")
@click.option("--strict", is_flag=True, help="Core rules only, without rules/scenarios/hitom.lp.")
@click.option("--skip-unknown", is_flag=True, help="Warn about unknown sentences, skip them.")
@click.option("--explain", "explain", help="Explain the question with this id on stderr.")
@click.option("--output-file", type=click.Path(dir_okay=False), help="Write JSON Lines here.")
@click.option("--hide-progress", is_flag=True, help="No progress bar.")
@click.option("--jobs", type=click.IntRange(min=1), default=1, show_default=True,
              help="Worker processes solving stories (output order unchanged).")
@click.option("--batch", type=click.IntRange(min=1), default=200, show_default=True,
              help="Stories grounded per clingo Control (same answers as one by one; "
                   "1: each story through the engine's KB).")
def hitom(file: str, extra: tuple[str, ...], strict: bool, skip_unknown: bool,
          explain: str | None, output_file: str | None, hide_progress: bool, jobs: int,
          batch: int) -> None:
    """Answer Hi-ToM questions: one JSON line per record, in file order (FILE - is stdin).

    \b
    $ beliefkb hitom tests/stories/fixtures/hitom_sample.jsonl | head -1
    {"answer": "green_bucket", "id": "notell-len1-s04-ord0"}
    """
    from queries.stories.hitom import parse_hitom, read_hitom

    start = time.perf_counter()
    if file == "-":
        stories = parse_hitom(sys.stdin, "<stdin>", skip_unknown=skip_unknown)
    else:
        stories = read_hitom(file, skip_unknown=skip_unknown)
    answers = _solve(stories, _rules("hitom", strict, extra), hide_progress, explain, jobs,
                     batch)
    _write((json.dumps({"id": a.question.key, "answer": a.answer}, sort_keys=True)
            for a in answers), output_file)
    _report(answers, ["order", "condition", "condition_order", "length"], time.perf_counter() - start)
    if explain is not None:
        _explain(stories, answers, explain)


COMMANDS: list[click.Command] = [tomi, hitom]
BENCH_COMMANDS: list[click.Command] = []
