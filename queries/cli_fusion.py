"""Fusion commands: ``beliefkb track`` (single-view tracker), ``beliefkb fit`` (fusion
parameters from training scenes), ``beliefkb bench fusion``, ``beliefkb bench exp1``
(Experiment 1, Table I).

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
    71 frames, 321 detections -> 10 tracks, 320 boxes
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


def _scenes(dataset: str | None, seed: int | None, scenes: int, frames: int):  # type: ignore[no-untyped-def]
    """(spec, description) of the scenes named by --dataset DIR or --seed S."""
    from kb.errors import BeliefKBError
    from perception.sim.dataset import DatasetSpec
    from queries.exp1 import dataset_spec

    if (dataset is None) == (seed is None):
        raise BeliefKBError("options: found both or neither of --dataset/--seed; expected exactly one")
    if dataset is not None:
        spec = dataset_spec(dataset)
        return spec, f"dataset {dataset} (seed {spec.seed}, {spec.scenes} scenes)"
    return DatasetSpec(scenes=scenes, seed=seed, frames=frames), f"simulated set seed {seed}"


class _Progress:
    """A progress bar on stderr over scenes (silent when not a TTY or when hidden)."""

    def __init__(self, n: int, label: str, hide: bool) -> None:
        import sys

        self.bar = None if hide or not sys.stderr.isatty() else click.progressbar(
            length=n, label=label, file=sys.stderr)  # fmt: skip

    def __enter__(self) -> _Progress:
        if self.bar is not None:
            self.bar.__enter__()
        return self

    def __exit__(self, *exc: object) -> None:
        if self.bar is not None:
            self.bar.__exit__(None, None, None)

    def update(self, *_: object) -> None:
        if self.bar is not None:
            self.bar.update(1)


_SET_OPTIONS = [
    click.option("--dataset", type=click.Path(file_okay=False, exists=True),
                 help="A dataset directory written by `beliefkb sim dataset`."),
    click.option("--seed", type=int, help="Build the simulated set of this seed on the fly instead."),
    click.option("--scenes", type=click.IntRange(1), default=2, show_default=True,
                 help="Scenes of the on-the-fly set (--seed)."),
    click.option("--frames", type=click.IntRange(60), default=2272, show_default=True,
                 help="Frames per scene of the on-the-fly set (--seed)."),
    click.option("--hide-progress", is_flag=True),
]


def _set_options(f):  # type: ignore[no-untyped-def]
    for option in reversed(_SET_OPTIONS):
        f = option(f)
    return f


def _print_table(tab: dict, seeds: list[int]) -> None:
    click.echo(f"queries {tab['queries']} (scenes {', '.join(map(str, seeds))}); "
               f"per bin {' / '.join(str(tab['counts'][b]) for b in ('0', '1', '2', '3'))}")  # fmt: skip
    click.echo(f"{'# interactions':<24}{'0':>7}{'1':>7}{'2':>7}{'3+':>7}{'overall':>9}")
    for name, label in (("without_humans", "parsing w/o humans acc."), ("joint", "joint parsing acc.")):
        row = tab[name]
        cells = "".join(f"{row[b]:>7.3f}" for b in ("0", "1", "2", "3"))
        click.echo(f"{label:<24}{cells}{row['overall']:>9.3f}")


@click.command("exp1")
@_set_options
@click.option("--queries", "n_queries", type=click.IntRange(1), default=2000, show_default=True)
@click.option("--params", type=click.Path(dir_okay=False, exists=True),
              help="params.json from `beliefkb fit` (default: built-in parameters).")  # fmt: skip
@click.option("--bin-by", type=click.Choice(["scene", "between"]), default="scene", show_default=True,
              help="scene: grasps of the object in the whole scene; between: grasps between t and t_q.")  # fmt: skip
@click.option("--mot", is_flag=True, help="Also MOTA / IDF1 per view and global (needs TrackEval).")
@click.option("--failures", is_flag=True,
              help="Also count why joint answers fail (reads the truth: for training scenes).")  # fmt: skip
@click.option("--json", "json_path", type=click.Path(dir_okay=False), help="Write the table here.")
def bench_exp1_command(dataset: str | None, seed: int | None, scenes: int, frames: int, hide_progress: bool,
                       n_queries: int, params: str | None, bin_by: str, mot: bool, failures: bool,
                       json_path: str | None) -> None:  # fmt: skip
    """Experiment 1 (Table I): cross-view localisation queries, joint parsing vs without humans.

    Samples --queries queries q = (k, t, b, t_q) from the ground-truth tracks, answers each
    by the paper's two steps on the joint parse graph (and on the one fused without person
    proposals, --no-humans ablation row), scores IoU > 0.5 in a view showing the object.

    \b
    $ beliefkb bench exp1 --seed 0 --scenes 1 --frames 300 --queries 100 --hide-progress
    queries 100 (scenes 0); per bin ...
    """
    from collections import Counter

    from kb.fusion.config import FusionConfig
    from kb.fusion.fit import load_params
    from perception.sim.dataset import iter_scenes
    from queries.exp1 import run_set, table

    spec, where = _scenes(dataset, seed, scenes, frames)
    config = load_params(params) if params else FusionConfig()
    log.info("exp1 on %s, %d queries, params %s", where, n_queries, params or "built-in")
    seeds: list[int] = []
    with _Progress(spec.scenes, "exp1", hide_progress) as bar:
        parts = run_set(iter_scenes(spec), spec.scenes, n_queries, config, mot=mot, failures=failures,
                        on_scene=lambda s, _p: (seeds.append(s.seed), bar.update()))  # fmt: skip
    tab = table(parts, bin_by)
    per_scene = {str(s): table([p], bin_by) for s, p in zip(seeds, parts, strict=True)}
    for s, p in zip(seeds, parts, strict=True):
        for key in ("mot_joint", "mot_without_humans"):
            if key in p:
                per_scene[str(s)][key] = p[key]
    reasons = sum((p["failures"] for p in parts if "failures" in p), Counter())
    if json_path:
        _write_json(json_path, {"joint": tab["joint"], "without_humans": tab["without_humans"],
                                "queries": tab["queries"], "counts": tab["counts"], "bin_by": bin_by,
                                "scenes": seeds, "per_scene": per_scene, "params": params,
                                **({"failures": [[*k, n] for k, n in reasons.most_common()]} if failures else {})})  # fmt: skip
    _print_table(tab, seeds)
    if failures:
        click.echo("joint failures: count, bin, step 1, step 2, object at t_q, detection at t_q")
        for k, n in reasons.most_common():
            click.echo(f"{n:>6}  {k[0]}  {k[1]:<10}{k[2]:<10}{k[3]:<6}{k[4]}")
    for s, p in zip(seeds, parts, strict=True):
        if "mot_joint" in p:
            cells = ", ".join(f"{m} {p['mot_' + m]['global']['MOTA']:.3f} / {p['mot_' + m]['global']['IDF1']:.3f}"
                              for m in ("joint", "without_humans"))  # fmt: skip
            click.echo(f"scene {s} global MOTA / IDF1: {cells}")


@click.command("fit")
@click.argument("dataset", required=False, type=click.Path(file_okay=False, exists=True))
@click.option("--seed", type=int, help="Fit on the simulated set of this seed (instead of DATASET).")
@click.option("--scenes", type=click.IntRange(1), default=2, show_default=True)
@click.option("--frames", type=click.IntRange(60), default=2272, show_default=True)
@click.option("--queries", "n_queries", type=click.IntRange(1), default=1000, show_default=True,
              help="Experiment 1 queries (training scenes) scoring each grid point.")  # fmt: skip
@click.option("--out", "out", required=True, type=click.Path(dir_okay=False))
@click.option("--hide-progress", is_flag=True)
def fit_command(dataset: str | None, seed: int | None, scenes: int, frames: int, n_queries: int, out: str,
                hide_progress: bool) -> None:  # fmt: skip
    """Fit the fusion's E_ST probabilities and held-by thresholds on TRAINING scenes.

    E_ST from the true held-by sequences; take_after and reach by a small grid scored by
    Experiment 1 (joint parsing) accuracy on the same training scenes. Never pass the
    evaluation scenes. Writes params.json atomically (load with `bench exp1 --params`).

    \b
    $ beliefkb fit --seed 1 --scenes 1 --frames 300 --queries 50 --out /tmp/params.json --hide-progress
    fitted on scenes 1000: take_after ..., reach ... -> /tmp/params.json
    """
    from kb.fusion.fit import GRID, fit_params, save_params
    from perception.sim.dataset import iter_scenes
    from queries.exp1 import run_set, table, training_appearance

    spec, where = _scenes(dataset, seed, scenes, frames)
    train = list(iter_scenes(spec))
    names = [str(s.seed) for s in train]

    def evaluate(cfg) -> float:  # type: ignore[no-untyped-def]
        parts = run_set(train, len(train), n_queries, cfg, joint_only=True)
        return float(table(parts)["joint"]["overall"])

    with _Progress(len(GRID), "fit", hide_progress) as bar:
        def scored(cfg) -> float:  # type: ignore[no-untyped-def]
            value = evaluate(cfg)
            bar.update()
            return value

        fit = fit_params([s.timeline.held_by for s in train], scored, [f"{where}: {n}" for n in names],
                         appearance=training_appearance(train))
    save_params(out, fit)
    click.echo(f"fitted on scenes {', '.join(names)}: take_after {fit.config.take_after}, "
               f"reach {fit.config.reach}, appearance gates {fit.config.appearance_gate:.3f} / "
               f"{fit.config.agent_appearance_gate:.3f} -> {out}")  # fmt: skip


COMMANDS: list[click.Command] = [track_command, fit_command]
BENCH_COMMANDS: list[click.Command] = [bench_fusion_command, bench_exp1_command]
