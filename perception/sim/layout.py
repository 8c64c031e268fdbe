"""The default world: two rooms, four calibrated views, the paper's cast.

Room 1 is ``x in [0, 5], y in [0, 4]``, room 2 is ``x in [5, 10]``; a door at
``(5.0, 2.8)`` joins them and each has an entrance to the corridor on its south wall.
Each room has two ceiling-corner cameras (2.4 m high, 640x480, f = 525 px) aimed
at the room's table from the two south corners, so their fields of view overlap
over the table and each also sees a part of the room the other does not.
"""

from __future__ import annotations

import logging

import numpy as np

from perception.calibration import Camera, look_at
from perception.sim.world import AgentSpec, ObjectSpec, Place, Room, World

log = logging.getLogger(__name__)

__all__ = ["default_agents", "default_cups", "default_world", "room_places"]

CAMERA_HEIGHT = 2.4
FOCAL_PX = 525.0


def room_places(room: str, dx: float, suffix: str) -> list[Place]:
    """Furniture of one room whose west wall is at ``x = dx``."""
    def r(x0: float, y0: float, x1: float, y1: float) -> tuple[float, float, float, float]:
        return (x0 + dx, y0, x1 + dx, y1)

    def b(x0: float, y0: float, z0: float, x1: float, y1: float, z1: float) -> tuple[float, ...]:
        return (x0 + dx, y0, z0, x1 + dx, y1, z1)

    return [
        Place(f"table{suffix}", room, "surface", r(1.7, 1.5, 3.3, 2.5), 0.75,
              body=b(1.6, 1.4, 0.0, 3.4, 2.6, 0.75), colour=(70, 110, 160)),
        Place(f"shelf{suffix}", room, "surface", r(0.35, 3.45, 1.55, 3.8), 1.0,
              body=b(0.3, 3.4, 0.0, 1.6, 3.85, 1.0), colour=(50, 80, 120)),
        Place(f"counter{suffix}", room, "surface", r(3.3, 3.45, 3.85, 3.8), 0.9,
              body=b(3.25, 3.4, 0.0, 4.75, 3.85, 0.9), colour=(150, 150, 145)),
        Place(f"microwave{suffix}", room, "container", r(3.95, 3.47, 4.45, 3.73), 0.93,
              visible_inside=True, body=b(3.9, 3.42, 0.9, 4.5, 3.78, 1.22), colour=(40, 40, 45)),
        Place(f"box{suffix}", room, "container", r(0.35, 1.85, 0.65, 2.15), 0.03,
              visible_inside=False, body=b(0.3, 1.8, 0.0, 0.7, 2.2, 0.3), colour=(60, 120, 170)),
        Place(f"basket{suffix}", room, "container", r(4.35, 1.85, 4.65, 2.15), 0.03,
              visible_inside=True, body=b(4.3, 1.8, 0.0, 4.7, 2.2, 0.2), colour=(50, 150, 190)),
    ]


def _room_cameras(dx: float, first: int) -> list[Camera]:
    target_z = 0.6
    return [
        look_at((dx + 0.25, 0.25, CAMERA_HEIGHT), (dx + 2.9, 2.5, target_z), FOCAL_PX,
                name=f"cam{first}"),
        look_at((dx + 4.75, 0.25, CAMERA_HEIGHT), (dx + 2.1, 2.5, target_z), FOCAL_PX,
                name=f"cam{first + 1}"),
    ]


def default_cups() -> tuple[ObjectSpec, ...]:
    """14 cups over 4 colours x 3 materials; four pairs are visually identical."""
    table = [
        ("red", "plastic"), ("red", "plastic"), ("red", "ceramic"), ("red", "paper"),
        ("blue", "plastic"), ("blue", "paper"), ("blue", "paper"), ("blue", "ceramic"),
        ("white", "ceramic"), ("white", "ceramic"), ("white", "paper"),
        ("black", "plastic"), ("black", "plastic"), ("black", "ceramic"),
    ]
    return tuple(
        ObjectSpec(f"c{i:02d}", "cup", (("colour", c), ("material", m)))
        for i, (c, m) in enumerate(table)
    )


def default_agents() -> tuple[AgentSpec, ...]:
    """Three people with distinct heights and clothing (BGR colours)."""
    return (
        AgentSpec("h00", 1.80, shirt=(60, 140, 40), trousers=(90, 50, 30)),
        AgentSpec("h01", 1.68, shirt=(20, 130, 230), trousers=(120, 120, 120),
                  skin=(110, 140, 190), hair=(20, 50, 90)),
        AgentSpec("h02", 1.74, shirt=(140, 50, 120), trousers=(110, 160, 180),
                  skin=(80, 105, 150)),
    )


def default_world(views: int = 4) -> World:
    """Two rooms, ``views`` cameras (1, 2 or 4), 14 cups and three people.

    With ``views=1`` only ``cam0`` (room 1) is kept, with ``2`` both room-1 cameras.
    """
    rooms = (
        Room("room1", 0.0, 0.0, 5.0, 4.0, entrance=(2.5, 0.0)),
        Room("room2", 5.0, 0.0, 10.0, 4.0, entrance=(7.5, 0.0)),
    )
    places = tuple(room_places("room1", 0.0, "1") + room_places("room2", 5.0, "2"))
    cams = _room_cameras(0.0, 0) + _room_cameras(5.0, 2)
    cam_rooms = ("room1", "room1", "room2", "room2")
    if views not in (1, 2, 4):
        from kb.errors import ScenarioError

        msg = f"default_world: views={views}; expected 1, 2 or 4"
        raise ScenarioError(msg)
    return World(
        rooms=rooms,
        doors=(("room1", "room2", (5.0, 2.8)),),
        places=places,
        cameras=tuple(cams[:views]),
        camera_rooms=cam_rooms[:views],
        objects=default_cups(),
        agents=default_agents(),
        fps=30.0,
        meta={"name": "default", "version": "1"},
    )


def camera_coverage(world: World) -> dict[str, list[str]]:
    """Names of places whose region centre each camera sees (a layout sanity check)."""
    out: dict[str, list[str]] = {}
    for cam, room in zip(world.cameras, world.camera_rooms, strict=True):
        seen = []
        for p in world.places:
            if p.room != room:
                continue
            c = np.array([(p.region[0] + p.region[2]) / 2, (p.region[1] + p.region[3]) / 2, p.z])
            uv, d = cam.project(c)
            if d > 0 and 0 <= uv[0] < cam.width and 0 <= uv[1] < cam.height:
                seen.append(p.name)
        out[cam.name] = seen
    return out
