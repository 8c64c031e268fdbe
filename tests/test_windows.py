"""Solving a long scenario window by window gives exactly the answers of one solve.

Random stories from tests/strategies.py, every query of the differential plan at every time
point, asked with windows of 1 and 3 steps against one whole-story solve.
"""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import pytest

from queries.engine import KB
from tests.oracle import track
from tests.strategies import random_story
from tests.test_differential import expected_answers


def _answers(kb: KB, queries: list[str]) -> list[set[tuple[tuple[str, str], ...]]]:
    return [{tuple(sorted(a.bindings.items())) for a in answers}
            for answers in kb.ask_many(queries, explain=False)]


@pytest.mark.parametrize("seed", range(12))
def test_windows_agree_with_one_solve(seed: int):
    story = random_story(7000 + seed)
    queries = sorted(expected_answers(story, track(story), seed, full=True))
    whole = KB.from_scenario(story)
    reference = _answers(whole, queries)
    for window in (1, 3):
        kb = replace(whole, window=window)
        assert _answers(kb, queries) == reference, f"window {window}"
        assert kb.failures == whole.failures


def test_explanations_use_the_steps_of_the_whole_story():
    story = random_story(7003)
    query = f"believes({story.agents[0]}, in(A, R))"
    whole = KB.from_scenario(story).ask(query)
    windowed = replace(KB.from_scenario(story), window=2).ask(query)
    assert [a.bindings for a in windowed] == [a.bindings for a in whole]
    for mine, theirs in zip(windowed, whole, strict=True):
        # the same observation, named with the same step, unless it lies before the window
        assert str(mine.explanation) == str(theirs.explanation) or "already believed it" in str(mine.explanation)


@pytest.mark.parametrize("seed", range(4))
def test_windowed_graph_equals_the_whole_one(seed: int):
    import json

    story = random_story(8000 + seed)

    def edges(kb: KB) -> list[str]:
        return sorted(json.dumps([u, v, d], sort_keys=True) for u, v, d in kb.graph().edges(data=True))

    assert edges(replace(KB.from_scenario(story), window=2)) == edges(KB.from_scenario(story))


SUITE = sorted((Path(__file__).parent.parent / "scenarios").glob("*/*.yaml"))


@pytest.mark.parametrize("path", [p for p in SUITE if p.parent.name in ("helping", "edge", "classic")],
                         ids=lambda p: p.stem)
def test_suite_files_give_their_expected_answers_window_by_window(path: Path):
    kb = replace(KB.from_scenario(path), window=2)
    cases = [q for q in kb.scenario.queries if q.expect is not None]
    for case, answers in zip(cases, kb.ask_many([q.text for q in cases], explain=False), strict=True):
        got = {tuple(sorted(a.bindings.items())) for a in answers}
        assert got == {tuple(sorted(e.items())) for e in case.expect or ()}, f"{case.where}: {case.text}"
