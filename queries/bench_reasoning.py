"""The reasoning benchmark: a seeded random scenario, many belief queries, one solve, timings.

``beliefkb bench reasoning`` calls :func:`run`; results go in ``docs/performance.md``.
"""

from __future__ import annotations

import random
import resource
import time
from dataclasses import dataclass

from kb.model import Event, ObjectSpec, PlaceSpec, Scenario, Term
from queries.engine import KB

__all__ = ["BenchResult", "random_queries", "random_scenario", "run"]

COLOURS = ("red", "blue", "white", "black")


@dataclass(frozen=True, slots=True)
class BenchResult:
    """Sizes and the time split of one run, in seconds and MiB."""

    events: int
    queries: int
    ground_s: float
    solve_s: float
    answer_s: float
    total_s: float
    peak_rss_mb: float


def random_scenario(events: int, objects: int, agents: int, places: int = 10,
                    rooms: int = 3, seed: int = 0) -> Scenario:
    """A plausible random scenario: agents walk between rooms and handle objects there."""
    rng = random.Random(seed)
    room_names = [f"room{i}" for i in range(rooms)]
    place_specs = {f"place{i}": PlaceSpec(room=room_names[i % rooms], open=i % 2 == 0) for i in range(places)}
    objs = {f"obj{i}": ObjectSpec(appearance={"colour": COLOURS[i % 4], "kind": "cup"}) for i in range(objects)}
    people = [f"agent{i}" for i in range(agents)]
    where = {a: room_names[i % rooms] for i, a in enumerate(people)}
    at = {o: f"place{i % places}" for i, o in enumerate(objs)}
    held: dict[str, str] = {}
    init = [Term("in", (a, r)) for a, r in where.items()] + [Term("at", (o, p)) for o, p in at.items()]
    out: list[Event] = []
    for step in range(events):
        actor = rng.choice(people)
        room = where[actor]
        here = [p for p, s in place_specs.items() if s.room == room]
        reachable = [o for o, p in at.items() if place_specs[p].room == room]
        mine = [o for o, a in held.items() if a == actor]
        roll = rng.random()
        if roll < 0.15 or not (reachable or mine):
            new = rng.choice([r for r in room_names if r != room])
            term, where[actor] = Term("enter", (actor, new)), new
        elif mine and roll < 0.55:
            obj, place = rng.choice(mine), rng.choice(here)
            term, at[obj] = Term("put", (actor, obj, place)), place
            del held[obj]
        elif reachable and roll < 0.75:
            obj = rng.choice(reachable)
            term, held[obj] = Term("take", (actor, obj)), actor
            del at[obj]
        elif reachable:
            obj, place = rng.choice(reachable), rng.choice(here)
            term, at[obj] = Term("move", (actor, obj, place)), place
        else:
            obj, place = rng.choice(mine), rng.choice(here)
            term, at[obj] = Term("put", (actor, obj, place)), place
            del held[obj]
        out.append(Event(time=step, term=term))
    return Scenario(name=f"random-{seed}", agents=tuple(people), rooms=tuple(room_names),
                    places=place_specs, objects=objs, init=tuple(init), events=tuple(out))


def random_queries(scenario: Scenario, count: int, max_order: int = 3, seed: int = 0) -> list[str]:
    """Belief queries of orders 0..max_order about random objects at random times."""
    rng = random.Random(seed + 1)
    queries = []
    for _ in range(count):
        order = rng.randint(0, max_order)
        chain: list[str] = []
        while len(chain) < order:
            agent = rng.choice(scenario.agents)
            if not chain or chain[-1] != agent:
                chain.append(agent)
        text = f"at({rng.choice(list(scenario.objects))}, P)"
        for agent in reversed(chain):
            text = f"believes({agent}, {text})"
        queries.append(f"{text} @ {rng.randint(0, scenario.horizon)}")
    return queries


def run(events: int, objects: int, agents: int, queries: int, seed: int = 0) -> BenchResult:
    """Generate, then time grounding, solving and answering of ``queries`` queries."""
    scenario = random_scenario(events, objects, agents, seed=seed)
    texts = random_queries(scenario, queries, seed=seed)
    kb = KB.from_scenario(scenario)
    t0 = time.perf_counter()
    kb.ask_many(texts, explain=False)
    total = time.perf_counter() - t0
    assert kb.last is not None
    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    return BenchResult(events=events, queries=queries, ground_s=kb.last.ground_s,
                       solve_s=kb.last.solve_s,
                       answer_s=total - kb.last.ground_s - kb.last.solve_s, total_s=total,
                       peak_rss_mb=peak)
