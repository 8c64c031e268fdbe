"""Turn a story's sentences, one call per sentence, into a :class:`kb.model.Scenario`.

:class:`StoryBuilder` is shared by the ToMi and Hi-ToM front ends. It keeps the real state
(who is in which room, which object is in which container) so that it can check each
sentence against the story so far, and it infers what the stories leave implicit:

- **Containers are places in a room.** No story says which room a container is in. A move
  ``A moved the O to the C`` puts both C and O's current container in A's room; a claim about
  O puts the claimed container in the room of O's real container; a statement ``The O is in
  the C`` puts C in the room most recently entered (the narrator speaks where the agents
  have just arrived). The first two are certain and win over the third. Containers are
  closed (their contents are not seen from the room); benchmark rule files may say otherwise.
- **Objects look distinct.** Every object gets the appearance ``kind = <its name>``, so no two
  objects are look-alikes (the rule base could not tell unnamed objects apart otherwise).
- **The first statement of an object's container is its initial state** (``init``); a later
  statement must agree with the real state. Every statement is also a ``reveal`` event: the
  narrator shows the container's contents to everyone in its room.

One sentence with an effect is one step; the agents of a group entry enter at the same step.
Sentences without effect (distractors, "stayed ... for 1 minute") add no event.
"""

from __future__ import annotations

import logging
import re
from dataclasses import dataclass

from kb.errors import ScenarioError
from kb.model import Event, ObjectSpec, PlaceSpec, Scenario, Term

__all__ = ["StoryBuilder", "check_question", "name_of"]

log = logging.getLogger(__name__)

_NAME = re.compile(r"[a-z][a-z0-9_]*")
_A = {"agent": "an agent", "room": "a room", "object": "an object", "place": "a container"}


def name_of(word: str, where: str) -> str:
    """Lower-case a story word into a rule-base name (``TV_room`` -> ``tv_room``).

    >>> name_of("Ella", "x:1")
    'ella'
    """
    name = word.lower()
    if not _NAME.fullmatch(name):
        raise ScenarioError(
            f"{where}: '{word}' cannot be a name; expected a word of letters, digits and "
            "underscores starting with a letter"
        )
    return name


def check_question(scenario: Scenario, query: str, text: str, where: str) -> None:
    """Every agent and the object a question names must take part in the story's events."""
    agents = re.findall(r"believes\((\w+),", query)
    objects = re.findall(r"at\((\w+), P\)", query)
    for name in agents:
        if name not in scenario.agents:
            raise ScenarioError(f"{where}: the question {text!r} asks about '{name}', who takes "
                                "part in no event of the story; known agents: "
                                f"{', '.join(scenario.agents)}")
    for name in objects:
        if name not in scenario.objects:
            raise ScenarioError(f"{where}: the question {text!r} asks about the '{name}', which "
                                "the story never places; known objects: "
                                f"{', '.join(scenario.objects)}")


@dataclass(slots=True)
class _Guess:
    """A container's room as guessed from a statement (used only if nothing surer is known)."""

    room: str
    where: str


class StoryBuilder:
    """Accumulate sorts, initial state and events of one story; :meth:`build` the scenario."""

    def __init__(self, name: str, source: str) -> None:
        self.name = name
        self.source = source
        self.spelling: dict[str, str] = {}
        self._sorts: dict[str, str] = {}
        self._agents: list[str] = []
        self._rooms: list[str] = []
        self._objects: list[str] = []
        self._places: list[str] = []
        self._room_of: dict[str, tuple[str, str]] = {}
        self._guess: dict[str, _Guess] = {}
        self._same_room: list[tuple[str, str, str]] = []
        self._init: list[Term] = []
        self._events: list[Event] = []
        self._agent_room: dict[str, str | None] = {}
        self._obj_place: dict[str, str] = {}
        self._last_room: str | None = None
        self._step = 0

    # -- names and sorts ------------------------------------------------------------------

    def _name(self, word: str, sort: str, where: str) -> str:
        name = name_of(word, where)
        known = self._sorts.get(name)
        if known is None:
            self._sorts[name] = sort
            self.spelling[name] = word
            {"agent": self._agents, "room": self._rooms, "object": self._objects,
             "place": self._places}[sort].append(name)
        elif known != sort:
            raise ScenarioError(
                f"{where}: '{word}' is used as {_A[sort]} but was already {_A[known]}; a "
                "name must be one sort only"
            )
        return name

    def agent(self, word: str, where: str) -> str:
        """Declare (or look up) an agent."""
        return self._name(word, "agent", where)

    def room(self, word: str, where: str) -> str:
        """Declare (or look up) a room."""
        return self._name(word, "room", where)

    def obj(self, word: str, where: str) -> str:
        """Declare (or look up) an object."""
        return self._name(word, "object", where)

    def place(self, word: str, where: str) -> str:
        """Declare (or look up) a container (a closed place)."""
        return self._name(word, "place", where)

    # -- events ---------------------------------------------------------------------------

    def _emit(self, terms: list[Term], where: str) -> None:
        for term in terms:
            self._events.append(Event(self._step, term, where))
        self._step += 1

    def _in_room(self, agent: str, where: str) -> str:
        room = self._agent_room.get(agent)
        if room is None:
            raise ScenarioError(f"{where}: {self.spelling[agent]} is in no room here; "
                                f"expected {self.spelling[agent]} to have entered a room first")
        return room

    def _fix_room(self, place: str, room: str, where: str) -> None:
        known = self._room_of.get(place)
        if known is not None and known[0] != room:
            raise ScenarioError(
                f"{where}: the {self.spelling[place]} would be in the {self.spelling[room]}, "
                f"but {known[1]} put it in the {self.spelling[known[0]]}; a container "
                "stays in one room"
            )
        self._room_of[place] = (room, where)

    def enter(self, agent_words: list[str], room_word: str, where: str) -> None:
        """``A[, B ... and C] entered the R.``: the agents enter R at one step."""
        room = self.room(room_word, where)
        agents = [self.agent(word, where) for word in agent_words]
        terms = []
        for agent in agents:
            if self._agent_room.get(agent) == room:
                raise ScenarioError(f"{where}: {self.spelling[agent]} entered the "
                                    f"{room_word} but is already in it")
            self._agent_room[agent] = room
            terms.append(Term("enter", (agent, room)))
        self._last_room = room
        self._emit(terms, where)

    def exit(self, agent_word: str, room_word: str, where: str) -> None:
        """``A exited the R.``: A leaves R and is in no room."""
        agent, room = self.agent(agent_word, where), self.room(room_word, where)
        if self._in_room(agent, where) != room:
            here = self.spelling[self._agent_room[agent] or ""]
            raise ScenarioError(f"{where}: {agent_word} exited the {room_word} but is in "
                                f"the {here}")
        self._agent_room[agent] = None
        self._emit([Term("exit", (agent, room))], where)

    def stay(self, agent_word: str, room_word: str, where: str) -> None:
        """``A made no movements and stayed in the R ...``: checked, no event."""
        agent, room = self.agent(agent_word, where), self.room(room_word, where)
        if self._in_room(agent, where) != room:
            here = self.spelling[self._agent_room[agent] or ""]
            raise ScenarioError(f"{where}: {agent_word} stayed in the {room_word} but is "
                                f"in the {here}")

    def locate(self, agent_words: list[str], room_word: str, where: str) -> None:
        """``A [and B] is/are in the R.``: those not already in R enter it (one step)."""
        room = self.room(room_word, where)
        agents = [self.agent(word, where) for word in agent_words]
        moving = [self.spelling[a] for a in agents if self._agent_room.get(a) != room]
        if moving:
            self.enter(moving, room_word, where)

    def peek(self, agent_word: str, place_word: str, where: str) -> None:
        """``A looked in the C.``: ``peek(a, c)``; C is in A's room."""
        agent, place = self.agent(agent_word, where), self.place(place_word, where)
        self._fix_room(place, self._in_room(agent, where), where)
        self._emit([Term("peek", (agent, place))], where)

    def tell_where(self, speaker_word: str, listener_word: str, obj_word: str,
                   where: str) -> None:
        """``A told B where the O is.``: A tells B the O's real container."""
        real = self._obj_place.get(name_of(obj_word, where))
        if real is None:
            raise ScenarioError(f"{where}: {speaker_word} tells where the {obj_word} is before "
                                "the story says where it is")
        self.claim(speaker_word, listener_word, obj_word, self.spelling[real], where)

    def state(self, obj_word: str, place_word: str, where: str) -> None:
        """``The O is in the C.``: initial state on first mention, then ``reveal(C)``."""
        obj, place = self.obj(obj_word, where), self.place(place_word, where)
        real = self._obj_place.get(obj)
        if real is None:
            self._obj_place[obj] = place
            self._init.append(Term("at", (obj, place)))
        elif real != place:
            raise ScenarioError(f"{where}: the story says the {obj_word} is in the "
                                f"{place_word}, but it is in the {self.spelling[real]}")
        if self._last_room is None:
            raise ScenarioError(f"{where}: no one has entered a room yet; expected the "
                                "object's container to be stated after an entry")
        self._guess.setdefault(place, _Guess(self._last_room, where))
        self._emit([Term("reveal", (place,))], where)

    def move(self, agent_word: str, obj_word: str, place_word: str, where: str) -> None:
        """``A moved the O to the C.``: C and O's container are in A's room."""
        agent, obj = self.agent(agent_word, where), self.obj(obj_word, where)
        place = self.place(place_word, where)
        room = self._in_room(agent, where)
        source = self._obj_place.get(obj)
        if source is None:
            raise ScenarioError(f"{where}: the {obj_word} is moved before the story says "
                                f"where it is; expected 'The {obj_word} is in the ...' first")
        self._fix_room(source, room, where)
        self._fix_room(place, room, where)
        self._obj_place[obj] = place
        self._emit([Term("move", (agent, obj, place))], where)

    def claim(self, speaker_word: str, listener_word: str | None, obj_word: str,
              place_word: str, where: str) -> None:
        """A public claim (``listener_word`` None: ``announce``) or a private ``tell``."""
        speaker, obj = self.agent(speaker_word, where), self.obj(obj_word, where)
        place = self.place(place_word, where)
        self._in_room(speaker, where)
        real = self._obj_place.get(obj)
        if real is None:
            raise ScenarioError(f"{where}: a claim about the {obj_word} before the story "
                                "says where it is")
        self._same_room.append((place, real, where))
        fluent = Term("at", (obj, place))
        if listener_word is None:
            self._emit([Term("announce", (speaker, fluent))], where)
        else:
            listener = self.agent(listener_word, where)
            self._emit([Term("tell", (speaker, listener, fluent))], where)

    # -- result ---------------------------------------------------------------------------

    def _resolve_rooms(self) -> dict[str, str]:
        rooms = {place: room for place, (room, _) in self._room_of.items()}
        for place, guess in self._guess.items():
            rooms.setdefault(place, guess.room)
        changed = True
        while changed:
            changed = False
            for place, other, _ in self._same_room:
                if place not in rooms and other in rooms:
                    rooms[place], changed = rooms[other], True
        for place in self._places:
            if place not in rooms:
                raise ScenarioError(f"{self.source}: cannot tell which room the "
                                    f"{self.spelling[place]} is in; no move, statement or "
                                    "claim places it")
        return rooms

    def build(self) -> Scenario:
        """The scenario: sorts, initial state, events; every container closed."""
        rooms = self._resolve_rooms()
        places = {place: PlaceSpec(room=rooms[place]) for place in self._places}
        objects = {obj: ObjectSpec(appearance={"kind": obj}) for obj in self._objects}
        return Scenario(
            name=self.name, agents=tuple(self._agents), rooms=tuple(self._rooms),
            places=places, objects=objects, init=tuple(self._init),
            events=tuple(self._events), appearance_keys=("kind",), source=self.source,
        )
