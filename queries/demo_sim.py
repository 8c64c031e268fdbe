"""``beliefkb demo``: the Figure 3 scene simulated, rendered, perceived, fused and reasoned about.

:func:`run_demo` simulates a scene script (default the paper's ``fig3_twin_cups``), renders
the four views to ``OUT/videos/view<k>.mp4`` and hands the videos to the pipeline of
:mod:`queries.demo`, then writes ``OUT/report.html`` and ``OUT/kb.json``. The simulator's
ground truth is used only to name identities (see :mod:`queries.demo`) and to mark each
answer right or wrong in the report.
"""

from __future__ import annotations

import logging
import os
import time
from dataclasses import dataclass
from pathlib import Path

import cv2
import numpy as np

from kb.errors import PerceptionInputError
from kb.model import Event, ObjectSpec, Scenario, Term
from queries.demo import (
    Pipeline,
    default_names,
    fuse,
    name_from_truth,
    progress,
    read_and_detect,
    reason,
    scenario_places,
)
from queries.demo_answers import ask_where

log = logging.getLogger(__name__)

__all__ = ["DemoOptions", "render_videos", "run_demo"]

PELVIS = 18  # the simulator's pelvis body point


@dataclass(frozen=True, slots=True)
class DemoOptions:
    """Options of ``beliefkb demo``: output folder, noise seed, script, frame step and length."""

    out: Path
    seed: int = 0
    scene: str = "fig3_twin_cups"
    stride: int = 3
    frames: int = 0
    hide_progress: bool = False


def render_videos(scene, out: Path, stride: int, hide: bool) -> list[Path]:  # type: ignore[no-untyped-def]
    """Every ``stride``-th frame of each view to ``out/view<k>.mp4`` (atomic rename)."""
    from perception.sim.render import RenderOptions, ViewRenderer

    out.mkdir(parents=True, exist_ok=True)
    frames = range(0, scene.n_frames, stride)
    paths = []
    for v in range(len(scene.world.cameras)):
        r = ViewRenderer(scene.timeline, v, RenderOptions(seed=scene.seed))
        path = out / f"view{v}.mp4"
        tmp = out / f".view{v}.tmp.mp4"
        writer = cv2.VideoWriter(str(tmp), cv2.VideoWriter_fourcc(*"mp4v"),
                                 scene.world.fps / stride, (r.W, r.H))  # fmt: skip
        if not writer.isOpened():
            raise PerceptionInputError(f"{path}: this OpenCV build cannot write mp4v video")
        for f in progress(frames, len(frames), f"render {v} ", hide):
            writer.write(r.frame(f))
        writer.release()
        os.replace(tmp, path)
        paths.append(path)
    return paths


def _truth_names(pipe: Pipeline, scene) -> None:  # type: ignore[no-untyped-def]
    res, tl, s = pipe.fusion, scene.timeline, pipe.stride
    assert res is not None
    n = len(pipe.cups)
    obj_xy = tl.obj_pos[::s][:n, :, :2]
    agent_xy = tl.body[::s][:n, :, PELVIS, :2]
    given = name_from_truth(pipe.object_names, obj_xy, [o.name for o in scene.world.objects],
                            res.frame, res.entity, res.position)  # fmt: skip
    given |= name_from_truth(pipe.agent_names, agent_xy, [a.name for a in scene.world.agents],
                             res.agent_frame, res.agent, res.agent_position)  # fmt: skip
    pipe.truth_named = given


def _token_text(tok) -> str | None:  # type: ignore[no-untyped-def]
    if tok is None:
        return None
    return f"held by {tok[1]}" if tok[0] == "held" else f"at {tok[1]}"


def truth_scenario(scene, last: int) -> Scenario:  # type: ignore[no-untyped-def]
    """The scene's true initial state and events up to frame ``last`` (``reach`` left out) as a
    rule-base scenario.

    Asked beside the pipeline's scenario, it separates reasoning errors from perception errors.
    """
    tl, w = scene.timeline, scene.world
    init = []
    for j, a in enumerate(w.agents):
        r = int(tl.agent_room[0, j])
        init.append(Term("in", (a.name, w.rooms[r].name)) if r >= 0 else Term("out", (a.name,)))
    for o, obj in enumerate(w.objects):
        h = int(tl.held_by[0, o])
        init.append(Term("held", (obj.name, w.agents[h].name)) if h >= 0
                    else Term("at", (obj.name, w.places[int(tl.place_of[0, o])].name)))  # fmt: skip
    true = [e for e in scene.events if e.name != "reach" and e.frame <= last]
    events = tuple(Event(i, Term(e.name, e.args), f"frame {e.frame}") for i, e in enumerate(true))
    specs, _ = scenario_places(w.places)
    objects = {o.name: ObjectSpec(appearance={k: o.attr(k) for k in ("colour", "material")})
               for o in w.objects}  # fmt: skip
    return Scenario(name=f"{scene.name} (true events)", agents=tuple(a.name for a in w.agents),
                    rooms=tuple(r.name for r in w.rooms), places=specs, objects=objects,
                    init=tuple(init), events=events, source="simulator truth")  # fmt: skip


def _ask_truth(pipe: Pipeline, scene, obj: str, believer: str, o: int, last: int) -> None:  # type: ignore[no-untyped-def]
    """The same questions on the true events (reasoning alone, no perception)."""
    from perception.sim.beliefs import true_token
    from queries.engine import KB

    start = time.perf_counter()
    kb = KB.from_scenario(truth_scenario(scene, last))
    pipe.timings.reasoning += time.perf_counter() - start
    where = _token_text(true_token(scene.timeline, o, last))
    thinks = _token_text(scene.beliefs.location(believer, obj, last))
    ask_where(pipe, f"[true events] Where is {obj} now?", obj, None, where, kb)
    ask_where(
        pipe, f"[true events] Where does {believer} think {obj} is?", obj, believer, thinks, kb
    )


def _questions(pipe: Pipeline, scene) -> None:  # type: ignore[no-untyped-def]
    """The figure's two questions (about c00 and the first agent) on the pipeline and the truth."""
    from perception.sim.beliefs import true_token

    last = (len(pipe.cups) - 1) * pipe.stride
    objects = [o.name for o in scene.world.objects]
    obj = "c00" if "c00" in objects else objects[0]
    believer = scene.world.agents[0].name
    o = objects.index(obj)
    where = _token_text(true_token(scene.timeline, o, last))
    thinks = _token_text(scene.beliefs.location(believer, obj, last))
    ask_where(pipe, f"Where is {obj} now?", obj, None, where)
    ask_where(pipe, f"Where does {believer} think {obj} is?", obj, believer, thinks)
    _ask_truth(pipe, scene, obj, believer, o, last)


def run_demo(opt: DemoOptions) -> Pipeline:
    """The whole demo; returns the :class:`Pipeline` (the report is written to ``opt.out``)."""
    from perception.sim.api import build_scene
    from perception.sim.formats.worldmap import write_calibration, write_place_map
    from queries.report import write_report

    start = time.perf_counter()
    scene = build_scene(opt.scene, seed=opt.seed, frames=opt.frames)
    pipe = Pipeline(name=scene.name, stride=opt.stride, cameras=scene.world.cameras, videos=[])
    pipe.timings.simulate = time.perf_counter() - start
    start = time.perf_counter()
    pipe.videos = render_videos(scene, opt.out / "videos", opt.stride, opt.hide_progress)
    write_calibration(opt.out / "calibration.json", scene.world)
    write_place_map(opt.out / "place_map.json", scene.world)
    pipe.timings.render = time.perf_counter() - start
    read_and_detect(pipe, opt.hide_progress)
    place_specs, regions = scenario_places(scene.world.places)
    surfaces = np.array([[*r.region, r.z] for r in scene.world.places]).reshape(-1, 5)
    fuse(pipe, surfaces, opt.hide_progress)
    default_names(pipe)
    _truth_names(pipe, scene)
    rooms = [(r.name, r.x0, r.y0, r.x1, r.y1) for r in scene.world.rooms]
    reason(pipe, scene.name, rooms, place_specs, regions)
    _questions(pipe, scene)
    start = time.perf_counter()
    pipe.kb.save(opt.out / "kb.json")
    truth_events = [(e.frame, e.term) for e in scene.events]
    write_report(pipe, opt.out / "report.html", rooms, truth_events=truth_events)
    pipe.timings.report = time.perf_counter() - start
    return pipe
