"""Batch solving (queries/stories/batch.py) gives exactly the engine's answers, story by story.

Compared on every fixture story and on the seeded random Hi-ToM-like stories, with and
without the benchmark rule files, in batches that mix stories of different lengths.
"""

from __future__ import annotations

import json
from pathlib import Path

import clingo.ast as cast
import pytest

from queries.stories.answer import answer_story, benchmark_rules, load_rules
from queries.stories.batch import answer_batch, answer_batches, index_rules
from queries.stories.hitom import parse_hitom, read_hitom
from queries.stories.tomi import read_tomi

from .test_hitom_differential import random_story

FIXTURES = Path(__file__).parent / "fixtures"


def _random_stories() -> list:
    stories = []
    for seed in range(6):
        sentences, questions = random_story(seed)
        text = "\n".join(f"{i} {s}" for i, s in enumerate(sentences, 1))
        lines = [json.dumps({"id": f"{seed}-{i}", "story_id": f"s{seed}", "question": q,
                             "story": text}) for i, q in enumerate(questions)]
        stories += parse_hitom(lines, f"seed{seed}")
    return stories


CASES = [
    ("tomi", lambda: read_tomi(FIXTURES / "tomi_sample.txt"), ["tomi"]),
    ("tomi-strict", lambda: read_tomi(FIXTURES / "tomi_sample.txt"), []),
    ("hitom", lambda: read_hitom(FIXTURES / "hitom_sample.jsonl"), ["hitom"]),
    ("hitom-strict", lambda: read_hitom(FIXTURES / "hitom_sample.jsonl"), []),
    ("random-hitom", _random_stories, ["hitom"]),
]


@pytest.mark.parametrize(("name", "load", "benchmarks"), CASES, ids=[c[0] for c in CASES])
def test_batch_equals_engine(name: str, load, benchmarks: list[str]) -> None:
    stories = load()
    rules = load_rules([benchmark_rules(b) for b in benchmarks])
    engine = [a.answer for s in stories for a in answer_story(s, rules)]
    assert [a.answer for a in answer_batch(stories, rules)] == engine
    paths = [benchmark_rules(b) for b in benchmarks]
    by_story = list(answer_batches(stories, paths, size=3))
    assert [len(a) for a in by_story] == [len(s.questions) for s in stories]
    assert [a.answer for answers in by_story for a in answers] == engine


def test_every_atom_gets_the_story_argument() -> None:
    (rule,) = [s for s in index_rules(()) if str(s).startswith("time(")]
    assert str(rule) == "time(S__,(0..N)) :- story(S__); horizon(S__,N)."
    defined = {str(s) for s in index_rules(()) if s.ast_type == cast.ASTType.Defined}
    assert "#defined need/3." in defined  # need/2 in belief.lp, plus the story
    assert "#defined distrust/4." in defined


def test_atoms_shown_by_a_user_rule_file_are_ignored(tmp_path: Path) -> None:
    extra = tmp_path / "show.lp"
    extra.write_text("shown(X) :- agent(X).\n#show shown/1.\n")
    stories = read_tomi(FIXTURES / "tomi_sample.txt")[:2]
    rules = load_rules([benchmark_rules("tomi"), str(extra)])
    assert [a.answer for a in answer_batch(stories, rules)] == [
        a.answer for s in stories for a in answer_story(s, rules)]
