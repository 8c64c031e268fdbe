"""Hi-ToM front end: JSON Lines records to stories, questions to rule-base queries.

Each record (``shared/data/hitom/README.md``) holds a numbered story, one question and its
gold answer; records with the same ``story_id`` (and story text) are one story, solved once.

Sentences (complete inventory) and what they become:

===============================================  =========================================
``A, B and C entered the R.`` (1-5 names)         ``enter(a, r)`` ... at one step
``The O is in the C.``                            initial ``at(o, c)`` + ``reveal(c)``
``A moved the O to the C.``                       ``move(a, o, c)``
``A made no movements and stayed in the R ...``   checked, no event
``A exited the R.``                               ``exit(a, r)``
``A publicly claimed that O is in the C.``        ``announce(a, at(o, c))``
``A privately told B that the O is in the C.``    ``tell(a, b, at(o, c))``
``A saw a X.``, ``A lost his X.``,                distractors, no event
``A likes the X.``, ``A dislikes the X.``
===============================================  =========================================

Questions: ``Where is the O really?`` is ``at(o, P)``; ``Where does A really think the O
is?`` is ``believes(a, at(o, P))``; ``Where does A think B thinks [C thinks [D thinks]] the
O is?`` nests ``believes`` left to right.
"""

from __future__ import annotations

import json
import logging
import re
from collections.abc import Iterable
from pathlib import Path
from typing import Any

from kb.errors import ScenarioError
from queries.stories.builder import StoryBuilder, check_question, name_of
from queries.stories.model import Story, StoryQuestion

__all__ = ["SENTENCES", "hitom_question", "parse_hitom", "read_hitom"]

log = logging.getLogger(__name__)

_W = r"([A-Za-z][A-Za-z0-9_]*)"
_NAMES = r"([A-Z][A-Za-z0-9_]*(?:, [A-Z][A-Za-z0-9_]*)* and [A-Z][A-Za-z0-9_]*|[A-Z]\w*)"

#: Sentence patterns, in the order they are tried.
SENTENCES: tuple[tuple[str, re.Pattern[str]], ...] = (
    ("enter", re.compile(rf"{_NAMES} entered the {_W}\.")),
    ("state", re.compile(rf"The {_W} is in the {_W}\.")),
    ("move", re.compile(rf"{_W} moved the {_W} to the {_W}\.")),
    ("stay", re.compile(rf"{_W} made no movements and stayed in the {_W} for 1 minute\.")),
    ("exit", re.compile(rf"{_W} exited the {_W}\.")),
    ("public", re.compile(rf"{_W} publicly claimed that {_W} is in the {_W}\.")),
    ("private", re.compile(rf"{_W} privately told {_W} that the {_W} is in the {_W}\.")),
    ("distractor", re.compile(rf"{_W} (?:saw an? {_W}|lost his {_W}|likes the {_W}|"
                              rf"dislikes the {_W})\.")),
)

_Q_REALITY = re.compile(rf"Where is the {_W} really\?")
_Q_FIRST = re.compile(rf"Where does {_W} really think the {_W} is\?")
_Q_HIGHER = re.compile(rf"Where does {_W} think ((?:{_W} thinks )+)the {_W} is\?")

_REQUIRED = ("id", "question", "story")


def _apply(builder: StoryBuilder, text: str, where: str, skip_unknown: bool) -> None:
    """Parse one sentence and feed it to the builder."""
    for kind, pattern in SENTENCES:
        match = pattern.fullmatch(text)
        if match is None:
            continue
        words = match.groups()
        if kind == "enter":
            names = re.split(r", | and ", words[0])
            builder.enter(names, words[1], where)
        elif kind == "state":
            builder.state(words[0], words[1], where)
        elif kind == "move":
            builder.move(*words, where=where)
        elif kind == "stay":
            builder.stay(words[0], words[1], where)
        elif kind == "exit":
            builder.exit(words[0], words[1], where)
        elif kind == "public":
            builder.claim(words[0], None, words[1], words[2], where)
        elif kind == "private":
            builder.claim(words[0], words[1], words[2], words[3], where)
        return
    message = (f"{where}: unknown sentence {text!r}; expected a Hi-ToM sentence form (entered, "
               "is in, moved, made no movements, exited, publicly claimed, privately told, "
               "or a distractor)")
    if not skip_unknown:
        raise ScenarioError(message)
    log.warning("%s (skipped)", message)


def hitom_question(text: str, where: str) -> tuple[int, str]:
    """Map a Hi-ToM question to ``(order, query)``.

    >>> hitom_question("Where does Mila think Noah thinks the spinach is?", "f:1")
    (2, 'believes(mila, believes(noah, at(spinach, P)))')
    """
    if match := _Q_REALITY.fullmatch(text):
        return 0, f"at({name_of(match.group(1), where)}, P)"
    if match := _Q_FIRST.fullmatch(text):
        agents, obj = [match.group(1)], match.group(2)
    elif match := _Q_HIGHER.fullmatch(text):
        agents = [match.group(1), *match.group(2).split(" thinks ")[:-1]]
        obj = match.group(match.lastindex or 0)
    else:
        raise ScenarioError(f"{where}: unknown question {text!r}; expected 'Where is the O "
                            "really?', 'Where does A really think the O is?' or 'Where does "
                            "A think B thinks ... the O is?'")
    query = f"at({name_of(obj, where)}, P)"
    for agent in reversed(agents):
        query = f"believes({name_of(agent, where)}, {query})"
    return len(agents), query


def _records(lines: Iterable[str], source: str) -> list[tuple[int, dict[str, Any]]]:
    """Decode and check the JSON records; each error names its line."""
    records = []
    for lineno, line in enumerate(lines, 1):
        if not line.strip():
            continue
        try:
            record = json.loads(line)
        except json.JSONDecodeError as err:
            raise ScenarioError(f"{source}:{lineno}: bad JSON: {err.msg} at column "
                                f"{err.colno}; expected one JSON object per line") from err
        if not isinstance(record, dict):
            raise ScenarioError(f"{source}:{lineno}: expected a JSON object, found "
                                f"{type(record).__name__}")
        missing = [key for key in _REQUIRED if not isinstance(record.get(key), str)]
        if missing:
            raise ScenarioError(f"{source}:{lineno}: missing or non-string field(s) "
                                f"{', '.join(missing)}; expected {', '.join(_REQUIRED)}")
        records.append((lineno, record))
    return records


def _story(group: list[tuple[int, dict[str, Any]]], index0: int, source: str,
           skip_unknown: bool) -> Story:
    lineno0, first = group[0]
    name = str(first.get("story_id") or first["id"])
    builder = StoryBuilder(name, source)
    for number, text in enumerate(first["story"].split("\n"), 1):
        sentence = re.sub(r"^\d+ ", "", text.strip())
        if sentence:
            _apply(builder, sentence, f"{source}:{lineno0}: story line {number}", skip_unknown)
    scenario = builder.build()
    questions = []
    for offset, (lineno, record) in enumerate(group):
        where = f"{source}:{lineno}"
        order, query = hitom_question(record["question"].strip(), where)
        check_question(scenario, query, record["question"], where)
        condition = "tell" if record.get("tell") else "no_tell"
        labels = {"order": str(order), "condition": condition,
                  "length": str(record.get("story_length", "?")),
                  "condition_order": f"{condition}/{order}"}
        gold = record.get("answer")
        questions.append(StoryQuestion(index0 + offset, record["id"], record["question"],
                                       query, f"order_{order}",
                                       gold if isinstance(gold, str) else None, labels, where))
    return Story(scenario, tuple(questions), dict(builder.spelling))


def parse_hitom(lines: Iterable[str], source: str, *,
                skip_unknown: bool = False) -> list[Story]:
    """Parse Hi-ToM JSON Lines; consecutive records with the same story are one story."""
    stories: list[Story] = []
    group: list[tuple[int, dict[str, Any]]] = []
    count = 0
    for lineno, record in _records(lines, source):
        if group and (record.get("story_id"), record["story"]) != (
                group[0][1].get("story_id"), group[0][1]["story"]):
            stories.append(_story(group, count, source, skip_unknown))
            count += len(group)
            group = []
        group.append((lineno, record))
    if group:
        stories.append(_story(group, count, source, skip_unknown))
    return stories


def read_hitom(path: str | Path, *, skip_unknown: bool = False) -> list[Story]:
    """Read a Hi-ToM ``.jsonl`` file into stories."""
    with open(path, encoding="utf-8") as handle:
        return parse_hitom(handle, str(path), skip_unknown=skip_unknown)
