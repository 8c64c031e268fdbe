"""Plain-Python reference belief tracker, written from ``docs/semantics.md`` alone.

This is the oracle of the differential tests: it imports nothing from ``rules`` or
``queries``, only the data types of :mod:`kb.model`. Every function below restates one
paragraph of the semantics page; where that page is silent, the reading chosen is listed
in ``/work/notes/semantics-questions.md`` and marked *reading* here.

A state (of the world or of a chain's beliefs) is a dict from a *key* to the one fluent
holding for it: ``("loc", o)`` -> ``at(o,p)`` / ``held(o,a)``, ``("room", a)`` ->
``in(a,r)`` / ``out(a)``, ``("val", o, k)`` -> ``val(o,k,v)``. A missing key means "no
value" (reality) or "no belief" (a chain). The hooks of the page are arguments of
:func:`track`: ``distrust(listener, speaker, step)`` and :class:`Perception` (``saw/3``,
``blind/3``, ``perception_given``); both default to "absent".

>>> from kb.model import ObjectSpec, PlaceSpec, Scenario, Term
>>> s = Scenario("t", ("ann",), ("r",), {"p": PlaceSpec("r", open=True)},
...              {"o": ObjectSpec()}, init=(Term("in", ("ann", "r")), Term("at", ("o", "p"))))
>>> track(s).believes(("ann",), ("loc", "o"), 0)
Term(name='at', args=('o', 'p'))
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Callable, Iterable
from dataclasses import dataclass, field

from kb.model import Event, Scenario, Term

Key = tuple[str, ...]
State = dict[Key, Term]
Distrust = Callable[[str, str, int], bool]

__all__ = ["Judged", "OracleModel", "Perception", "key_of", "normalize_chain", "track", "witnessed_everything"]


def key_of(fluent: Term) -> Key:
    """The key of a fluent: ``loc(O)``, ``room(A)`` or ``val(O,K)``."""
    name, args = fluent.name, fluent.args
    if name in ("at", "held"):
        return ("loc", str(args[0]))
    if name in ("in", "out"):
        return ("room", str(args[0]))
    if name == "val":
        return ("val", str(args[0]), str(args[1]))
    raise ValueError(f"not a fluent: {fluent}")


def normalize_chain(chain: Iterable[str]) -> tuple[str, ...]:
    """Collapse an agent repeated twice in a row: ``[a,a,b]`` is ``[a,b]``."""
    out: list[str] = []
    for agent in chain:
        if not out or out[-1] != agent:
            out.append(agent)
    return tuple(out)


def _site(fluent: Term | None) -> str | None:
    """The site of a ``loc`` fluent: the place of ``at``, the agent of ``held``."""
    return None if fluent is None else str(fluent.args[1])


@dataclass(frozen=True, slots=True)
class Judged:
    """One event of a step, judged against the state at its step."""

    term: Term
    time: int
    why: str | None  # None: the precondition held
    witnesses: frozenset[str]
    effects: tuple[tuple[Key, Term | None], ...] = ()  # None value: the key is cleared
    listeners: frozenset[str] = frozenset()


@dataclass(frozen=True, slots=True)
class Perception:
    """Witnessing facts from video: ``saw(A,E,T)``, ``blind(A,E,T)``, ``perception_given``."""

    saw: frozenset[tuple[str, Term, int]] = frozenset()
    blind: frozenset[tuple[str, Term, int]] = frozenset()
    given: bool = False


@dataclass
class _World:
    """Sorts of a scenario and the real state at each time point."""

    scenario: Scenario
    states: list[State] = field(default_factory=list)
    steps: list[list[Judged]] = field(default_factory=list)
    stats: Counter[str] = field(default_factory=Counter)  # how often each rule fired
    hooks: Perception | None = None

    def room_of_place(self, place: str) -> str:
        return self.scenario.places[place].room

    def room(self, state: State, agent: str) -> str | None:
        fl = state.get(("room", agent))
        return None if fl is None or fl.name == "out" else str(fl.args[1])

    def agents_in(self, state: State, room: str | None) -> frozenset[str]:
        return frozenset(a for a in self.scenario.agents if room and self.room(state, a) == room)

    def at_place_in(self, state: State, obj: str, room: str | None) -> str | None:
        """The place of ``obj`` if it is at a place of ``room``."""
        fl = state.get(("loc", obj))
        if room and fl is not None and fl.name == "at" and self.room_of_place(str(fl.args[1])) == room:
            return str(fl.args[1])
        return None

    def reachable(self, state: State, agent: str, obj: str) -> bool:
        """``O at a place in R_A or held by A``."""
        return (self.at_place_in(state, obj, self.room(state, agent)) is not None
                or state.get(("loc", obj)) == Term("held", (obj, agent)))

    def look(self, obj: str) -> tuple[tuple[str, str], ...]:
        return tuple(sorted(self.scenario.objects[obj].appearance.items()))

    def real_at(self, state: State, site: str) -> set[str]:
        return {o for o in self.scenario.objects if _site(state.get(("loc", o))) == site}


def _precondition(w: _World, s: State, t: Term) -> str | None:
    """Why event ``t`` fails in state ``s`` (None when its precondition holds)."""
    a = [str(x) if not isinstance(x, Term) else x for x in t.args]
    ra = w.room(s, a[0]) if t.name not in ("reveal",) else None
    ok = {
        "enter": lambda: w.room(s, a[0]) != a[1],
        "exit": lambda: w.room(s, a[0]) == a[1],
        "take": lambda: w.at_place_in(s, a[1], ra) is not None,
        "put": lambda: (s.get(("loc", a[1])) == Term("held", (a[1], a[0]))
                        and ra is not None and w.room_of_place(a[2]) == ra),
        "move": lambda: (ra is not None and w.room_of_place(a[2]) == ra
                         and w.reachable(s, a[0], a[1])),
        "swap": lambda: (a[1] != a[2] and w.at_place_in(s, a[1], ra) is not None
                         and w.at_place_in(s, a[2], ra) is not None),
        "set": lambda: w.reachable(s, a[0], a[1]),
        "peek": lambda: (w.room_of_place(a[1]) == ra if a[1] in w.scenario.places
                         else w.reachable(s, a[0], a[1])),
        "reach": lambda: w.reachable(s, a[0], a[1]),
        "tell": lambda: True,
        "announce": lambda: ra is not None,
        "reveal": lambda: True,
    }[t.name]()
    return None if ok else f"precondition of {t.name} fails"


def _effects(s: State, t: Term) -> tuple[tuple[Key, Term | None], ...]:
    """The effects of a successful event on the state at the next time point."""
    a = [str(x) for x in t.args]
    if t.name == "enter":
        return ((("room", a[0]), Term("in", (a[0], a[1]))),)
    if t.name == "exit":
        return ((("room", a[0]), Term("out", (a[0],))),)
    if t.name == "take":
        return ((("loc", a[1]), Term("held", (a[1], a[0]))),)
    if t.name in ("put", "move"):
        return ((("loc", a[1]), Term("at", (a[1], a[2]))),)
    if t.name == "swap":
        p1, p2 = _site(s[("loc", a[1])]), _site(s[("loc", a[2])])
        return ((("loc", a[1]), Term("at", (a[1], p2))), (("loc", a[2]), Term("at", (a[2], p1))))
    if t.name == "set":
        return ((("val", a[1], a[2]), Term("val", (a[1], a[2], a[3]))),)
    return ()


def _witnesses(w: _World, s: State, t: Term, step: int) -> frozenset[str]:
    """Witnesses of ``t``: by co-presence unless ``perception_given``; ``saw`` adds,
    ``blind`` removes (the perception hooks of video)."""
    h = w.hooks or Perception()
    base = frozenset() if h.given else _copresent(w, s, t)
    return (base | {a for a, e, u in h.saw if e == t and u == step}) - {
        a for a, e, u in h.blind if e == t and u == step}


def _copresent(w: _World, s: State, t: Term) -> frozenset[str]:
    """Default witnessing by co-presence (the actor, plus everyone in the event's room)."""
    a = [str(x) for x in t.args]
    if t.name == "tell":
        return frozenset(a[:2])
    if t.name == "reveal":
        return w.agents_in(s, w.room_of_place(a[0]))
    room = a[1] if t.name in ("enter", "exit") else w.room(s, a[0])
    return frozenset({a[0]}) | w.agents_in(s, room)


def _judge_step(w: _World, s: State, events: list[Event]) -> tuple[list[Judged], State]:
    """Judge every event of one step against ``s``; return them and the next state."""
    judged: list[Judged] = []
    for ev in events:
        t = ev.term
        why = _precondition(w, s, t)
        wit = _witnesses(w, s, t, ev.time)
        listeners: frozenset[str] = frozenset()
        if t.name == "tell":
            listeners = frozenset({str(t.args[1])})
        elif t.name == "announce":
            listeners = wit - {str(t.args[0])}
        left = w.room(s, str(t.args[0])) if t.name == "enter" else None
        if why is None and left is not None:  # implied exit from the room left, listed first:
            ex = Term("exit", (t.args[0], left))  # it clears room(A), the enter then sets it
            clear = ((("room", str(t.args[0])), None),)
            judged.insert(0, Judged(ex, ev.time, None, _witnesses(w, s, ex, ev.time), clear))
        effects = _effects(s, t) if why is None else ()
        judged.append(Judged(t, ev.time, why, wit, effects, listeners))
    nxt = dict(s)
    for j in judged:
        for key, value in j.effects:
            if value is None:
                nxt.pop(key, None)
            else:
                nxt[key] = value
    return judged, nxt


def _initial_state(sc: Scenario) -> State:
    """``init`` facts; an object's ``state`` attributes are initial ``val`` facts too, and an
    agent with no initial room is ``out``."""
    s: State = {("room", a): Term("out", (a,)) for a in sc.agents}
    for obj, spec in sc.objects.items():
        for k, v in spec.state.items():
            s[("val", obj, k)] = Term("val", (obj, k, v))
    for fl in sc.init:
        s[key_of(fl)] = fl
    return s


class OracleModel:
    """Reality, failures and the belief of any chain at every time point of a scenario."""

    def __init__(self, scenario: Scenario, distrust: Distrust | None = None,
                 perception: Perception | None = None) -> None:
        self.scenario = scenario
        self.horizon = scenario.horizon
        self._distrust = distrust or (lambda listener, speaker, t: False)
        self._w = _World(scenario, hooks=perception)
        self._w.states.append(_initial_state(scenario))
        for step in range(self.horizon):
            events = [e for e in scenario.events if e.time == step]
            judged, nxt = _judge_step(self._w, self._w.states[-1], events)
            self._w.steps.append(judged)
            self._w.states.append(nxt)
        self._cache: dict[tuple[str, ...], list[State]] = {}

    @property
    def stats(self) -> Counter[str]:
        """How often each belief rule fired so far (over the chains computed), for coverage."""
        return self._w.stats

    # ----- reality -------------------------------------------------------------------------
    def state(self, t: int) -> State:
        """The real state at time point ``t`` (a copy)."""
        return dict(self._w.states[t])

    def holds(self, fluent: Term, t: int) -> bool:
        return self._w.states[t].get(key_of(fluent)) == fluent

    def failed(self) -> list[tuple[Term, int, str]]:
        """Every event whose precondition failed: (event, step, why)."""
        return [(j.term, j.time, j.why) for step in self._w.steps for j in step if j.why]

    def step(self, t: int) -> list[Judged]:
        """The judged events of step ``t`` (implied exits included)."""
        return list(self._w.steps[t])

    # ----- beliefs -------------------------------------------------------------------------
    def beliefs(self, chain: Iterable[str], t: int) -> State:
        """Everything chain ``chain`` believes at ``t`` (a copy)."""
        c = normalize_chain(chain)
        if c not in self._cache:
            self._cache[c] = self._track_chain(c)
        return dict(self._cache[c][t])

    def believes(self, chain: Iterable[str], key_or_fluent: Key | Term, t: int) -> Term | bool | None:
        """With a key: the believed fluent of that key (or None). With a fluent: whether believed."""
        b = self.beliefs(chain, t)
        if isinstance(key_or_fluent, Term):
            return b.get(key_of(key_or_fluent)) == key_or_fluent
        return b.get(tuple(key_or_fluent))

    def false_belief(self, agent: str, obj: str, t: int) -> bool:
        """``agent`` believes a ``loc``/``val`` fluent about ``obj`` that does not hold at ``t``."""
        real = self._w.states[t]
        return any(k[0] in ("loc", "val") and k[1] == obj and real.get(k) != f
                   for k, f in self.beliefs((agent,), t).items())

    def _track_chain(self, c: tuple[str, ...]) -> list[State]:
        w, sc = self._w, self.scenario
        b: State = {k: f for k, f in w.states[0].items() if k[0] == "val"}
        for chain, fl in sc.beliefs:  # initial beliefs override the val defaults
            if normalize_chain(chain) == c:
                b[key_of(fl)] = fl
        rooms0 = {w.room(w.states[0], a) for a in c}
        if len(rooms0) == 1 and None not in rooms0:  # then the look-around at 0
            _observe(w, c, b, w.states[0], rooms={rooms0.pop()}, sites=set(), peeked=set())
        out = [dict(b)]
        for t, judged in enumerate(w.steps):
            b = self._update(c, dict(b), judged, t)
            out.append(dict(b))
        return out

    def _update(self, c: tuple[str, ...], b: State, judged: list[Judged], t: int) -> State:
        """Belief of chain ``c`` at ``t+1`` from its belief ``b`` at ``t`` (stages 1-3)."""
        w, members = self._w, set(c)
        seen = [j for j in judged if j.why is None and members <= j.witnesses]
        touched: set[Key] = set()
        for j in seen:  # 1. witnessed effects
            for key, value in j.effects:
                touched.add(key)
                if value is None:
                    b.pop(key, None)
                else:
                    b[key] = value
        for j in seen:  # 2. communication
            if j.term.name in ("tell", "announce") and c[-1] in j.listeners:
                speaker, fl = str(j.term.args[0]), j.term.args[-1]
                assert isinstance(fl, Term)
                if self._distrust(c[-1], speaker, t) or key_of(fl) in touched:
                    w.stats["claim distrusted" if key_of(fl) not in touched else "claim overruled"] += 1
                else:
                    w.stats["claim believed"] += 1
                    b[key_of(fl)] = fl
        rooms, sites, peeked = _observations(w, c, judged)  # 3. observation at t+1
        if rooms or sites or peeked:
            _observe(w, c, b, w.states[t + 1], rooms, sites, peeked)
        return b

    # ----- helping -------------------------------------------------------------------------
    def should_give(self, agent: str, t: int) -> str | None:
        """Which object to hand ``agent`` at ``t`` (None: no reach yet, or nothing suitable)."""
        reaches = [j for step in self._w.steps[: t + 1] for j in step
                   if j.term.name == "reach" and j.term.args[0] == agent and j.why is None]
        if not reaches:
            return None
        x = str(reaches[-1].term.args[1])  # reading: a failed reach does not count
        w, real, bel = self._w, self._w.states[t], self.beliefs((agent,), t)
        real_site = _site(real.get(("loc", x)))
        alike = sorted(o for o in self.scenario.objects if w.look(o) == w.look(x))
        believed_there = [o for o in alike if real_site and _site(bel.get(("loc", o))) == real_site]
        intended = x if x in believed_there else (believed_there[0] if believed_there else x)
        wanted = [f for k, f in bel.items() if k[0] == "val" and k[1] == intended]
        suitable = [o for o in self.scenario.objects
                    if w.look(o) == w.look(intended) and _at_place(real, o) is not None
                    and all(real.get(("val", o, str(f.args[1]))) == Term("val", (o, *f.args[1:]))
                            for f in wanted)]
        if x in suitable:
            return x
        if not suitable:
            return None
        return min(suitable, key=lambda o: (self._distance(real, x, o), o))

    def _distance(self, real: State, x: str, o: str) -> int:
        """Distance from X's place to o's place; a held X stands in its holder's room (reading)."""
        places = self.scenario.places
        px, po = _at_place(real, x), _at_place(real, o)
        assert po is not None
        if px is not None and places[px].pos is not None and places[po].pos is not None:
            (x1, y1), (x2, y2) = places[px].pos, places[po].pos
            return (x1 - x2) ** 2 + (y1 - y2) ** 2
        if px == po:
            return 0
        if px is not None:
            room_x = places[px].room
        else:
            holder = _site(real.get(("loc", x)))
            room_x = self._w.room(real, holder) if holder else None
        return 1 if room_x is not None and room_x == places[po].room else 2


def _at_place(state: State, obj: str) -> str | None:
    fl = state.get(("loc", obj))
    return str(fl.args[1]) if fl is not None and fl.name == "at" else None


def _observations(w: _World, c: tuple[str, ...], judged: list[Judged]
                  ) -> tuple[set[str], set[str], set[str]]:
    """What chain ``c`` observes at t+1 after step t: rooms looked around, sites, peeked objects."""
    rooms: set[str] = set()
    sites: set[str] = set()
    peeked: set[str] = set()
    members = set(c)
    for j in judged:
        if j.why is not None:
            continue
        name, a = j.term.name, [str(x) for x in j.term.args]
        if name == "enter" and a[0] in members:
            rooms.add(a[1])  # checked against the state at t+1 in _observe
        elif name == "peek" and c == (a[0],):
            (sites if a[1] in w.scenario.places else peeked).add(a[1])
        elif name == "reveal" and members <= j.witnesses:  # semantics: the reveal's witnesses
            sites.add(a[0])
    return rooms, sites, peeked


def _observe(w: _World, c: tuple[str, ...], b: State, real: State,
             rooms: set[str], sites: set[str], peeked: set[str]) -> None:
    """Stage 3 on the mid beliefs ``b`` (in place): keep / retract / learn, rooms, peeks."""
    rooms = {r for r in rooms if all(w.room(real, a) == r for a in c)}
    sites = set(sites)
    for r in rooms:
        sites |= {p for p, spec in w.scenario.places.items() if spec.room == r and spec.open}
        sites |= w.agents_in(real, r)
    classes = {w.look(o) for o in w.scenario.objects}
    plan = []
    for x in sorted(sites):
        for look in sorted(classes):
            objs = {o for o in w.scenario.objects if w.look(o) == look}
            believed = {o for o in objs if _site(b.get(("loc", o))) == x}
            really = objs & w.real_at(real, x)
            # keep: a look-alike stands there; retract: nothing that looks like it does
            kept = believed - really if really else set()
            dropped = set() if really else believed
            w.stats["keep (look-alike)"] += bool(kept)
            w.stats["retract"] += bool(dropped)
            plan.append((x, really, kept, dropped))
    for _x, _really, _kept, dropped in plan:  # retraction everywhere before learning
        for o in dropped:
            del b[("loc", o)]
    for x, really, kept, _dropped in plan:
        cand = {o for o in really if ("loc", o) not in b}
        if kept:  # the chain takes what it sees here for the look-alikes it keeps here
            w.stats["learn blocked"] += bool(cand)
            continue
        if cand:
            w.stats["learn"] += 1
            for o in cand:
                b[("loc", o)] = Term("held" if x in w.scenario.agents else "at", (o, x))
    for r in rooms:
        for a in w.scenario.agents:
            if w.room(real, a) == r:
                b[("room", a)] = Term("in", (a, r))
            elif w.room(b, a) == r:
                del b[("room", a)]
    for o in peeked:
        for k, f in real.items():
            if k[0] == "val" and k[1] == o:
                b[k] = f


def track(scenario: Scenario, distrust: Distrust | None = None,
          perception: Perception | None = None) -> OracleModel:
    """Run the reference semantics on ``scenario``; ``distrust(listener, speaker, t)`` is the
    communication hook (nobody distrusts anybody by default), ``perception`` the video hooks."""
    return OracleModel(scenario, distrust, perception)


def witnessed_everything(m: OracleModel, agent: str, t: int) -> bool:
    """Whether ``agent`` witnessed every successful event before ``t``, heard only claims that
    were true, and has no initial belief of its own: then it must believe only what is real."""
    for step in range(t):
        for j in m.step(step):
            if j.why is None and agent not in j.witnesses:
                return False
            claim = j.term.args[-1]
            if j.why is None and agent in j.listeners and isinstance(claim, Term) and not m.holds(
                    claim, step + 1):
                return False
    return not any(normalize_chain(c) == (agent,) for c, _ in m.scenario.beliefs)
