"""Plain data model shared by every front end: terms, events, scenarios.

A :class:`Scenario` is what a YAML scenario file, a ToMi/Hi-ToM story or the video
pipeline hands to the rule base: the sorts (agents, objects, places, rooms), the
initial state, initial beliefs that differ from the default, and timed events.
Terms are solver-neutral: :class:`Term` is a function symbol with arguments that are
names (``str``), integers or other terms; ``kb.facts`` converts them to clingo symbols.
"""

from __future__ import annotations

from dataclasses import dataclass, field

__all__ = [
    "DEFAULT_APPEARANCE_KEYS",
    "EVENT_ARITY",
    "FLUENT_ARITY",
    "Event",
    "ObjectSpec",
    "PlaceSpec",
    "Scenario",
    "ScenarioQuery",
    "Term",
]

#: Attribute keys a person perceives by looking (an object's appearance).
DEFAULT_APPEARANCE_KEYS: tuple[str, ...] = ("colour", "material", "kind", "shape", "size", "pattern")

#: Event names and their arities (DESIGN.md vocabulary plus ``reveal``).
EVENT_ARITY: dict[str, int] = {
    "enter": 2, "exit": 2, "take": 2, "put": 3, "move": 3, "swap": 3, "set": 4,
    "peek": 2, "reach": 2, "tell": 3, "announce": 2, "reveal": 1,
}

#: Fluent names and their arities.
FLUENT_ARITY: dict[str, int] = {"at": 2, "held": 2, "in": 2, "out": 1, "val": 3}


@dataclass(frozen=True, slots=True)
class Term:
    """A function symbol: ``Term("at", ("marble", "basket"))`` is ``at(marble,basket)``."""

    name: str
    args: tuple[str | int | Term, ...] = ()

    def __str__(self) -> str:
        if not self.args:
            return self.name
        return f"{self.name}({','.join(str(a) for a in self.args)})"


@dataclass(frozen=True, slots=True)
class Event:
    """An event term at a step; ``where`` is a source location for messages (``file:line``)."""

    time: int
    term: Term
    where: str = ""


@dataclass(frozen=True, slots=True)
class PlaceSpec:
    """A container or surface: its room, whether its contents are seen from the room, a position."""

    room: str
    open: bool = False
    pos: tuple[int, int] | None = None


@dataclass(frozen=True, slots=True)
class ObjectSpec:
    """An object: appearance attributes (static, perceived) and state attributes (mutable)."""

    appearance: dict[str, str] = field(default_factory=dict)
    state: dict[str, str] = field(default_factory=dict)


@dataclass(frozen=True, slots=True)
class ScenarioQuery:
    """A query of a scenario file with its hand-written expected answers.

    ``expect`` is a list of answers, each a mapping from variable name to value; a
    yes/no query expects ``[{}]`` (yes) or ``[]`` (no).
    """

    text: str
    expect: tuple[dict[str, str], ...] | None = None
    where: str = ""


@dataclass(frozen=True, slots=True)
class Scenario:
    """Everything the rule base needs about one scenario or story."""

    name: str
    agents: tuple[str, ...]
    rooms: tuple[str, ...]
    places: dict[str, PlaceSpec]
    objects: dict[str, ObjectSpec]
    init: tuple[Term, ...] = ()
    beliefs: tuple[tuple[tuple[str, ...], Term], ...] = ()
    events: tuple[Event, ...] = ()
    queries: tuple[ScenarioQuery, ...] = ()
    rule_files: tuple[str, ...] = ()
    appearance_keys: tuple[str, ...] = DEFAULT_APPEARANCE_KEYS
    source: str = ""
    expect_failures: tuple[str, ...] | None = None
    steps: int | None = None
    carried_reaches: tuple[tuple[str, str], ...] = ()

    @property
    def horizon(self) -> int:
        """The last time point: ``steps`` if given, else one past the last event step."""
        if self.steps is not None:
            return self.steps
        return max((e.time for e in self.events), default=-1) + 1
