"""Fusion benchmark harness: synthetic multi-view proposals and the timed fusion run.

The simulator's detector (perception/sim) does not emit detections yet, so this harness
generates its own benchmark input, clearly not the simulator: ``n_views`` cameras on a
ring around a square room look at its centre; ``n_objects`` cups stand on a table plane
(z = 0.75 m) on a jittered grid 0.4 m apart, four colours; ``n_agents`` people walk
circles around the room centre. Each view detects every cup and person whose foot point
falls inside its 640x480 image, misses 5 % at random, with box jitter of 3 % of the box
height (detector noise grows with box size) and colour
probabilities 0.85 for the true colour. The proposals of each frame are stacked over
views (:func:`kb.fusion.batch.stack_views`) before timing; only the fusion
(:meth:`kb.fusion.joint.JointFusion.run`: the proposals' entity-independent terms, then
``step_batch`` frame by frame) is timed, after one warm-up frame and after
loading the solvers scipy imports lazily on first use (``scipy.optimize``,
``scipy.sparse.csgraph``: about 0.1 s, once per process, which the warm-up frame does not
always trigger and which used to land inside the timed loop of the short runs).
"""

from __future__ import annotations

import importlib
import logging
import resource
import time
from dataclasses import dataclass

import numpy as np

from kb.fusion.batch import stack_views
from kb.fusion.config import FusionConfig
from kb.fusion.joint import JointFusion
from kb.fusion.views import ViewProposals

log = logging.getLogger(__name__)

__all__ = ["RingCamera", "run_fusion_bench", "synthetic_views"]

TABLE_Z, CUP_H, CUP_W, PERSON_H, PERSON_W = 0.75, 0.12, 0.1, 1.7, 0.5
N_COLOURS = 4


@dataclass(frozen=True, slots=True)
class RingCamera:
    """Ideal pinhole camera (no distortion) with the members fusion needs.

    ``K`` (3, 3) pixels, ``R`` (3, 3) world -> camera rotation, ``t`` (3,) metres.
    """

    K: np.ndarray
    R: np.ndarray
    t: np.ndarray
    K_inv: np.ndarray
    width: int = 640
    height: int = 480

    @classmethod
    def look_at(cls, eye: np.ndarray, target: np.ndarray, focal: float = 525.0) -> RingCamera:
        """Camera at ``eye`` looking at ``target`` (metres), world z up in the image."""
        fwd = (target - eye) / np.linalg.norm(target - eye)
        right = np.cross(fwd, [0.0, 0.0, 1.0])
        right /= np.linalg.norm(right)
        R = np.stack([right, np.cross(fwd, right), fwd])
        K = np.array([[focal, 0.0, 319.5], [0.0, focal, 239.5], [0.0, 0.0, 1.0]])
        return cls(K, R, -R @ eye, np.linalg.inv(K))

    def project(self, points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """World (..., 3) -> pixels (..., 2), depth (...,)."""
        cam = np.asarray(points, dtype=np.float64) @ self.R.T + self.t
        depth = cam[..., 2]
        safe = np.where(np.abs(depth) < 1e-9, 1e-9, depth)
        uvw = cam @ self.K.T
        return uvw[..., :2] / safe[..., None], depth

    def backproject_to_plane(self, uv: np.ndarray, z: float | np.ndarray = 0.0) -> np.ndarray:
        """Pixels (..., 2) -> world (..., 3) on the plane ``z``; NaN where no intersection."""
        uv = np.asarray(uv, dtype=np.float64)
        d = (uv @ self.K_inv[:, :2].T + self.K_inv[:, 2]) @ self.R
        c = -self.R.T @ self.t
        with np.errstate(divide="ignore", invalid="ignore"):
            s = (np.asarray(z) - c[2]) / d[..., 2]
        s = np.where(s > 0, s, np.nan)
        return c + s[..., None] * d


def _boxes(
    cam: RingCamera, base: np.ndarray, height: float, width: float
) -> tuple[np.ndarray, np.ndarray]:
    """(K, 4) boxes of upright objects standing at ``base`` (K, 3) and a (K,) in-view mask."""
    foot, depth = cam.project(base)
    top, _ = cam.project(base + np.array([0.0, 0.0, height]))
    h = foot[:, 1] - top[:, 1]
    w = h * width / height
    box = np.column_stack([foot[:, 0] - w / 2, foot[:, 1] - h, w, h])
    inside = (depth > 0.3) & (foot[:, 0] >= 0) & (foot[:, 0] < cam.width) & (foot[:, 1] >= 0)
    return box, inside & (foot[:, 1] < cam.height) & (h > 2)


def _scene(n_views: int, n_objects: int, rng: np.random.Generator):
    side = int(np.ceil(np.sqrt(n_objects)))
    size = 0.4 * side
    grid = np.stack(np.meshgrid(np.arange(side), np.arange(side)), -1).reshape(-1, 2)[:n_objects]
    cups = np.column_stack(
        [grid * 0.4 + rng.uniform(-0.05, 0.05, (n_objects, 2)), np.full(n_objects, TABLE_Z)]
    )
    centre = np.array([size / 2, size / 2, 0.0])
    radius = max(3.0, 1.2 * size)
    angles = 2 * np.pi * (np.arange(n_views) + 0.5) / n_views
    eyes = np.column_stack(
        [radius * np.cos(angles), radius * np.sin(angles), np.full(n_views, 3.0)]
    )
    target = centre + np.array([0.0, 0.0, 0.5])
    cams = [RingCamera.look_at(centre + eye, target) for eye in eyes]
    return cams, cups, centre, radius


def synthetic_views(n_views: int, n_objects: int, n_agents: int, n_frames: int, seed: int = 0):
    """Return ``(cameras, frames, cups)``: ``frames[t]`` lists the ViewProposals of frame t,
    ``cups`` (n_objects, 3) are the true cup positions, metres."""
    rng = np.random.default_rng(seed)
    cams, cups, centre, radius = _scene(n_views, n_objects, rng)
    colour = rng.integers(0, N_COLOURS, n_objects)
    phase = rng.uniform(0, 2 * np.pi, n_agents)
    frames = []
    for t in range(n_frames):
        ang = phase + 0.01 * t
        agents = centre + 0.6 * radius * np.column_stack(
            [np.cos(ang), np.sin(ang), np.zeros(n_agents)]
        )
        frames.append([_view(k, t, cam, cups, colour, agents, rng) for k, cam in enumerate(cams)])
    return cams, frames, cups


def _view(k: int, t: int, cam: RingCamera, cups, colour, agents, rng) -> ViewProposals:
    obox, oin = _boxes(cam, cups, CUP_H, CUP_W)
    abox, ain = _boxes(cam, agents, PERSON_H, PERSON_W)
    oin &= rng.random(len(oin)) > 0.05
    ain &= rng.random(len(ain)) > 0.05
    obox = obox[oin] + rng.normal(0, 1.0, (int(oin.sum()), 4)) * 0.03 * obox[oin, 3:4]
    abox = abox[ain] + rng.normal(0, 1.0, (int(ain.sum()), 4)) * 0.03 * abox[ain, 3:4]
    prob = np.full((len(obox), N_COLOURS), 0.05)
    prob[np.arange(len(obox)), colour[oin]] = 0.85
    return ViewProposals(
        view=k, frame=t, obj_box=obox, obj_score=np.full(len(obox), 0.9),
        obj_feature=np.zeros((len(obox), 0)), obj_attr_prob=(prob,),
        agent_box=abox, agent_score=np.full(len(abox), 0.9), agent_feature=np.zeros((len(abox), 0)),
    )  # fmt: skip


def run_fusion_bench(
    n_views: int, n_objects: int, n_agents: int, n_frames: int, seed: int = 0
) -> dict:
    """Time the fusion of synthetic proposals; returns figures for ``--json``."""
    cams, frames, cups = synthetic_views(n_views, n_objects, n_agents, n_frames, seed)
    n_props = sum(len(v.obj_box) + len(v.agent_box) for f in frames for v in f)
    batches = [(stack_views(f, 0), stack_views(f, 1)) for f in frames]
    JointFusion(cams, FusionConfig(object_z=TABLE_Z), n_attr=1).step_batch(
        0, *batches[0]
    )  # warm-up
    importlib.import_module("scipy.optimize")  # loaded lazily at the first assignment solve
    importlib.import_module("scipy.sparse.csgraph")
    fusion = JointFusion(cams, FusionConfig(object_z=TABLE_Z), n_attr=1)
    start, cpu_start = time.perf_counter(), time.process_time()
    fusion.run(batches)  # step_batch per frame, the proposals' own terms a chunk of frames at a time
    elapsed, cpu = time.perf_counter() - start, time.process_time() - cpu_start
    peak_kb = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    pos = fusion.objects.pos
    error = np.linalg.norm(cups[:, None, :] - pos[None], axis=2).min(axis=1) if len(pos) else np.inf
    return {
        "views": n_views, "objects": n_objects, "agents": n_agents, "frames": n_frames,
        "seed": seed, "proposals": n_props, "seconds": elapsed,
        "view_frames_per_s": n_views * n_frames / elapsed,
        "cpu_seconds": cpu, "view_frames_per_cpu_s": n_views * n_frames / cpu,
        "peak_rss_mb": peak_kb / 1024.0,
        "joint_objects": fusion.confirmed()[0], "joint_agents": fusion.confirmed()[1],
        "final_position_error_m_max": float(np.max(error)),
    }  # fmt: skip
