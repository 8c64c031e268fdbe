"""Benchmark kernels of the simulator (called by ``bench/bench_sim.py`` and ``beliefkb bench sim``).

Nothing here runs in the unit tests: timings belong in ``docs/performance.md``.
"""

from __future__ import annotations

import logging
import resource
import time

from perception.sim.api import build_scene
from perception.sim.dataset import scene_seed
from perception.sim.randomscript import random_script

log = logging.getLogger(__name__)

__all__ = ["peak_rss_mb", "run_detection_bench"]


def peak_rss_mb() -> float:
    """Peak resident set size of this process in MiB (Linux ``ru_maxrss`` is in KiB)."""
    return round(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0, 1)


def run_detection_bench(scenes: int, frames: int, views: int, seed: int = 0) -> dict[str, float]:
    """Time scripts + simulation + ground truth + detections for a multi-view set.

    Script generation (including its false-belief check) is timed separately from
    scene building, and both are reported; nothing is written to disk.
    """
    t_script = t_scene = 0.0
    n_obj = n_pose = 0
    cpu0 = time.process_time()
    for i in range(scenes):
        t0 = time.perf_counter()
        script = random_script(scene_seed(seed, i), frames=frames, name=f"scene_{i:02d}")
        t1 = time.perf_counter()
        scene = build_scene(script, seed=scene_seed(seed, i), views=views, frames=frames)
        t2 = time.perf_counter()
        t_script += t1 - t0
        t_scene += t2 - t1
        n_obj += sum(len(t) for t in scene.objects)
        n_pose += sum(len(t) for t in scene.poses)
        del scene
    total = t_script + t_scene
    cpu = time.process_time() - cpu0
    vf = scenes * views * frames
    return {"view_frames": vf, "seconds": round(total, 2), "cpu_seconds": round(cpu, 2),
            "script_seconds": round(t_script, 2),
            "scene_seconds": round(t_scene, 2), "view_frames_per_s": round(vf / total, 1),
            "object_detections": n_obj, "person_detections": n_pose, "peak_rss_mb": peak_rss_mb()}


def run_render_bench(frames: int = 600, views: int = 4, seed: int = 0, encode_dir: str | None = None,
                     motion_blur: bool = False) -> dict[str, float]:
    """Frames per second per view of the renderer on a random scene (``frames`` per view).

    With ``encode_dir`` the frames are also written as mp4v video there, and the
    encoding time is included in a second figure.
    """
    from pathlib import Path

    from perception.sim.render import RenderOptions, ViewRenderer, render_view

    script = random_script(scene_seed(seed, 0), frames=max(frames, 600), name="render_bench")
    scene = build_scene(script, seed=seed, views=views, frames=frames)
    opt = RenderOptions(seed=seed, motion_blur=motion_blur)
    per_view: list[float] = []
    per_view_cpu: list[float] = []
    for v in range(views):
        r = ViewRenderer(scene.timeline, v, opt)
        t0, c0 = time.perf_counter(), time.process_time()
        for f in range(frames):
            r.frame(f)
        per_view.append(frames / (time.perf_counter() - t0))
        per_view_cpu.append(frames / (time.process_time() - c0))
    out = {"frames_per_view": frames, "views": views, "render_fps_per_view": round(min(per_view), 1),
           "render_fps_per_view_mean": round(sum(per_view) / views, 1),
           "render_fps_per_cpu_second_min": round(min(per_view_cpu), 1)}
    if encode_dir is not None:
        t0 = time.perf_counter()
        for v in range(views):
            render_view(scene.timeline, v, Path(encode_dir) / f"view{v}", "video", opt)
        out["render_and_encode_fps_per_view"] = round(frames * views / (time.perf_counter() - t0), 1)
    out["peak_rss_mb"] = peak_rss_mb()
    return out
