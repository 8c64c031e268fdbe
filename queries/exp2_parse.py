"""Parses of a simulated scene for Experiment 2: from the detections (fusion) or from truth.

A :class:`Parse` is what the box queries read: per-frame joint tracks (objects with
position and holder, agents with floor position), the objects' voted appearance, and the
:class:`kb.events.Extraction` of the scene. :func:`parse_from_fusion` is the system
(detections -> :class:`kb.fusion.JointFusion` -> held-by runs -> events);
:func:`parse_from_truth` builds the same structure from ground-truth tracks, an *upper
bound* used only when labelled as such. The ``truth`` columns of the detection tables are
never read by :func:`parse_from_fusion`.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass, field, replace

import numpy as np

from kb.events import Extraction, ParsedScene, extract_events, vote_attributes
from kb.fusion import FusionConfig, JointFusion, Place, state_runs
from kb.fusion.states import StateRun
from kb.graph import intervals
from kb.model import PlaceSpec
from perception.sim.tables import LABELS
from perception.sim.world import COLOURS, MATERIALS
from queries.exp2_state import content_readings

log = logging.getLogger(__name__)

__all__ = ["Parse", "parse_from_fusion", "parse_from_truth", "places_of"]

PELVIS = 18
#: Held runs shorter than this that end at their starting place are dropped (fusion only:
#: a person passing a table, the fusion's phantom take and put back). 90 frames was tried
#: on the development scenes of dataset seed 0 and did not help, so it was off (0); with
#: exits at the last sighting (``AGENT_GAP_FROM_START``) a person leaving while the fusion
#: had a passer-by "hold" the cups was told they were held (single-view fig3_twin_cups, dev
#: seeds 1 and 3: false belief 0.94 -> 0.44 and 0.56 -> 0.06), and 30 frames restores it
#: (0.94, 0.56); a real take and put back on one place lasts longer (emptying a milk box
#: holds it for 45+ frames).
NOOP_FRAMES = 30
#: Re-identify people by appearance before extracting events (see queries/exp2_reid.py).
REID = True
#: Unseen put-downs: an ``at`` run right after a ``held`` run with fewer than
#: ``UNSEEN_DETECTIONS`` detections of the object in its first ``UNSEEN_FRAMES`` frames (put
#: into a basket or box, out of the cameras' sight) rests on the place nearest where it was
#: last held (its mean position over the last ``HAND_FRAMES`` held frames), if that place is
#: within ``PUT_REACH`` metres (horizontal distance to its region); the fusion's own resting
#: position of an unseen object is a guess (docs/experiment2.md).
UNSEEN_FRAMES = 60
#: ... and so do the ``at`` runs that follow it starting within ``UNSEEN_FRAMES`` (the
#: fusion often has a frame "unknown" before resting the unseen object on a surface).
FOLLOW_AT = True
UNSEEN_DETECTIONS = 3
HAND_FRAMES = 10
PUT_REACH = 0.35
#: Unseen while held: a ``held`` run whose object goes undetected for its last
#: ``UNSEEN_FRAMES`` frames or more, while its holder is detected on at least
#: ``HOLDER_SEEN`` of them, was put down where it was last seen (nearest place within
#: ``PUT_REACH``). An object seen again in the same hands was carried (hidden by the body).
HOLDER_SEEN = 0.5
#: A held object unseen for ``UNSEEN_FRAMES`` or more and seen again beside the floor
#: container (see ``FLOOR_Z``) nearest where it vanished was put into it and taken out
#: again (whether or not the holder was seen meanwhile), by the agent nearest it then
#: (within ``TAKER_REACH`` m; else the fusion's holder).
REFOUND = True
#: Where an object vanished / was seen again: median over this many sightings.
SIGHTINGS = 5
TAKER_REACH = 1.0
#: A held run right after an at run on a floor container, its object unseen for its first
#: ``UNSEEN_FRAMES`` frames: still inside until seen (the fusion rests it there for a frame
#: then keeps it held by the last holder).
STILL_INSIDE = True
#: A held object's last sighting is often at hand height beside a floor container, farther
#: than ``PUT_REACH`` from it: floor containers are accepted up to ``FLOOR_REACH`` m (set
#: on the development seeds' unseen gaps: objects really in a container were last seen
#: 0.14-0.51 m from it, objects carried or elsewhere 0.56 m or more, but one at 0.40 m).
FLOOR_REACH = 0.55
#: Unseen origins: an object first seen held, within ``PUT_REACH`` of a floor container
#: (a place lower than ``FLOOR_Z`` m: baskets and boxes, whose contents the cameras do not
#: see), was taken out of it: it rested there from frame 0.
FLOOR_Z = 0.1
BIRTH_FLICKER = 10
ORIGIN_REACH = 0.5  # metres from the mean of its first HAND_FRAMES held positions
#: End held runs where the holder's wrists leave the object (queries/exp2_hands.py).
HANDS = True
#: A person unseen for longer than the room gap left when last seen (see ``_agent_rooms``).
AGENT_GAP_FROM_START = True
#: Vote the detections' content readings per state run into ``set`` events (queries/exp2_state.py).
STATES = True
#: Appearance vocabulary of the voted attributes: detector label as ``kind``.
CLASSES = {"colour": COLOURS, "material": MATERIALS, "kind": LABELS}


@dataclass(frozen=True, slots=True)
class Parse:
    """Joint tracks of a scene plus its extracted events.

    ``frame, entity, position (R, 3) m, holder`` are object rows (holder 0 free, j+1 held by
    agent j); ``agent_frame, agent, agent_position (Q, 3) m`` agent rows; ``names[e]`` is
    entity e's object name (``""`` for entities left out); ``agent_names[j]`` likewise;
    ``assigned`` (P, 5) rows ``view, frame, kind (0 object, 1 agent), proposal, entity`` of
    the detections given to each entity (empty for the truth parse).
    """

    frame: np.ndarray
    entity: np.ndarray
    position: np.ndarray
    holder: np.ndarray
    agent_frame: np.ndarray
    agent: np.ndarray
    agent_position: np.ndarray
    names: tuple[str, ...]
    agent_names: tuple[str, ...]
    attrs: dict[str, dict[str, str]]
    extraction: Extraction
    source: str
    assigned: np.ndarray = field(default_factory=lambda: np.zeros((0, 5), dtype=np.int64))

    def objects_at(self, frame: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(entity (M,), position (M, 3), holder (M,)) of named objects live at ``frame``."""
        sel = self.frame == frame
        ent = self.entity[sel]
        keep = np.array([bool(self.names[e]) for e in ent], dtype=bool)
        return ent[keep], self.position[sel][keep], self.holder[sel][keep]

    def agents_at(self, frame: int) -> tuple[np.ndarray, np.ndarray]:
        sel = self.agent_frame == frame
        return self.agent[sel], self.agent_position[sel]


def places_of(world) -> tuple[list[Place], dict[str, PlaceSpec]]:  # type: ignore[no-untyped-def]
    """Resting regions and rule-base places (open = contents seen; pos in decimetres)."""
    regions = [Place(p.name, *p.region, p.z) for p in world.places]
    specs = {
        p.name: PlaceSpec(room=p.room, open=bool(p.visible_inside),
                          pos=(round(5 * (p.region[0] + p.region[2])), round(5 * (p.region[1] + p.region[3]))))
        for p in world.places
    }  # fmt: skip
    return regions, specs


def _rooms_of(world, xy: np.ndarray) -> np.ndarray:  # type: ignore[no-untyped-def]
    out = np.full(len(xy), -1, dtype=np.int64)
    for r, room in enumerate(world.rooms):
        out[room.contains(xy)] = r
    return out


def parse_from_truth(scene) -> Parse:  # type: ignore[no-untyped-def]
    """Ground-truth tracks as a parse (upper bound: perfect perception)."""
    tl, w = scene.timeline, scene.world
    T, O = tl.held_by.shape
    names = tuple(o.name for o in w.objects)
    agents = tuple(a.name for a in w.agents)
    attrs = {o.name: {"kind": o.kind, "colour": o.attr("colour"), "material": o.attr("material")}
             for o in w.objects}  # fmt: skip
    runs: list[StateRun] = []
    for o in range(O):
        samples = [(t, f"held:{agents[h]}" if h >= 0 else f"at:{w.places[p].name}")
                   for t, (h, p) in enumerate(zip(tl.held_by[:, o].tolist(), tl.place_of[:, o].tolist()))]
        for value, a, b in intervals(samples, T - 1):
            rel, _, val = value.partition(":")
            runs.append(StateRun(o, rel, val, a, b))
    _, specs = places_of(w)
    states = {o.name: {k: v for k, v in o.attributes if k not in ("colour", "material")} for o in w.objects}
    sets = tuple((e.frame, e.args[0], e.args[1], e.args[2], e.args[3]) for e in scene.events if e.name == "set")
    parsed = ParsedScene(scene.name, attrs, tuple(runs), agents, tl.agent_room.astype(np.int64),
                         tuple(r.name for r in w.rooms), specs, {k: v for k, v in states.items() if v}, sets)
    frame = np.repeat(np.arange(T), O)
    pelvis = tl.body[:, :, PELVIS].reshape(-1, 3).astype(np.float64)
    return Parse(
        frame=frame, entity=np.tile(np.arange(O), T), position=tl.obj_pos.reshape(-1, 3).astype(np.float64),
        holder=(tl.held_by.reshape(-1) + 1).astype(np.int64),
        agent_frame=np.repeat(np.arange(T), len(agents)), agent=np.tile(np.arange(len(agents)), T),
        agent_position=pelvis * np.array([1.0, 1.0, 0.0]), names=names, agent_names=agents,
        attrs=attrs, extraction=extract_events(parsed, min_frames=1), source="truth",
    )  # fmt: skip


def _vote(scene, assigned: np.ndarray, n_ent: int) -> dict[int, dict[str, str]]:  # type: ignore[no-untyped-def]
    """Voted appearance per entity from the detections assigned to it."""
    probs: dict[int, dict[str, list[np.ndarray]]] = {}
    for v, table in enumerate(scene.objects):
        rows = assigned[(assigned[:, 0] == v) & (assigned[:, 2] == 0)]
        if len(rows) == 0:
            continue
        start = np.searchsorted(table.frame, rows[:, 1])
        idx = start + rows[:, 3]
        label = np.eye(len(LABELS))[table.label[idx]]
        for key, arr in (("colour", table.colour[idx]), ("material", table.material[idx]), ("kind", label)):
            for e in np.unique(rows[:, 4]).tolist():
                probs.setdefault(e, {}).setdefault(key, []).append(arr[rows[:, 4] == e])
    return {e: vote_attributes({k: np.concatenate(p) for k, p in d.items()}, CLASSES)
            for e, d in probs.items() if e < n_ent}  # fmt: skip


def _region_distance(xy: np.ndarray, regions: list[Place]) -> np.ndarray:
    """(P,) horizontal distance (m) from point ``xy`` (2,) to each place's region (0 inside)."""
    box = np.array([[p.x0, p.y0, p.x1, p.y1] for p in regions], dtype=np.float64)
    dx = np.maximum(np.maximum(box[:, 0] - xy[0], xy[0] - box[:, 2]), 0.0)
    dy = np.maximum(np.maximum(box[:, 1] - xy[1], xy[1] - box[:, 3]), 0.0)
    return np.hypot(dx, dy)


def unseen_puts(runs: list[StateRun], res, regions: list[Place]) -> list[StateRun]:  # type: ignore[no-untyped-def]
    """``runs`` with the place of unseen put-downs taken from the last held positions
    (see ``UNSEEN_FRAMES``); other runs unchanged."""
    obj = res.assigned[res.assigned[:, 2] == 0]
    seen = {e: np.unique(obj[obj[:, 4] == e, 1]) for e in np.unique(obj[:, 4]).tolist()}
    out = list(runs)
    for i in range(1, len(out)):
        prev, cur = out[i - 1], out[i]
        if prev.entity != cur.entity or prev.relation != "held" or cur.relation != "at":
            continue
        frames = seen.get(cur.entity, np.zeros(0, dtype=np.int64))
        n_seen = int(np.count_nonzero((frames >= cur.start) & (frames < cur.start + UNSEEN_FRAMES)))
        if n_seen >= UNSEEN_DETECTIONS:
            continue
        rows = np.flatnonzero((res.entity == cur.entity) & (res.frame >= prev.end - HAND_FRAMES) & (res.frame < prev.end))
        if len(rows) == 0:
            continue
        place = _put_place(res.position[rows, :2].mean(axis=0), regions)
        if place is None:
            continue
        j = i  # the at runs that follow within the unseen window (after an "unknown" flicker) too
        while (j < len(out) and out[j].entity == cur.entity and out[j].relation == "at"
               and out[j].start < prev.end + UNSEEN_FRAMES and (j == i or FOLLOW_AT)
               and np.count_nonzero((frames >= out[j].start) & (frames < out[j].start + UNSEEN_FRAMES))
               < UNSEEN_DETECTIONS):
            if out[j].value != place:
                log.debug("entity %d: unseen put at frame %d on %s, not %s", cur.entity, out[j].start, place,
                          out[j].value)
                out[j] = replace(out[j], value=place)
            j += 1
    return out


def _nearest_place(xy: np.ndarray, regions: list[Place], reach: float = PUT_REACH) -> str | None:
    d = _region_distance(xy, regions)
    best = int(d.argmin())
    return regions[best].name if d[best] <= reach else None


def _put_place(xy: np.ndarray, regions: list[Place]) -> str | None:
    """Where an object last seen at ``xy`` was put unseen: the nearest place within
    ``PUT_REACH``, else the nearest floor container within ``FLOOR_REACH``."""
    floor = [p for p in regions if p.z < FLOOR_Z]
    near = _nearest_place(xy, regions)
    return near if near is not None or not floor else _nearest_place(xy, floor, FLOOR_REACH)


def _position(res, entity: int, frame: int) -> np.ndarray | None:  # type: ignore[no-untyped-def]
    row = np.flatnonzero((res.entity == entity) & (res.frame == frame))
    return res.position[row[0], :2] if len(row) else None


def _sighted(res, entity: int, frames: np.ndarray) -> np.ndarray | None:  # type: ignore[no-untyped-def]
    """Median floor position (2,) of ``entity`` over ``frames`` (a few sightings: one
    sighting's fused position can jump to another detection), None if none."""
    rows = np.flatnonzero((res.entity == entity) & np.isin(res.frame, frames))
    return np.median(res.position[rows, :2], axis=0) if len(rows) else None


def _taker(res, pos: np.ndarray, frame: int, default: str) -> str:  # type: ignore[no-untyped-def]
    """The joint agent nearest ``pos`` at ``frame`` (within ``TAKER_REACH`` m), else ``default``."""
    sel = np.flatnonzero(res.agent_frame == frame)
    if len(sel) == 0:
        return default
    d = np.linalg.norm(res.agent_position[sel, :2] - pos, axis=1)
    k = int(d.argmin())
    return f"agent{int(res.agent[sel[k]])}" if d[k] <= TAKER_REACH else default


def _split_held(run: StateRun, res, obj_frames: np.ndarray, holder_frames: np.ndarray,  # type: ignore[no-untyped-def]
                regions: list[Place]) -> list[StateRun]:
    """A held run cut where its object is unseen: put down (unseen to the end of the run
    while the holder is seen), or put into a floor container and taken out again (seen again
    beside the container it vanished at, ``REFOUND``; held after by the agent nearest then)."""
    seen = obj_frames[(obj_frames >= run.start) & (obj_frames < run.end)]
    if len(seen) == 0:
        return [run]
    floor = [p for p in regions if p.z < FLOOR_Z]
    out, cur, holder = [], run.start, run.value
    for a, b in zip(seen.tolist(), [*seen[1:].tolist(), run.end], strict=True):
        if b - a - 1 < UNSEEN_FRAMES:
            continue
        last = _sighted(res, run.entity, obj_frames[obj_frames <= a][-SIGHTINGS:])
        if last is None:
            continue
        nxt = obj_frames[obj_frames >= b][:SIGHTINGS]  # seen again at b (in this run or the next)?
        again = _sighted(res, run.entity, nxt) if len(nxt) and nxt[0] == b else None
        place = _nearest_place(last, floor, FLOOR_REACH) if REFOUND and floor and again is not None else None
        if place is not None and _nearest_place(again, floor, FLOOR_REACH) != place:
            place = None  # seen again elsewhere: carried (hidden by the body)
        if place is None and b == run.end:  # put down unseen if the holder was seen meanwhile
            gap = np.count_nonzero((holder_frames > a) & (holder_frames < b))
            place = _put_place(last, regions) if gap >= HOLDER_SEEN * (b - a - 1) else None
        if place is None:
            continue
        out += [replace(run, value=holder, start=cur, end=a + 1), StateRun(run.entity, "at", place, a + 1, b)]
        if b != run.end and again is not None:
            holder = _taker(res, again, b, run.value)
        cur = b
    if cur < run.end:
        out.append(replace(run, value=holder, start=cur, end=run.end))
    return out


def unseen_holds(runs: list[StateRun], res, regions: list[Place]) -> list[StateRun]:  # type: ignore[no-untyped-def]
    """``runs`` with held runs split where the object was put down unseen (``HOLDER_SEEN``)."""
    obj = res.assigned[res.assigned[:, 2] == 0]
    ag = res.assigned[res.assigned[:, 2] == 1]
    out: list[StateRun] = []
    for r in runs:
        if r.relation != "held" or not r.value.startswith("agent"):
            out.append(r)
            continue
        obj_frames = np.unique(obj[obj[:, 4] == r.entity, 1])
        holder_frames = np.unique(ag[ag[:, 4] == int(r.value[5:]), 1])
        if STILL_INSIDE and out and out[-1].entity == r.entity:
            r = _still_inside(out, r, res, obj_frames, regions)
            if r.start >= r.end:
                continue
        out += _split_held(r, res, obj_frames, holder_frames, regions)
    return out


def _still_inside(out: list[StateRun], run: StateRun, res, obj_frames: np.ndarray,  # type: ignore[no-untyped-def]
                  regions: list[Place]) -> StateRun:
    """A held run right after an ``at`` run on a floor container whose object is not seen
    for its first ``UNSEEN_FRAMES`` frames or more: still in the container until it is seen
    (the ``at`` run in ``out`` is extended), then held by the agent nearest it; returns the
    held part (the run unchanged otherwise)."""
    prev = out[-1]
    floor = {p.name for p in regions if p.z < FLOOR_Z}
    seen = obj_frames[(obj_frames >= run.start) & (obj_frames < run.end)]
    first = int(seen[0]) if len(seen) else run.end
    if prev.relation != "at" or prev.value not in floor or first - run.start < UNSEEN_FRAMES:
        return run
    out[-1] = replace(prev, end=first)
    if first >= run.end:
        out[-1] = replace(prev, end=run.end)
        return replace(run, start=run.end)
    pos = _position(res, run.entity, first)
    return replace(run, start=first, value=_taker(res, pos, first, run.value) if pos is not None else run.value)


def unseen_origins(runs: list[StateRun], res, regions: list[Place]) -> list[StateRun]:  # type: ignore[no-untyped-def]
    """``runs`` with an ``at`` run on a floor container before objects born held next to one
    (held from their first frame, or after a flicker of under ``BIRTH_FLICKER`` frames: the
    fusion's first estimate of an object seen in a hand may land on a surface)."""
    floor = [p for p in regions if p.z < FLOOR_Z]
    out: list[StateRun] = []
    born = -1
    for i, r in enumerate(runs):
        if i == 0 or runs[i - 1].entity != r.entity:
            born = r.start
            held = next((h for h in runs[i:] if h.entity == r.entity and h.relation == "held"), None)
            if floor and born > 0 and held is not None and held.start - born < BIRTH_FLICKER:
                rows = np.flatnonzero((res.entity == r.entity) & (res.frame >= held.start)
                                      & (res.frame < held.start + HAND_FRAMES))
                place = _nearest_place(res.position[rows, :2].mean(axis=0), floor, ORIGIN_REACH) if len(rows) else None
                if place is not None:
                    out.append(StateRun(r.entity, "at", place, 0, born))
        out.append(r)
    return out


def _holders_from_runs(entity: np.ndarray, frame: np.ndarray, holder: np.ndarray, runs: list[StateRun]) -> np.ndarray:
    """(R,) holder column (0 free, j+1 held by agent j) rewritten from the corrected runs, so
    the answer step sees the same held/free states as the events."""
    out = holder.copy()
    for r in runs:
        sel = (entity == r.entity) & (frame >= r.start) & (frame < r.end)
        out[sel] = int(r.value[5:]) + 1 if r.relation == "held" else 0
    return out


def _agent_rooms(scene, res, n_ag: int, gap: int = 45) -> np.ndarray:  # type: ignore[no-untyped-def]
    """(T, A) room of each joint agent on frames it is detected in some view; unseen gaps of
    up to ``gap`` frames keep the previous room, longer ones count as out of every room
    from their first frame (the cameras cover the rooms, not the corridor: the person left
    when last seen; before, the exit came ``gap`` frames late, after people who stayed had
    seen the next events, ``AGENT_GAP_FROM_START``)."""
    T = scene.n_frames
    seen = np.zeros((T, n_ag), dtype=bool)
    rows = res.assigned[res.assigned[:, 2] == 1]
    seen[rows[:, 1], rows[:, 4]] = True
    room = np.full((T, n_ag), -1, dtype=np.int64)
    room[res.agent_frame, res.agent] = _rooms_of(scene.world, res.agent_position[:, :2])
    room[~seen] = -1
    for j in range(n_ag):
        idx = np.flatnonzero(seen[:, j])
        for a, b in zip(idx.tolist(), [*idx[1:].tolist(), T], strict=True):
            if b - a - 1 <= gap:
                room[a + 1 : b, j] = room[a, j]
            elif not AGENT_GAP_FROM_START:
                room[a + 1 : a + 1 + gap, j] = room[a, j]
    return room


def parse_from_fusion(scene, config: FusionConfig | None = None, reid: bool = REID) -> Parse:  # type: ignore[no-untyped-def]
    """The system: fuse the scene's detections, extract held-by runs and events.

    ``reid``: relabel the fusion's agents by person identity first
    (:func:`queries.exp2_reid.reidentify_agents`)."""
    from queries.fusion_sim import scene_batches, surfaces_of

    cfg = replace(config or FusionConfig(), surfaces=surfaces_of(scene.world))
    fusion = JointFusion(scene.world.cameras, cfg, 2)
    for t, (objects, agents) in enumerate(scene_batches(scene)):
        fusion.step_batch(t, objects, agents)
    res = fusion.result()
    if reid:
        from queries.exp2_reid import reidentify_agents

        res = reidentify_agents(res, scene.poses, scene.n_frames)
    n_ent = int(res.entity.max()) + 1 if len(res.entity) else 0
    votes = _vote(scene, res.assigned, n_ent)
    names = tuple(f"o{e}" if e in votes else "" for e in range(n_ent))
    n_ag = int(res.agent.max()) + 1 if len(res.agent) else 0
    confirmed_a = set(res.assigned[res.assigned[:, 2] == 1, 4].tolist())
    agent_names = tuple(f"agent{j}" if j in confirmed_a else "" for j in range(n_ag))
    regions, specs = places_of(scene.world)
    keep = np.array([bool(names[e]) for e in res.entity], dtype=bool)
    runs = unseen_holds(unseen_puts(state_runs(res, regions, scene.n_frames - 1), res, regions), res, regions)
    if HANDS:
        from queries.exp2_hands import hand_releases

        runs = hand_releases(runs, res, scene, regions, _nearest_place)
    runs = unseen_origins(runs, res, regions)
    runs = [r for r in runs if names[r.entity]]
    runs = [r for r in runs if r.relation == "at" or agent_names[int(r.value[5:])]]
    holder = _holders_from_runs(res.entity, res.frame, res.holder, runs)
    obj_names = tuple(n for n in names if n)
    index = {n: i for i, n in enumerate(obj_names)}
    runs = [replace(r, entity=index[names[r.entity]]) for r in runs]
    room = _agent_rooms(scene, res, n_ag)
    ag_keep = [j for j in range(n_ag) if agent_names[j]]
    readings = {names[e]: (rd,) for e, rd in content_readings(scene.objects, res.assigned).items()
                if e < n_ent and names[e]} if STATES else {}  # fmt: skip
    parsed = ParsedScene(scene.name, {f"o{e}": votes[e] for e in range(n_ent) if names[e]}, tuple(runs),
                         tuple(agent_names[j] for j in ag_keep), room[:, ag_keep],
                         tuple(r.name for r in scene.world.rooms), specs, readings=readings)  # fmt: skip
    log.info("%s: fusion %d objects, %d agents", scene.name, len(obj_names), len(ag_keep))
    return Parse(
        frame=res.frame[keep], entity=res.entity[keep], position=res.position[keep], holder=holder[keep],
        agent_frame=res.agent_frame, agent=res.agent, agent_position=res.agent_position,
        names=names, agent_names=agent_names, attrs={n: votes[int(n[1:])] for n in obj_names},
        extraction=extract_events(parsed, noop_frames=NOOP_FRAMES), source="fusion", assigned=res.assigned,
    )  # fmt: skip
