"""Records of the story front ends: a parsed story and its questions.

A :class:`Story` is one scenario (the story's events) with every question asked about it,
so that the rule base solves it once and answers all of them from one model. A
:class:`StoryQuestion` carries the question text, the rule-base query it maps to and, when
the file has one, the gold answer and its labels (question type, story type, order).
"""

from __future__ import annotations

from dataclasses import dataclass, field

from kb.model import Scenario

__all__ = ["Story", "StoryQuestion"]


@dataclass(frozen=True, slots=True)
class StoryQuestion:
    """One question about a story.

    ``index`` is the 0-based position of the question in its file (ToMi's question-block
    index, Hi-ToM's record index); ``key`` is what the output line names it by (``story``
    index for ToMi, the record ``id`` for Hi-ToM). ``query`` is rule-base query text with
    one variable ``P`` whose binding is the answer. ``labels`` holds the breakdown keys
    (``qtype``, ``story_type``, ``order``, ``condition``...), all strings.
    """

    index: int
    key: str | int
    text: str
    query: str
    kind: str
    gold: str | None = None
    labels: dict[str, str] = field(default_factory=dict)
    where: str = ""


@dataclass(frozen=True, slots=True)
class Story:
    """A scenario built from a story's sentences, plus the questions asked about it."""

    scenario: Scenario
    questions: tuple[StoryQuestion, ...]
    #: Original spelling of each lower-cased name (``tv_room`` -> ``TV_room``).
    spelling: dict[str, str] = field(default_factory=dict)
