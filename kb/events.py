"""Event extraction: from the joint parse graph (or any tracks) to the rule base's scenario.

The joint parse graph is summarised as a :class:`ParsedScene`: runs of unchanged object
state (held by an agent / at a place, :class:`kb.fusion.states.StateRun`), each agent's room
per frame, and each object's appearance (majority vote of attribute probabilities,
:func:`vote_attributes`). :func:`extract_events` turns it into a :class:`kb.model.Scenario`
with one step per extracted event (``enter``, ``exit``, ``take``, ``put``, ``move``) and keeps
the frame of each step and a confidence per event (:class:`Extraction`), so the same belief
rules answer video and stories. Perceived mutable state (a milk box's ``content``,
:class:`StateReadings`) is voted per object state run; the first confident vote is the
object's initial ``val``, and a change of the voted state across a run in which someone
holds the object is that holder's ``set`` event (a change nobody handled is ignored). Witnessing is left to the rule base's default (co-presence in
the extracted rooms), which is what the simulator's ground truth uses too.
"""

from __future__ import annotations

import logging
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np

from kb.fusion.states import UNKNOWN, StateRun, merge_runs
from kb.model import Event, ObjectSpec, PlaceSpec, Scenario, Term

log = logging.getLogger(__name__)

__all__ = ["Extraction", "ParsedScene", "StateReadings", "extract_events", "room_runs", "vote_attributes"]

#: Order of events extracted at the same frame: rooms are entered first, left last.
_ORDER = {"enter": 0, "take": 1, "set": 2, "put": 3, "move": 4, "exit": 5}
#: A state run's vote counts with at least this many readings and this share for the winner.
STATE_MIN_READINGS = 5
STATE_SHARE = 0.6


@dataclass(frozen=True, slots=True)
class StateReadings:
    """Per-detection readings of one mutable state key of one object.

    ``frame`` (N,) int frames; ``prob`` (N, C) float class probabilities in ``classes``
    order (a row of zeros is no reading).
    """

    key: str
    classes: tuple[str, ...]
    frame: np.ndarray
    prob: np.ndarray


@dataclass(frozen=True, slots=True)
class ParsedScene:
    """What event extraction reads from a parse graph.

    Attributes
    ----------
    objects : dict[str, dict[str, str]]
        Object name -> appearance attributes (e.g. ``{"colour": "red", "material": "paper"}``).
    runs : tuple[StateRun, ...]
        Object state runs; ``entity`` indexes ``tuple(objects)``, ``value`` is an agent
        name (``held``) or a place name or ``"unknown"`` (``at``).
    agents : tuple[str, ...]
        Agent names, the columns of ``agent_room``.
    agent_room : numpy.ndarray
        (T, A) int room index into ``rooms`` per frame, -1 in no room (or unseen).
    rooms : tuple[str, ...]
    places : dict[str, PlaceSpec]
    states : dict[str, dict[str, str]]
        Initial mutable state of objects (e.g. ``{"b01": {"content": "full"}}``), if perceived.
    sets : tuple[tuple[int, str, str, str, str], ...]
        Perceived state changes ``(frame, agent, object, key, value)`` (``set`` events).
    readings : dict[str, tuple[StateReadings, ...]]
        Object name -> per-detection state readings, voted per state run (objects in
        ``states`` keep those instead).
    """

    name: str
    objects: dict[str, dict[str, str]]
    runs: tuple[StateRun, ...]
    agents: tuple[str, ...]
    agent_room: np.ndarray
    rooms: tuple[str, ...]
    places: dict[str, PlaceSpec]
    states: dict[str, dict[str, str]] = field(default_factory=dict)
    sets: tuple[tuple[int, str, str, str, str], ...] = ()
    readings: dict[str, tuple[StateReadings, ...]] = field(default_factory=dict)


@dataclass(frozen=True, slots=True)
class Extraction:
    """The scenario, the frame of each step (``frames[s]``) and each event's confidence."""

    scenario: Scenario
    frames: tuple[int, ...]
    confidence: tuple[float, ...]

    def step_at(self, frame: int) -> int:
        """The time point of the state at ``frame``: after every event at frames <= ``frame``."""
        return int(np.searchsorted(np.asarray(self.frames, dtype=np.int64), frame, side="right"))


def vote_attributes(probs: dict[str, np.ndarray], classes: dict[str, Sequence[str]]) -> dict[str, str]:
    """Majority vote over detections: per key, the class most often the arg-max.

    ``probs[key]`` is (N, C) attribute probabilities of the N detections of one entity.

    >>> vote_attributes({"colour": np.array([[0.9, 0.1], [0.2, 0.8], [0.7, 0.3]])},
    ...                 {"colour": ("red", "blue")})
    {'colour': 'red'}
    """
    out = {}
    for key, p in probs.items():
        if len(p) == 0:
            continue
        votes = np.bincount(np.asarray(p).argmax(axis=1), minlength=len(classes[key]))
        out[key] = str(classes[key][int(votes.argmax())])
    return out


def room_runs(rooms: np.ndarray, min_frames: int = 10) -> list[tuple[int, int, int]]:
    """(room, start, end) runs of a (T,) room sequence; runs shorter than ``min_frames`` are
    absorbed by the previous run (tracking flicker, doorway frames).

    >>> room_runs(np.array([0] * 20 + [-1] * 3 + [0] * 20 + [1] * 15))
    [(0, 0, 43), (1, 43, 58)]
    """
    edges = np.flatnonzero(np.diff(rooms)) + 1
    bounds = [0, *edges.tolist(), len(rooms)]
    runs: list[list[int]] = []
    for a, b in zip(bounds[:-1], bounds[1:], strict=True):
        r = int(rooms[a])
        if runs and (b - a < min_frames or runs[-1][0] == r):
            runs[-1][2] = b
        else:
            runs.append([r, a, b])
    merged: list[list[int]] = []
    for r in runs:
        if merged and merged[-1][0] == r[0]:
            merged[-1][2] = r[2]
        else:
            merged.append(r)
    return [(r, a, b) for r, a, b in merged]


def _agent_events(parsed: ParsedScene, min_frames: int) -> tuple[list[Term], list[tuple[int, Term, float]]]:
    init: list[Term] = []
    events: list[tuple[int, Term, float]] = []
    for j, agent in enumerate(parsed.agents):
        runs = room_runs(parsed.agent_room[:, j], min_frames)
        if not runs:
            init.append(Term("out", (agent,)))
            continue
        first = runs[0][0]
        init.append(Term("in", (agent, parsed.rooms[first])) if first >= 0 else Term("out", (agent,)))
        for (r0, a0, b0), (r1, a1, b1) in zip(runs[:-1], runs[1:], strict=True):
            conf = min(1.0, min(b0 - a0, b1 - a1) / 30.0)
            if r0 >= 0:  # a room switch: the exit one frame before the enter, as in the simulator
                at = a1 - 1 if r1 >= 0 and a1 - 1 > a0 else a1
                events.append((at, Term("exit", (agent, parsed.rooms[r0])), conf))
            if r1 >= 0:
                events.append((a1, Term("enter", (agent, parsed.rooms[r1])), conf))
    return init, events


def _smooth(runs: list[StateRun], min_frames: int, noop_frames: int, settle_frames: int = 0) -> list[StateRun]:
    """Merge equal neighbours, drop runs shorter than ``min_frames`` (all kept if all are
    short), merge again."""
    runs = merge_runs(runs)
    runs = merge_runs([r for r in runs if r.end - r.start >= min_frames] or runs)
    runs = merge_runs([_absorb(runs, i, noop_frames, "held", "at") for i in range(len(runs))])
    runs = merge_runs([_settle(runs, i, settle_frames) for i in range(len(runs))])
    return _one_holder(merge_runs([_absorb(runs, i, noop_frames, "at", "held") for i in range(len(runs))]))


def _one_holder(runs: list[StateRun]) -> list[StateRun]:
    """Consecutive held runs with different holders become one, held by the agent who held
    it longest: the vocabulary has no hand-over, so two holders in a row are a tracker's
    confusion of the hands (a hand-over left in would make the later ``put`` fail).

    >>> rs = [StateRun(0, "held", "a1", 0, 5), StateRun(0, "held", "a2", 5, 30), StateRun(0, "at", "t", 30, 40)]
    >>> [(r.value, r.start, r.end) for r in _one_holder(rs)]
    [('a2', 0, 30), ('t', 30, 40)]
    """
    out: list[StateRun] = []
    group: list[StateRun] = []
    for r in [*runs, None]:
        if r is not None and r.relation == "held" and group:
            group.append(r)
            continue
        if group:
            frames: dict[str, int] = {}
            for g in group:
                frames[g.value] = frames.get(g.value, 0) + g.end - g.start
            who = max(sorted(frames), key=lambda v: frames[v])
            out.append(StateRun(group[0].entity, "held", who, group[0].start, group[-1].end))
            group = []
        if r is not None:
            (group if r.relation == "held" else out).append(r)
    return out


def _absorb(runs: list[StateRun], i: int, noop_frames: int, inner: str, outer: str) -> StateRun:
    """A short ``inner`` run between two equal ``outer`` runs moved nothing: it joins them.

    ``inner="held", outer="at"``: a person passing by (the object never left the place).
    ``inner="at", outer="held"``: a put and take back by one holder (a tracker's flicker
    beside a surface).

    >>> rs = [StateRun(0, "held", "a", 0, 50), StateRun(0, "at", "t", 50, 62), StateRun(0, "held", "a", 62, 90)]
    >>> _absorb(rs, 1, 30, "at", "held")
    StateRun(entity=0, relation='held', value='a', start=50, end=62)
    """
    r = runs[i]
    if (r.relation != inner or noop_frames <= 0 or r.end - r.start >= noop_frames
            or not 0 < i < len(runs) - 1):
        return r
    before, after = runs[i - 1], runs[i + 1]
    if before.relation == after.relation == outer and before.value == after.value:
        return StateRun(r.entity, outer, before.value, r.start, r.end)
    return r


def _settle(runs: list[StateRun], i: int, settle_frames: int) -> StateRun:
    """A short ``at`` run right after a put, followed by an ``at`` run on another place with
    nobody holding the object between, is the object settling: it was put on the second
    place (a noodle put into the microwave on the counter is first placed "on the counter").

    >>> rs = [StateRun(0, "held", "a", 0, 50), StateRun(0, "at", "counter", 50, 90), StateRun(0, "at", "oven", 90, 200)]
    >>> _settle(rs, 1, 60)
    StateRun(entity=0, relation='at', value='oven', start=50, end=90)
    """
    r = runs[i]
    if (r.relation != "at" or settle_frames <= 0 or r.end - r.start >= settle_frames
            or not 0 < i < len(runs) - 1):
        return r
    before, after = runs[i - 1], runs[i + 1]
    if before.relation == "held" and after.relation == "at" and after.value != r.value:
        return StateRun(r.entity, "at", after.value, r.start, r.end)
    return r


def _run_vote(rd: StateReadings, run: StateRun) -> int:
    """Class index voted by the readings inside ``run`` (arg-max per reading), -1 with
    fewer than ``STATE_MIN_READINGS`` readings or a winner under ``STATE_SHARE``."""
    sel = (rd.frame >= run.start) & (rd.frame < run.end)
    p = np.asarray(rd.prob)[sel]
    p = p[p.any(axis=1)]
    if len(p) < STATE_MIN_READINGS:
        return -1
    votes = np.bincount(p.argmax(axis=1), minlength=len(rd.classes))
    best = int(votes.argmax())
    return best if votes[best] >= STATE_SHARE * len(p) else -1


def _state_events(o: str, runs: list[StateRun], readings: Sequence[StateReadings]) -> tuple[dict[str, str], list[tuple[int, Term, float]]]:
    """Initial state and ``set`` events of object ``o`` from its readings voted per run.

    A voted change from one run to a later one is a ``set`` by the holder of the last held
    run from the earlier run to the later one, both included: at its last frame (before the
    put), or at its first frame when the new value is voted on that held run itself; a
    change with no held run there is ignored (the state stays as voted before).
    """
    state: dict[str, str] = {}
    events: list[tuple[int, Term, float]] = []
    for rd in readings:
        known = [(i, v) for i, v in enumerate(_run_vote(rd, r) for r in runs) if v >= 0]
        if not known:
            continue
        last, cur = known[0]
        state[rd.key] = rd.classes[cur]
        for i, v in known[1:]:
            held = [k for k in range(last, i + 1) if runs[k].relation == "held"]
            if v != cur and not held:
                log.debug("%s: %s voted %s at frame %d with nobody holding it: ignored", o, rd.key,
                          rd.classes[v], runs[i].start)
                continue
            if v != cur:
                h = runs[held[-1]]
                at = h.start if held[-1] == i else max(h.start, h.end - 1)
                events.append((at, Term("set", (h.value, o, rd.key, rd.classes[v])), 1.0))
            last, cur = i, v
    return state, events


def _present_holders(parsed: ParsedScene, runs: list[StateRun]) -> list[StateRun]:
    """Held runs whose holder is not in the room of the place the object is put on: held by an
    agent who is there then (:func:`_nearest_actor`), if that agent was also in the room the
    object was taken from (or it was held from the start); the rule base would fail the put
    (a tracker's sticky holder: the person who held it first and has left)."""
    out = list(runs)
    last = len(parsed.agent_room) - 1
    for i in range(len(out) - 1):
        h, nxt = out[i], out[i + 1]
        if h.relation != "held" or nxt.relation != "at" or h.value not in parsed.agents:
            continue
        room = parsed.rooms.index(parsed.places[nxt.value].room)
        if parsed.agent_room[min(nxt.start, last), parsed.agents.index(h.value)] == room:
            continue
        who = _nearest_actor(parsed, nxt.value, min(nxt.start, last))
        if who is None:
            continue
        if i > 0 and out[i - 1].relation == "at":
            origin = parsed.rooms.index(parsed.places[out[i - 1].value].room)
            if parsed.agent_room[min(h.start, last), parsed.agents.index(who)] != origin:
                continue
        log.debug("%s put at frame %d by %s, not %s (not in the room)", h.entity, nxt.start, who, h.value)
        out[i] = StateRun(h.entity, "held", who, h.start, h.end)
    return out


def _object_events(parsed: ParsedScene, min_frames: int, noop_frames: int, present_holders: bool = False,
                   settle_frames: int = 0
                   ) -> tuple[list[Term], list[tuple[int, Term, float]], dict[str, dict[str, str]]]:
    names = tuple(parsed.objects)
    init: list[Term] = []
    events: list[tuple[int, Term, float]] = []
    perceived: dict[str, dict[str, str]] = {}
    by_obj: dict[int, list[StateRun]] = {}
    for r in parsed.runs:
        if r.relation == "at" and r.value == UNKNOWN:
            continue
        by_obj.setdefault(r.entity, []).append(r)
    for ent, runs in by_obj.items():
        o = names[ent]
        runs = _smooth(sorted(runs, key=lambda r: r.start), min_frames, noop_frames, settle_frames)
        if not runs:
            continue
        if present_holders:
            runs = _present_holders(parsed, runs)
        if o not in parsed.states and parsed.readings.get(o):
            state, s_events = _state_events(o, runs, parsed.readings[o])
            perceived[o] = state
            events += s_events
        first = runs[0]
        init.append(Term("held", (o, first.value)) if first.relation == "held" else Term("at", (o, first.value)))
        for prev, cur in zip(runs[:-1], runs[1:], strict=True):
            if (prev.relation, prev.value) == (cur.relation, cur.value):
                continue
            conf = min(1.0, min(prev.end - prev.start, cur.end - cur.start) / 30.0)
            if cur.relation == "held":
                if prev.relation == "held":
                    continue  # hand-over between agents: not in the vocabulary (see _one_holder)
                events.append((cur.start, Term("take", (cur.value, o)), conf))
            elif prev.relation == "held":
                events.append((cur.start, Term("put", (prev.value, o, cur.value)), conf))
            else:
                actor = _nearest_actor(parsed, cur.value, cur.start)
                if actor is not None:
                    events.append((cur.start, Term("move", (actor, o, cur.value)), 0.5 * conf))
    return init, events, perceived


def _nearest_actor(parsed: ParsedScene, place: str, frame: int) -> str | None:
    """Some agent in the place's room at ``frame`` (the first by name), None if nobody."""
    room = parsed.rooms.index(parsed.places[place].room)
    here = [a for j, a in enumerate(parsed.agents) if parsed.agent_room[frame, j] == room]
    return min(here) if here else None


def extract_events(parsed: ParsedScene, min_frames: int = 10, noop_frames: int = 0,
                   present_holders: bool = False, settle_frames: int = 0) -> Extraction:
    """The scenario of a parsed scene: one step per event, in frame order.

    Object state runs and room runs shorter than ``min_frames`` are treated as tracking
    flicker and merged into their neighbours before events are read off; with
    ``noop_frames``, a held run shorter than that which ends where it began (same place) is
    dropped too (a take and put back that moved nothing). State readings are voted on the
    smoothed runs (:func:`_state_events`). ``present_holders``: a put by a holder who is not
    in the place's room is given to someone who is (:func:`_present_holders`).
    ``settle_frames``: an ``at`` run shorter than that right after a put and before an
    ``at`` run on another place was a put on that place (:func:`_settle`).
    """
    a_init, a_events = _agent_events(parsed, min_frames)
    o_init, o_events, perceived = _object_events(parsed, min_frames, noop_frames, present_holders, settle_frames)
    states = {**{o: kv for o, kv in perceived.items() if kv}, **parsed.states}
    placed = {str(t.args[0]) for t in o_init}
    s_events = [(f, Term("set", (a, o, k, v)), 1.0) for f, a, o, k, v in parsed.sets if o in placed]
    o_init += [Term("val", (o, k, v)) for o, kv in states.items() if o in placed for k, v in kv.items()]
    rows = sorted(a_events + o_events + s_events, key=lambda e: (e[0], _ORDER[e[1].name], str(e[1])))
    events = tuple(Event(s, term, f"frame {f}") for s, (f, term, _) in enumerate(rows))
    objects = {o: ObjectSpec(appearance=dict(attrs), state=dict(states.get(o, {})))
               for o, attrs in parsed.objects.items() if o in placed}
    scenario = Scenario(
        name=parsed.name, agents=tuple(parsed.agents), rooms=tuple(parsed.rooms),
        places=dict(parsed.places), objects=objects, init=tuple(a_init + o_init), events=events,
        source="video",
    )  # fmt: skip
    log.info("%s: %d events from %d object runs", parsed.name, len(events), len(parsed.runs))
    return Extraction(scenario, tuple(f for f, _, _ in rows), tuple(c for _, _, c in rows))
