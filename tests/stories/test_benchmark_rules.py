"""rules/scenarios/tomi.lp and hitom.lp on hand-worked stories, each beside its strict answer.

Every expected answer below is derived by hand from docs/semantics.md (strict) and from the
convention's statement in docs/benchmarks.md (with the rule file); none is copied from the
engine's output.
"""

from __future__ import annotations

import json

import pytest

from queries.stories.answer import answer_story, benchmark_rules, load_rules
from queries.stories.hitom import parse_hitom
from queries.stories.tomi import parse_tomi

CORE: tuple = ()


@pytest.fixture(scope="module")
def tomi_rules() -> tuple:
    return load_rules([benchmark_rules("tomi")])


@pytest.fixture(scope="module")
def hitom_rules() -> tuple:
    return load_rules([benchmark_rules("hitom")])


def _tomi(sentences: list[str], questions: list[str]):
    lines: list[str] = []
    for q in questions:
        lines += [f"{i} {s}" for i, s in enumerate(sentences, 1)]
        lines.append(f"{len(sentences) + 1} {q}\tx\t1")
    (story,) = parse_tomi(lines, "t.txt")
    return story


def _answers(story, rules) -> list[str | None]:
    return [a.answer for a in answer_story(story, rules)]


START = ["Ann entered the den.", "Bob entered the den.", "The ball is in the red_box."]
Q = ["Where will Ann look for the ball?", "Where will Bob look for the ball?",
     "Where does Ann think that Bob searches for the ball?",
     "Where does Bob think that Ann searches for the ball?"]


def test_t1_returning_agent_sees_into_containers(tomi_rules) -> None:
    story = _tomi([*START, "Bob exited the den.", "Ann moved the ball to the blue_box.",
                   "Bob entered the den."], Q)
    # strict: Bob returns to closed boxes and keeps his old belief; so does every pair
    assert _answers(story, CORE) == ["blue_box", "red_box", "red_box", "red_box"]
    # T1: Bob sees the ball in the blue box, and Ann (still there) sees him see it
    assert _answers(story, tomi_rules) == ["blue_box", "blue_box", "blue_box", "blue_box"]


def test_t2_third_agent_entry_sets_the_pair_beliefs_only(tomi_rules) -> None:
    story = _tomi(["Cal entered the den.", *START, "Bob exited the den.",
                   "Ann moved the ball to the blue_box."], Q)
    assert _answers(story, CORE) == ["blue_box", "red_box", "red_box", "red_box"]
    # T2: Cal's entry (even before the move) gives Ann and Bob's beliefs about each other
    # the final container; Bob's own belief is untouched
    assert _answers(story, tomi_rules) == ["blue_box", "red_box", "blue_box", "blue_box"]


def test_t2_third_agent_in_another_room_changes_nothing(tomi_rules) -> None:
    story = _tomi([*START, "Cal entered the hall.", "Bob exited the den.",
                   "Ann moved the ball to the blue_box."], Q)
    assert _answers(story, tomi_rules) == _answers(story, CORE) == [
        "blue_box", "red_box", "red_box", "red_box"]


def test_t2_return_after_the_mover_left(tomi_rules) -> None:
    story = _tomi([*START, "Bob exited the den.", "Ann moved the ball to the blue_box.",
                   "Ann exited the den.", "Bob entered the den."], Q)
    assert _answers(story, CORE) == ["blue_box", "red_box", "red_box", "red_box"]
    # T1 gives Bob the ball's place; T2 credits Ann with knowing it although she had left
    assert _answers(story, tomi_rules) == ["blue_box", "blue_box", "blue_box", "blue_box"]


def _hitom(sentences: list[str], questions: list[str]):
    story = "\n".join(f"{i} {s}" for i, s in enumerate(sentences, 1))
    lines = [json.dumps({"id": f"q{i}", "story_id": "s", "question": q, "story": story})
             for i, q in enumerate(questions)]
    (parsed,) = parse_hitom(lines, "h.jsonl")
    return parsed


CHAPTER = ["Ann, Bob and Cal entered the den.", "The ball is in the red_box.",
           "Ann exited the den.", "Bob moved the ball to the blue_box.", "Bob exited the den.",
           "Cal exited the den.", "Ann, Bob and Cal entered the waiting_room."]
HQ = ["Where does Ann really think the ball is?", "Where does Cal really think the ball is?",
      "Where does Bob think Ann thinks the ball is?",
      "Where does Ann think Cal thinks the ball is?"]


@pytest.mark.parametrize(("claim", "strict", "hitom"), [
    # Cal left last: Ann and Bob (left before him) trust him; the speaker's own belief and
    # beliefs about the speaker do not change, so [Ann, Cal] keeps what Ann last saw
    ("Cal publicly claimed that ball is in the green_box.",
     ["green_box", "blue_box", "green_box", "red_box"],
     ["green_box", "blue_box", "green_box", "red_box"]),
    # Ann left first: Cal distrusts her (and Ann knows it); strict trusts everybody
    ("Ann publicly claimed that ball is in the green_box.",
     ["red_box", "green_box", "red_box", "green_box"],
     ["red_box", "blue_box", "red_box", "red_box"]),
    # a private tell reaches the listener only; Bob left after Ann, so she trusts him
    ("Bob privately told Ann that the ball is in the green_box.",
     ["green_box", "blue_box", "green_box", "red_box"],
     ["green_box", "blue_box", "green_box", "red_box"]),
])
def test_h2_trust_by_exit_order(hitom_rules, claim: str, strict: list[str],
                                hitom: list[str]) -> None:
    story = _hitom([*CHAPTER, claim], HQ)
    assert _answers(story, CORE) == strict
    assert _answers(story, hitom_rules) == hitom


def test_h2_agent_absent_from_the_chapter_trusts(hitom_rules) -> None:
    sentences = ["Ann, Bob and Cal entered the den.", "The ball is in the red_box.",
                 "Ann exited the den.", "Bob exited the den.", "Cal exited the den.",
                 "Ann, Bob and Cal entered the waiting_room.",
                 "Bob and Cal entered the den.", "Bob moved the ball to the blue_box.",
                 "Bob exited the den.", "Cal exited the den.",
                 "Bob and Cal entered the waiting_room.",
                 "Bob publicly claimed that ball is in the green_box."]
    story = _hitom(sentences, ["Where does Ann really think the ball is?",
                               "Where does Cal really think the ball is?"])
    # Ann was not in the last chapter: she trusts Bob; Cal left after Bob: he does not
    assert _answers(story, hitom_rules) == ["green_box", "blue_box"]


def test_h1_returning_agent_sees_into_containers(hitom_rules) -> None:
    sentences = [*CHAPTER, "Ann and Bob entered the den.", "The pear is in the blue_box."]
    story = _hitom(sentences, ["Where does Ann really think the ball is?"])
    # strict: the reveal of the blue box shows the ball, but Ann believes it in the red
    # box, unseen, so she keeps that belief; H1: she sees both boxes
    assert _answers(story, CORE) == ["red_box"]
    assert _answers(story, hitom_rules) == ["blue_box"]
