"""The world state of a scene at every frame: poses, object positions, holders, places.

:func:`build_timeline` turns a :class:`perception.sim.planner.Plan` into dense arrays
(one row per frame) and completes the event list with ``enter`` / ``exit`` events
derived from where each agent walks. Every array is indexed ``[frame, entity]``.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass

import numpy as np

from perception.sim.planner import Plan, SimEvent
from perception.sim.skeleton import body_points
from perception.sim.world import KINDS, World

log = logging.getLogger(__name__)

__all__ = ["Timeline", "build_timeline"]


@dataclass(frozen=True, slots=True)
class Timeline:
    """Ground-truth world state over ``T`` frames.

    Attributes
    ----------
    world : World
    body : (T, A, 20, 3) float32 body points (COCO-17, neck, pelvis, head), metres.
    agent_room : (T, A) int8 room index, -1 in the corridor (or a doorway).
    obj_pos : (T, O, 3) float32 bottom-centre of each object, metres.
    held_by : (T, O) int8 agent index holding the object, -1 if none.
    place_of : (T, O) int8 place index the object rests at, -1 while held.
    obj_room : (T, O) int8 room index of the object (its holder's room while held).
    events : tuple[SimEvent, ...] sorted by frame.
    attr_changes : tuple of (frame, obj, key, value): attribute values from that frame on.
    """

    world: World
    body: np.ndarray
    agent_room: np.ndarray
    obj_pos: np.ndarray
    held_by: np.ndarray
    place_of: np.ndarray
    obj_room: np.ndarray
    events: tuple[SimEvent, ...]
    attr_changes: tuple[tuple[int, int, str, str], ...]

    @property
    def n_frames(self) -> int:
        return int(self.body.shape[0])

    def attributes_at(self, obj: int, frame: int) -> dict[str, str]:
        """Attribute values of object ``obj`` at ``frame``."""
        attrs = dict(self.world.objects[obj].attributes)
        for f, o, k, v in self.attr_changes:
            if o == obj and f <= frame:
                attrs[k] = v
        return attrs


def natural_length(plan: Plan) -> int:
    """Frames until every agent has finished its last step."""
    return max((m.frame for m in plan.motions), default=1)


def build_timeline(plan: Plan, frames: int = 0) -> Timeline:
    """Dense per-frame state; ``frames`` pads (idle) or cuts the scene (0: natural length + 1 s)."""
    w = plan.world
    T = frames or natural_length(plan) + int(w.fps)
    A, _O = len(w.agents), len(w.objects)
    body = np.empty((T, A, 20, 3), dtype=np.float32)
    for a, (spec, m) in enumerate(zip(w.agents, plan.motions, strict=True)):
        body[:, a] = body_points(m.channels(T), spec.height)
    agent_room = w.room_of_points(body[:, :, 18, :2]) if A else np.zeros((T, 0), np.int8)
    obj_pos, held_by, place_of = _object_tracks(plan, body, T)
    place_room = np.array([w.room_index(p.room) for p in w.places], dtype=np.int8)
    obj_room = np.where(held_by >= 0,
                        np.take_along_axis(agent_room, np.clip(held_by, 0, None).astype(np.int64), axis=1),
                        place_room[np.clip(place_of, 0, None)]).astype(np.int8)
    events = [e for e in plan.events if e.frame < T] + _room_events(w, agent_room)
    events.sort(key=lambda e: (e.frame, _EVENT_ORDER.get(e.name, 9), e.args))
    changes = tuple(c for c in sorted(plan.attr_changes) if c[0] < T)
    return Timeline(world=w, body=body, agent_room=agent_room, obj_pos=obj_pos, held_by=held_by,
                    place_of=place_of, obj_room=obj_room, events=tuple(events), attr_changes=changes)


_EVENT_ORDER = {"exit": 0, "enter": 1, "reach": 2, "take": 3, "set": 4, "put": 5, "move": 5, "swap": 5}


def _object_tracks(plan: Plan, body: np.ndarray, T: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    w = plan.world
    n_obj = len(w.objects)
    obj_pos = np.zeros((T, n_obj, 3), dtype=np.float32)
    held_by = np.full((T, n_obj), -1, dtype=np.int8)
    place_of = np.full((T, n_obj), -1, dtype=np.int8)
    grasped = np.full((T, n_obj), -1, dtype=np.int64)  # frame of the grasp, while held
    for o in range(n_obj):
        h = KINDS[w.objects[o].kind][2]
        # state from frame 0: resting or held
        if o in plan.initial_held:
            state: tuple[int, int, tuple[float, float, float]] = (plan.initial_held[o], -1, (0.0, 0.0, 0.0))
        else:
            place, slot = plan.initial_place[o]
            state = (-1, place, slot)
        changes = sorted((hd for hd in plan.hands if hd.obj == o), key=lambda hd: hd.frame)
        starts = [0] + [hd.frame for hd in changes] + [T]
        states = [state] + [(hd.agent, hd.place, hd.slot) for hd in changes]
        for (agent, place, slot), f0, f1 in zip(states, starts[:-1], starts[1:], strict=True):
            f0, f1 = min(f0, T), min(f1, T)
            if f1 <= f0:
                continue
            if agent >= 0:
                held_by[f0:f1, o] = agent
                grasped[f0:f1, o] = f0
                obj_pos[f0:f1, o] = body[f0:f1, agent, 10] - np.array([0.0, 0.0, h / 2.0], np.float32)
            else:
                place_of[f0:f1, o] = place
                obj_pos[f0:f1, o] = slot
    _left_hands(w, body, held_by, grasped, obj_pos)
    return obj_pos, held_by, place_of


def _left_hands(w: World, body: np.ndarray, held_by: np.ndarray, grasped: np.ndarray, obj_pos: np.ndarray) -> None:
    """An agent holding several objects has the one grasped last in the right hand (the
    reaching arm) and the others in the left hand (left wrist, keypoint 9), in place.

    Until 2026-12-13 every held object was at the right wrist, so two look-alikes carried
    together were at one point and no tracker could tell which one was put down
    (fig4_noodle_same: h01 carries n01 and takes n00)."""
    heights = np.array([KINDS[o.kind][2] for o in w.objects], dtype=np.float32)
    cols = np.arange(held_by.shape[1])
    for a in range(body.shape[1]):
        mine = held_by == a
        several = mine.sum(axis=1) >= 2
        if not several.any():
            continue
        latest = np.where(mine, grasped, -1).argmax(axis=1)
        left = mine & several[:, None] & (cols[None, :] != latest[:, None])
        f, o = np.nonzero(left)
        obj_pos[f, o] = body[f, a, 9]
        obj_pos[f, o, 2] -= heights[o] / 2.0


def _room_events(w: World, agent_room: np.ndarray) -> list[SimEvent]:
    """enter/exit events from changes of each agent's room (the doorway counts as leaving)."""
    out = []
    for a in range(agent_room.shape[1]):
        r = agent_room[:, a].astype(np.int16)
        changed = np.flatnonzero(r[1:] != r[:-1]) + 1
        for f in changed:
            before, after = int(r[f - 1]), int(r[f])
            if before >= 0:
                out.append(SimEvent(int(f), "exit", (w.agents[a].name, w.rooms[before].name)))
            if after >= 0:
                out.append(SimEvent(int(f), "enter", (w.agents[a].name, w.rooms[after].name)))
    return out
