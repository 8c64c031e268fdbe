"""Fusion commands: ``beliefkb track`` (single-view tracker), ``beliefkb bench fusion``.

Exports ``COMMANDS`` (top-level commands) and ``BENCH_COMMANDS`` (subcommands of
``beliefkb bench``), attached by :func:`queries.cli._attach`.
"""

from __future__ import annotations

import json
import logging
import os
import tempfile
import time
from pathlib import Path

import click

log = logging.getLogger(__name__)


@click.command("track")
@click.argument("detections", type=click.Path(dir_okay=False))
@click.option("--out", "out", required=True, type=click.Path(dir_okay=False),
              help="MOTChallenge tracks file to write (atomically).")  # fmt: skip
@click.option("--max-gap", type=int, default=20, show_default=True,
              help="Fill gaps of at most this many frames by interpolation (0: off).")  # fmt: skip
def track_command(detections: str, out: str, max_gap: int) -> None:
    """Track MOTChallenge detections (frame,id,x,y,w,h,score,...) of one view.

    Prints one summary line on stdout; the tracks go to --out.

    \b
    $ beliefkb track tests/data/mot15/TUD-Campus/det.txt --out /tmp/tracks.txt
    71 frames, 321 detections -> 14 tracks, 351 boxes
    """
    from kb.fusion.motfile import read_mot, write_mot
    from kb.tracking import TrackerConfig, track

    dets = read_mot(detections)
    start = time.perf_counter()
    tracks = track(dets, TrackerConfig(max_gap=max_gap))
    elapsed = time.perf_counter() - start
    write_mot(out, tracks)
    log.info("tracked %d frames in %.4f s", dets.n_frames, elapsed)
    n_tracks = len(set(tracks.ident.tolist()))
    click.echo(
        f"{dets.n_frames} frames, {len(dets.frame)} detections -> "
        f"{n_tracks} tracks, {len(tracks.frame)} boxes"
    )


def _write_json(path: str, data: dict) -> None:
    """Write ``data`` as sorted-key JSON, atomically (temp file + rename)."""
    target = Path(path)
    fd, tmp = tempfile.mkstemp(dir=target.parent, prefix=f".{target.name}.")
    with os.fdopen(fd, "w", encoding="utf-8") as handle:
        json.dump(data, handle, indent=1, sort_keys=True)
    os.replace(tmp, target)


@click.command("fusion")
@click.option("--views", type=click.IntRange(1), default=4, show_default=True)
@click.option("--objects", type=click.IntRange(1), default=16, show_default=True)
@click.option("--agents", type=click.IntRange(0), default=3, show_default=True)
@click.option("--frames", type=click.IntRange(1), default=500, show_default=True)
@click.option("--seed", type=int, default=0, show_default=True)
@click.option("--source", type=click.Choice(["synthetic", "sim"]), default="synthetic", show_default=True,
              help="synthetic: the harness's own proposals; sim: a random simulator scene "
                   "(--objects/--agents ignored: 12-16 cups, 3 people; --views 1, 2 or 4).")  # fmt: skip
@click.option(
    "--json", "json_path", type=click.Path(dir_okay=False), help="Write the figures here."
)
def bench_fusion_command(views: int, objects: int, agents: int, frames: int, seed: int,
                         source: str, json_path: str | None) -> None:  # fmt: skip
    """Time multi-view fusion on simulated proposals (generation not timed).

    --source synthetic uses the harness's own scene (queries/bench_fusion.py); --source sim
    a random scene of the simulator (perception/sim), scored against its ground truth,
    with E_ST fitted on two other scenes (seeds S+1000, S+1001). Prints one summary line;
    --json writes all figures.

    \b
    $ beliefkb bench fusion --views 1 --objects 4 --agents 1 --frames 20
    1 views x 20 frames, 4 objects, 1 agents: ... view-frames/s, peak RSS ... MiB
    """
    if source == "sim":
        from kb.fusion.config import FusionConfig
        from queries.fusion_sim import fit_transitions, run_sim_fusion

        config = FusionConfig(transition=fit_transitions([seed + 1000, seed + 1001], frames))
        result = run_sim_fusion(seed, frames, views, config)
        objects, agents = result["true_objects"], result["true_agents"]
    else:
        from queries.bench_fusion import run_fusion_bench

        result = run_fusion_bench(views, objects, agents, frames, seed)
    if json_path:
        _write_json(json_path, result)
    click.echo(
        f"{views} views x {frames} frames, {objects} objects, {agents} agents: "
        f"{result['view_frames_per_s']:.0f} view-frames/s, peak RSS {result['peak_rss_mb']:.0f} MiB"
    )


COMMANDS: list[click.Command] = [track_command]
BENCH_COMMANDS: list[click.Command] = [bench_fusion_command]
