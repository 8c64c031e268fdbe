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
from queries.exp2_unseen import _nearest_place, unseen_holds, unseen_origins, unseen_puts

log = logging.getLogger(__name__)

__all__ = ["Parse", "parse_from_fusion", "parse_from_truth", "places_of", "unseen_holds", "unseen_origins", "unseen_puts"]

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
#: A put followed within this many frames by a "move" to another place that nobody held it
#: for was a put on that place (kb.events._settle; 0: off).
SETTLE_FRAMES = 60
#: Re-identify people by appearance before extracting events (see queries/exp2_reid.py).
REID = True
#: End held runs where the holder's wrists leave the object (queries/exp2_hands.py).
HANDS = True
#: A person unseen for longer than the room gap left when last seen (see ``_agent_rooms``).
AGENT_GAP_FROM_START = True
#: A put by a holder who is not in the place's room is by someone who is (kb.events).
PRESENT_HOLDERS = True
#: Vote the detections' content readings per state run into ``set`` events (queries/exp2_state.py).
STATES = True
#: Undo identity switches between a carried object and its resting look-alike
#: (queries/exp2_swaps.py).
SWITCHES = True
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


def _corrected_runs(scene, res, regions: list[Place]) -> list[StateRun]:  # type: ignore[no-untyped-def]
    """The fusion's state runs with the unseen put-downs (queries/exp2_unseen.py) and the
    wrists' releases (queries/exp2_hands.py) applied."""
    runs = unseen_holds(unseen_puts(state_runs(res, regions, scene.n_frames - 1), res, regions), res, regions)
    if HANDS:
        from queries.exp2_hands import hand_releases

        runs = hand_releases(runs, res, scene, regions, _nearest_place)
    return unseen_origins(runs, res, regions)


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
    regions, specs = places_of(scene.world)
    if SWITCHES:
        from queries.exp2_swaps import undo_switches

        looks = _vote(scene, res.assigned, n_ent)
        res = undo_switches(res, lambda r: _corrected_runs(scene, r, regions), scene.n_frames - 1,
                            lambda x, y: x in looks and looks[x] == looks.get(y))
    votes = _vote(scene, res.assigned, n_ent)
    names = tuple(f"o{e}" if e in votes else "" for e in range(n_ent))
    n_ag = int(res.agent.max()) + 1 if len(res.agent) else 0
    confirmed_a = set(res.assigned[res.assigned[:, 2] == 1, 4].tolist())
    agent_names = tuple(f"agent{j}" if j in confirmed_a else "" for j in range(n_ag))
    keep = np.array([bool(names[e]) for e in res.entity], dtype=bool)
    runs = _corrected_runs(scene, res, regions)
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
        extraction=extract_events(parsed, noop_frames=NOOP_FRAMES, present_holders=PRESENT_HOLDERS,
                                  settle_frames=SETTLE_FRAMES),
        source="fusion", assigned=res.assigned,
    )  # fmt: skip
