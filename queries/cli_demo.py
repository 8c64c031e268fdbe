"""Demo commands: ``beliefkb demo`` (the Figure 3 video demo) and ``beliefkb run`` (own data).

Exports ``COMMANDS`` and ``BENCH_COMMANDS``, attached by :func:`queries.cli._attach`.
``beliefkb demo --text`` runs the text Sally-Anne demo of :mod:`queries.cli_core`.
"""

from __future__ import annotations

import json
import logging
from pathlib import Path

import click

from kb.errors import BeliefKBError

log = logging.getLogger(__name__)

COMMANDS: list[click.Command] = []
BENCH_COMMANDS: list[click.Command] = []


class DemoFailed(BeliefKBError):
    """An unexpected failure inside the pipeline, reported as one line (exit 2)."""


def _guarded(step: str, fn, *args):  # type: ignore[no-untyped-def]
    """Run ``fn``; user errors pass through, anything else becomes a one-line :class:`DemoFailed`."""
    try:
        return fn(*args)
    except BeliefKBError:
        raise
    except Exception as err:
        log.debug("%s failed", step, exc_info=True)
        raise DemoFailed(
            f"{step} failed: {type(err).__name__}: {err} (run with -vv for the traceback)"
        ) from err


def _summary(pipe) -> None:  # type: ignore[no-untyped-def]
    for qa in pipe.answers:
        verdict = {True: "correct", False: "WRONG", None: ""}[qa.correct]
        truth = f"   (truth: {qa.truth}: {verdict})" if qa.truth else ""
        click.echo(f"? {qa.question}")
        for answer, why in zip(qa.answers, qa.explanations, strict=False):
            click.echo(f"  {answer}{truth}")
            if why:
                click.echo(f"    because: {why}")
    click.echo("timings (s): " + json.dumps(pipe.timings.as_dict(), sort_keys=True))


@click.command()
@click.option(
    "--out",
    "out",
    default="demo-out",
    show_default=True,
    type=click.Path(path_type=Path),
    help="Folder for videos, report.html and kb.json.",
)
@click.option("--seed", default=0, show_default=True, help="Seed of the renderer's noise.")
@click.option(
    "--scene",
    "scene",
    default="fig3_twin_cups",
    show_default=True,
    help="Scene script: a paper set-up name (beliefkb sim list) or a YAML file.",
)
@click.option(
    "--stride",
    default=3,
    show_default=True,
    type=click.IntRange(1, 30),
    help="Process every N-th simulator frame (the videos hold only those).",
)
@click.option(
    "--frames",
    default=0,
    show_default=True,
    type=click.IntRange(0),
    help="Cut or pad the scene to this many frames (0: the script's own).",
)
@click.option("--hide-progress", is_flag=True, help="No progress bars.")
@click.option("--text", is_flag=True, help="Run the text Sally-Anne demo instead (no video).")
@click.pass_context
def demo(
    ctx: click.Context,
    out: Path,
    seed: int,
    scene: str,
    stride: int,
    frames: int,
    hide_progress: bool,
    text: bool,
) -> None:
    """Simulate the paper's Figure 3 scene, render four videos, detect, fuse, reason, report.

    \b
    $ beliefkb demo --out demo-out
    ? Where is c00 now?
    ...
    wrote demo-out/report.html
    """
    if text:
        from queries.cli_core import demo as text_demo

        ctx.invoke(text_demo)
        return
    from queries.demo_sim import DemoOptions, run_demo

    opt = DemoOptions(
        out=out, seed=seed, scene=scene, stride=stride, frames=frames, hide_progress=hide_progress
    )
    pipe = _guarded("demo", run_demo, opt)
    _summary(pipe)
    click.echo(f"wrote {out / 'report.html'} and {out / 'kb.json'}")


@click.command("run")
@click.argument("views", nargs=-1, type=click.Path(exists=True, path_type=Path))
@click.option(
    "--calibration",
    required=True,
    type=click.Path(exists=True, path_type=Path),
    help="calibration.json (cameras per view, docs/simulator.md).",
)
@click.option(
    "--places",
    required=True,
    type=click.Path(exists=True, path_type=Path),
    help="place_map.json (rooms and places, docs/simulator.md).",
)
@click.option(
    "--detections",
    type=click.Path(exists=True, path_type=Path),
    help="JSON Lines records of 'beliefkb perception detect' instead of running the built-in detector.",
)
@click.option("--coco", multiple=True, type=click.Path(exists=True, path_type=Path),
              help="COCO results JSON of one view's objects; repeat once per view, in view order.")
@click.option("--alphapose", multiple=True, type=click.Path(exists=True, path_type=Path),
              help="AlphaPose JSON of one view's people; repeat once per view, in view order.")
@click.option("--mot", multiple=True, type=click.Path(exists=True, path_type=Path),
              help="MOTChallenge det.txt of one view's objects; repeat once per view.")
@click.option("--mot-people", multiple=True, type=click.Path(exists=True, path_type=Path),
              help="MOTChallenge det.txt of one view's people; repeat once per view.")
@click.option(
    "--rules",
    "rules",
    multiple=True,
    type=click.Path(exists=True, path_type=Path),
    help="Extra rule file (.lp); repeatable.",
)
@click.option(
    "--ask",
    "queries",
    multiple=True,
    metavar="QUERY",
    help="Query to answer in the report (default: at(O, P) for every object); repeatable.",
)
@click.option(
    "--sync",
    type=click.Choice(["index", "timestamp"]),
    default="index",
    show_default=True,
    help="Synchronise the views by frame index or by timestamps (docs/perception.md).",
)
@click.option(
    "--strict", is_flag=True, help="Refuse views of different lengths instead of truncating."
)
@click.option(
    "--fps", type=float, default=30.0, show_default=True, help="Frame rate of image folders."
)
@click.option("--out", "out", default="run-out", show_default=True, type=click.Path(path_type=Path))
@click.option("--hide-progress", is_flag=True, help="No progress bars.")
def run(
    views: tuple[Path, ...],
    calibration: Path,
    places: Path,
    detections: Path | None,
    coco: tuple[Path, ...],
    alphapose: tuple[Path, ...],
    mot: tuple[Path, ...],
    mot_people: tuple[Path, ...],
    rules: tuple[Path, ...],
    queries: tuple[str, ...],
    sync: str,
    strict: bool,
    fps: float,
    out: Path,
    hide_progress: bool,
) -> None:
    """Run the pipeline on your own VIEWS (videos or image folders, one per view, in view order).

    \b
    $ beliefkb run cam0.mp4 cam1.mp4 --calibration calibration.json --places place_map.json
    ? at(o3, P)
      P = table1
    ...
    wrote run-out/report.html and run-out/kb.json
    """
    from queries.demo_user import RunOptions, run_user, view_files

    opt = RunOptions(
        out=out,
        calibration=calibration,
        places=places,
        views=views,
        detections=detections,
        view_files=view_files(coco, alphapose, mot, mot_people),
        rules=rules,
        queries=queries,
        sync=sync,
        strict=strict,
        fps=fps,
        hide_progress=hide_progress,
    )
    pipe = _guarded("run", run_user, opt)
    _summary(pipe)
    click.echo(f"wrote {out / 'report.html'} and {out / 'kb.json'}")


COMMANDS += [demo, run]
