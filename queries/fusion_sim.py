"""Joint fusion on the simulator's scenes: input adapter, timed run and scoring.

:func:`scene_batches` turns a :class:`perception.sim.api.Scene`'s columnar per-view
detections into per-frame :class:`kb.fusion.batch.ViewBatch` pairs (objects, agents);
:func:`surfaces_of` gives the place map (resting regions and heights) to the fusion
config. :func:`score_fusion` compares the joint parse graph with the ground truth:

- each ground-truth object (agent) is mapped to the joint entity most often nearest to it
  (within 0.3 m, over all frames);
- ``object_localisation``: fraction of (frame, object) pairs where the mapped entity is
  within 0.3 m (horizontal) of the true position, every frame counted, including frames
  where the object is held or out of every view;
- ``held_by``: among (frame, object) pairs where the object is truly held, the fraction
  where the fusion says it is held by the mapped holder.

The ``truth`` columns of the simulator's tables are used only here, never by the fusion.
"""

from __future__ import annotations

import importlib
import logging
import resource
import time
from collections.abc import Sequence

import numpy as np

from kb.fusion.batch import ViewBatch
from kb.fusion.config import FusionConfig
from kb.fusion.joint import FusionResult, JointFusion
from kb.fusion.views import ground_points

log = logging.getLogger(__name__)

__all__ = ["fit_transitions", "run_sim_fusion", "scene_batches", "score_fusion", "surfaces_of"]

NEAR = 0.3  # metres
PELVIS = 18  # index of the pelvis among the simulator's 20 body points


def surfaces_of(world) -> np.ndarray:  # type: ignore[no-untyped-def]
    """(S, 5) ``x0, y0, x1, y1, z`` of every place of a simulated world."""
    return np.array([[*p.region, p.z] for p in world.places], dtype=np.float64).reshape(-1, 5)


def _split(view: np.ndarray, frame: np.ndarray, n_frames: int, columns: dict[str, np.ndarray]):
    """Sort rows by (frame, view) and cut them into per-frame column dicts."""
    order = np.lexsort((view, frame))
    frame = frame[order]
    cols = {k: v[order] for k, v in columns.items()}
    cols["view"] = view[order]
    bounds = np.searchsorted(frame, np.arange(n_frames + 1))
    return [{k: v[bounds[t] : bounds[t + 1]] for k, v in cols.items()} for t in range(n_frames)]


def _batch(c: dict[str, np.ndarray], attr_keys: Sequence[str]) -> ViewBatch:
    box = c["box"].astype(np.float64)
    return ViewBatch(
        view=c["view"].astype(np.int64), uv=ground_points(box), height=box[:, 3].copy(),
        score=c["score"].astype(np.float64), feature=c["feature"].astype(np.float64),
        attr_prob=tuple(c[k].astype(np.float64) for k in attr_keys), index=c["index"],
    )  # fmt: skip


def _stack(tables, n_frames: int, attr_keys: Sequence[str]) -> list[ViewBatch]:  # type: ignore[no-untyped-def]
    keys = ("box", "score", "feature", *attr_keys)
    cols = {k: np.concatenate([getattr(t, k) for t in tables]) for k in keys}
    frame = np.concatenate([t.frame for t in tables]).astype(np.int64)
    view = np.concatenate([np.full(len(t), t.view) for t in tables]).astype(np.int64)
    starts = {t.view: np.searchsorted(t.frame, t.frame) for t in tables}
    cols["index"] = np.concatenate([np.arange(len(t)) - starts[t.view] for t in tables]).astype(
        np.int64
    )
    return [_batch(c, attr_keys) for c in _split(view, frame, n_frames, cols)]


def scene_batches(scene) -> list[tuple[ViewBatch, ViewBatch]]:  # type: ignore[no-untyped-def]
    """Per-frame (objects, agents) batches of every view of a simulated scene."""
    objects = _stack(scene.objects, scene.n_frames, ("colour", "material"))
    agents = _stack(scene.poses, scene.n_frames, ())
    return list(zip(objects, agents, strict=True))


def _mapping(
    truth_xy: np.ndarray, frame: np.ndarray, entity: np.ndarray, pos: np.ndarray
) -> np.ndarray:
    """(K,) joint entity most often nearest each of K true tracks (T, K, 2); -1 if none."""
    n_ent = int(entity.max()) + 1 if len(entity) else 0
    votes = np.zeros((truth_xy.shape[1], max(n_ent, 1)), dtype=np.int64)
    for t in range(truth_xy.shape[0]):
        sel = frame == t
        if not sel.any():
            continue
        d = np.linalg.norm(truth_xy[t][:, None, :] - pos[sel][None, :, :2], axis=2)
        near = d.min(axis=1) < NEAR
        np.add.at(votes, (np.flatnonzero(near), entity[sel][d.argmin(axis=1)[near]]), 1)
    return np.where(votes.max(axis=1) > 0, votes.argmax(axis=1), -1)


def score_fusion(scene, res: FusionResult) -> dict[str, float]:  # type: ignore[no-untyped-def]
    """Localisation and held-by accuracy of the joint parse graph against the truth."""
    tl = scene.timeline
    obj_xy, agent_xy = tl.obj_pos[:, :, :2], tl.body[:, :, PELVIS, :2]
    o_map = _mapping(obj_xy, res.frame, res.entity, res.position)
    a_map = _mapping(agent_xy, res.agent_frame, res.agent, res.agent_position)
    n_obj = tl.obj_pos.shape[1]
    n_ent = int(res.entity.max()) + 1 if len(res.entity) else 0
    pos = np.full((tl.n_frames, max(n_ent, 1), 3), np.nan)
    holder = np.zeros((tl.n_frames, max(n_ent, 1)), dtype=np.int64)
    pos[res.frame, res.entity] = res.position
    holder[res.frame, res.entity] = res.holder
    mapped = np.maximum(o_map, 0)
    err = np.linalg.norm(pos[:, mapped, :2] - obj_xy, axis=2)
    ok = (o_map[None, :] >= 0) & (err < NEAR)
    truly_held = tl.held_by >= 0
    want = np.where(truly_held, a_map[np.maximum(tl.held_by, 0)] + 1, 0)
    held_ok = (holder[:, mapped] == want) & (o_map[None, :] >= 0)
    return {
        "object_localisation": float(ok.mean()),
        "held_by": float(held_ok[truly_held].mean()) if truly_held.any() else float("nan"),
        "held_frames": int(truly_held.sum()),
        "true_objects": int(n_obj), "joint_objects": int(n_ent),
        "true_agents": int(tl.body.shape[1]),
        "joint_agents": int(res.agent.max()) + 1 if len(res.agent) else 0,
    }  # fmt: skip


def _near_runs(held: np.ndarray, near: np.ndarray) -> list[np.ndarray]:
    """Runs of a (T,) holder sequence over the frames where ``near`` (T,) holds."""
    edges = np.flatnonzero(np.diff(np.concatenate([[0], near.astype(np.int8), [0]])))
    return [held[a:b] for a, b in zip(edges[::2], edges[1::2], strict=True) if b - a > 1]


def fit_transitions(
    train_seeds: Sequence[int], frames: int, reach: float | None = None
) -> np.ndarray:
    """E_ST probabilities from the true held-by sequences of training scenes.

    With ``reach``, only transitions while some person stands within ``reach`` of the
    object count: p(s_{t+1} | s_t, a hand is near), the case in which the fusion offers
    the held state at all.
    """
    from kb.fusion.config import fit_transition_probabilities
    from perception.sim.randomscript import random_script
    from perception.sim.scene import simulate

    seqs: list[np.ndarray] = []
    for seed in train_seeds:
        tl = simulate(random_script(seed, frames=frames), frames=frames)
        pelvis = tl.body[:, :, PELVIS, :2]
        for o in range(tl.held_by.shape[1]):
            held = tl.held_by[:, o] + 1
            if reach is None:
                seqs.append(held)
                continue
            dist = np.linalg.norm(tl.obj_pos[:, o, None, :2] - pelvis, axis=2).min(axis=1)
            seqs += _near_runs(held, (dist <= reach) | (held > 0))
    return fit_transition_probabilities(seqs)


def run_sim_fusion(seed: int, frames: int, views: int, config: FusionConfig | None = None) -> dict:
    """Simulate a random scene (not timed), fuse it (timed) and score it.

    Only the fusion loop is timed, after one warm-up frame and after loading the solvers
    scipy imports lazily (as :func:`queries.bench_fusion.run_fusion_bench` does).

    ``config`` defaults to :class:`FusionConfig` with the scene's place map; E_ST stays
    at its neutral default unless ``config`` carries fitted probabilities.
    """
    from dataclasses import replace

    from perception.sim.api import build_scene
    from perception.sim.randomscript import random_script

    scene = build_scene(random_script(seed, frames=frames), seed=seed, views=views, frames=frames)
    batches = scene_batches(scene)
    cfg = replace(config or FusionConfig(), surfaces=surfaces_of(scene.world))
    n_attr = 2
    JointFusion(scene.world.cameras, cfg, n_attr).step_batch(0, *batches[0])  # warm-up
    # solvers scipy loads lazily at the first assignment solve: not inside the timed loop
    importlib.import_module("scipy.optimize")
    importlib.import_module("scipy.sparse.csgraph")
    fusion = JointFusion(scene.world.cameras, cfg, n_attr)
    start, cpu_start = time.perf_counter(), time.process_time()
    for t, (objects, agents) in enumerate(batches):
        fusion.step_batch(t, objects, agents)
    elapsed, cpu = time.perf_counter() - start, time.process_time() - cpu_start
    n_views = len(scene.world.cameras)
    out = {
        "source": "sim", "seed": seed, "views": n_views, "frames": scene.n_frames,
        "seconds": elapsed, "cpu_seconds": cpu,
        "view_frames_per_s": n_views * scene.n_frames / elapsed,
        "view_frames_per_cpu_s": n_views * scene.n_frames / cpu,
        "peak_rss_mb": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0,
    }  # fmt: skip
    out.update(score_fusion(scene, fusion.result()))
    out["joint_objects"], out["joint_agents"] = fusion.confirmed()
    return out
