"""The end-to-end video pipeline behind ``beliefkb demo`` and ``beliefkb run``.

Steps (each timed, each with a progress bar on stderr): simulate a scene script
(demo only) -> render every view to a video -> read the videos back -> built-in
OpenCV detector -> joint fusion (:class:`kb.fusion.JointFusion`) -> runs of
held/at state (:func:`kb.fusion.state_runs`) -> events (:func:`kb.events.extract_events`)
-> rule base (:class:`queries.engine.KB`) -> answers (:mod:`queries.demo_answers`).
:mod:`queries.report` draws the result as ``report.html``.

Videos are processed every ``stride``-th simulator frame (the video holds only those
frames, at ``fps / stride``); the fusion's per-frame speeds and delays are scaled by
``stride``. Global identities are ``o<k>`` (objects) and ``a<k>`` (agents); on a
simulated scene each true object and person is given, for readability, the name of
the identity it coincides with most often (ground truth used for naming only, never
by detection, fusion or reasoning; the report says which names came from it).
"""

from __future__ import annotations

import logging
import sys
import time
from collections.abc import Iterable, Iterator, Sequence
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

import numpy as np

from kb.errors import BeliefKBError
from kb.fusion import FusionConfig, FusionResult, JointFusion, Place, StateRun, state_runs
from kb.fusion.views import proposals_from_records
from kb.model import PlaceSpec
from perception.records import Detection, Pose

log = logging.getLogger(__name__)

__all__ = ["ATTRIBUTES", "Pipeline", "Timings", "fuse", "progress", "read_and_detect"]

#: Attribute vocabulary of the built-in detector, in the fusion's key order.
ATTRIBUTES: dict[str, tuple[str, ...]] = {
    "colour": ("red", "blue", "white", "black"),
    "material": ("plastic", "paper", "ceramic"),
}
NEAR = 0.3  # metres: a true object "coincides" with an identity (naming only)
MIN_SEEN = 5  # steps an identity must be observed in to enter the scenario


def progress(items: Iterable[Any], length: int, label: str, hide: bool) -> Iterator[Any]:
    """Yield ``items`` with a click progress bar on stderr (none if hidden or not a TTY)."""
    if hide or not sys.stderr.isatty():
        yield from items
        return
    import click

    with click.progressbar(items, length=length, label=label, file=sys.stderr) as bar:
        yield from bar


@dataclass(slots=True)
class Timings:
    """Wall seconds per pipeline step."""

    simulate: float = 0.0
    render: float = 0.0
    read: float = 0.0
    detect: float = 0.0
    fusion: float = 0.0
    events: float = 0.0
    reasoning: float = 0.0
    report: float = 0.0

    def as_dict(self) -> dict[str, float]:
        """Step -> seconds, plus the total."""
        out = {k: round(getattr(self, k), 3) for k in self.__slots__}
        out["total"] = round(sum(out.values()), 3)
        return out


@dataclass(slots=True)
class Pipeline:
    """Everything one run produced (the report's input)."""

    name: str
    stride: int
    cameras: Sequence[Any]
    videos: list[Path]
    cups: list[list[list[Detection]]] = field(default_factory=list)  # [step][view] -> cups
    poses: list[list[list[Pose]]] = field(default_factory=list)  # [step][view] -> poses
    frame_index: list[list[int]] = field(default_factory=list)  # [step][view] -> frame in its video
    sync: str = ""
    fusion: FusionResult | None = None
    object_names: dict[int, str] = field(default_factory=dict)  # entity -> name
    agent_names: dict[int, str] = field(default_factory=dict)
    truth_named: set[str] = field(default_factory=set)  # names given from the ground truth
    runs: list[StateRun] = field(
        default_factory=list
    )  # renamed: entity = object order, value = names
    extraction: Any = None
    kb: Any = None
    answers: list[Any] = field(default_factory=list)  # queries.demo_answers.QA
    timings: Timings = field(default_factory=Timings)
    notes: list[str] = field(default_factory=list)


def read_and_detect(
    pipe: Pipeline,
    hide: bool,
    background_frames: int = 25,
    by: str = "index",
    policy: str = "truncate",
    fps: float = 30.0,
) -> None:
    """Read the views (synchronised ``by`` index or timestamp, :func:`perception.readers.synchronise`)
    and run the built-in detector on each frame; ``fps`` is the rate of image folders."""
    from perception.detect.run import detectors_for_views
    from perception.readers import open_view, synchronise

    start = time.perf_counter()
    sources = [open_view(p, v, fps) for v, p in enumerate(pipe.videos)]
    detectors = detectors_for_views(sources, samples=background_frames)
    report, steps = synchronise(sources, by=by, policy=policy)
    pipe.sync = report.describe()
    pipe.timings.read += time.perf_counter() - start
    it = iter(steps)
    bar = progress(range(report.steps), report.steps, "detect   ", hide)
    for _ in bar:
        t0 = time.perf_counter()
        frames = next(it, None)
        t1 = time.perf_counter()
        pipe.timings.read += t1 - t0
        if frames is None:
            break
        cups_v, poses_v = [], []
        pipe.frame_index.append([f.index for f in frames])
        for frame in frames:
            found = detectors[frame.view].detect(frame.image, frame.view, frame.index)
            cups_v.append([d for d in found.detections if d.label == "cup"])
            poses_v.append(list(found.poses))
        pipe.cups.append(cups_v)
        pipe.poses.append(poses_v)
        pipe.timings.detect += time.perf_counter() - t1


def fusion_config(surfaces: np.ndarray, stride: int) -> FusionConfig:
    """The default config with the place map, its per-frame quantities scaled to ``stride``."""
    base = FusionConfig()
    return replace(
        base,
        surfaces=surfaces,
        tau=base.tau * stride,
        tau_object=base.tau_object * stride,
        max_speed=base.max_speed * stride,
        take_after=max(2, base.take_after // stride),
    )


def fuse(pipe: Pipeline, surfaces: np.ndarray, hide: bool) -> None:
    """Joint fusion of every step's proposals."""
    start = time.perf_counter()
    fusion = JointFusion(pipe.cameras, fusion_config(surfaces, pipe.stride), len(ATTRIBUTES))
    dims = _feature_dims(pipe)
    for t in progress(range(len(pipe.cups)), len(pipe.cups), "fuse     ", hide):
        views = [
            _proposals(v, t, pipe.cups[t][v], pipe.poses[t][v], dims)
            for v in range(len(pipe.cameras))
        ]
        fusion.step(t, views)
    pipe.fusion = reidentify_people(pipe, fusion.result())
    pipe.timings.fusion += time.perf_counter() - start


@dataclass(frozen=True, slots=True)
class _PeopleTable:
    """One view's person detections in step order: ``frame`` (N,) and ``feature`` (N, D)."""

    frame: np.ndarray
    feature: np.ndarray


def reidentify_people(pipe: Pipeline, res: FusionResult) -> FusionResult:
    """Relabel fused agents by clustering people's appearance features (the same step as
    Experiment 2's parse, :func:`queries.exp2_reid.reidentify_agents`): the fusion may split
    one person into two agents or merge two, which breaks take/put chains."""
    from queries.exp2_reid import reidentify_agents

    dim = _feature_dims(pipe)[1]
    if dim == 0 or len(res.agent) == 0:
        return res
    tables = []
    for v in range(len(pipe.cameras)):
        frames = [t for t, step in enumerate(pipe.poses) for _ in step[v]]
        feats = [p.feature if p.feature is not None else np.zeros(dim) for step in pipe.poses for p in step[v]]
        tables.append(_PeopleTable(np.asarray(frames, dtype=np.int64),
                                   np.asarray(feats, dtype=np.float64).reshape(-1, dim)))
    return reidentify_agents(res, tables, len(pipe.poses))


def _feature_dims(pipe: Pipeline) -> tuple[int, int]:
    """Feature lengths of cups and people (0 if none has one)."""
    dims = []
    for records in (pipe.cups, pipe.poses):
        found = next(
            (r.feature for step in records for view in step for r in view if r.feature is not None),
            None,
        )
        dims.append(0 if found is None else len(found))
    return dims[0], dims[1]


def _proposals(view: int, t: int, cups: list[Detection], poses: list[Pose], dims: tuple[int, int]):  # type: ignore[no-untyped-def]
    """Proposals of one view and step; empty lists get features of the run's length."""
    p = proposals_from_records(view, t, cups, poses, ATTRIBUTES)
    if not cups:
        p = replace(p, obj_feature=np.zeros((0, dims[0])))
    if not poses:
        p = replace(p, agent_feature=np.zeros((0, dims[1])))
    return p


def seen_counts(res: FusionResult, kind: int) -> dict[int, int]:
    """Identity -> number of steps it was given a proposal in."""
    rows = res.assigned[res.assigned[:, 2] == kind]
    pairs = np.unique(rows[:, [1, 4]], axis=0) if len(rows) else np.zeros((0, 2), np.int64)
    ids, counts = np.unique(pairs[:, 1], return_counts=True)
    return dict(zip(ids.tolist(), counts.tolist(), strict=True))


def default_names(pipe: Pipeline) -> None:
    """``o<k>`` / ``a<k>`` for every identity observed in at least :data:`MIN_SEEN` steps."""
    assert pipe.fusion is not None
    for kind, names, prefix in ((0, pipe.object_names, "o"), (1, pipe.agent_names, "a")):
        for ident, n in sorted(seen_counts(pipe.fusion, kind).items()):
            if n >= MIN_SEEN:
                names[ident] = f"{prefix}{ident}"


def name_from_truth(
    names: dict[int, str],
    true_xy: np.ndarray,
    true_names: Sequence[str],
    frame: np.ndarray,
    ident: np.ndarray,
    pos: np.ndarray,
) -> set[str]:
    """Give each true track (``true_xy`` (T, K, 2) metres) the name of the kept identity it
    is most often within :data:`NEAR` of, one identity per true track (Hungarian on the counts).

    Returns the names given.
    """
    from scipy.optimize import linear_sum_assignment

    kept = np.array(sorted(names), dtype=np.int64)
    if len(kept) == 0:
        return set()
    col = {int(k): i for i, k in enumerate(kept)}
    votes = np.zeros((true_xy.shape[1], len(kept)))
    for t in range(true_xy.shape[0]):
        sel = np.flatnonzero((frame == t) & np.isin(ident, kept))
        if len(sel) == 0:
            continue
        d = np.linalg.norm(true_xy[t][:, None, :] - pos[sel][None, :, :2], axis=2)
        for k, j in zip(*np.nonzero(d < NEAR), strict=True):
            votes[k, col[int(ident[sel[j]])]] += 1
    rows, cols = linear_sum_assignment(-votes)
    given = set()
    for k, j in zip(rows.tolist(), cols.tolist(), strict=True):
        if votes[k, j] > 0:
            names[int(kept[j])] = true_names[k]
            given.add(true_names[k])
    return given


def _room_of(xy: np.ndarray, rooms: Sequence[tuple[str, float, float, float, float]]) -> np.ndarray:
    out = np.full(len(xy), -1, dtype=np.int64)
    for i, (_, x0, y0, x1, y1) in enumerate(rooms):
        inside = (xy[:, 0] >= x0) & (xy[:, 0] < x1) & (xy[:, 1] >= y0) & (xy[:, 1] < y1)
        out[inside & (out < 0)] = i
    return out


def agent_rooms(
    pipe: Pipeline, rooms: Sequence[tuple[str, float, float, float, float]]
) -> np.ndarray:
    """(T, A) room index of each named agent per step while it is observed, else -1."""
    res = pipe.fusion
    assert res is not None
    agents = sorted(pipe.agent_names)
    out = np.full((len(pipe.cups), len(agents)), -1, dtype=np.int64)
    rows = res.assigned[res.assigned[:, 2] == 1]
    seen = {(int(f), int(e)) for f, e in rows[:, [1, 4]].tolist()}
    room = _room_of(res.agent_position[:, :2], rooms)
    col = {a: j for j, a in enumerate(agents)}
    for f, a, r in zip(res.agent_frame.tolist(), res.agent.tolist(), room.tolist(), strict=True):
        if a in col and (f, a) in seen and f < len(out):
            out[f, col[a]] = r
    return out


#: Attributes people are taken to tell objects apart by in the rule base. Material is left
#: out: the built-in detector's material accuracy is 0.573 on its held-out test scenes
#: (docs/perception.md), too close to chance to decide whether two cups look alike.
APPEARANCE_KEYS: tuple[str, ...] = ("colour",)


def named_runs(
    pipe: Pipeline, places: Sequence[Place]
) -> tuple[dict[str, dict[str, str]], list[StateRun]]:
    """Objects (name -> voted appearance) and their state runs in names, for the scenario.

    Identities without a name, or never at a known place nor held by a named agent, are dropped.
    """
    from kb.events import vote_attributes

    assert pipe.fusion is not None
    holders = {f"agent{a}": n for a, n in pipe.agent_names.items()}
    runs = [r for r in state_runs(pipe.fusion, places, horizon=len(pipe.cups) - 1)
            if r.entity in pipe.object_names
            and (r.relation == "at" or r.value in holders)]  # fmt: skip
    located = sorted({r.entity for r in runs if r.relation == "held" or r.value != "unknown"})
    order = {e: i for i, e in enumerate(located)}
    probs = _attribute_probs(pipe)
    objects = {pipe.object_names[e]: {k: v for k, v in vote_attributes(probs.get(e, {}), ATTRIBUTES).items()
                                      if k in APPEARANCE_KEYS} for e in located}
    renamed = [StateRun(order[r.entity], r.relation, holders.get(r.value, r.value) if r.relation == "held"
                        else r.value, r.start, r.end) for r in runs if r.entity in order]  # fmt: skip
    return objects, renamed


def _attribute_probs(pipe: Pipeline) -> dict[int, dict[str, np.ndarray]]:
    assert pipe.fusion is not None
    rows = pipe.fusion.assigned[pipe.fusion.assigned[:, 2] == 0]
    acc: dict[int, dict[str, list[list[float]]]] = {}
    for view, frame, _, prop, ent in rows.tolist():
        det = pipe.cups[frame][view][prop]
        per = acc.setdefault(ent, {k: [] for k in ATTRIBUTES})
        for key, classes in ATTRIBUTES.items():
            given = det.attributes.get(key, {})
            per[key].append([given.get(c, 1.0 / len(classes)) for c in classes])
    return {e: {k: np.asarray(v) for k, v in d.items()} for e, d in acc.items()}


def scenario_places(places: Sequence[Any]) -> tuple[dict[str, PlaceSpec], list[Place]]:
    """Rule-base places and fusion places of a simulator-style place list."""
    specs = {p.name: PlaceSpec(room=p.room, open=bool(p.kind == "surface" or p.visible_inside))
             for p in places}  # fmt: skip
    regions = [Place(p.name, *(float(v) for v in p.region[:4]), z=float(p.z)) for p in places]
    return specs, regions


def check_names_unique(names: Iterable[str], where: str) -> None:
    """Refuse a place map whose names collide with the generated identity names."""
    clash = sorted(n for n in names if n[:1] in "oa" and n[1:].isdigit())
    if clash:
        raise BeliefKBError(
            f"{where}: place or room names {', '.join(clash)} look like identity "
            "names (o<k>, a<k>); expected other names"
        )


def reason(
    pipe: Pipeline,
    name: str,
    rooms: Sequence[tuple[str, float, float, float, float]],
    place_specs: dict[str, PlaceSpec],
    regions: Sequence[Place],
    rules: Sequence[str | Path] = (),
) -> None:
    """Events from the fused state runs, then the KB (rule base) over them."""
    from kb.events import ParsedScene, extract_events
    from queries.engine import KB

    start = time.perf_counter()
    objects, runs = named_runs(pipe, regions)
    agents = tuple(pipe.agent_names[a] for a in sorted(pipe.agent_names))
    parsed = ParsedScene(name=name, objects=objects, runs=tuple(runs), agents=agents,
                         agent_room=agent_rooms(pipe, rooms), rooms=tuple(r[0] for r in rooms),
                         places=dict(place_specs))  # fmt: skip
    pipe.runs = runs
    pipe.extraction = extract_events(parsed)
    pipe.timings.events += time.perf_counter() - start
    start = time.perf_counter()
    pipe.kb = KB.from_scenario(pipe.extraction.scenario, list(rules))
    pipe.kb.graph()
    pipe.timings.reasoning += time.perf_counter() - start
