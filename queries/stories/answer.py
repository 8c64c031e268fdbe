"""Answer story questions with the rule base: one solve per story, every question from it.

:func:`answer_story` builds the knowledge base of one story (core rules plus the given
scenario rule files, parsed once for all stories by :func:`load_rules`), asks all its
questions in one ``ask_many`` call and takes the binding of ``P`` as each answer.
:func:`benchmark_rules` finds a benchmark's rule file (``rules/scenarios/<name>.lp``).
"""

from __future__ import annotations

import functools
import logging
from collections.abc import Iterable, Iterator, Sequence
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass
from typing import Any

from kb.scenario import validate
from queries.engine import KB
from queries.stories.model import Story, StoryQuestion
from rules.loader import RuleFile, load_rule_file, scenario_rule_path

__all__ = ["StoryAnswer", "answer_parallel", "answer_stories", "answer_story", "benchmark_rules",
           "load_rules", "rules_once"]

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
    """Path of the shipped ``rules/scenarios/<name>.lp`` (package data)."""
    return str(scenario_rule_path(name))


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


def load_rules(paths: Sequence[str]) -> tuple[RuleFile, ...]:
    """Parse scenario and user rule files once, to be shared by every story."""
    return tuple(load_rule_file(path) for path in paths)


def answer_story(story: Story, rules: Sequence[RuleFile] = (), *,
                 explain: bool = False) -> list[StoryAnswer]:
    """Solve one story once and answer each of its questions, in order.

    ``rules`` are parsed rule files (:func:`load_rules`), added to the core rule base;
    ``explain`` also collects each answer's explanation (a larger program).
    """
    validate(story.scenario)
    kb = KB(scenario=story.scenario, rule_files=tuple(rules))
    results = kb.ask_many([q.query for q in story.questions], explain=explain)
    return [_pick(story, q, answers) for q, answers in zip(story.questions, results, strict=True)]


def answer_stories(stories: Iterable[Story], rules: Sequence[RuleFile] = ()
                   ) -> Iterator[StoryAnswer]:
    """Answers to every question of every story, in input order."""
    for story in stories:
        yield from answer_story(story, rules)


@functools.cache
def rules_once(paths: tuple[str, ...]) -> tuple[RuleFile, ...]:
    """The rule files, parsed once per (worker) process."""
    return load_rules(paths)


def _answer_in_worker(story: Story, paths: tuple[str, ...]) -> list[StoryAnswer]:
    return answer_story(story, rules_once(paths))


def answer_parallel(stories: Sequence[Story], paths: Sequence[str], jobs: int
                    ) -> Iterator[list[StoryAnswer]]:
    """Each story's answers, in input order, solved by ``jobs`` worker processes.

    Each worker parses the rule files ``paths`` once; answers come without explanations.
    """
    chunk = max(1, len(stories) // (jobs * 8))
    work = functools.partial(_answer_in_worker, paths=tuple(paths))
    with ProcessPoolExecutor(max_workers=jobs) as pool:
        yield from pool.map(work, stories, chunksize=chunk)
