"""Differential test of tomi.lp: random ToMi-like stories, engine vs the reference tracker.

Stories follow the shape of ToMi's generator (two main agents enter, the object is stated,
one move and one or two exits/returns in random order, a third agent entering and maybe
leaving anywhere, distractors), written as English. The reference is ``tests/oracle.py``
with every place open (T1), then T2 as docs/benchmarks.md states it, applied in Python: a
two-agent chain [A, B] believes the object's final container when someone other than A and
B entered the object's room at any point, or anyone entered it after the move.
"""

from __future__ import annotations

import random
import re

import pytest

from kb.model import PlaceSpec, Scenario
from queries.stories.answer import answer_story, benchmark_rules, load_rules
from queries.stories.tomi import parse_tomi
from tests.oracle import track


def random_story(seed: int) -> list[str]:
    """Sentences of one random story: Ann moves the ball, Bob is the other, Cal the third."""
    rng = random.Random(seed)
    first = ["Ann", "Bob"]
    rng.shuffle(first)
    main = [f"{first[0]} entered the den.", f"{first[1]} entered the den.",
            "The ball is in the red_box."]
    where = {"Ann": "den", "Bob": "den"}
    acts = ["move"] + ["change"] * rng.randint(1, 2)
    rng.shuffle(acts)
    for i, act in enumerate(acts):
        if act == "move":
            main.append("Ann moved the ball to the blue_box.")
        elif where["Bob"] == "den":
            main.append("Bob exited the den.")
            where["Bob"] = None
        else:
            if i == len(acts) - 1 and rng.random() < 0.5:
                main.append("Ann exited the den.")
            where["Bob"] = rng.choice(["den", "hall"])
            main.append(f"Bob entered the {where['Bob']}.")
    slots = sorted(rng.sample(range(len(main) + 1), rng.randint(0, 2)))
    room = rng.choice(["den", "hall"])
    for offset, (slot, text) in enumerate(zip(slots, [f"Cal entered the {room}.",
                                                      f"Cal exited the {room}."],
                                              strict=False)):
        main.insert(slot + offset, text)
    for _ in range(rng.randint(0, 2)):
        main.insert(rng.randint(0, len(main)), f"{rng.choice(['Ann', 'Bob', 'Cal'])} likes "
                                               f"the {rng.choice(['ball', 'hall'])}")
    return main


QUESTIONS = ["Where was the ball at the beginning?", "Where is the ball really?",
             "Where will Ann look for the ball?", "Where will Bob look for the ball?",
             "Where does Ann think that Bob searches for the ball?",
             "Where does Bob think that Ann searches for the ball?"]


def _reference(scenario: Scenario, query: str) -> str | None:
    opened = Scenario(**{**{f: getattr(scenario, f) for f in Scenario.__dataclass_fields__},
                         "places": {p: PlaceSpec(s.room, True) for p, s in scenario.places.items()}})
    model, n = track(opened), scenario.horizon
    chain = tuple(re.findall(r"believes\((\w+),", query))
    time = 0 if query.endswith("@ 0") else n
    final = model.state(n)[("loc", "ball")]
    if len(chain) == 2:
        moved = [e.time for e in scenario.events if e.term.name == "move"]
        entries = [e for e in scenario.events if e.term.name == "enter"
                   and e.term.args[1] == scenario.places[str(final.args[1])].room]
        if any(e.term.args[0] not in chain or e.time > moved[0] for e in entries):
            return str(final.args[1])
    state = model.beliefs(chain, time) if chain else model.state(time)
    fluent = state.get(("loc", "ball"))
    return None if fluent is None else str(fluent.args[1])


@pytest.fixture(scope="module")
def tomi_rules() -> tuple:
    return load_rules([benchmark_rules("tomi")])


@pytest.mark.parametrize("seed", range(16))
def test_tomi_rules_agree_with_the_reference(tomi_rules, seed: int) -> None:
    sentences = random_story(seed)
    lines: list[str] = []
    for question in QUESTIONS:
        lines += [f"{i} {s}" for i, s in enumerate(sentences, 1)]
        lines.append(f"{len(sentences) + 1} {question}\tx\t1")
    (story,) = parse_tomi(lines, f"seed{seed}.txt")
    ours = [a.answer for a in answer_story(story, tomi_rules)]
    reference = [_reference(story.scenario, q.query) for q in story.questions]
    assert ours == reference, "\n".join(sentences)
