"""Calibration JSON (cameras per view) and the place/room map JSON: export and import.

``calibration.json``::

    {"convention": "...", "views": [{"view": 0, "room": "room1", "camera": {"name", "width",
     "height", "K", "R", "t", "dist"}, "floor_homography": [[...], [...], [...]]}, ...]}

``place_map.json``: ``rooms`` (name, ``rect`` [x0, y0, x1, y1], ``entrance``), ``doors``
(two rooms and the floor point), ``places`` (name, room, kind, ``region``, ``z``,
``open`` = contents visible from outside, ``body`` solid box or null, ``colour`` BGR).
All in world metres, ``z`` up.
"""

from __future__ import annotations

import logging
from pathlib import Path
from typing import Any

from kb.errors import PerceptionInputError
from perception.calibration import Camera
from perception.sim.formats.fileio import atomic_write_text, dumps, load_json
from perception.sim.world import Place, Room, World

log = logging.getLogger(__name__)

__all__ = ["CONVENTION", "read_calibration", "read_place_map", "write_calibration", "write_place_map"]

CONVENTION = ("world: metres, z up, floor z=0; X_cam = R X_world + t (OpenCV camera axes: x right, "
              "y down, z forward); pixels (u, v) = K X_cam / z_cam; floor_homography maps pixels to "
              "floor (x, y); no lens distortion")


def write_calibration(path: str | Path, world: World) -> None:
    views = []
    for v, (cam, room) in enumerate(zip(world.cameras, world.camera_rooms, strict=True)):
        H = cam.floor_homography(0.0)
        views.append({"view": v, "room": room, "camera": cam.to_dict(),
                      "floor_homography": [[float(x) for x in row] for row in H]})
    atomic_write_text(path, dumps({"convention": CONVENTION, "views": views}))


def read_calibration(path: str | Path) -> tuple[tuple[Camera, ...], tuple[str, ...]]:
    """Cameras and the room each one watches, in view order."""
    data = load_json(path)
    views = data.get("views") if isinstance(data, dict) else None
    if not isinstance(views, list):
        msg = f"{path}: expected an object with a 'views' list"
        raise PerceptionInputError(msg)
    cams, rooms = [], []
    for i, v in enumerate(sorted(views, key=lambda v: v.get("view", 0) if isinstance(v, dict) else 0)):
        where = f"{path}: views[{i}]"
        if not isinstance(v, dict) or not isinstance(v.get("camera"), dict):
            msg = f"{where}: expected {{'view', 'room', 'camera': {{...}}}}"
            raise PerceptionInputError(msg)
        cams.append(Camera.from_dict(v["camera"], where=f"{where}.camera"))
        rooms.append(str(v.get("room", "")))
    return tuple(cams), tuple(rooms)


def _place_dict(p: Place) -> dict[str, Any]:
    return {"name": p.name, "room": p.room, "kind": p.kind, "region": list(p.region), "z": p.z,
            "open": p.visible_inside, "body": list(p.body) if p.body is not None else None,
            "colour": list(p.colour)}


def write_place_map(path: str | Path, world: World) -> None:
    rooms = [{"name": r.name, "rect": [r.x0, r.y0, r.x1, r.y1], "entrance": list(r.entrance)} for r in world.rooms]
    doors = [{"rooms": [a, b], "xy": list(xy)} for a, b, xy in world.doors]
    places = [_place_dict(p) for p in world.places]
    atomic_write_text(path, dumps({"rooms": rooms, "doors": doors, "places": places}))


def read_place_map(path: str | Path) -> tuple[tuple[Room, ...], tuple[tuple[str, str, tuple[float, float]], ...],
                                              tuple[Place, ...]]:
    """Rooms, doors and places of a place map file."""
    data = load_json(path)
    try:
        rooms = tuple(Room(str(r["name"]), *map(float, r["rect"]), entrance=tuple(map(float, r["entrance"])))
                      for r in data["rooms"])
        doors = tuple((str(d["rooms"][0]), str(d["rooms"][1]), tuple(map(float, d["xy"]))) for d in data["doors"])
        places = tuple(
            Place(str(p["name"]), str(p["room"]), str(p["kind"]), tuple(map(float, p["region"])), float(p["z"]),
                  visible_inside=bool(p["open"]),
                  body=tuple(map(float, p["body"])) if p.get("body") is not None else None,
                  colour=tuple(int(c) for c in p.get("colour", (60, 90, 130))))
            for p in data["places"])
    except (KeyError, TypeError, ValueError, IndexError) as err:
        msg = f"{path}: malformed place map ({type(err).__name__}: {err}); expected rooms, doors, places as documented"
        raise PerceptionInputError(msg) from err
    known = {r.name for r in rooms}
    for p in places:
        if p.room not in known:
            msg = f"{path}: place {p.name} is in unknown room '{p.room}'; known rooms: {sorted(known)}"
            raise PerceptionInputError(msg)
    return rooms, doors, places  # type: ignore[return-value]
