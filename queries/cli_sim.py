"""Simulator commands: the ``sim`` group (dataset, scene, script, list) and ``bench sim``.

Exports ``COMMANDS`` (top-level commands) and ``BENCH_COMMANDS`` (subcommands of
``beliefkb bench``), attached by :func:`queries.cli._attach`.
"""

from __future__ import annotations

import json
import logging
import sys
import typing
from pathlib import Path

import click

log = logging.getLogger(__name__)

COMMANDS: list[click.Command] = []
BENCH_COMMANDS: list[click.Command] = []


def _progress(n: int, label: str, hide: bool) -> click._termui_impl.ProgressBar[int]:
    """A click progress bar on stderr, silent when hidden or stderr is not a terminal."""
    show = not hide and sys.stderr.isatty()
    out = sys.stderr if show else typing.cast(typing.TextIO, _Null())
    return click.progressbar(length=n, label=label, file=out)


class _Null:
    def write(self, _s: str) -> int:
        return 0

    def flush(self) -> None:
        return None

    def isatty(self) -> bool:
        return False


@click.group()
def sim() -> None:
    """Multi-view world simulator: scenes, ground truth, detections, rendering."""


@sim.command("dataset")
@click.option("--scenes", type=click.IntRange(1), default=None, help="Scenes (default 8; single-view: --scenarios).")
@click.option("--views", type=click.Choice(["1", "2", "4"]), default="4", show_default=True)
@click.option("--seed", type=int, default=0, show_default=True)
@click.option("--frames", type=click.IntRange(1), default=None,
              help="Frames per scene and view [multi-view 2272, single-view 2506].")
@click.option("--noise", default="default", show_default=True, help="Noise preset: clean, default, hard.")
@click.option("--single-view", is_flag=True, help="The single-view subset: the paper's scripted scenarios, one view.")
@click.option("--scenarios", type=click.IntRange(1, 6), default=5, show_default=True,
              help="Scenarios of the single-view subset.")
@click.option("--render", type=click.Choice(["none", "video", "png"]), default="none", show_default=True)
@click.option("--out", type=click.Path(file_okay=False, path_type=Path), required=True)
@click.option("--hide-progress", is_flag=True)
def dataset_cmd(scenes: int | None, views: str, seed: int, frames: int | None, noise: str, single_view: bool,
                scenarios: int, render: str, out: Path, hide_progress: bool) -> None:
    """Build the multi-view (or single-view) dataset under OUT, one directory per scene.

    Prints one line per scene: directory, frames, views, object and person detections.

    \b
    $ beliefkb sim dataset --scenes 1 --frames 60 --seed 0 --out /tmp/ds --hide-progress
    scene_00 frames=60 views=4 objects=... persons=...
    """
    from perception.sim.dataset import DatasetSpec, build_dataset
    from perception.sim.noise import preset

    preset(noise)
    n = scenarios if single_view else (scenes or 8)
    spec = DatasetSpec(scenes=n, views=1 if single_view else int(views), seed=seed,
                       frames=frames or (2506 if single_view else 2272), noise=noise, single_view=single_view)
    per_scene = 1 + (spec.views if render != "none" else 0)  # build, then each rendered view
    with _progress(n * per_scene, "building scenes", hide_progress) as bar:
        def after(scene, d):  # type: ignore[no-untyped-def]
            bar.update(1)
            if render != "none":
                from perception.sim.render import RenderOptions, render_view

                for v in range(spec.views):
                    render_view(scene.timeline, v, d / f"view{v}", render, RenderOptions(seed=scene.seed))
                    bar.update(1)

        index = build_dataset(spec, out, on_scene=after)
    for e in index:
        click.echo(f"{e['dir']} frames={e['frames']} views={e['views']} objects={e['object_detections']} "
                   f"persons={e['person_detections']}")


@sim.command("scene")
@click.argument("script")
@click.option("--seed", type=int, default=0, show_default=True)
@click.option("--views", type=click.Choice(["1", "2", "4"]), default="4", show_default=True)
@click.option("--frames", type=click.IntRange(0), default=0, help="Scene length (0: the script's own).")
@click.option("--noise", default="default", show_default=True)
@click.option("--render", type=click.Choice(["none", "video", "png"]), default="none", show_default=True)
@click.option("--out", type=click.Path(file_okay=False, path_type=Path), required=True)
def scene_cmd(script: str, seed: int, views: str, frames: int, noise: str, render: str, out: Path) -> None:
    """Simulate one SCRIPT (a YAML file or a paper script name) into the scene directory OUT.

    Prints the ground-truth events, one per line: frame, event, witnesses.

    \b
    $ beliefkb sim scene fig5_milk_unseen --out /tmp/milk
    49 enter(h01,room1) h00,h01
    ...
    """
    from perception.sim import build_scene
    from perception.sim.export import write_scene

    scene = build_scene(script, seed=seed, noise=noise, views=int(views), frames=frames)
    d = write_scene(scene, out)
    if render != "none":
        from perception.sim.render import render_scene

        render_scene(scene, d, mode=render)
    for e in scene.events:
        click.echo(f"{e.frame} {e.term} {','.join(e.witnesses)}")


@sim.command("render")
@click.argument("scene_dir", type=click.Path(exists=True, file_okay=False, path_type=Path))
@click.option("--mode", type=click.Choice(["video", "png"]), default="video", show_default=True)
@click.option("--motion-blur", is_flag=True, help="Average each frame with the previous one.")
@click.option("--masks", is_flag=True, help="Also write 16-bit instance label PNGs (viewK/masks/).")
@click.option("--hide-progress", is_flag=True)
def render_cmd(scene_dir: Path, mode: str, motion_blur: bool, masks: bool, hide_progress: bool) -> None:
    """Render the views of an existing SCENE_DIR (re-simulated from its script.yaml).

    Prints the path of each view's video or frame folder.

    \b
    $ beliefkb sim render /tmp/milk --mode png
    /tmp/milk/view0/frames
    ...
    """
    from perception.sim import build_scene
    from perception.sim.formats.fileio import load_json
    from perception.sim.formats.worldmap import read_calibration
    from perception.sim.render import RenderOptions, render_view

    seed = int(load_json(scene_dir / "noise.json")["seed"])
    cams, _ = read_calibration(scene_dir / "calibration.json")
    truth = load_json(scene_dir / "truth.json")
    scene = build_scene(scene_dir / "script.yaml", seed=seed, views=len(cams), frames=int(truth["frames"]))
    opt = RenderOptions(seed=seed, motion_blur=motion_blur)
    with _progress(len(cams), "rendering views", hide_progress) as bar:
        for v in range(len(cams)):
            out = render_view(scene.timeline, v, scene_dir / f"view{v}", mode, opt, masks=masks)
            bar.update(1)
            click.echo(str(out))


@sim.command("script")
@click.option("--seed", type=int, default=0, show_default=True)
@click.option("--frames", type=click.IntRange(1), default=2272, show_default=True)
@click.option("--paper", default=None, help="Print a paper script instead (see `beliefkb sim list`).")
def script_cmd(seed: int, frames: int, paper: str | None) -> None:
    """Print a random scene script (YAML) for SEED, or a paper script with --paper.

    \b
    $ beliefkb sim script --seed 3 --frames 600 | head -2
    name: random_3
    description: random scene, seed ...
    """
    import yaml

    from perception.sim.randomscript import random_script
    from perception.sim.scene import paper_script
    from perception.sim.script import script_to_dict

    s = paper_script(paper) if paper else random_script(seed, frames=frames)
    click.echo(yaml.safe_dump(script_to_dict(s), sort_keys=False), nl=False)


@sim.command("noise-check")
@click.option("--noise", default="default", show_default=True, help="Noise preset to check.")
@click.option("--seeds", default="90001,90002,90003,90004", show_default=True,
              help="Comma-separated random-scene seeds (default: the calibration scenes).")
@click.option("--frames", type=click.IntRange(100), default=2272, show_default=True)
@click.option("--queries", type=click.IntRange(1), default=2000, show_default=True)
@click.option("--calibrate", is_flag=True, help="Bisect the difficulty factor instead (slow).")
def noise_check_cmd(noise: str, seeds: str, frames: int, queries: int, calibrate: bool) -> None:
    """Single-view localisation accuracy of untouched cups under a noise preset.

    The reference localiser and its queries are described in docs/simulator.md
    (Calibration). Prints one line per scene, then the mean.

    \b
    $ beliefkb sim noise-check --seeds 90001 --frames 600 --queries 200
    seed=90001 accuracy=...
    mean=...
    """
    import numpy as np

    from perception.sim import build_scene
    from perception.sim.calibrate import calibrate_scale, reference_accuracy
    from perception.sim.noise import preset
    from perception.sim.randomscript import random_script

    try:
        seed_list = tuple(int(x) for x in seeds.split(","))
    except ValueError as err:
        raise click.BadParameter(f"found {seeds!r}; expected integers separated by commas", param_hint="--seeds") from err
    if calibrate:
        from perception.sim.noise import BURSTY_BASE, NoiseModel

        bases = {"default": NoiseModel(), "bursty": BURSTY_BASE}
        if noise not in bases:
            raise click.BadParameter(f"found {noise!r}; --calibrate works on {sorted(bases)}", param_hint="--noise")
        cal = calibrate_scale(seeds=seed_list, frames=frames, n_queries=queries, base=bases[noise])
        for k, acc in cal.probes:
            click.echo(f"scale={k} accuracy={acc}")
        click.echo(f"best scale={cal.scale} accuracy={cal.accuracy}")
        return
    model = preset(noise)
    accs = []
    for s in seed_list:
        acc = reference_accuracy(build_scene(random_script(s, frames=frames), seed=s, noise=model), queries, seed=s)
        accs.append(acc)
        click.echo(f"seed={s} accuracy={acc:.4f}")
    click.echo(f"mean={float(np.nanmean(accs)):.4f}")


@sim.command("list")
def list_cmd() -> None:
    """List the paper's scripted set-ups with their descriptions.

    \b
    $ beliefkb sim list | head -1
    fig1_sally_anne: Sally-Anne with a marble, a closed box and an open basket
    """
    from perception.sim.scene import PAPER_SCRIPTS, paper_script

    for name in PAPER_SCRIPTS:
        click.echo(f"{name}: {paper_script(name).description}")


@click.command("sim")
@click.option("--scenes", type=click.IntRange(1), default=8, show_default=True)
@click.option("--frames", type=click.IntRange(1), default=2272, show_default=True)
@click.option("--views", type=click.Choice(["1", "2", "4"]), default="4", show_default=True)
@click.option("--json", "json_path", type=click.Path(dir_okay=False, path_type=Path), default=None)
def bench_sim(scenes: int, frames: int, views: str, json_path: Path | None) -> None:
    """Time detection generation for SCENES x VIEWS x FRAMES (simulation, ground truth, noise).

    \b
    $ beliefkb bench sim --scenes 1 --frames 300
    view_frames=1200 seconds=... view_frames_per_s=... peak_rss_mb=...
    """
    from perception.sim.benchmark import run_detection_bench

    res = run_detection_bench(scenes, frames, int(views))
    if json_path is not None:
        from perception.sim.formats.fileio import atomic_write_text

        atomic_write_text(json_path, json.dumps(res, sort_keys=True) + "\n")
    click.echo(" ".join(f"{k}={v}" for k, v in sorted(res.items())))


COMMANDS.append(sim)
BENCH_COMMANDS.append(bench_sim)
