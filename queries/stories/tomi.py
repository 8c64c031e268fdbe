"""ToMi front end: bAbI-style question blocks to stories, questions to rule-base queries.

File layout (``shared/data/tomi/README.md``): a question block is a run of lines numbered
from 1; every line but the last is a story sentence, the last is
``<n> <question>\\t<answer>\\t1``. Consecutive blocks with the same sentences are one story,
solved once; question ``i`` is the ``i``-th block of the file.

Sentences (the complete inventory of the release) and what they become:

=====================================  ===============================================
``A entered the R.``                   ``enter(a, r)``
``A exited the R.``                    ``exit(a, r)`` (also ``left``, ``went out of``)
``The O is in the C.``                 initial ``at(o, c)`` + ``reveal(c)``
``A moved the O to the C.``            ``move(a, o, c)``
``A likes/dislikes/loves/hates the X`` distractor, no event
``A [and B] is/are in the R.``         ``enter`` for those not in R (generator only)
``A looked in the C.``                 ``peek(a, c)`` (generator only)
``A told B where the O is.``           ``tell(a, b, at(o, <real container>))`` (same)
=====================================  ===============================================

Questions and their queries (variable ``P`` is the answer):

================================================  =========================================
``Where will A look for the O?``                  ``believes(a, at(o, P))``
``Where does A think that B searches for the O?`` ``believes(a, believes(b, at(o, P)))``
``Where is the O really?``                        ``at(o, P)``
``Where was the O at the beginning?``             ``at(o, P) @ 0``
================================================  =========================================
"""

from __future__ import annotations

import logging
import re
from collections.abc import Iterable, Iterator
from dataclasses import dataclass
from pathlib import Path

from kb.errors import ScenarioError
from queries.stories.builder import StoryBuilder, check_question, name_of
from queries.stories.model import Story, StoryQuestion

__all__ = ["SENTENCES", "parse_tomi", "read_tomi", "read_trace", "tomi_question"]

log = logging.getLogger(__name__)

_W = r"([A-Za-z][A-Za-z0-9_]*)"

#: Sentence patterns, in the order they are tried. The last four are templates of ToMi's
#: generator that this release never uses; they are accepted so that other splits made by
#: the same generator parse.
SENTENCES: tuple[tuple[str, re.Pattern[str]], ...] = (
    ("enter", re.compile(rf"{_W} entered the {_W}\.")),
    ("exit", re.compile(rf"{_W} (?:exited|left|went out of) the {_W}\.")),
    ("state", re.compile(rf"The {_W} is in the {_W}\.")),
    ("move", re.compile(rf"{_W} moved the {_W} to the {_W}\.")),
    ("distractor", re.compile(rf"{_W} (?:likes|dislikes|loves|hates) the {_W}\.?")),
    ("located", re.compile(rf"{_W}(?: and {_W})? (?:is|are) in the {_W}\.")),
    ("peek", re.compile(rf"{_W} looked in the {_W}\.")),
    ("tell", re.compile(rf"{_W} told {_W} where the {_W} is\.")),
)

_QUESTIONS: tuple[tuple[str, re.Pattern[str]], ...] = (
    ("first_order", re.compile(rf"Where will {_W} look for the {_W}\?")),
    ("second_order", re.compile(rf"Where does {_W} think that {_W} searches for the {_W}\?")),
    ("reality", re.compile(rf"Where is the {_W} really\?")),
    ("memory", re.compile(rf"Where was the {_W} at the beginning\?")),
)

_NUMBERED = re.compile(r"(\d+) (.*)")


@dataclass(frozen=True, slots=True)
class _Block:
    """One question block: its sentences (line number, text), the question line and answer."""

    index: int
    sentences: tuple[tuple[int, str], ...]
    question: str
    answer: str
    line: int


def _blocks(lines: Iterable[str], source: str) -> Iterator[_Block]:
    """Split a bAbI file into question blocks, checking numbering and the question line."""
    sentences: list[tuple[int, str]] = []
    expected = 1
    index = 0
    for lineno, raw in enumerate(lines, 1):
        line = raw.rstrip("\r\n")
        if not line.strip():
            continue
        match = _NUMBERED.fullmatch(line)
        if match is None:
            raise ScenarioError(f"{source}:{lineno}: expected '<n> <sentence>', found {line!r}")
        number, text = int(match.group(1)), match.group(2)
        if number == 1 and sentences:
            raise ScenarioError(f"{source}:{lineno}: a new block starts at 1 but the previous "
                                "block has no question line (expected '<n> <question>\\t"
                                "<answer>\\t1' to end it)")
        if number != expected:
            raise ScenarioError(f"{source}:{lineno}: line number {number}, expected {expected}")
        if "\t" not in text:
            if "?" in text:
                raise ScenarioError(f"{source}:{lineno}: question line without a tab: "
                                    f"{text!r}; expected '<question>\\t<answer>\\t1'")
            sentences.append((lineno, text.strip()))
            expected += 1
            continue
        fields = text.split("\t")
        if len(fields) < 2 or not fields[1].strip():
            raise ScenarioError(f"{source}:{lineno}: question line {text!r} has no answer "
                                "field; expected '<question>\\t<answer>\\t1'")
        yield _Block(index, tuple(sentences), fields[0].strip(), fields[1].strip(), lineno)
        index, sentences, expected = index + 1, [], 1
    if sentences:
        raise ScenarioError(f"{source}: the file ends inside a block (line "
                            f"{sentences[-1][0]}) without its question line")


def _apply(builder: StoryBuilder, text: str, where: str, skip_unknown: bool) -> None:
    """Parse one sentence and feed it to the builder."""
    for kind, pattern in SENTENCES:
        match = pattern.fullmatch(text)
        if match is None:
            continue
        words = match.groups()
        if kind == "enter":
            builder.enter([words[0]], words[1], where)
        elif kind == "exit":
            builder.exit(words[0], words[1], where)
        elif kind == "state":
            builder.state(words[0], words[1], where)
        elif kind == "move":
            builder.move(*words, where=where)
        elif kind == "located":
            builder.locate([w for w in words[:2] if w], words[2], where)
        elif kind == "peek":
            builder.peek(words[0], words[1], where)
        elif kind == "tell":
            builder.tell_where(*words, where=where)
        return
    message = (f"{where}: unknown sentence {text!r}; expected one of: 'A entered the R.', "
               "'A exited the R.', 'The O is in the C.', 'A moved the O to the C.', "
               "'A likes the X', 'A is in the R.', 'A looked in the C.', "
               "'A told B where the O is.'")
    if not skip_unknown:
        raise ScenarioError(message)
    log.warning("%s (skipped)", message)


def tomi_question(text: str, where: str) -> tuple[str, str]:
    """Map a ToMi question to ``(kind, query)``.

    >>> tomi_question("Where does Avery think that Ella searches for the spinach?", "f:7")
    ('second_order', 'believes(avery, believes(ella, at(spinach, P)))')
    """
    for kind, pattern in _QUESTIONS:
        match = pattern.fullmatch(text)
        if match is None:
            continue
        names = [name_of(word, where) for word in match.groups()]
        target = f"at({names[-1]}, P)"
        if kind == "memory":
            return kind, target + " @ 0"
        for agent in reversed(names[:-1]):
            target = f"believes({agent}, {target})"
        return kind, target
    raise ScenarioError(f"{where}: unknown question {text!r}; expected 'Where will A look for "
                        "the O?', 'Where does A think that B searches for the O?', 'Where is "
                        "the O really?' or 'Where was the O at the beginning?'")


def _story(blocks: list[_Block], number: int, source: str, skip_unknown: bool,
           traces: list[tuple[str, str]] | None) -> Story:
    builder = StoryBuilder(f"tomi-{number}", source)
    for lineno, text in blocks[0].sentences:
        _apply(builder, text, f"{source}:{lineno}", skip_unknown)
    scenario = builder.build()
    questions = []
    for block in blocks:
        where = f"{source}:{block.line}"
        kind, query = tomi_question(block.question, where)
        check_question(scenario, query, block.question, where)
        labels = {"qtype": kind}
        if traces is not None:
            labels = {"qtype": traces[block.index][0], "story_type": traces[block.index][1]}
        questions.append(StoryQuestion(block.index, block.index, block.question, query, kind,
                                       block.answer, labels, where))
    return Story(scenario, tuple(questions), dict(builder.spelling))


def parse_tomi(lines: Iterable[str], source: str, *, skip_unknown: bool = False,
               traces: list[tuple[str, str]] | None = None) -> list[Story]:
    """Parse ToMi text into stories; consecutive blocks with equal sentences share one.

    ``traces`` (from :func:`read_trace`) adds each question's type and story type labels;
    it must have one entry per question block.
    """
    stories: list[Story] = []
    group: list[_Block] = []
    for block in _blocks(lines, source):
        if traces is not None and block.index >= len(traces):
            raise ScenarioError(f"{source}:{block.line}: question {block.index} has no line "
                                f"in the trace file ({len(traces)} lines)")
        if group and [s for _, s in group[0].sentences] != [s for _, s in block.sentences]:
            stories.append(_story(group, len(stories), source, skip_unknown, traces))
            group = []
        group.append(block)
    if group:
        stories.append(_story(group, len(stories), source, skip_unknown, traces))
    count = sum(len(s.questions) for s in stories)
    if traces is not None and count != len(traces):
        raise ScenarioError(f"{source}: {count} questions but the trace file has "
                            f"{len(traces)} lines; expected one trace line per question")
    return stories


def read_tomi(path: str | Path, *, skip_unknown: bool = False,
              trace: str | Path | None = None) -> list[Story]:
    """Read a ToMi ``.txt`` file (and optionally its ``.trace``) into stories."""
    traces = read_trace(trace) if trace is not None else None
    with open(path, encoding="utf-8") as handle:
        return parse_tomi(handle, str(path), skip_unknown=skip_unknown, traces=traces)


def read_trace(path: str | Path) -> list[tuple[str, str]]:
    """Read a ToMi trace file: ``(question type, story type)`` per line (its last 2 fields)."""
    labels = []
    with open(path, encoding="utf-8") as handle:
        for lineno, line in enumerate(handle, 1):
            fields = line.strip().split(",")
            if len(fields) < 2 or not all(fields[-2:]):
                raise ScenarioError(f"{path}:{lineno}: expected comma-separated fields ending "
                                    f"'<question type>,<story type>', found {line.strip()!r}")
            labels.append((fields[-2], fields[-1]))
    return labels
