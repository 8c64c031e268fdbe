"""Ground-truth beliefs of every agent: what each person last saw (Principle of Inertia).

Perception model (documented in ``docs/simulator.md``):

- **Witnessing.** An agent in the room where an event happens sees it, with identity:
  after ``take``/``put``/``move``/``swap`` the agent believes the true new location of
  the objects involved, after ``set`` the new attribute value.
- **Sighting by appearance.** Whenever anything changes in the agent's room (and when the
  agent enters one) the agent looks around: objects on surfaces, in open or glass-front
  containers and in people's hands are seen, objects in closed containers are not. A
  person sees appearance (kind, colour, material), not identity: a belief "O is at P"
  that is matched by some look-alike of O at P is kept (even when it is really another
  object). Beliefs about places in the room that no sighting matches are revised: to the
  true location if O itself is seen elsewhere in the room (among the unmatched
  sightings of its class), else to unknown. When look-alike beliefs compete for fewer
  matching sightings, the longest-standing beliefs are kept (ties by object name).
- Attribute values start as common knowledge and change only by witnessing ``set``.
- Everyone always knows what they hold themselves.

A location token is ``("at", place)``, ``("held", agent)`` or ``None`` (unknown).
"""

from __future__ import annotations

import logging
from dataclasses import dataclass

import numpy as np

from perception.sim.timeline import Timeline

log = logging.getLogger(__name__)

__all__ = ["BeliefChange", "Beliefs", "compute_beliefs"]

Token = tuple[str, str] | None


@dataclass(frozen=True, slots=True)
class BeliefChange:
    """From ``frame`` on, ``agent`` believes ``obj``'s location is ``token``
    (``key``/``value`` empty) or its attribute ``key`` is ``value``."""

    frame: int
    agent: str
    obj: str
    token: Token
    key: str = ""
    value: str = ""


@dataclass(frozen=True, slots=True)
class Beliefs:
    """All belief changes of a scene, sorted by (frame, agent, object)."""

    changes: tuple[BeliefChange, ...]

    def location(self, agent: str, obj: str, frame: int) -> Token:
        """What ``agent`` believes about where ``obj`` is at ``frame`` (None: unknown)."""
        tok: Token = None
        for c in self.changes:
            if c.frame > frame:
                break
            if c.agent == agent and c.obj == obj and not c.key:
                tok = c.token
        return tok

    def value(self, agent: str, obj: str, key: str, frame: int, default: str = "") -> str:
        out = default
        for c in self.changes:
            if c.frame > frame:
                break
            if c.agent == agent and c.obj == obj and c.key == key:
                out = c.value
        return out


def true_token(tl: Timeline, o: int, f: int) -> Token:
    """The true location token of object ``o`` at frame ``f``."""
    w = tl.world
    if tl.held_by[f, o] >= 0:
        return ("held", w.agents[int(tl.held_by[f, o])].name)
    return ("at", w.places[int(tl.place_of[f, o])].name)


class _State:
    def __init__(self, tl: Timeline) -> None:
        self.tl = tl
        w = tl.world
        self.loc: list[dict[int, Token]] = [{} for _ in w.agents]
        self.since: list[dict[int, int]] = [{} for _ in w.agents]
        self.out: list[BeliefChange] = []
        self.cls = [o.appearance for o in w.objects]

    def set_loc(self, a: int, o: int, tok: Token, f: int) -> None:
        if self.loc[a].get(o, None) == tok and o in self.loc[a]:
            return
        self.loc[a][o] = tok
        self.since[a][o] = f
        w = self.tl.world
        self.out.append(BeliefChange(f, w.agents[a].name, w.objects[o].name, tok))

    def token_room(self, tok: Token, f: int) -> int:
        w = self.tl.world
        if tok is None:
            return -1
        if tok[0] == "held":
            return int(self.tl.agent_room[f, w.agent_index(tok[1])])
        return w.room_index(w.place(tok[1]).room)

    def seen(self, o: int, f: int) -> bool:
        """Whether object o can be seen by a person in its room at frame f."""
        tl = self.tl
        if tl.held_by[f, o] >= 0:
            return True
        return tl.world.places[int(tl.place_of[f, o])].visible_inside

    def believed_visible(self, tok: Token) -> bool:
        if tok is None:
            return False
        return tok[0] == "held" or self.tl.world.place(tok[1]).visible_inside

    def sight(self, a: int, f: int) -> None:
        tl, room = self.tl, int(self.tl.agent_room[f, a])
        if room < 0:
            return
        n_obj = len(tl.world.objects)
        here = [o for o in range(n_obj) if tl.obj_room[f, o] == room and self.seen(o, f)]
        for c in sorted({self.cls[o] for o in here} | {self.cls[o] for o in self.loc[a]}):
            members = [o for o in range(n_obj) if self.cls[o] == c]
            pool: dict[Token, list[int]] = {}
            for o in here:
                if self.cls[o] == c:
                    pool.setdefault(true_token(tl, o, f), []).append(o)
            claim = [o for o in members if o in self.loc[a] and self.token_room(self.loc[a][o], f) == room
                     and self.believed_visible(self.loc[a][o])]
            claim.sort(key=lambda o: (self.since[a][o], tl.world.objects[o].name))
            revise = []
            for o in claim:
                seen_there = pool.get(self.loc[a][o], [])
                if seen_there:
                    seen_there.pop(seen_there.index(o) if o in seen_there else 0)
                else:
                    revise.append(o)
            left = {o for objs in pool.values() for o in objs}
            for o in revise:
                self.set_loc(a, o, true_token(tl, o, f) if o in left else None, f)
                left.discard(o)
            for o in sorted(left):
                if o not in self.loc[a] or self.loc[a][o] is None:
                    self.set_loc(a, o, true_token(tl, o, f), f)

    def own_hands(self, a: int, f: int) -> None:
        for o in np.flatnonzero(self.tl.held_by[f] == a):
            self.set_loc(a, int(o), ("held", self.tl.world.agents[a].name), f)


def _witness(st: _State, f: int, ev_args: tuple[str, ...], name: str, a: int) -> None:
    tl = st.tl
    w = tl.world
    if name in ("take", "put", "move"):
        objs = [w.object_index(ev_args[1])]
    elif name == "swap":
        objs = [w.object_index(ev_args[1]), w.object_index(ev_args[2])]
    else:
        return
    for o in objs:
        st.set_loc(a, o, true_token(tl, o, f), f)


def compute_beliefs(tl: Timeline) -> Beliefs:
    """Every agent's belief changes over the scene (see the module docstring)."""
    w = tl.world
    st = _State(tl)
    T = tl.n_frames
    changed = np.zeros(T, dtype=bool)
    changed[0] = True
    for arr in (tl.agent_room, tl.held_by, tl.place_of):
        changed[1:] |= np.any(arr[1:] != arr[:-1], axis=1)
    for e in tl.events:
        changed[e.frame] = True
    by_frame: dict[int, list] = {}
    for e in tl.events:
        by_frame.setdefault(e.frame, []).append(e)
    for _o, spec in enumerate(w.objects):
        for k, v in spec.attributes:
            if k not in ("colour", "material"):
                for a in range(len(w.agents)):
                    st.out.append(BeliefChange(0, w.agents[a].name, spec.name, None, k, v))
    for f in np.flatnonzero(changed):
        f = int(f)
        for e in by_frame.get(f, []):
            actor = w.agent_index(e.args[0])
            room = int(tl.agent_room[f, actor])
            for a in range(len(w.agents)):
                if room >= 0 and int(tl.agent_room[f, a]) == room:
                    _witness(st, f, e.args, e.name, a)
                    if e.name == "set":
                        st.out.append(BeliefChange(f, w.agents[a].name, e.args[1], None, e.args[2], e.args[3]))
        for a in range(len(w.agents)):
            st.own_hands(a, f)
            st.sight(a, f)
    changes = sorted(st.out, key=lambda c: (c.frame, c.agent, c.obj, c.key))
    return Beliefs(tuple(changes))


def witnesses(tl: Timeline, frame: int, actor: str) -> tuple[str, ...]:
    """Agents in the actor's room at ``frame`` (the actor included), sorted."""
    w = tl.world
    room = int(tl.agent_room[frame, w.agent_index(actor)])
    if room < 0:
        return (actor,)
    return tuple(sorted(a.name for i, a in enumerate(w.agents) if int(tl.agent_room[frame, i]) == room))
