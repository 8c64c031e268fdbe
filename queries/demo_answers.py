"""The demo's questions: "where is X" / "where does Y think X is" and query-language questions.

Each question asked of a pipeline's KB (or of a KB built from a simulator's true events) is
recorded as a :class:`QA` in ``Pipeline.answers``, with the rule base's explanation of each
answer and, when the truth is known, the verdict; :mod:`queries.report` and ``beliefkb demo`` /
``beliefkb run`` show them. Split from :mod:`queries.demo` (the pipeline itself).
"""

from __future__ import annotations

import logging
import time
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from queries.demo import Pipeline

log = logging.getLogger(__name__)

__all__ = ["QA", "ask_query", "ask_where", "where_text"]


@dataclass(frozen=True, slots=True)
class QA:
    """One question: the query asked, the pipeline's answers, the truth (if known), verdict."""

    question: str
    queries: tuple[str, ...]
    answers: tuple[str, ...]
    explanations: tuple[str, ...]
    truth: str | None
    correct: bool | None


def where_text(
    kb: Any, obj: str, believer: str | None
) -> tuple[tuple[str, ...], tuple[str, ...], tuple[str, ...]]:
    """Queries, answers ("at table2", "held by h02") and explanations of where ``obj`` is
    (``believer`` None) or where ``believer`` thinks it is, at the last time point."""
    wrap = (lambda f: f"believes({believer}, {f})") if believer else (lambda f: f)
    queries = (wrap(f"at({obj}, P)"), wrap(f"held({obj}, A)"))
    results = kb.ask_many(list(queries))
    answers, why = [], []
    for answers_q, label, var in zip(results, ("at", "held by"), ("P", "A"), strict=True):
        for a in answers_q:
            answers.append(f"{label} {a.bindings[var]}")
            why.append(str(a.explanation) if a.explanation is not None else "")
    return queries, tuple(answers), tuple(why)


def ask_where(
    pipe: Pipeline, question: str, obj: str, believer: str | None, truth: str | None, kb: Any = None
) -> QA:
    """Answer one "where is / where does X think" question; unknown names are answered as such.

    ``kb`` defaults to the pipeline's KB (the demo also asks a KB built from the true events).
    """
    start = time.perf_counter()
    kb = kb or pipe.kb
    scen = kb.scenario
    missing = [n for n in (obj, believer) if n and n not in scen.objects and n not in scen.agents]
    if missing:
        answers: tuple[str, ...] = (
            f"not answerable: {', '.join(missing)} not identified by the pipeline",
        )
        qa = QA(question, (), answers, ("",), truth, False if truth else None)
    else:
        queries, answers, why = where_text(kb, obj, believer)
        correct = None if truth is None else (answers == (truth,))
        qa = QA(question, queries, answers or ("no answer",), why or ("",), truth, correct)
    pipe.answers.append(qa)
    pipe.timings.reasoning += time.perf_counter() - start
    return qa


def ask_query(pipe: Pipeline, text: str) -> QA:
    """Answer one query of the query language (no ground truth)."""
    start = time.perf_counter()
    answers = pipe.kb.ask(text)
    shown = tuple(", ".join(f"{k} = {v}" for k, v in a.bindings.items()) or "yes" for a in answers)
    why = tuple(str(a.explanation) if a.explanation is not None else "" for a in answers)
    qa = QA(text, (text,), shown or ("no",), why or ("",), None, None)
    pipe.answers.append(qa)
    pipe.timings.reasoning += time.perf_counter() - start
    return qa
