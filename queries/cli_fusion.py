"""Fusion commands: ``beliefkb track`` (single-view tracker on MOTChallenge detections).

Exports ``COMMANDS`` (top-level commands) and ``BENCH_COMMANDS`` (subcommands of
``beliefkb bench``), attached by :func:`queries.cli._attach`.
"""

from __future__ import annotations

import logging
import time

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


COMMANDS: list[click.Command] = [track_command]
BENCH_COMMANDS: list[click.Command] = []
