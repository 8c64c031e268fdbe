"""Walking paths: around furniture inside a room, through doors between rooms.

Furniture bodies, grown by a clearance, are rectangular obstacles; a path inside a
room is the shortest route over the visibility graph of their corners (exact for
rectangles). Between rooms the path goes through the connecting door; to and from
the corridor it goes through the room's entrance. All points are floor ``(x, y)``
in metres.
"""

from __future__ import annotations

import functools
import heapq
import logging

import numpy as np

from kb.errors import ScenarioError
from perception.sim.world import Place, Room, World

log = logging.getLogger(__name__)

__all__ = ["CLEARANCE", "offstage_point", "room_path", "route", "stand_point"]

CLEARANCE = 0.32  # metres between a walking person's centre and furniture
WALL_MARGIN = 0.25


def _obstacles(world: World, room: str) -> list[tuple[float, float, float, float]]:
    out = []
    for p in world.places:
        if p.room == room and p.body is not None:
            x0, y0, _, x1, y1, _ = p.body
            out.append((x0 - CLEARANCE, y0 - CLEARANCE, x1 + CLEARANCE, y1 + CLEARANCE))
    return out


def _segment_hits(p: np.ndarray, q: np.ndarray, rect: tuple[float, float, float, float]) -> bool:
    """Whether the open segment p-q passes through the interior of rect (Liang-Barsky)."""
    x0, y0, x1, y1 = rect
    eps = 1e-6
    x0, y0, x1, y1 = x0 + eps, y0 + eps, x1 - eps, y1 - eps
    d = q - p
    t0, t1 = 0.0, 1.0
    for pk, qk in ((-d[0], p[0] - x0), (d[0], x1 - p[0]), (-d[1], p[1] - y0), (d[1], y1 - p[1])):
        if abs(pk) < 1e-12:
            if qk < 0:
                return False
            continue
        t = qk / pk
        if pk < 0:
            t0 = max(t0, t)
        else:
            t1 = min(t1, t)
        if t0 > t1:
            return False
    return t1 - t0 > 1e-9


@functools.lru_cache(maxsize=64)
def _corner_graph(obst: tuple[tuple[float, float, float, float], ...],
                  rect: tuple[float, float, float, float]) -> tuple[np.ndarray, np.ndarray]:
    """Usable obstacle corners (C, 2) of a room and their pairwise free-segment matrix (C, C)."""
    corners = []
    for x0, y0, x1, y1 in obst:
        for c in ((x0, y0), (x1, y0), (x1, y1), (x0, y1)):
            inside = rect[0] + WALL_MARGIN <= c[0] <= rect[2] - WALL_MARGIN and rect[1] + WALL_MARGIN <= c[1] <= rect[3] - WALL_MARGIN
            if inside and not any(_strictly_inside(c, o) for o in obst):
                corners.append(c)
    pts = np.asarray(corners, float).reshape(-1, 2)
    free = np.array([[i != j and not any(_segment_hits(pts[i], pts[j], o) for o in obst) for j in range(len(pts))]
                     for i in range(len(pts))], dtype=bool).reshape(len(pts), len(pts))
    return pts, free


def room_path(world: World, room: str, p: tuple[float, float], q: tuple[float, float]) -> list[tuple[float, float]]:
    """Shortest obstacle-free waypoints from p to q inside one room (q included, p not)."""
    obst = tuple(_obstacles(world, room))
    a, b = np.asarray(p, float), np.asarray(q, float)
    if not any(_segment_hits(a, b, o) for o in obst):
        return [(float(b[0]), float(b[1]))]
    r = world.room(room)
    corners, corner_free = _corner_graph(obst, (r.x0, r.y0, r.x1, r.y1))
    nodes = [a, b, *corners]
    n = len(nodes)
    free = np.zeros((n, n), dtype=bool)
    free[2:, 2:] = corner_free
    for i in (0, 1):
        for j in range(2, n):
            free[i, j] = free[j, i] = not any(_segment_hits(nodes[i], nodes[j], o) for o in obst)
    dist = [np.inf] * n
    prev = [-1] * n
    dist[0] = 0.0
    heap = [(0.0, 0)]
    while heap:
        d, i = heapq.heappop(heap)
        if d > dist[i] or i == 1:
            continue
        for j in np.flatnonzero(free[i]):
            nd = d + float(np.linalg.norm(nodes[i] - nodes[j]))
            if nd < dist[j] - 1e-12:
                dist[j], prev[j] = nd, i
                heapq.heappush(heap, (nd, int(j)))
    if not np.isfinite(dist[1]):
        log.debug("no obstacle-free path in %s from %s to %s; walking straight", room, p, q)
        return [(float(b[0]), float(b[1]))]
    out, k = [], 1
    while k != 0:
        out.append((float(nodes[k][0]), float(nodes[k][1])))
        k = prev[k]
    return out[::-1]


def _strictly_inside(c: tuple[float, float], rect: tuple[float, float, float, float]) -> bool:
    return rect[0] + 1e-6 < c[0] < rect[2] - 1e-6 and rect[1] + 1e-6 < c[1] < rect[3] - 1e-6


def _entrance_points(room: Room) -> tuple[tuple[float, float], tuple[float, float]]:
    """(inside, outside) floor points of the room's corridor entrance."""
    ex, ey = room.entrance
    if abs(ey - room.y0) < 1e-9:
        return (ex, room.y0 + 0.45), (ex, room.y0 - 0.8)
    if abs(ey - room.y1) < 1e-9:
        return (ex, room.y1 - 0.45), (ex, room.y1 + 0.8)
    if abs(ex - room.x0) < 1e-9:
        return (room.x0 + 0.45, ey), (room.x0 - 0.8, ey)
    return (room.x1 - 0.45, ey), (room.x1 + 0.8, ey)


def offstage_point(world: World, room: str) -> tuple[float, float]:
    """Where an agent waits in the corridor behind ``room``'s entrance."""
    return _entrance_points(world.room(room))[1]


def route(world: World, from_room: str | None, p: tuple[float, float], to_room: str | None,
          q: tuple[float, float] | None) -> list[tuple[float, float]]:
    """Waypoints from p (in from_room, None = corridor) to q in to_room (None = corridor).

    Entering from or leaving to the corridor goes through the room's entrance; between
    two rooms through their door. ``q=None`` with ``to_room=None`` ends off stage.
    """
    if from_room is None and to_room is None:
        msg = "route: an agent in the corridor must enter a room first"
        raise ScenarioError(msg)
    if from_room is None:
        inside, _ = _entrance_points(world.room(to_room))  # type: ignore[arg-type]
        return [inside, *room_path(world, to_room, inside, q)]  # type: ignore[arg-type]
    if to_room is None:
        inside, outside = _entrance_points(world.room(from_room))
        return [*room_path(world, from_room, p, inside), outside]
    if from_room == to_room:
        return room_path(world, from_room, p, q)  # type: ignore[arg-type]
    dx, dy = world.door_between(from_room, to_room)
    ca, cb = world.room(from_room).centre, world.room(to_room).centre
    side = np.sign(np.array(cb) - np.array(ca))
    near = (dx - 0.45 * side[0], dy - 0.45 * side[1])
    far = (dx + 0.45 * side[0], dy + 0.45 * side[1])
    return [*room_path(world, from_room, p, near), far, *room_path(world, to_room, far, q)]  # type: ignore[arg-type]


def stand_point(world: World, place: Place, slot: np.ndarray, near: tuple[float, float]) -> tuple[float, float]:
    """Floor point from which a person reaches ``slot`` (3,): beside the furniture, nearest ``near``."""
    room = world.room(place.room)
    x0, y0, x1, y1 = (place.body[0], place.body[1], place.body[3], place.body[4]) if place.body else place.region
    gap = CLEARANCE + 0.02
    sx, sy = float(slot[0]), float(slot[1])
    cands = [(x0 - gap, sy), (x1 + gap, sy), (sx, y0 - gap), (sx, y1 + gap)]
    ok = [c for c in cands if room.x0 + WALL_MARGIN <= c[0] <= room.x1 - WALL_MARGIN
          and room.y0 + WALL_MARGIN <= c[1] <= room.y1 - WALL_MARGIN]
    if not ok:
        msg = f"place {place.name}: no free side to stand at for slot {slot.tolist()}"
        raise ScenarioError(msg)
    # prefer the side closest to the slot (short reach), then the one nearest the agent
    def cost(c: tuple[float, float]) -> float:
        return float(np.hypot(c[0] - sx, c[1] - sy)) * 2.0 + 0.2 * float(np.hypot(c[0] - near[0], c[1] - near[1]))

    return min(ok, key=cost)
