"""Write a simulated scene as a directory of standard files, and read one back.

Layout of a scene directory (``docs/simulator.md``)::

    script.yaml  calibration.json  place_map.json  truth.json  noise.json
    world.txt (frame, id, x, y, z per entity and frame)  skeletons.npy (T, A, 17, 3)
    view0/ det_objects.json (+ .features.npy)   COCO results
           det_poses.json   (+ .features.npy)   AlphaPose
           det.txt  det_person.txt              MOTChallenge detections
           gt/gt.txt                            MOTChallenge ground truth
           video.avi or frames/000000.png ...   with rendering
    view1/ ...
"""

from __future__ import annotations

import dataclasses
import logging
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from kb.errors import PerceptionInputError
from perception.calibration import Camera
from perception.sim.api import Scene, track_id
from perception.sim.formats.alphapose import read_alphapose, write_alphapose
from perception.sim.formats.coco import read_coco_results, write_coco_results
from perception.sim.formats.fileio import atomic_write_text, dumps, save_npy
from perception.sim.formats.mot import MotRows, read_mot, write_mot_det, write_mot_gt
from perception.sim.formats.truth import read_truth, write_truth
from perception.sim.formats.worldmap import (
    read_calibration,
    read_place_map,
    write_calibration,
    write_place_map,
)
from perception.sim.formats.worldpos import (
    WorldRows,
    read_world_positions,
    world_rows,
    write_world_positions,
)
from perception.sim.groundtruth import INSIDE_CLOSED, OCC_FURNITURE, VISIBLE
from perception.sim.script import script_to_dict
from perception.sim.tables import LABELS, ObjectTable, PoseTable
from perception.sim.world import KINDS, Place, Room

log = logging.getLogger(__name__)

__all__ = ["SceneFiles", "mot_det_rows", "mot_gt_rows", "read_scene_dir", "write_scene"]


def mot_gt_rows(scene: Scene, view: int) -> MotRows:
    """gt.txt rows of one view: every entity with an image box (see :mod:`formats.mot`)."""
    vt, w = scene.truths[view], scene.world
    rows: list[tuple[int, int, np.ndarray, int, int, float, int]] = []
    t_a, a_i = np.nonzero(vt.agent_reason == VISIBLE)
    for t, a in zip(t_a, a_i, strict=True):
        rows.append((int(t), track_id(w, "agent", int(a)), vt.agent_box[t, a], 1, 1, float(vt.agent_vis[t, a]), VISIBLE))
    has_box = (vt.obj_reason == VISIBLE) | ((vt.obj_reason >= INSIDE_CLOSED) & (vt.obj_reason <= OCC_FURNITURE)
                                            & (vt.obj_box[..., 2] > 0))
    cls = [LABELS.index(KINDS[o.kind][3]) + 1 for o in w.objects]
    for t, o in zip(*np.nonzero(has_box), strict=True):
        flag = 0 if vt.obj_reason[t, o] == INSIDE_CLOSED else 1
        rows.append((int(t), track_id(w, "object", int(o)), vt.obj_box[t, o], flag, cls[o], float(vt.obj_vis[t, o]),
                     int(vt.obj_reason[t, o])))
    rows.sort(key=lambda r: (r[0], r[1]))
    n = len(rows)
    return MotRows(frame=np.array([r[0] for r in rows], np.int64), ids=np.array([r[1] for r in rows], np.int64),
                   box=np.array([r[2] for r in rows], np.float64).reshape(n, 4),
                   conf=np.array([r[3] for r in rows], np.float64), cls=np.array([r[4] for r in rows], np.int64),
                   vis=np.array([r[5] for r in rows], np.float64), reason=np.array([r[6] for r in rows], np.int64))


def mot_det_rows(table: ObjectTable | PoseTable) -> MotRows:
    n = len(table)
    return MotRows(frame=table.frame.astype(np.int64), ids=np.full(n, -1, np.int64), box=table.box.astype(np.float64),
                   conf=table.score.astype(np.float64), cls=np.full(n, -1, np.int64), vis=np.full(n, -1.0),
                   reason=np.full(n, -1, np.int64))


def _noise_dict(scene: Scene) -> dict[str, Any]:
    d = dataclasses.asdict(scene.noise)
    return {k: (list(map(list, v)) if isinstance(v, tuple) and v and isinstance(v[0], tuple) else
                list(v) if isinstance(v, tuple) else v) for k, v in d.items()}


def write_scene(scene: Scene, out: str | Path) -> Path:
    """Write every file of a scene directory (rendering is done separately)."""
    d = Path(out)
    d.mkdir(parents=True, exist_ok=True)
    atomic_write_text(d / "script.yaml", yaml.safe_dump(script_to_dict(scene.script), sort_keys=False))
    write_calibration(d / "calibration.json", scene.world)
    write_place_map(d / "place_map.json", scene.world)
    write_truth(d / "truth.json", scene)
    atomic_write_text(d / "noise.json", dumps({"seed": scene.seed, "model": _noise_dict(scene)}))
    write_world_positions(d / "world.txt", world_rows(scene))
    save_npy(d / "skeletons.npy", scene.timeline.body[:, :, :17, :].astype(np.float32))
    for v in range(len(scene.world.cameras)):
        vd = d / f"view{v}"
        write_coco_results(vd / "det_objects.json", scene.objects[v])
        write_alphapose(vd / "det_poses.json", scene.poses[v])
        write_mot_det(vd / "det.txt", mot_det_rows(scene.objects[v]))
        write_mot_det(vd / "det_person.txt", mot_det_rows(scene.poses[v]))
        write_mot_gt(vd / "gt" / "gt.txt", mot_gt_rows(scene, v))
    log.info("wrote scene %s to %s", scene.name, d)
    return d


@dataclass(frozen=True, slots=True)
class SceneFiles:
    """A scene directory read back: what a consumer without the simulator gets."""

    cameras: tuple[Camera, ...]
    camera_rooms: tuple[str, ...]
    rooms: tuple[Room, ...]
    doors: tuple[tuple[str, str, tuple[float, float]], ...]
    places: tuple[Place, ...]
    truth: dict[str, Any]
    objects: tuple[ObjectTable, ...]
    poses: tuple[PoseTable, ...]
    gt: tuple[MotRows, ...]
    world_positions: WorldRows
    skeletons: np.ndarray


def read_scene_dir(path: str | Path) -> SceneFiles:
    """Read a directory written by :func:`write_scene` (or by hand in the same layout)."""
    d = Path(path)
    if not (d / "calibration.json").exists():
        msg = f"{d}: not a scene directory (no calibration.json); expected the layout of docs/simulator.md"
        raise PerceptionInputError(msg)
    cams, cam_rooms = read_calibration(d / "calibration.json")
    rooms, doors, places = read_place_map(d / "place_map.json")
    objs, poses, gts = [], [], []
    for v in range(len(cams)):
        vd = d / f"view{v}"
        objs.append(read_coco_results(vd / "det_objects.json", view=v))
        poses.append(read_alphapose(vd / "det_poses.json", view=v))
        gts.append(read_mot(vd / "gt" / "gt.txt"))
    from perception.sim.formats.fileio import load_npy

    return SceneFiles(cameras=cams, camera_rooms=cam_rooms, rooms=rooms, doors=doors, places=places,
                      truth=read_truth(d / "truth.json"), objects=tuple(objs), poses=tuple(poses), gt=tuple(gts),
                      world_positions=read_world_positions(d / "world.txt"), skeletons=load_npy(d / "skeletons.npy"))
