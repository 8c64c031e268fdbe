"""The simulator's Python API: one call from a script to a complete :class:`Scene`.

>>> from perception.sim import build_scene
>>> scene = build_scene("fig3_twin_cups", seed=0, frames=300)
>>> scene.n_frames, len(scene.world.cameras)
(300, 4)
>>> [e.term for e in scene.events[:2]]
['put(h00,c00,table1)', 'enter(h01,room1)']

A scene holds the world (rooms, places with regions and open/closed, cameras), the
dense ground-truth timeline, every agent's beliefs, per-view ground truth, and per-view
detections (columnar tables; ``records()`` gives :class:`perception.records.Detection`
and :class:`Pose` lists).
"""

from __future__ import annotations

import logging
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from perception.records import Detection, Pose, Track
from perception.sim.beliefs import Beliefs, compute_beliefs
from perception.sim.detect import detect_view
from perception.sim.groundtruth import VISIBLE, ViewTruth, view_truth
from perception.sim.layout import default_world
from perception.sim.noise import NoiseModel, preset
from perception.sim.scene import resolve_script, simulate
from perception.sim.script import Script
from perception.sim.tables import ObjectTable, PoseTable
from perception.sim.timeline import Timeline
from perception.sim.world import KINDS, World

log = logging.getLogger(__name__)

__all__ = ["GTEvent", "Scene", "build_scene", "track_id"]


@dataclass(frozen=True, slots=True)
class GTEvent:
    """A ground-truth event with the agents who witnessed it (in the actor's room)."""

    frame: int
    name: str
    args: tuple[str, ...]
    witnesses: tuple[str, ...]

    @property
    def term(self) -> str:
        return f"{self.name}({','.join(self.args)})"


def track_id(world: World, kind: str, index: int) -> int:
    """Global MOTChallenge identity: agents 1..A, objects 101.. (stable within a scene)."""
    return 1 + index if kind == "agent" else 101 + index


@dataclass(frozen=True, slots=True)
class Scene:
    """Everything simulated for one scene (see the module docstring)."""

    name: str
    seed: int
    script: Script
    world: World
    timeline: Timeline
    beliefs: Beliefs
    events: tuple[GTEvent, ...]
    truths: tuple[ViewTruth, ...]
    objects: tuple[ObjectTable, ...]
    poses: tuple[PoseTable, ...]
    noise: NoiseModel

    @property
    def n_frames(self) -> int:
        return self.timeline.n_frames

    def detections(self, view: int, lo: int = 0, hi: int | None = None) -> list[Detection]:
        """Object detections of one view for frames ``lo <= f < hi``."""
        return self.objects[view].records(lo, hi)

    def pose_records(self, view: int, lo: int = 0, hi: int | None = None) -> list[Pose]:
        """Person detections (COCO-17 keypoints) of one view for frames ``lo <= f < hi``."""
        return self.poses[view].records(lo, hi)

    def interactions(self, obj: str, frame: int | None = None) -> int:
        """How many times ``obj`` was picked up before ``frame`` (default: the whole scene).

        Each grasp counts once, so a ``move`` or ``take`` counts 1 and a ``swap`` counts 1
        for each of its two objects: the "# interactions" of the paper's Table I.
        """
        col = self.timeline.held_by[: self.n_frames if frame is None else frame, self.world.object_index(obj)]
        held = col >= 0
        return int(held[0]) + int(np.sum(held[1:] & ~held[:-1]))

    def tracks(self, view: int) -> list[Track]:
        """Ground-truth tracks of one view: every visible agent and object, by frame then id."""
        vt = self.truths[view]
        rows: list[tuple[int, int, tuple[float, ...], str]] = []
        for t, a in zip(*np.nonzero(vt.agent_reason == VISIBLE), strict=True):
            rows.append((int(t), track_id(self.world, "agent", int(a)), tuple(map(float, vt.agent_box[t, a])), "person"))
        for t, o in zip(*np.nonzero(vt.obj_reason == VISIBLE), strict=True):
            label = KINDS[self.world.objects[o].kind][3]
            rows.append((int(t), track_id(self.world, "object", int(o)), tuple(map(float, vt.obj_box[t, o])), label))
        rows.sort(key=lambda r: (r[0], r[1]))
        return [Track(view=view, frame=t, track_id=i, box=b, score=1.0, label=lab) for t, i, b, lab in rows]  # type: ignore[arg-type]


def _gt_events(tl: Timeline) -> tuple[GTEvent, ...]:
    w = tl.world
    out = []
    for e in tl.events:
        actor = w.agent_index(e.args[0])
        f = e.frame - 1 if e.name == "exit" and e.frame > 0 else e.frame
        room = int(tl.agent_room[f, actor])
        if e.name == "exit":
            room = w.room_index(e.args[1])
        wit = tuple(sorted(a.name for i, a in enumerate(w.agents)
                           if room >= 0 and int(tl.agent_room[f, i]) == room) or (e.args[0],))
        out.append(GTEvent(e.frame, e.name, e.args, wit))
    return tuple(out)


def build_scene(script: Script | str | Path, seed: int = 0, noise: NoiseModel | str = "default",
                views: int = 4, frames: int = 0, world: World | None = None) -> Scene:
    """Simulate a script and everything derived from it.

    Parameters
    ----------
    script : Script, path or paper script name (see ``perception.sim.scene.PAPER_SCRIPTS``).
    seed : int
        Seed of the detector noise (the world simulation itself is deterministic).
    noise : NoiseModel or preset name.
    views : int
        Cameras of the default world to keep (1, 2 or 4); ignored when ``world`` is given.
    frames : int
        Scene length (0: the script's own).
    """
    nm = preset(noise) if isinstance(noise, str) else noise
    nm.check()
    script = resolve_script(script)
    tl = simulate(script, world or default_world(views), frames)
    w = tl.world
    name = script.name
    truths = tuple(view_truth(tl, cam, w.room_index(room), v)
                   for v, (cam, room) in enumerate(zip(w.cameras, w.camera_rooms, strict=True)))
    dets = [detect_view(tl, vt, nm, seed, name) for vt in truths]
    return Scene(name=name, seed=seed, script=script, world=w, timeline=tl, beliefs=compute_beliefs(tl),
                 events=_gt_events(tl), truths=truths, objects=tuple(d[0] for d in dets),
                 poses=tuple(d[1] for d in dets), noise=nm)



