"""Random stories for the differential tests, as :class:`kb.model.Scenario` objects.

One generator, :func:`build_story`, draws every choice through a small *chooser*, so the
same code serves two masters: :class:`RandomChooser` (a seeded ``random.Random``, for
plain loops and benchmarks) and the Hypothesis strategy :func:`stories` (which can shrink
a failing story). Stories have up to 3 rooms, open and closed places (with or without
positions), look-alike objects, up to 4 agents, initial beliefs that differ from reality,
and events of every kind, mostly valid but sometimes with failing preconditions
(``take`` of an object that is elsewhere, ``enter`` of the room one is in, ...). A step
holds one event, sometimes two events of disjoint agents and objects.

:func:`term` parses the plain term syntax used by the hand-made tests
(``term("put(sally,marble,basket)")``).
"""

from __future__ import annotations

import random
import re
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any, Protocol, TypeVar

from hypothesis import strategies as st

from kb.model import Event, ObjectSpec, PlaceSpec, Scenario, Term

__all__ = ["RandomChooser", "StoryConfig", "build_story", "random_story", "stories", "term",
           "to_yaml"]

X = TypeVar("X")
_TOKEN = re.compile(r"\s*([A-Za-z_][A-Za-z0-9_]*|-?\d+|[(),])")


def term(text: str) -> Term:
    """Parse ``name(arg, ...)`` with nested terms: ``term("tell(a,b,at(o,p))")``."""
    tokens = _TOKEN.findall(text)
    pos = 0

    def parse() -> Any:
        nonlocal pos
        tok = tokens[pos]
        pos += 1
        if re.fullmatch(r"-?\d+", tok):
            return int(tok)
        if pos < len(tokens) and tokens[pos] == "(":
            pos += 1
            args = [parse()]
            while tokens[pos] == ",":
                pos += 1
                args.append(parse())
            pos += 1  # ")"
            return Term(tok, tuple(args))
        return tok

    out = parse()
    return out if isinstance(out, Term) else Term(out)


class Chooser(Protocol):
    def integer(self, lo: int, hi: int) -> int: ...
    def choice(self, seq: Sequence[X]) -> X: ...
    def chance(self, p: float) -> bool: ...


class RandomChooser:
    """Choices from a seeded :class:`random.Random`."""

    def __init__(self, seed: int) -> None:
        self.rng = random.Random(seed)

    def integer(self, lo: int, hi: int) -> int:
        return self.rng.randint(lo, hi)

    def choice(self, seq: Sequence[X]) -> X:
        return seq[self.rng.randrange(len(seq))]

    def chance(self, p: float) -> bool:
        return self.rng.random() < p


class _DrawChooser:
    """Choices drawn from Hypothesis (shrinks towards small numbers, first items, False)."""

    def __init__(self, draw: Any) -> None:
        self.draw = draw

    def integer(self, lo: int, hi: int) -> int:
        return int(self.draw(st.integers(lo, hi)))

    def choice(self, seq: Sequence[X]) -> X:
        return seq[self.draw(st.integers(0, len(seq) - 1))]

    def chance(self, p: float) -> bool:
        return bool(self.draw(st.integers(0, 999)) >= 1000 - round(1000 * p))


@dataclass(frozen=True, slots=True)
class StoryConfig:
    """Size limits of random stories."""

    max_agents: int = 4
    max_rooms: int = 3
    max_places: int = 6
    max_objects: int = 5
    max_events: int = 12
    p_invalid: float = 0.12  # an event drawn without regard to its precondition
    p_double: float = 0.12  # a second event in the same step
    p_comm: float = 0.15  # weight of tell / announce among events
    p_motif: float = 0.2  # someone leaves, others handle objects, the one who left returns


AGENTS = ("ann", "bob", "cat", "dan")
LOOKS = ({"colour": "red", "kind": "cup"}, {"colour": "blue", "kind": "cup"},
         {"colour": "red", "kind": "box"})
CONTENTS = ("milk", "water", "empty")


def build_story(ch: Chooser, cfg: StoryConfig = StoryConfig(), name: str = "story") -> Scenario:
    """Draw one random scenario (see the module docstring)."""
    agents = AGENTS[: 1 if ch.chance(0.1) else ch.integer(2, max(2, cfg.max_agents))]
    rooms = tuple(f"r{i}" for i in range(1, ch.integer(1, cfg.max_rooms) + 1))
    with_pos = ch.choice(("none", "all", "some"))
    places = {}
    for i in range(1, ch.integer(max(2, len(rooms)), max(2, cfg.max_places)) + 1):
        pos = (ch.integer(0, 9), ch.integer(0, 9)) if with_pos == "all" or (
            with_pos == "some" and ch.chance(0.5)) else None
        room = rooms[(i - 1) % len(rooms)] if i <= len(rooms) else ch.choice(rooms)
        places[f"p{i}"] = PlaceSpec(room, open=ch.chance(0.5), pos=pos)
    n_looks = ch.integer(1, len(LOOKS))
    objects = {}
    for i in range(1, ch.integer(1, cfg.max_objects) + 1):
        state = {"content": ch.choice(CONTENTS)} if ch.chance(0.6) else {}
        look = 0 if ch.chance(0.5) else ch.integer(0, n_looks - 1)  # many look-alikes
        objects[f"o{i}"] = ObjectSpec(dict(LOOKS[look]), state)
    init = _initial(ch, agents, rooms, tuple(places), tuple(objects))
    sc = Scenario(name, agents, rooms, places, objects, init=tuple(init))
    beliefs: dict[tuple[tuple[str, ...], tuple[str, ...]], tuple[tuple[str, ...], Term]] = {}
    for _ in range(ch.integer(1, 3) if ch.chance(0.3) else 0):
        chain, fl = _random_belief(ch, sc)  # one initial belief per chain and key
        beliefs.setdefault((chain, _fluent_key(fl)), (chain, fl))
    events = _events(ch, cfg, sc)
    return Scenario(name, agents, rooms, places, objects, init=tuple(init),
                    beliefs=tuple(beliefs.values()), events=tuple(events))


def _initial(ch: Chooser, agents: Sequence[str], rooms: Sequence[str], places: Sequence[str],
             objects: Sequence[str]) -> list[Term]:
    init = [Term("in", (a, ch.choice(rooms))) for a in agents if not ch.chance(0.1)]
    for o in objects:
        if ch.chance(0.1):
            init.append(Term("held", (o, ch.choice(agents))))
        else:  # kb.scenario.validate wants every object located
            init.append(Term("at", (o, ch.choice(places))))
    return init


def _random_chain(ch: Chooser, agents: Sequence[str], max_len: int = 4) -> tuple[str, ...]:
    chain = [ch.choice(agents)]
    for _ in range(ch.integer(1, max_len) - 1):
        others = [a for a in agents if a != chain[-1]]
        if not others:
            break
        chain.append(ch.choice(others))
    return tuple(chain)


def _random_fluent(ch: Chooser, sc: Scenario) -> Term:
    kind = ch.choice(("at", "at", "held", "in", "out", "val"))
    obj = ch.choice(tuple(sc.objects))
    keys = tuple(sc.objects[obj].state)
    if kind == "val" and keys:
        return Term("val", (obj, ch.choice(keys), ch.choice(CONTENTS)))
    if kind == "held":
        return Term("held", (obj, ch.choice(sc.agents)))
    if kind == "in":
        return Term("in", (ch.choice(sc.agents), ch.choice(sc.rooms)))
    if kind == "out":
        return Term("out", (ch.choice(sc.agents),))
    return Term("at", (obj, ch.choice(tuple(sc.places))))


def _random_belief(ch: Chooser, sc: Scenario) -> tuple[tuple[str, ...], Term]:
    return _random_chain(ch, sc.agents, 3), _random_fluent(ch, sc)


class _Sim:
    """A rough world model that steers the generator towards events that can happen."""

    def __init__(self, sc: Scenario) -> None:
        self.sc = sc
        self.room = {str(f.args[0]): str(f.args[1]) for f in sc.init if f.name == "in"}
        self.site = {str(f.args[0]): str(f.args[1]) for f in sc.init if f.name in ("at", "held")}

    def here(self, agent: str) -> list[str]:
        """Objects at a place in the agent's room."""
        r = self.room.get(agent)
        return [o for o, s in self.site.items() if s in self.sc.places and self.sc.places[s].room == r]

    def places_here(self, agent: str) -> list[str]:
        return [p for p, spec in self.sc.places.items() if spec.room == self.room.get(agent)]

    def held(self, agent: str) -> list[str]:
        return [o for o, s in self.site.items() if s == agent]

    def apply(self, t: Term) -> None:
        """Apply ``t`` if its (roughly checked) precondition holds."""
        a = [str(x) for x in t.args]
        if t.name == "enter" and self.room.get(a[0]) != a[1]:
            self.room[a[0]] = a[1]
        elif t.name == "exit" and self.room.get(a[0]) == a[1]:
            self.room.pop(a[0])
        elif t.name == "take" and a[1] in self.here(a[0]):
            self.site[a[1]] = a[0]
        elif t.name in ("put", "move") and a[2] in self.places_here(a[0]) and a[1] in (
                self.held(a[0]) if t.name == "put" else self.here(a[0]) + self.held(a[0])):
            self.site[a[1]] = a[2]
        elif t.name == "swap" and a[1] != a[2] and {a[1], a[2]} <= set(self.here(a[0])):
            self.site[a[1]], self.site[a[2]] = self.site[a[2]], self.site[a[1]]


def _valid_event(ch: Chooser, sim: _Sim, actor: str, kind: str) -> Term | None:
    """An event of ``kind`` by ``actor`` whose precondition holds (None if there is none)."""
    sc, here, held, places = sim.sc, sim.here(actor), sim.held(actor), sim.places_here(actor)
    room = sim.room.get(actor)
    reach = here + held
    if kind == "enter":
        elsewhere = [r for r in sc.rooms if r != room]
        return Term("enter", (actor, ch.choice(elsewhere))) if elsewhere else None
    if kind == "exit":
        return Term("exit", (actor, room)) if room else None
    if kind == "take" and here:
        return Term("take", (actor, ch.choice(here)))
    if kind in ("put", "move") and places and (held if kind == "put" else reach):
        return Term(kind, (actor, ch.choice(held if kind == "put" else reach), ch.choice(places)))
    if kind == "swap" and len(here) >= 2:
        o1 = ch.choice(here)
        return Term("swap", (actor, o1, ch.choice([o for o in here if o != o1])))
    if kind == "set" and reach:
        obj = ch.choice(reach)
        keys = tuple(sc.objects[obj].state)
        return Term("set", (actor, obj, keys[0], ch.choice(CONTENTS))) if keys else None
    if kind in ("peek", "reach") and (reach or (kind == "peek" and places)):
        pool = reach + places if kind == "peek" else reach
        return Term(kind, (actor, ch.choice(pool)))
    if kind == "announce" and room:
        return Term("announce", (actor, _random_fluent(ch, sc)))
    return _any_event(ch, sc, actor, kind) if kind in ("tell", "reveal") else None


def _any_event(ch: Chooser, sc: Scenario, actor: str, kind: str) -> Term:
    """An event of ``kind`` with well-sorted but otherwise random arguments."""
    objs, places = tuple(sc.objects), tuple(sc.places)
    others = [a for a in sc.agents if a != actor]
    args: dict[str, tuple[Any, ...]] = {
        "enter": (actor, ch.choice(sc.rooms)), "exit": (actor, ch.choice(sc.rooms)),
        "take": (actor, ch.choice(objs)), "put": (actor, ch.choice(objs), ch.choice(places)),
        "move": (actor, ch.choice(objs), ch.choice(places)),
        "swap": (actor, ch.choice(objs), ch.choice(objs)),
        "peek": (actor, ch.choice(objs + places)), "reach": (actor, ch.choice(objs)),
        "announce": (actor, _random_fluent(ch, sc)), "reveal": (ch.choice(places),),
        "tell": (actor, ch.choice(others), _random_fluent(ch, sc)) if others else (),
    }
    if kind == "set":
        obj = ch.choice([o for o in objs if sc.objects[o].state] or [""])
        if obj:
            return Term("set", (actor, obj, "content", ch.choice(CONTENTS)))
        kind = "take"
    if kind == "tell" and not others:
        kind = "reveal"
    return Term(kind, args[kind])


KINDS = ("enter", "enter", "enter", "exit", "exit", "take", "take", "put", "put", "move",
         "move", "swap", "set", "peek", "reach", "reveal")


def _one_event(ch: Chooser, cfg: StoryConfig, sim: _Sim, actors: Sequence[str]) -> Term:
    """A random event; valid unless drawn invalid on purpose (or nothing valid was found)."""
    invalid = ch.chance(cfg.p_invalid)
    for _ in range(4):
        actor = ch.choice(actors)
        kind = ch.choice(("tell", "announce")) if ch.chance(cfg.p_comm) else ch.choice(KINDS)
        ev = None if invalid else _valid_event(ch, sim, actor, kind)
        if ev is not None:
            return ev
        if invalid:
            break
    return _any_event(ch, sim.sc, actor, kind)


def _names(t: Term, sc: Scenario) -> set[str]:
    """Agents and objects a term mentions."""
    out: set[str] = set()
    for x in t.args:
        if isinstance(x, Term):
            out |= _names(x, sc)
        elif x in sc.agents or x in sc.objects:
            out.add(str(x))
    return out


def _fluent_key(f: Term) -> tuple[str, ...]:
    kind = {"at": "loc", "held": "loc", "in": "room", "out": "room"}.get(f.name, f.name)
    return (kind, *map(str, f.args[: 2 if f.name == "val" else 1]))


def _compatible(e1: Term, e2: Term, sc: Scenario) -> bool:
    """Two events may share a step: distinct actors; two world-changing events share no agent
    or object; two communications are about different keys (so no effect is ill-defined)."""
    comm = ("tell", "announce")
    if e1 == e2 or (e1.name != "reveal" and e2.name != "reveal" and e1.args[0] == e2.args[0]):
        return False
    if e1.name in comm and e2.name in comm:
        f1, f2 = e1.args[-1], e2.args[-1]
        assert isinstance(f1, Term)
        assert isinstance(f2, Term)
        return _fluent_key(f1) != _fluent_key(f2)
    if e1.name in comm or e2.name in comm:
        return True  # a world effect and a claim about the same key: effects win (stage 2)
    return not _names(e1, sc) & _names(e2, sc)


def _away_and_back(ch: Chooser, sim: _Sim) -> list[Term]:
    """A Sally-Anne motif: someone leaves a room (plainly or into another room), others
    handle the objects there, and the one who left comes back and looks around."""
    sc = sim.sc
    rooms = [r for r in sc.rooms if sum(v == r for v in sim.room.values()) >= 2]
    if not rooms:
        return []
    room = ch.choice(rooms)
    leaver = ch.choice([a for a, r in sim.room.items() if r == room])
    others = [r for r in sc.rooms if r != room]
    out = [Term("enter", (leaver, ch.choice(others))) if others and ch.chance(0.4)
           else Term("exit", (leaver, room))]
    sim.apply(out[0])
    stayers = [a for a, r in sim.room.items() if r == room]
    out += _substitute(ch, sim, ch.choice(stayers), room) if ch.chance(0.7) else []
    for _ in range(ch.integer(0, 1) if len(out) > 1 else ch.integer(1, 2)):
        actor = ch.choice(stayers)
        ev = _valid_event(ch, sim, actor, ch.choice(("move", "move", "swap", "take", "put", "set")))
        if ev is not None:
            out.append(ev)
            sim.apply(ev)
    out.append(Term("enter", (leaver, room)))
    sim.apply(out[-1])
    return out


def _substitute(ch: Chooser, sim: _Sim, actor: str, room: str) -> list[Term]:
    """Replace an object on an open place of ``room`` by a look-alike (or swap two)."""
    sc = sim.sc
    places = [p for p, spec in sc.places.items() if spec.room == room]
    shown = [o for o in sim.here(actor) if sc.places[sim.site[o]].open]
    pairs = [(o, x) for o in shown for x in sim.here(actor) + sim.held(actor)
             if x != o and sc.objects[x].appearance == sc.objects[o].appearance]
    if not pairs:
        return []
    o, x = ch.choice(pairs)
    if x in sim.here(actor) and ch.chance(0.5):
        out = [Term("swap", (actor, o, x))]
    else:
        out = [Term("move", (actor, o, ch.choice(places))), Term("move", (actor, x, sim.site[o]))]
    for t in out:
        sim.apply(t)
    return out


def _claim_about(ch: Chooser, sc: Scenario, event: Term) -> Term | None:
    """A tell or announce, by someone else, about the object ``event`` handles."""
    objs = [str(x) for x in event.args if x in sc.objects]
    speakers = [a for a in sc.agents if a != event.args[0]]
    if not objs or not speakers or event.name == "reveal":
        return None
    speaker, obj = ch.choice(speakers), ch.choice(objs)
    fl = (Term("at", (obj, ch.choice(tuple(sc.places)))) if ch.chance(0.7)
          else Term("held", (obj, ch.choice(sc.agents))))
    listeners = [a for a in sc.agents if a != speaker]
    if ch.chance(0.5):
        return Term("announce", (speaker, fl))
    return Term("tell", (speaker, ch.choice(listeners), fl))


def _events(ch: Chooser, cfg: StoryConfig, sc: Scenario) -> list[Event]:
    sim, events, step, budget = _Sim(sc), [], -1, ch.integer(0, cfg.max_events)
    while len(events) < budget:
        if ch.chance(cfg.p_motif):
            for t in _away_and_back(ch, sim):
                step += 1
                events.append(Event(step, t))
            continue
        step += 2 if ch.chance(0.05) else 1  # now and then a step without events
        terms = [_one_event(ch, cfg, sim, sc.agents)]
        if ch.chance(cfg.p_double):
            second = (_claim_about(ch, sc, terms[0]) if ch.chance(0.5) else None) or _one_event(
                ch, cfg, sim, sc.agents)
            if _compatible(terms[0], second, sc):
                terms.append(second)
        events.extend(Event(step, t) for t in terms)
        for t in terms:
            sim.apply(t)
    return events


def random_story(seed: int, cfg: StoryConfig = StoryConfig()) -> Scenario:
    """The story of a seed (deterministic)."""
    return build_story(RandomChooser(seed), cfg, name=f"story{seed}")


@st.composite
def stories(draw: Any, cfg: StoryConfig = StoryConfig()) -> Scenario:
    """Hypothesis strategy of random stories."""
    return build_story(_DrawChooser(draw), cfg)


def to_yaml(sc: Scenario) -> str:
    """The scenario in the YAML format of docs/scenarios.md (for reports and reproduction)."""
    def flow(d: dict[str, Any]) -> str:
        return "{" + ", ".join(f"{k}: {v}" for k, v in d.items()) + "}"

    places = {p: flow({"room": s.room, "open": str(s.open).lower()}
                      | ({"pos": list(s.pos)} if s.pos else {})) for p, s in sc.places.items()}
    initial = {n: {str(f.args[0]): str(f.args[1]) for f in sc.init if f.name == n}
               for n in ("in", "at", "held")}
    lines = [f"name: {sc.name}", f"agents: [{', '.join(sc.agents)}]",
             f"rooms: [{', '.join(sc.rooms)}]", "places:"]
    lines += [f"  {p}: {v}" for p, v in places.items()]
    lines += ["objects:"] + [f"  {o}: {flow(spec.appearance | spec.state)}"
                             for o, spec in sc.objects.items()]
    lines += ["initial:"] + [f"  {n}: {flow(d)}" for n, d in initial.items()]
    if sc.beliefs:
        lines += ["beliefs:"] + [f'  - {{chain: [{", ".join(c)}], believe: "{f}"}}'
                                 for c, f in sc.beliefs]
    lines += ["events:"] + [f'  - {{t: {e.time}, event: "{e.term}"}}' for e in sc.events]
    return "\n".join(lines)
