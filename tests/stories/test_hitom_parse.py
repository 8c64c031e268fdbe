"""Hi-ToM front end: every sentence and question form, record grouping, malformed input."""

from __future__ import annotations

import json
import logging
from pathlib import Path

import pytest

from kb.errors import ScenarioError
from kb.model import Term
from queries.stories.hitom import hitom_question, parse_hitom, read_hitom

FIXTURES = Path(__file__).parent / "fixtures"

SENTENCES = [
    "Noah saw a dog.",
    "Noah, Emily and Mila entered the front_yard.",
    "The spinach is in the green_bucket.",
    "Noah made no movements and stayed in the front_yard for 1 minute.",
    "Noah exited the front_yard.",
    "Emily lost his watch.",
    "Emily moved the spinach to the red_box.",
    "Emily exited the front_yard.",
    "Mila likes the red_box.",
    "Mila dislikes the spinach.",
    "Mila exited the front_yard.",
    "Noah, Emily and Mila entered the waiting_room.",
    "Emily publicly claimed that spinach is in the blue_pantry.",
    "Mila privately told Noah that the spinach is in the red_box.",
]


def _record(sentences: list[str], question: str = "Where is the spinach really?",
            **extra: object) -> str:
    story = "\n".join(f"{i} {s}" for i, s in enumerate(sentences, 1))
    return json.dumps({"id": "x-ord0", "story_id": "x", "question": question, "story": story,
                       "answer": "red_box", "tell": True, "story_length": 1, **extra})


def test_every_sentence_form_becomes_its_events() -> None:
    (story,) = parse_hitom([_record(SENTENCES)], "h.jsonl")
    sc = story.scenario
    assert [(e.time, str(e.term)) for e in sc.events] == [
        (0, "enter(noah,front_yard)"), (0, "enter(emily,front_yard)"),
        (0, "enter(mila,front_yard)"),
        (1, "reveal(green_bucket)"),
        (2, "exit(noah,front_yard)"),
        (3, "move(emily,spinach,red_box)"),
        (4, "exit(emily,front_yard)"),
        (5, "exit(mila,front_yard)"),
        (6, "enter(noah,waiting_room)"), (6, "enter(emily,waiting_room)"),
        (6, "enter(mila,waiting_room)"),
        (7, "announce(emily,at(spinach,blue_pantry))"),
        (8, "tell(mila,noah,at(spinach,red_box))"),
    ]
    assert sc.init == (Term("at", ("spinach", "green_bucket")),)
    # the claimed container is put in the room of the object's real container
    assert {p: s.room for p, s in sc.places.items()} == {
        "green_bucket": "front_yard", "red_box": "front_yard", "blue_pantry": "front_yard"}
    assert story.questions[0].labels == {"order": "0", "condition": "tell", "length": "1",
                                         "condition_order": "tell/0"}


@pytest.mark.parametrize(("question", "order", "query"), [
    ("Where is the spinach really?", 0, "at(spinach, P)"),
    ("Where does Noah really think the spinach is?", 1, "believes(noah, at(spinach, P))"),
    ("Where does Mila think Noah thinks the spinach is?", 2,
     "believes(mila, believes(noah, at(spinach, P)))"),
    ("Where does Emily think Mila thinks Noah thinks the spinach is?", 3,
     "believes(emily, believes(mila, believes(noah, at(spinach, P))))"),
    ("Where does Evelyn think Emily think Mila thinks Noah thinks the spinach is?", None, ""),
    ("Where does Evelyn think Emily thinks Mila thinks Noah thinks the spinach is?", 4,
     "believes(evelyn, believes(emily, believes(mila, believes(noah, at(spinach, P)))))"),
])
def test_question_forms(question: str, order: int | None, query: str) -> None:
    if order is None:
        with pytest.raises(ScenarioError, match=r"^q:1: unknown question"):
            hitom_question(question, "q:1")
    else:
        assert hitom_question(question, "q:1") == (order, query)


def test_records_of_one_story_share_one_scenario() -> None:
    lines = [_record(SENTENCES, "Where is the spinach really?"),
             _record(SENTENCES, "Where does Noah really think the spinach is?", id="x-ord1")]
    (story,) = parse_hitom(lines, "h.jsonl")
    assert [(q.index, q.key) for q in story.questions] == [(0, "x-ord0"), (1, "x-ord1")]


def test_fixture_parses() -> None:
    stories = read_hitom(FIXTURES / "hitom_sample.jsonl")
    assert [len(s.questions) for s in stories] == [5, 5, 5, 5, 5]
    assert stories[0].scenario.name == "notell-len1-s04"


def test_later_chapter_statement_must_agree_with_reality() -> None:
    wrong = [*SENTENCES[1:8], "The spinach is in the green_bucket."]
    with pytest.raises(ScenarioError, match=r"story line 8: the story says the spinach is in "
                                            r"the green_bucket, but it is in the red_box"):
        parse_hitom([_record(wrong)], "h.jsonl")


@pytest.mark.parametrize(("lines", "message"), [
    (['{"id": "a", "question": "q", "story": "1 x"', ""], r"^h\.jsonl:1: bad JSON"),
    (["[1, 2]"], r"^h\.jsonl:1: expected a JSON object, found list"),
    (['{"id": "a", "story": "1 x"}'], r"^h\.jsonl:1: missing or non-string field\(s\) question"),
    ([_record(["Noah, Emily and Mila entered the den.", "Noah sang a song."])],
     r"^h\.jsonl:1: story line 2: unknown sentence 'Noah sang a song\.'"),
    ([_record([*SENTENCES[:3], "Mila stayed in the den for 1 minute."])],
     r"story line 4: unknown sentence"),
    ([_record([*SENTENCES[:3], "Mila made no movements and stayed in the den for 1 minute."])],
     r"story line 4: Mila stayed in the den but is in the front_yard"),
])
def test_malformed_input_names_the_line(lines: list[str], message: str) -> None:
    with pytest.raises(ScenarioError, match=message):
        parse_hitom(lines, "h.jsonl")


def test_skip_unknown_warns_and_goes_on(caplog: pytest.LogCaptureFixture) -> None:
    with caplog.at_level(logging.WARNING):
        (story,) = parse_hitom([_record([*SENTENCES[:3], "Noah sang a song."])], "h.jsonl",
                               skip_unknown=True)
    assert "story line 4: unknown sentence" in caplog.text
    assert len(story.scenario.events) == 4
