"""ToMi front end: every sentence and question form, block grouping, malformed input."""

from __future__ import annotations

import logging
from pathlib import Path

import pytest

from kb.errors import ScenarioError
from kb.model import Term
from queries.stories.tomi import parse_tomi, read_tomi, read_trace, tomi_question

FIXTURES = Path(__file__).parent / "fixtures"

STORY = [
    "1 Ella entered the garage.",
    "2 Avery entered the garage.",
    "3 The spinach is in the green_crate.",
    "4 Ella exited the garage.",
    "5 Aiden loves the tangerine",
    "6 Avery moved the spinach to the green_treasure_chest.",
]


def _one(lines: list[str], question: str = "Where is the spinach really?\tgreen_crate\t1"):
    text = [*lines, f"{len(lines) + 1} {question}"]
    (story,) = parse_tomi(text, "t.txt")
    return story


def test_every_sentence_form_becomes_its_events() -> None:
    scenario = _one(STORY).scenario
    assert [(e.time, str(e.term)) for e in scenario.events] == [
        (0, "enter(ella,garage)"),
        (1, "enter(avery,garage)"),
        (2, "reveal(green_crate)"),
        (3, "exit(ella,garage)"),
        (4, "move(avery,spinach,green_treasure_chest)"),
    ]
    assert scenario.init == (Term("at", ("spinach", "green_crate")),)
    assert scenario.agents == ("ella", "avery")  # Aiden only appears in a distractor
    assert {p: spec.room for p, spec in scenario.places.items()} == {
        "green_crate": "garage", "green_treasure_chest": "garage"}
    assert not any(spec.open for spec in scenario.places.values())
    assert scenario.objects["spinach"].appearance == {"kind": "spinach"}


@pytest.mark.parametrize("verb", ["likes", "dislikes", "loves", "hates"])
@pytest.mark.parametrize("thing", ["tangerine", "TV_room"])
def test_distractors_have_no_effect(verb: str, thing: str) -> None:
    with_noise = _one([*STORY[:2], f"3 Ella {verb} the {thing}",
                       *[f"{i + 1} {s.split(' ', 1)[1]}" for i, s in enumerate(STORY[2:], 3)]])
    assert [str(e.term) for e in with_noise.scenario.events] == [
        str(e.term) for e in _one(STORY).scenario.events]


@pytest.mark.parametrize(("question", "kind", "query"), [
    ("Where will Avery look for the spinach?", "first_order", "believes(avery, at(spinach, P))"),
    ("Where does Avery think that Ella searches for the spinach?", "second_order",
     "believes(avery, believes(ella, at(spinach, P)))"),
    ("Where is the spinach really?", "reality", "at(spinach, P)"),
    ("Where was the spinach at the beginning?", "memory", "at(spinach, P) @ 0"),
])
def test_question_forms(question: str, kind: str, query: str) -> None:
    assert tomi_question(question, "t.txt:7") == (kind, query)


def test_upper_case_room_is_lowered_and_spelled_back() -> None:
    story = _one(["1 Liam entered the TV_room.", "2 The lime is in the green_crate.",
                  "3 Liam exited the TV_room."], "Where is the lime really?\tgreen_crate\t1")
    assert story.scenario.rooms == ("tv_room",)
    assert story.spelling["tv_room"] == "TV_room"


def test_container_room_comes_from_the_move_not_the_latest_entry() -> None:
    scenario = _one(["1 Ella entered the garage.", "2 Avery entered the garage.",
                     "3 Logan entered the lounge.", "4 The spinach is in the green_crate.",
                     "5 Avery moved the spinach to the red_box."]).scenario
    assert scenario.places["green_crate"].room == "garage"
    assert scenario.places["red_box"].room == "garage"


def test_blocks_with_the_same_story_are_one_story() -> None:
    lines = []
    for q in ["Where is the spinach really?\tgreen_treasure_chest\t1",
              "Where will Ella look for the spinach?\tgreen_crate\t1"]:
        lines += [*STORY, f"7 {q}"]
    (story,) = parse_tomi(lines, "t.txt")
    assert [(q.index, q.key, q.gold) for q in story.questions] == [
        (0, 0, "green_treasure_chest"), (1, 1, "green_crate")]
    assert story.questions[1].where == "t.txt:14"


def test_fixture_has_seven_stories_and_trace_labels() -> None:
    stories = read_tomi(FIXTURES / "tomi_sample.txt", trace=FIXTURES / "tomi_sample.trace")
    assert len(stories) == 7
    assert sum(len(s.questions) for s in stories) == 42
    first = stories[0].questions[2]
    assert first.labels == {"qtype": "second_order_0_tom", "story_type": "false_belief"}
    assert len(read_trace(FIXTURES / "tomi_sample.trace")) == 42


def test_trace_with_too_few_lines_is_an_error(tmp_path: Path) -> None:
    trace = tmp_path / "x.trace"
    trace.write_text("a,memory,true_belief\n")
    with pytest.raises(ScenarioError, match=r"question 1 has no line in the trace file"):
        read_tomi(FIXTURES / "tomi_sample.txt", trace=trace)


@pytest.mark.parametrize(("lines", "message"), [
    ([*STORY, "7 Where is the spinach really? green_crate 1"],
     r"^t\.txt:7: question line without a tab"),
    (["1 Ella entered the garage.", "2 Ella jumped over the garage.",
      "3 Where is the spinach really?\tgreen_crate\t1"],
     r"^t\.txt:2: unknown sentence 'Ella jumped over the garage\.'"),
    (["1 Ella entered the garage.", "3 Where is the spinach really?\tx\t1"],
     r"^t\.txt:2: line number 3, expected 2"),
    (["1 Ella entered the garage.", "1 Ella exited the garage."],
     r"^t\.txt:2: a new block starts at 1"),
    (["1 Ella entered the garage."], r"^t\.txt: the file ends inside a block"),
    (["Ella entered the garage."], r"^t\.txt:1: expected '<n> <sentence>'"),
    (["1 Ella entered the garage.", "2 Who is Ella?\tnobody\t1"],
     r"^t\.txt:2: unknown question 'Who is Ella\?'"),
    (["1 Ella exited the garage.", "2 Where is the x really?\ty\t1"],
     r"^t\.txt:1: Ella is in no room here"),
    (["1 Ella entered the garage.", "2 Ella moved the x to the box.",
      "3 Where is the x really?\ty\t1"], r"^t\.txt:2: the x is moved before the story says"),
    (["1 Ella entered the garage.", "2 The Ella is in the box.",
      "3 Where is the x really?\ty\t1"], r"^t\.txt:2: 'Ella' is used as an object but was already an agent"),
    ([*STORY, "7 Where will Aiden look for the spinach?\tx\t1"],
     r"^t\.txt:7: the question .* asks about 'aiden', who takes part in no event"),
    ([*STORY, "7 Where is the tangerine really?\tx\t1"],
     r"^t\.txt:7: the question .* asks about the 'tangerine', which the story never places"),
])
def test_malformed_input_names_the_line(lines: list[str], message: str) -> None:
    with pytest.raises(ScenarioError, match=message):
        parse_tomi(lines, "t.txt")


def test_skip_unknown_warns_and_goes_on(caplog: pytest.LogCaptureFixture) -> None:
    lines = ["1 Ella entered the garage.", "2 Ella jumped over the garage.",
             "3 The x is in the box.", "4 Where is the x really?\tbox\t1"]
    with caplog.at_level(logging.WARNING):
        (story,) = parse_tomi(lines, "t.txt", skip_unknown=True)
    assert "t.txt:2: unknown sentence" in caplog.text
    assert [str(e.term) for e in story.scenario.events] == ["enter(ella,garage)", "reveal(box)"]


def test_generator_templates_absent_from_this_release() -> None:
    story = _one(["1 Ella is in the garage.", "2 Ella and Avery are in the garage.",
                  "3 The spinach is in the green_crate.", "4 Ella left the garage.",
                  "5 Avery looked in the green_crate.", "6 Ella entered the garage.",
                  "7 Avery told Ella where the spinach is.", "8 Ella went out of the garage."])
    assert [(e.time, str(e.term)) for e in story.scenario.events] == [
        (0, "enter(ella,garage)"), (1, "enter(avery,garage)"), (2, "reveal(green_crate)"),
        (3, "exit(ella,garage)"), (4, "peek(avery,green_crate)"), (5, "enter(ella,garage)"),
        (6, "tell(avery,ella,at(spinach,green_crate))"), (7, "exit(ella,garage)")]
