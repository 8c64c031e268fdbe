"""Seeded random scene scripts for the multi-view subset (12-16 cups, three people).

:func:`random_script` draws a cast of cups (several visually identical pairs), an
initial layout over both rooms and a sequence of actions (put down, pick up, move
within a room, carry to another room, swap, enter, exit, wait, reach), tracking the
symbolic state in file order so every step is valid. Only a random 40-65 % of the
cups are ever handled; the rest stay where they start (the paper's "0 interactions"). The scene is then simulated,
and redrawn (with a derived seed) until at least one person ends with a false belief
about some object, as every scene of the paper's dataset contains a false-belief test.
"""

from __future__ import annotations

import logging

import numpy as np

from kb.errors import ScenarioError
from perception.sim.beliefs import compute_beliefs, true_token
from perception.sim.layout import default_world
from perception.sim.planner import plan_script
from perception.sim.scene import cast_world, simulate
from perception.sim.script import Script, Step
from perception.sim.timeline import natural_length
from perception.sim.world import COLOURS, MATERIALS, ObjectSpec, World

log = logging.getLogger(__name__)

__all__ = ["false_beliefs", "random_script"]

_SURFACES = ("table", "shelf", "counter", "basket")
#: Scenes shorter than this (frames) may come without a false belief (logged).
SHORT_SCENE = 1200


def _cups(rng: np.random.Generator) -> tuple[ObjectSpec, ...]:
    n = int(rng.integers(12, 17))
    classes = [(c, m) for c in COLOURS for m in MATERIALS]
    order = [classes[i] for i in rng.permutation(len(classes))]
    pairs = int(rng.integers(2, 5))
    chosen = [x for x in order[:pairs] for _ in range(2)] + order[pairs:]
    chosen = chosen[:n]
    while len(chosen) < n:  # more cups than classes: repeat from the start
        chosen.append(order[len(chosen) % len(order)])
    chosen = [chosen[i] for i in rng.permutation(n)]
    return tuple(ObjectSpec(f"c{i:02d}", "cup", (("colour", c), ("material", m))) for i, (c, m) in enumerate(chosen))


class _Gen:
    def __init__(self, world: World, rng: np.random.Generator) -> None:
        self.w, self.rng = world, rng
        self.places = [p for p in world.places if p.name.rstrip("0123456789") in _SURFACES]
        self.cap = {p.name: max(1, len(p.slots()) - 1) for p in self.places}
        self.at: dict[str, str] = {}
        self.held: dict[str, str] = {}
        self.room: dict[str, str | None] = {}
        self.steps: list[Step] = []
        # only some cups are handled; the others stay put all scene (0 interactions)
        names = [o.name for o in world.objects]
        k = max(4, round(len(names) * rng.uniform(0.4, 0.65)))
        self.active = {names[i] for i in rng.permutation(len(names))[:k]}

    def count(self, place: str) -> int:
        return sum(1 for p in self.at.values() if p == place)

    def free_place(self, room: str | None) -> str | None:
        cands = [p.name for p in self.places if (room is None or p.room == room) and self.count(p.name) < self.cap[p.name]]
        return str(self.rng.choice(cands)) if cands else None

    def objects_in(self, room: str) -> list[str]:
        return sorted(o for o, p in self.at.items() if self.w.place(p).room == room and o in self.active)

    def step(self, agent: str) -> None:
        """Append one valid step for ``agent`` given the state so far."""
        r, rng = self.room[agent], self.rng
        mine = [o for o, a in self.held.items() if a == agent]
        if r is None:
            room = str(rng.choice([x.name for x in self.w.rooms]))
            self.steps.append(Step(agent, "enter", room=room))
            self.room[agent] = room
            return
        other = next(x.name for x in self.w.rooms if x.name != r)
        if mine:
            self._step_holding(agent, r, other, mine[0])
        else:
            self._step_free(agent, r, other)

    def _step_holding(self, agent: str, r: str, other: str, obj: str) -> None:
        """Carry to the other room (35 %) or put down in this one."""
        if self.rng.random() < 0.35:
            self.steps.append(Step(agent, "goto", room=other))
            self.room[agent] = other
            return
        place = self.free_place(r)
        if place is None:
            self.steps.append(Step(agent, "wait", frames=30))
            return
        self.steps.append(Step(agent, "put", object=obj, place=place))
        self.at[obj] = place
        del self.held[obj]

    def _step_free(self, agent: str, r: str, other: str) -> None:
        """Move, take, swap, exit, change rooms or wait."""
        rng = self.rng
        here = self.objects_in(r)
        u = rng.random()
        if u < 0.3 and here:
            o = str(rng.choice(here))
            place = self.free_place(r)
            if place is not None and place != self.at[o]:
                self.steps.append(Step(agent, "move", object=o, place=place))
                self.at[o] = place
                return
        if u < 0.55 and here:
            o = str(rng.choice(here))
            self.steps.append(Step(agent, "take", object=o))
            del self.at[o]
            self.held[o] = agent
            return
        if u < 0.65 and len(here) >= 2:
            a, b = (str(x) for x in rng.choice(here, 2, replace=False))
            self.steps.append(Step(agent, "swap", objects=(a, b)))
            self.at[a], self.at[b] = self.at[b], self.at[a]
            return
        if u < 0.8:
            self.steps.append(Step(agent, "exit"))
            self.room[agent] = None
            return
        if u < 0.9:
            self.steps.append(Step(agent, "goto", room=other))
            self.room[agent] = other
            return
        self.steps.append(Step(agent, "wait", frames=int(rng.integers(30, 150))))


def _draw(world: World, seed: int, frames: int, name: str) -> Script:
    rng = np.random.default_rng(seed)
    cups = _cups(rng)
    g = _Gen(world.with_cast(cups, world.agents), rng)
    for o in cups:
        place = g.free_place(None)
        if place is None:
            msg = f"random_script: no room for {len(cups)} cups"
            raise ScenarioError(msg)
        g.at[o.name] = place
    initial_at = dict(g.at)
    init_agents = []
    for a in world.agents:
        r = [None, *(x.name for x in world.rooms)][int(rng.integers(0, 1 + len(world.rooms)))]
        g.room[a.name] = r
        if r is not None:
            init_agents.append((a.name, r, None))
    n_steps = max(6, int(2 * frames / 110))
    for _ in range(n_steps):
        g.step(str(rng.choice([a.name for a in world.agents])))

    def make(k: int) -> Script:
        return Script(name=name, objects=cups, agents=tuple(a.name for a in world.agents),
                      initial_at=tuple(sorted(initial_at.items())), initial_held=(),
                      initial_agents=tuple(init_agents), steps=tuple(g.steps[:k]), frames=frames,
                      description=f"random scene, seed {seed}")

    return make(_fitting_prefix(world, make, len(g.steps), frames))


def _fitting_prefix(world: World, make, n: int, frames: int) -> int:  # type: ignore[no-untyped-def]
    """The most steps whose plan ends before ``frames`` (no action is cut mid-way)."""
    def fits(k: int) -> bool:
        script = make(k)
        return natural_length(plan_script(cast_world(world, script), script)) < frames

    lo, hi = 0, n
    if fits(n):
        return n
    while lo < hi - 1:  # fits(lo) holds, fits(hi) does not
        mid = (lo + hi) // 2
        if fits(mid):
            lo = mid
        else:
            hi = mid
    return lo


def false_beliefs(script: Script, world: World | None = None) -> list[tuple[str, str]]:
    """(agent, object) pairs whose final belief is a definite, wrong location."""
    tl = simulate(script, world)
    b = compute_beliefs(tl)
    f = tl.n_frames - 1
    out = []
    for a in tl.world.agents:
        for o, spec in enumerate(tl.world.objects):
            tok = b.location(a.name, spec.name, f)
            if tok is not None and tok != true_token(tl, o, f):
                out.append((a.name, spec.name))
    return out


def random_script(seed: int, frames: int = 2272, world: World | None = None, name: str = "",
                  tries: int = 20) -> Script:
    """A valid random script of ``frames`` frames with at least one false belief at the end."""
    w = world or default_world()
    valid = None
    for k in range(tries):
        sub = int(np.random.default_rng([seed, k]).integers(0, 2**31 - 1))
        script = _draw(w, sub, frames, name or f"random_{seed}")
        try:
            if false_beliefs(script, w):
                return script
            valid = valid or script
        except ScenarioError as err:
            log.debug("random_script seed %d try %d rejected: %s", seed, k, err)
    if valid is not None and frames < SHORT_SCENE:
        log.warning("random_script: %d frames are too few for a false belief (seed %d); scene has none",
                    frames, seed)
        return valid
    msg = f"random_script: no valid scene with a false belief for seed {seed} in {tries} tries"
    raise ScenarioError(msg)
