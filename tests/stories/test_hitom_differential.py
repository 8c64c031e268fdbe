"""Differential test of hitom.lp: random Hi-ToM-like stories, engine vs the reference tracker.

The stories are written as Hi-ToM English (so the parser is exercised too) from a seeded
generator. The reference is ``tests/oracle.py`` (written from docs/semantics.md) with every
place open (H1) and a plain-Python reading of H2 (trust by exit order), restated here from
docs/benchmarks.md, not from the rule file.
"""

from __future__ import annotations

import json
import random
import re

import pytest

from kb.model import PlaceSpec, Scenario
from queries.stories.answer import answer_story, benchmark_rules, load_rules
from queries.stories.hitom import parse_hitom
from tests.oracle import track

NAMES = ["Ann", "Bob", "Cal", "Dee", "Eve"]
ROOMS = {"den": ["red_box", "blue_box", "green_box", "red_jar"],
         "hall": ["blue_jar", "green_jar", "red_tub", "blue_tub"]}
OBJECTS = {"den": "plum", "hall": "pear"}


def _chapter(rng: random.Random, agents: list[str], real: dict[str, str], out: list[str]
             ) -> str:
    room = rng.choice(sorted(ROOMS))
    obj = OBJECTS[room]
    out.append(f"{', '.join(agents[:-1])} and {agents[-1]} entered the {room}.")
    out.append(f"The {obj} is in the {real[obj]}.")
    for agent in agents:
        if rng.random() < 0.5:
            real[obj] = rng.choice([c for c in ROOMS[room] if c != real[obj]])
            out.append(f"{agent} moved the {obj} to the {real[obj]}.")
        else:
            out.append(f"{agent} made no movements and stayed in the {room} for 1 minute.")
        out.append(f"{agent} exited the {room}.")
    out.append(f"{', '.join(agents[:-1])} and {agents[-1]} entered the waiting_room.")
    return obj


def _claims(rng: random.Random, everyone: list[str], stated: list[str], out: list[str]) -> None:
    for _ in range(rng.randint(0, 2)):
        room = rng.choice(sorted(r for r, o in OBJECTS.items() if o in stated))
        obj, place = OBJECTS[room], rng.choice(ROOMS[room])
        speaker, listener = rng.sample(everyone, 2)
        if rng.random() < 0.5:
            out.append(f"{speaker} publicly claimed that {obj} is in the {place}.")
        else:
            out.append(f"{speaker} privately told {listener} that the {obj} is in the {place}.")


def random_story(seed: int) -> tuple[list[str], list[str]]:
    """Sentences and questions of one random story (2-3 chapters, 0-2 claims after each)."""
    rng = random.Random(seed)
    real = {obj: rng.choice(ROOMS[room]) for room, obj in OBJECTS.items()}
    out: list[str] = []
    stated: list[str] = []
    for chapter in range(rng.randint(2, 3)):
        agents = list(NAMES) if chapter == 0 else rng.sample(NAMES, rng.randint(2, 4))
        stated.append(_chapter(rng, agents, real, out))
        _claims(rng, NAMES, stated, out)
    questions = []
    for obj in sorted(set(stated)):
        for order in range(5):
            chain = rng.sample(NAMES, order)
            if order == 0:
                questions.append(f"Where is the {obj} really?")
            elif order == 1:
                questions.append(f"Where does {chain[0]} really think the {obj} is?")
            else:
                inner = " ".join(f"{a} thinks" for a in chain[1:])
                questions.append(f"Where does {chain[0]} think {inner} the {obj} is?")
    return out, questions


def exit_order_distrust(scenario: Scenario):
    """H2 in Python: L distrusts S at a claim if both left the chapter's room, L after S."""
    events = scenario.events

    def distrust(listener: str, speaker: str, t: int) -> bool:
        exits = [e for e in events if e.term.name == "exit" and e.time < t
                 and e.term.args[1] != "waiting_room"]
        if not exits:
            return False
        last = exits[-1]
        room = last.term.args[1]
        start = max(e.time for e in events if e.term.name == "enter"
                    and e.term.args[1] == room and e.time < last.time)
        left = {e.term.args[0]: e.time for e in exits
                if e.term.args[1] == room and start < e.time <= last.time}
        return listener in left and speaker in left and left[speaker] < left[listener]

    return distrust


def _reference(scenario: Scenario, query: str) -> str | None:
    opened = Scenario(**{**{f: getattr(scenario, f) for f in Scenario.__dataclass_fields__},
                         "places": {p: PlaceSpec(s.room, True) for p, s in scenario.places.items()}})
    model = track(opened, exit_order_distrust(opened))
    chain = tuple(re.findall(r"believes\((\w+),", query))
    obj = re.search(r"at\((\w+), P\)", query).group(1)
    state = model.beliefs(chain, scenario.horizon) if chain else model.state(scenario.horizon)
    fluent = state.get(("loc", obj))
    return None if fluent is None else str(fluent.args[1])


@pytest.fixture(scope="module")
def hitom_rules() -> tuple:
    return load_rules([benchmark_rules("hitom")])


@pytest.mark.parametrize("seed", range(12))
def test_hitom_rules_agree_with_the_reference(hitom_rules, seed: int) -> None:
    sentences, questions = random_story(seed)
    text = "\n".join(f"{i} {s}" for i, s in enumerate(sentences, 1))
    lines = [json.dumps({"id": f"q{i}", "story_id": f"s{seed}", "question": q, "story": text})
             for i, q in enumerate(questions)]
    (story,) = parse_hitom(lines, f"seed{seed}.jsonl")
    ours = [a.answer for a in answer_story(story, hitom_rules)]
    reference = [_reference(story.scenario, q.query) for q in story.questions]
    assert ours == reference, "\n".join(sentences)
