"""The static world of a simulated scene: rooms, doors, places, object and agent specs.

All geometry is in world metres (``z`` up, floor ``z = 0``); see
:mod:`perception.calibration` for the camera conventions. A :class:`World` is
immutable; what changes over time (positions, holders) lives in
:class:`perception.sim.timeline.Timeline`.

Identifiers are lowercase solver atoms: agents ``h00``, cups ``c00``, cup noodles
``n00``, milk boxes ``b00``, balls ``m00``; places ``table1``; rooms ``room1``.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass, field

import numpy as np

from kb.errors import ScenarioError, did_you_mean
from perception.calibration import Camera

log = logging.getLogger(__name__)

__all__ = [
    "COLOURS",
    "KINDS",
    "MATERIALS",
    "AgentSpec",
    "ObjectSpec",
    "Place",
    "Room",
    "World",
]

#: Attribute vocabularies of the paper's multi-view subset (index order is fixed:
#: it is the column order of attribute probability arrays and confusion matrices).
COLOURS: tuple[str, ...] = ("red", "blue", "white", "black")
MATERIALS: tuple[str, ...] = ("plastic", "paper", "ceramic")
#: Object kinds: name -> (shape, radius or half-width m, height m, detector label).
KINDS: dict[str, tuple[str, float, float, str]] = {
    "cup": ("cylinder", 0.04, 0.10, "cup"),
    "noodle": ("cylinder", 0.055, 0.10, "bowl"),
    "milk": ("cuboid", 0.035, 0.20, "box"),
    "ball": ("sphere", 0.03, 0.06, "sports ball"),
}


@dataclass(frozen=True, slots=True)
class Room:
    """An axis-aligned rectangular room ``[x0, x1] x [y0, y1]`` (metres).

    ``entrance`` is the floor point of the door to the corridor (outside every view);
    agents that exit walk through it and leave the stage.
    """

    name: str
    x0: float
    y0: float
    x1: float
    y1: float
    entrance: tuple[float, float]

    def contains(self, xy: np.ndarray) -> np.ndarray:
        """Boolean mask (...,) of floor points (..., 2) strictly inside the room."""
        xy = np.asarray(xy)
        return (xy[..., 0] > self.x0) & (xy[..., 0] < self.x1) & (xy[..., 1] > self.y0) & (
            xy[..., 1] < self.y1
        )

    @property
    def centre(self) -> tuple[float, float]:
        return ((self.x0 + self.x1) / 2.0, (self.y0 + self.y1) / 2.0)


@dataclass(frozen=True, slots=True)
class Place:
    """A surface or container where objects rest.

    Attributes
    ----------
    name, room : str
    kind : str
        ``"surface"`` (table, shelf, counter) or ``"container"`` (microwave, box, basket).
    region : tuple[float, float, float, float]
        ``(x0, y0, x1, y1)`` of the resting area, metres.
    z : float
        Height of the resting plane, metres.
    visible_inside : bool
        Whether contents are seen from outside (open basket, glass-door microwave).
        Closed containers hide their contents from cameras and people alike.
    body : tuple[float, ...] or None
        ``(x0, y0, z0, x1, y1, z1)`` solid box drawn by the renderer and, for
        containers, used as an occluder of things behind it.
    colour : tuple[int, int, int]
        BGR colour for the renderer.
    """

    name: str
    room: str
    kind: str
    region: tuple[float, float, float, float]
    z: float
    visible_inside: bool = True
    body: tuple[float, float, float, float, float, float] | None = None
    colour: tuple[int, int, int] = (60, 90, 130)

    def slots(self, spacing: float = 0.15, margin: float = 0.07) -> np.ndarray:
        """(S, 3) resting points on a grid inside ``region``, row-major from (x0, y0)."""
        x0, y0, x1, y1 = self.region
        xs = _grid(x0 + margin, x1 - margin, spacing)
        ys = _grid(y0 + margin, y1 - margin, spacing)
        gx, gy = np.meshgrid(xs, ys)
        return np.stack([gx.ravel(), gy.ravel(), np.full(gx.size, self.z)], axis=1)

    @property
    def occludes(self) -> bool:
        """Containers are solid occluders; open surfaces are not."""
        return self.kind == "container" and self.body is not None


def _grid(lo: float, hi: float, spacing: float) -> np.ndarray:
    if hi <= lo:
        return np.array([(lo + hi) / 2.0])
    n = int(np.floor((hi - lo) / spacing)) + 1
    start = lo + ((hi - lo) - (n - 1) * spacing) / 2.0
    return start + spacing * np.arange(n)


@dataclass(frozen=True, slots=True)
class ObjectSpec:
    """A movable object: identity, kind and attributes.

    ``attributes`` holds at least ``colour`` and ``material``; milk boxes also hold
    ``content`` (``full`` / ``empty``), which ``set`` events change. Two objects with
    the same kind, colour and material are visually identical (same appearance class).
    """

    name: str
    kind: str
    attributes: tuple[tuple[str, str], ...]

    def attr(self, key: str) -> str:
        for k, v in self.attributes:
            if k == key:
                return v
        msg = f"object {self.name}: no attribute '{key}'"
        raise ScenarioError(msg)

    @property
    def appearance(self) -> tuple[str, str, str]:
        """Appearance class (kind, colour, material): what a person or camera can tell apart."""
        return (self.kind, self.attr("colour"), self.attr("material"))


@dataclass(frozen=True, slots=True)
class AgentSpec:
    """A person: identity, body height (m) and clothing colours (BGR)."""

    name: str
    height: float
    shirt: tuple[int, int, int]
    trousers: tuple[int, int, int]
    skin: tuple[int, int, int] = (140, 170, 215)
    hair: tuple[int, int, int] = (30, 35, 40)


@dataclass(frozen=True, slots=True)
class World:
    """Rooms, doors, places, cameras and the cast of objects and agents."""

    rooms: tuple[Room, ...]
    doors: tuple[tuple[str, str, tuple[float, float]], ...]
    places: tuple[Place, ...]
    cameras: tuple[Camera, ...]
    camera_rooms: tuple[str, ...]
    objects: tuple[ObjectSpec, ...] = ()
    agents: tuple[AgentSpec, ...] = ()
    fps: float = 30.0
    meta: dict[str, str] = field(default_factory=dict)

    def room(self, name: str) -> Room:
        for r in self.rooms:
            if r.name == name:
                return r
        raise ScenarioError(did_you_mean(name, [r.name for r in self.rooms], "room"))

    def place(self, name: str) -> Place:
        for p in self.places:
            if p.name == name:
                return p
        raise ScenarioError(did_you_mean(name, [p.name for p in self.places], "place"))

    def object_index(self, name: str) -> int:
        for i, o in enumerate(self.objects):
            if o.name == name:
                return i
        raise ScenarioError(did_you_mean(name, [o.name for o in self.objects], "object"))

    def agent_index(self, name: str) -> int:
        for i, a in enumerate(self.agents):
            if a.name == name:
                return i
        raise ScenarioError(did_you_mean(name, [a.name for a in self.agents], "agent"))

    def place_index(self, name: str) -> int:
        return self.places.index(self.place(name))

    def room_index(self, name: str) -> int:
        return self.rooms.index(self.room(name))

    def room_of_points(self, xy: np.ndarray) -> np.ndarray:
        """(...,) int8 room index of floor points (..., 2); -1 outside every room."""
        out = np.full(np.asarray(xy).shape[:-1], -1, dtype=np.int8)
        for i, r in enumerate(self.rooms):
            out[r.contains(xy)] = i
        return out

    def door_between(self, a: str, b: str) -> tuple[float, float]:
        for ra, rb, xy in self.doors:
            if {ra, rb} == {a, b}:
                return xy
        msg = f"world: no door between {a} and {b}; doors: {[(d[0], d[1]) for d in self.doors]}"
        raise ScenarioError(msg)

    def with_cast(self, objects: tuple[ObjectSpec, ...], agents: tuple[AgentSpec, ...]) -> World:
        """A copy of this world with another set of objects and agents."""
        return World(
            rooms=self.rooms, doors=self.doors, places=self.places, cameras=self.cameras,
            camera_rooms=self.camera_rooms, objects=objects, agents=agents, fps=self.fps,
            meta=dict(self.meta),
        )
