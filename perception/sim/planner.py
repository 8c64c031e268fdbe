"""Turn a :class:`Script` into timed motion, object hand-offs and symbolic events.

Steps run in file order for object state (where each object is when a step is
planned) while each agent keeps its own clock, so agents act at the same time. A
step that needs an object another agent releases later waits for it; a put takes
the slot nearest the agent that stays free from the release on.

Events use the project's vocabulary (DESIGN.md): ``take``, ``put``, ``set``, ``reach``
come from here; ``enter`` and ``exit`` are derived from the walked trajectories in
:mod:`perception.sim.timeline`. Every grasp is a ``take`` and every release a ``put``, at
the frame the object changes hands, so witnesses are the people who can see the change:
a ``move`` step is ``take`` then ``put``, a ``swap`` step ``take(a)``, then ``put(a)`` and
``take(b)`` at the exchange, then ``put(b)``, and ``set`` is ``take``, ``set``, ``put``
(until 2026-12-13 these three were one event at the end of the action, so a person who
watched the pick-up and left kept believing the object was at its origin).
"""

from __future__ import annotations

import logging
from dataclasses import dataclass, field

import numpy as np

from kb.errors import ScenarioError
from perception.sim.motion import REACH_UP, AgentMotion
from perception.sim.navigation import offstage_point, route, stand_point
from perception.sim.script import Script, Step
from perception.sim.world import KINDS, World

log = logging.getLogger(__name__)

__all__ = ["Hand", "Plan", "SimEvent", "plan_script"]

IDLE = 8  # frames of pause between two steps of one agent


@dataclass(frozen=True, slots=True)
class SimEvent:
    """A symbolic event: ``name(args)`` at ``frame`` (0-based)."""

    frame: int
    name: str
    args: tuple[str, ...]

    @property
    def term(self) -> str:
        return f"{self.name}({','.join(self.args)})"


@dataclass(frozen=True, slots=True)
class Hand:
    """An object changes hands: grasped by agent (``agent >= 0``) or released at a slot."""

    frame: int
    obj: int
    agent: int  # -1 for a release
    place: int  # -1 for a grasp
    slot: tuple[float, float, float]


@dataclass(slots=True)
class Plan:
    """Everything the planner produced, consumed by :func:`perception.sim.timeline.build_timeline`."""

    world: World
    motions: list[AgentMotion]
    hands: list[Hand] = field(default_factory=list)
    events: list[SimEvent] = field(default_factory=list)
    attr_changes: list[tuple[int, int, str, str]] = field(default_factory=list)  # frame, obj, key, value
    initial_place: dict[int, tuple[int, tuple[float, float, float]]] = field(default_factory=dict)
    initial_held: dict[int, int] = field(default_factory=dict)


class _Planner:
    def __init__(self, world: World, script: Script) -> None:
        self.w = world
        self.s = script
        self.loc: dict[int, tuple[str, int, tuple[float, float, float]]] = {}  # obj -> (kind, idx, slot)
        self.free_from: dict[int, int] = {}
        self.slot_busy: dict[tuple[int, tuple[float, float, float]], int] = {}  # -> busy-from frame
        self.slot_freed: dict[tuple[int, tuple[float, float, float]], int] = {}  # -> freed at frame
        self.room: list[str | None] = []
        self.plan = Plan(world=world, motions=[])
        self.step_i = -1

    # -- initial state -------------------------------------------------------------
    def setup(self) -> None:
        init_room = {n: (r, xy) for n, r, xy in self.s.initial_agents}
        for i, a in enumerate(self.w.agents):
            r, xy = init_room.get(a.name, ("outside", None))
            if r == "outside":
                self.room.append(None)
                self.plan.motions.append(AgentMotion(offstage_point(self.w, self.w.rooms[i % len(self.w.rooms)].name)))
                continue
            room = self.w.room(r)
            home = xy or (room.x0 + 1.9 + 0.6 * i, 3.0)
            self.room.append(r)
            self.plan.motions.append(AgentMotion(home, heading=-np.pi / 2))
        by_place: dict[str, list[int]] = {}
        for oname, pname in self.s.initial_at:
            by_place.setdefault(pname, []).append(self.w.object_index(oname))
        for pname, objs in sorted(by_place.items()):
            place = self.w.place(pname)
            slots = place.slots()
            if len(objs) > len(slots):
                msg = f"script {self.s.name}: initial.at puts {len(objs)} objects on {pname}; it has {len(slots)} slots"
                raise ScenarioError(msg)
            pick = np.round(np.linspace(0, len(slots) - 1, len(objs))).astype(int)
            for o, k in zip(objs, pick, strict=True):
                self._rest(o, self.w.place_index(pname), tuple(map(float, slots[k])), 0)
                self.plan.initial_place[o] = self.loc[o][1], self.loc[o][2]
        for oname, aname in self.s.initial_held:
            o, a = self.w.object_index(oname), self.w.agent_index(aname)
            self.loc[o] = ("held", a, (0.0, 0.0, 0.0))
            self.plan.initial_held[o] = a
            self.plan.motions[a].carrying = True
        for o in range(len(self.w.objects)):
            if o not in self.loc:
                msg = f"script {self.s.name}: object {self.w.objects[o].name} has no initial place or holder"
                raise ScenarioError(msg)

    def _rest(self, o: int, place: int, slot: tuple[float, float, float], frame: int) -> None:
        self.loc[o] = ("at", place, slot)
        self.free_from[o] = frame + 1
        self.slot_busy[(place, slot)] = frame

    # -- helpers ---------------------------------------------------------------------
    def _where(self, step: Step, where: str) -> str:
        return f"script {self.s.name}: steps[{self.step_i}] ({step.agent} {step.do}): {where}"

    def _object_at(self, step: Step, name: str) -> tuple[int, int, tuple[float, float, float]]:
        o = self.w.object_index(name)
        kind, idx, slot = self.loc[o]
        if kind != "at":
            holder = self.w.agents[idx].name
            raise ScenarioError(self._where(step, f"{name} is held by {holder}, expected it at a place"))
        return o, idx, slot

    def _go_to_slot(self, a: int, step: Step, place: int, slot: tuple[float, float, float]) -> None:
        p = self.w.places[place]
        m = self.plan.motions[a]
        if self.room[a] is None:
            raise ScenarioError(self._where(step, f"{self.w.agents[a].name} is outside; add an 'enter' step first"))
        stand = stand_point(self.w, p, np.asarray(slot), m.xy)
        m.walk(route(self.w, self.room[a], m.xy, p.room, stand))
        self.room[a] = p.room

    def _hand_target(self, o: int, slot: tuple[float, float, float]) -> np.ndarray:
        h = KINDS[self.w.objects[o].kind][2]
        return np.array([slot[0], slot[1], slot[2] + h / 2.0])

    def _wait_for(self, a: int, o: int, extra: int) -> None:
        """Delay agent a so that its next grasp (``extra`` frames ahead) follows o's release."""
        m = self.plan.motions[a]
        need = self.free_from.get(o, 0) - (m.frame + extra)
        if need > 0:
            m.stand(need)

    def _grasp(self, a: int, o: int, step: Step, event: str | None) -> tuple[int, int]:
        _, place, slot = self._object_at(step, self.w.objects[o].name)
        m = self.plan.motions[a]
        p = self.w.places[place]
        stand = stand_point(self.w, p, np.asarray(slot), m.xy)
        walk = m.walk_frames(route(self.w, self.room[a], m.xy, p.room, stand)) if self.room[a] else 0
        self._wait_for(a, o, walk + REACH_UP - 1)
        self._go_to_slot(a, step, place, slot)
        start, peak = m.reach(self._hand_target(o, slot), carry_after=True)
        self.plan.events.append(SimEvent(start, "reach", (self.w.agents[a].name, self.w.objects[o].name)))
        self.plan.hands.append(Hand(peak, o, a, -1, slot))
        self.slot_busy.pop((place, slot), None)
        self.slot_freed[(place, slot)] = peak
        self.loc[o] = ("held", a, slot)
        if event:
            self.plan.events.append(SimEvent(peak, event, (self.w.agents[a].name, self.w.objects[o].name)))
        return start, peak

    def _free_slot(self, a: int, place: int, frame: int) -> tuple[float, float, float]:
        m = self.plan.motions[a]
        best, best_d = None, np.inf
        for s in self.w.places[place].slots():
            key = (place, tuple(map(float, s)))
            if key in self.slot_busy or self.slot_freed.get(key, 0) > frame:
                continue
            d = float(np.hypot(s[0] - m.xy[0], s[1] - m.xy[1]))
            if d < best_d:
                best, best_d = key[1], d
        if best is None:
            msg = f"script {self.s.name}: place {self.w.places[place].name} is full at frame {frame}"
            raise ScenarioError(msg)
        return best  # type: ignore[return-value]

    def _release(self, a: int, o: int, place: int, slot: tuple[float, float, float] | None,
                 step: Step, event: str | None) -> int:
        m = self.plan.motions[a]
        if slot is None:
            slot = self._free_slot(a, place, m.frame)
        self.slot_busy[(place, slot)] = m.frame
        self._go_to_slot(a, step, place, slot)
        _, peak = m.reach(self._hand_target(o, slot), carry_after=False)
        self.plan.hands.append(Hand(peak, o, -1, place, slot))
        self._rest(o, place, slot, peak)
        if event:
            self.plan.events.append(SimEvent(peak, event, (self.w.agents[a].name, self.w.objects[o].name,
                                                           self.w.places[place].name)))
        return peak

    def _holding(self, a: int, step: Step, name: str) -> int:
        o = self.w.object_index(name)
        if self.loc[o][0] != "held" or self.loc[o][1] != a:
            raise ScenarioError(self._where(step, f"{self.w.agents[a].name} does not hold {name}"))
        return o

    # -- steps ---------------------------------------------------------------------
    def run(self) -> Plan:
        self.setup()
        for i, step in enumerate(self.s.steps):
            self.step_i = i
            try:
                a = self.w.agent_index(step.agent)
                m = self.plan.motions[a]
                if step.at > m.frame:
                    m.stand(step.at - m.frame)
                getattr(self, "_do_" + step.do)(a, step)
                m.stand(IDLE)
            except ScenarioError as err:
                text = str(err)
                if not text.startswith(f"script {self.s.name}:"):
                    text = f"script {self.s.name}: steps[{i}] ({step.agent} {step.do}): {text}"
                raise ScenarioError(text) from err
        return self.plan

    def _do_enter(self, a: int, step: Step) -> None:
        if self.room[a] is not None:
            raise ScenarioError(self._where(step, f"agent is already in {self.room[a]}"))
        m = self.plan.motions[a]
        room = self.w.room(step.room)
        m.xy = offstage_point(self.w, room.name)
        m.walk(route(self.w, None, m.xy, room.name, step.xy or (room.x0 + 1.9 + 0.6 * a, 3.0)))
        self.room[a] = room.name

    def _do_exit(self, a: int, step: Step) -> None:
        if self.room[a] is None:
            raise ScenarioError(self._where(step, "agent is already outside"))
        m = self.plan.motions[a]
        m.walk(route(self.w, self.room[a], m.xy, None, None))
        self.room[a] = None

    def _do_goto(self, a: int, step: Step) -> None:
        m = self.plan.motions[a]
        room = self.w.room(step.room)
        m.walk(route(self.w, self.room[a], m.xy, room.name, step.xy or (room.x0 + 1.9 + 0.6 * a, 3.0)))
        self.room[a] = room.name

    def _do_take(self, a: int, step: Step) -> None:
        self._grasp(a, self.w.object_index(step.object), step, "take")

    def _do_put(self, a: int, step: Step) -> None:
        o = self._holding(a, step, step.object)
        self._release(a, o, self.w.place_index(step.place), None, step, "put")

    def _do_move(self, a: int, step: Step) -> None:
        # emitted as the physical changes a watcher sees: take at the grasp, put at the release
        o = self.w.object_index(step.object)
        self._grasp(a, o, step, "take")
        self._release(a, o, self.w.place_index(step.place), None, step, "put")

    def _do_swap(self, a: int, step: Step) -> None:
        n1, n2 = step.objects
        o1, o2 = self.w.object_index(n1), self.w.object_index(n2)
        _, p1, s1 = self._object_at(step, n1)
        _, p2, s2 = self._object_at(step, n2)
        self._grasp(a, o1, step, "take")
        # exchange at o2's slot: o1 is released where o2 is grasped, in the same frame
        self._wait_for(a, o2, 0)
        self._go_to_slot(a, step, p2, s2)
        m = self.plan.motions[a]
        _, peak = m.reach(self._hand_target(o2, s2), carry_after=True)
        self.plan.hands.append(Hand(peak, o2, a, -1, s2))
        self.plan.hands.append(Hand(peak, o1, -1, p2, s2))
        self._rest(o1, p2, s2, peak)
        self.loc[o2] = ("held", a, s2)
        actor = self.w.agents[a].name
        self.plan.events.append(SimEvent(peak, "put", (actor, n1, self.w.places[p2].name)))
        self.plan.events.append(SimEvent(peak, "take", (actor, n2)))
        end = self._release(a, o2, p1, s1, step, "put")
        self.free_from[o1] = max(self.free_from[o1], end + 1)  # nobody takes o1 before the swap is done

    def _do_empty(self, a: int, step: Step) -> None:
        self._set(a, step, "content", "empty")

    def _do_set(self, a: int, step: Step) -> None:
        self._set(a, step, step.key, step.value)

    def _set(self, a: int, step: Step, key: str, value: str) -> None:
        o, place, slot = self._object_at(step, step.object)
        self._grasp(a, o, step, "take")
        m = self.plan.motions[a]
        m.stand(45)  # pour out / handle the object
        peak = self._release(a, o, place, slot, step, "put")  # set sorts before put (timeline)
        self.plan.attr_changes.append((peak, o, key, value))
        self.plan.events.append(SimEvent(peak, "set", (self.w.agents[a].name, step.object, key, value)))

    def _do_reach(self, a: int, step: Step) -> None:
        o, place, slot = self._object_at(step, step.object)
        self._go_to_slot(a, step, place, slot)
        m = self.plan.motions[a]
        start, _ = m.reach(self._hand_target(o, slot), hold=max(step.frames, 1) if step.frames else 20)
        self.plan.events.append(SimEvent(start, "reach", (self.w.agents[a].name, step.object)))

    def _do_wait(self, a: int, step: Step) -> None:
        self.plan.motions[a].stand(step.frames)


def plan_script(world: World, script: Script) -> Plan:
    """Plan a script in a world whose cast already matches the script (see ``scene``)."""
    return _Planner(world, script).run()
