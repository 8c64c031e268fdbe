"""Perception commands: check a user model, run user models over videos or image folders.

Exports ``COMMANDS`` (top-level commands) and ``BENCH_COMMANDS`` (subcommands of
``beliefkb bench``), attached by :func:`queries.cli._attach`.
"""

from __future__ import annotations

import logging
import sys
from collections.abc import Callable, Iterable, Iterator
from pathlib import Path
from typing import TYPE_CHECKING

import click

if TYPE_CHECKING:
    from perception.readers import Frame, FrameSource
    from perception.records import Detection, Pose

    Runner = Callable[[Iterable[list[Frame]]], Iterator[Detection | Pose]]

log = logging.getLogger(__name__)

COMMANDS: list[click.Command] = []
BENCH_COMMANDS: list[click.Command] = []


@click.group()
def perception() -> None:
    """Perception from pixels: user ONNX models and frame readers."""


@perception.command("check-model")
@click.argument("config", type=click.Path(path_type=Path))
@click.option("--model", type=click.Path(path_type=Path), help="The .onnx file (overrides 'model:' in CONFIG).")
def check_model(config: Path, model: Path | None) -> None:
    """Load a model YAML and its .onnx file, check them, and print what was found.

    \b
    $ beliefkb perception check-model yolov8.yaml --model yolov8n.onnx
    task detector, layout yolov8, input images (1, 3, 640, 640), letterbox rgb
    outputs: output0
    """
    from perception.onnx import load_backend

    backend = load_backend(config, model)
    spec = backend.config.input
    shape = (1, 3, *spec.size)
    click.echo(f"task {backend.config.task}, layout {backend.config.layout}, input "
               f"{backend.session.input_name} {shape}, {spec.resize} {spec.channel_order}")
    click.echo("outputs: " + ", ".join(backend.session.output_names))


def _progress(steps: Iterator[list[Frame]], length: int, hide: bool, label: str) -> Iterator[list[Frame]]:
    if hide or not sys.stderr.isatty():
        yield from steps
        return
    with click.progressbar(steps, length=length, label=label, file=sys.stderr) as bar:
        yield from bar


@perception.command("detect")
@click.argument("views", nargs=-1, required=True, type=click.Path(path_type=Path))
@click.option("--detector", "detector_yaml", type=click.Path(path_type=Path),
              help="Detector model YAML (its 'model:' names the .onnx file); default: the built-in detector.")
@click.option("--pose", "pose_yaml", type=click.Path(path_type=Path), help="Top-down pose model YAML.")
@click.option("--reid", "reid_yaml", type=click.Path(path_type=Path), help="Re-id embedder YAML.")
@click.option("--attributes", "attr_yaml", type=click.Path(path_type=Path), help="Attribute classifier YAML.")
@click.option("--sync", type=click.Choice(["index", "timestamp"]), default="index", show_default=True)
@click.option("--strict", is_flag=True, help="Refuse views of different lengths instead of truncating.")
@click.option("--fps", type=float, default=30.0, show_default=True, help="Frame rate of image folders.")
@click.option("--plate", "plates", multiple=True, type=click.Path(path_type=Path),
              help="Built-in detector: an empty-room image per view (repeat, in view order).")
@click.option("--output-file", "-o", required=True, type=click.Path(path_type=Path), help="JSON Lines output.")
@click.option("--hide-progress", is_flag=True)
def detect(views: tuple[Path, ...], detector_yaml: Path | None, pose_yaml: Path | None, reid_yaml: Path | None,
           attr_yaml: Path | None, sync: str, strict: bool, fps: float, plates: tuple[Path, ...],
           output_file: Path, hide_progress: bool) -> None:
    """Detect cups and people in VIEWS (video files or image folders, one per view).

    The built-in OpenCV detector runs unless --detector gives a user ONNX model;
    --pose, --reid and --attributes add user models on top of either (top-down
    pose over the person boxes, embeddings and attributes of every box). Writes
    one JSON line per detection or pose; prints the sync report and the count.

    \b
    $ beliefkb perception detect cam0.avi cam1.avi --detector det.yaml -o dets.jsonl
    synchronised by index (truncate): 300 steps from view 0: 300 frames, view 1: 300 frames; frames dropped per view: [0, 0]
    1234 records written to dets.jsonl
    """
    from perception.onnx.pipeline import write_jsonl
    from perception.readers import open_view, synchronise

    sources = [open_view(path, view, fps) for view, path in enumerate(views)]
    yamls = (pose_yaml, reid_yaml, attr_yaml)
    run = _builtin_runner(sources, plates, *yamls) if detector_yaml is None else _onnx_runner(detector_yaml, *yamls)
    report, steps = synchronise(sources, by=sync, policy="strict" if strict else "truncate")
    click.echo(report.describe())
    count = write_jsonl(output_file, run(_progress(steps, report.steps, hide_progress, "detect")))
    click.echo(f"{count} records written to {output_file}")


def _builtin_runner(sources: list[FrameSource], plates: tuple[Path, ...], pose_yaml: Path | None,
                    reid_yaml: Path | None, attr_yaml: Path | None) -> Runner:
    from perception.detect.run import detectors_for_views, run_builtin
    from perception.onnx.pipeline import load_models, refine

    detectors = detectors_for_views(sources, plates=plates)
    _, pose, reid, attributes = load_models(None, pose_yaml, reid_yaml, attr_yaml)
    if pose is None and reid is None and attributes is None:
        return lambda steps: run_builtin(steps, detectors)
    return lambda steps: run_builtin(steps, detectors, lambda f, d, p: refine(f, d, p, pose, reid, attributes))


def _onnx_runner(detector_yaml: Path, pose_yaml: Path | None, reid_yaml: Path | None,
                 attr_yaml: Path | None) -> Runner:
    from perception.onnx.pipeline import Models, load_models, run_models

    detector, pose, reid, attributes = load_models(detector_yaml, pose_yaml, reid_yaml, attr_yaml)
    assert detector is not None  # a path was given
    models = Models(detector, pose, reid, attributes)
    return lambda steps: run_models(steps, models)


@click.command("detect")
@click.argument("view", type=click.Path(path_type=Path))
@click.option("--frames", type=int, default=300, show_default=True, help="Frames to time (from the start).")
@click.option("--json", "as_json", is_flag=True, help="Print the figures as one JSON object.")
def bench_detect(view: Path, frames: int, as_json: bool) -> None:
    """Time the built-in detector on one VIEW (video file or image folder), one core.

    \b
    $ beliefkb bench detect cam0.avi --frames 300
    300 frames 640x480: detect 2.10 s (142.9 frames/s wall, 150.2 per CPU second), read 0.41 s
    """
    import json
    import time

    import cv2

    from perception.detect.run import detectors_for_views
    from perception.detect.timing import time_detector
    from perception.readers import open_view

    cv2.setNumThreads(1)
    source = open_view(view, 0)
    detector = detectors_for_views([source])[0]
    start, images = time.perf_counter(), []
    for frame in source:
        images.append(frame.image)
        if len(images) >= frames:
            break
    timing = time_detector(detector, images, read_s=time.perf_counter() - start)
    if as_json:
        click.echo(json.dumps(timing.as_dict(), sort_keys=True))
    else:
        click.echo(f"{timing.frames} frames {timing.width}x{timing.height}: detect {timing.detect_s:.2f} s "
                   f"({timing.fps:.1f} frames/s wall, {timing.cpu_fps:.1f} per CPU second), "
                   f"read {timing.read_s:.2f} s")


COMMANDS.append(perception)
BENCH_COMMANDS.append(bench_detect)
