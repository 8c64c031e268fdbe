"""Answer story questions with the rule base: one solve per story, every question from it.

:func:`answer_story` builds the knowledge base of one story (core rules plus the given
scenario rule files), asks all its questions in one ``ask_many`` call and takes the binding
of ``P`` as each answer. :func:`benchmark_rules` finds a benchmark's rule file
(``rules/scenarios/<name>.lp``) as package data.
"""

from __future__ import annotations

import logging
from collections.abc import Iterable, Iterator, Sequence
from dataclasses import dataclass
from importlib.resources import files
from typing import Any

from kb.errors import RuleFileError
from queries.stories.model import Story, StoryQuestion

__all__ = ["StoryAnswer", "answer_stories", "answer_story", "benchmark_rules"]

log = logging.getLogger(__name__)


@dataclass(frozen=True, slots=True)
class StoryAnswer:
    """The answer to one question: a container name, or None when the chain believes nothing.

    ``explanation`` is the engine's explanation of that answer (None without an answer).
    """

    question: StoryQuestion
    answer: str | None
    explanation: Any = None


def benchmark_rules(name: str) -> str:
    """Path of ``rules/scenarios/<name>.lp`` (package data)."""
    path = files("rules").joinpath("scenarios", f"{name}.lp")
    if not path.is_file():
        raise RuleFileError(f"rules/scenarios/{name}.lp: not found in the installed package; "
                            "expected it beside the core rule files")
    return str(path)


def _pick(story: Story, question: StoryQuestion, answers: Sequence[Any]) -> StoryAnswer:
    values = sorted({str(a.bindings.get("P")) for a in answers if a.bindings.get("P")})
    if not values:
        return StoryAnswer(question, None, None)
    if len(values) > 1:
        log.warning("%s: %d answers %s to %r; taking the first", question.where,
                    len(values), values, question.query)
    chosen = values[0]
    explanation = next(a.explanation for a in answers if str(a.bindings.get("P")) == chosen)
    return StoryAnswer(question, story.spelling.get(chosen, chosen), explanation)


def answer_story(story: Story, rules: Sequence[str] = ()) -> list[StoryAnswer]:
    """Solve one story once and answer each of its questions, in order."""
    from queries.engine import KB

    kb = KB.from_scenario(story.scenario, rules=list(rules))
    results = kb.ask_many([q.query for q in story.questions])
    return [_pick(story, q, answers) for q, answers in zip(story.questions, results, strict=True)]


def answer_stories(stories: Iterable[Story], rules: Sequence[str] = ()) -> Iterator[StoryAnswer]:
    """Answers to every question of every story, in input order."""
    for story in stories:
        yield from answer_story(story, rules)
