"""Experiment 2 commands: ask-box; bench exp2.

Exports ``COMMANDS`` (top-level commands) and ``BENCH_COMMANDS`` (subcommands of
``beliefkb bench``), attached by :func:`queries.cli._attach`.
"""

from __future__ import annotations

import json
import logging
from pathlib import Path

import click

from kb.errors import PerceptionInputError

log = logging.getLogger(__name__)


def _write_json(path: str, data: object) -> None:
    from perception.fileio import atomic_write_text

    atomic_write_text(path, json.dumps(data, indent=2, sort_keys=True) + "\n")


def _box(text: str) -> tuple[float, float, float, float]:
    parts = text.split(",")
    if len(parts) != 4:
        raise PerceptionInputError(f"box '{text}': expected x,y,w,h (pixels)")
    try:
        return tuple(float(p) for p in parts)  # type: ignore[return-value]
    except ValueError as err:
        raise PerceptionInputError(f"box '{text}': expected four numbers x,y,w,h") from err


def _scenes_from_dir(root: Path):  # type: ignore[no-untyped-def]
    """Scenes of a dataset directory, re-simulated from script.yaml and noise.json's seed."""
    from perception.sim import build_scene

    dirs = sorted(d for d in root.glob("scene_*") if (d / "script.yaml").exists())
    if not dirs:
        raise PerceptionInputError(f"{root}: no scene_NN/script.yaml; expected a `beliefkb sim dataset` output")
    for d in dirs:
        meta = json.loads((d / "noise.json").read_text())
        views = len(json.loads((d / "calibration.json").read_text())["views"])
        yield build_scene(d / "script.yaml", seed=int(meta["seed"]), views=views)


def _drawer(root: Path, per_kind: int):  # type: ignore[no-untyped-def]
    """on_answer callback: PNGs of the first ``per_kind`` queries of each kind (and
    correctness), named KIND_ok|wrong_SCENE_N.png."""
    import cv2

    from perception.fileio import atomic_write_bytes
    from queries.exp2_draw import draw_query

    root.mkdir(parents=True, exist_ok=True)
    count: dict[tuple[str, bool], int] = {}

    def on_answer(scene, outcome, answer, true_box) -> None:  # type: ignore[no-untyped-def]
        key = (outcome.kind, outcome.correct)
        if count.get(key, 0) >= per_kind:
            return
        count[key] = count.get(key, 0) + 1
        q = outcome.query if len(outcome.query) == 7 else None
        if q is None:
            return
        _, png = cv2.imencode(".png", draw_query(scene, q, answer, true_box))
        name = f"{outcome.kind}_{'ok' if outcome.correct else 'wrong'}_{scene.name}_{count[key]}.png"
        atomic_write_bytes(root / name, png.tobytes())

    return on_answer


@click.command("exp2")
@click.option("--dataset", type=click.Path(exists=True, file_okay=False), help="Multi-view dataset directory.")
@click.option("--single-dataset", type=click.Path(exists=True, file_okay=False),
              help="Single-view dataset directory (default with --dataset: built from --seed).")
@click.option("--seed", type=int, default=0, show_default=True, help="Dataset seed (scenes seed*1000+i).")
@click.option("--scenes", type=int, default=8, show_default=True, help="Multi-view scenes built from --seed.")
@click.option("--frames", type=int, default=2272, show_default=True)
@click.option("--multi", "n_multi", type=int, default=200, show_default=True)
@click.option("--single", "n_single", type=int, default=100, show_default=True)
@click.option("--truth", is_flag=True, help="UPPER BOUND: ground-truth tracks instead of the detections.")
@click.option("--json", "json_out", type=click.Path(dir_okay=False), help="Summary JSON to write.")
@click.option("--failures", type=click.Path(dir_okay=False), help="JSON list of the wrong answers.")
@click.option("--single-scenes", type=int, default=6, show_default=True,
              help="Single-view paper scripts built from --seed (5: without fig5_milk_seen, as before).")
@click.option("--draw", "draw_dir", type=click.Path(file_okay=False),
              help="Directory for pictures of the first --draw-n belief queries of each kind.")
@click.option("--draw-n", type=int, default=2, show_default=True)
@click.option("--sampling", type=click.Choice(["sally-anne", "all"]), default="sally-anne", show_default=True,
              help="sally-anne: belief queries about moved objects, spread over beliefs, a fifth helping "
                   "overall; all: the earlier sampling (any object, a fifth helping per scene).")
def bench_exp2(dataset, single_dataset, seed, scenes, frames, n_multi, n_single, truth, json_out, failures,
               single_scenes, draw_dir, draw_n, sampling):  # type: ignore[no-untyped-def]
    """Experiment 2: multi-view and single-view belief and helping queries.

    \b
    $ beliefkb bench exp2 --seed 0 --json exp2.json --failures fails.json
    """
    from perception.sim.dataset import DatasetSpec, iter_scenes
    from queries.exp2 import run_exp2

    multi = (_scenes_from_dir(Path(dataset)) if dataset
             else iter_scenes(DatasetSpec(scenes=scenes, views=4, seed=seed, frames=frames)))  # fmt: skip
    single = (_scenes_from_dir(Path(single_dataset)) if single_dataset
              else iter_scenes(DatasetSpec(scenes=single_scenes, views=1, seed=seed, frames=2506, single_view=True)))
    on_answer = _drawer(Path(draw_dir), draw_n) if draw_dir else None
    summary, rows = run_exp2(multi, single, seed, truth, n_multi, n_single, sampling, on_answer)
    summary["sampling"] = sampling
    summary["source"] = "ground-truth tracks (upper bound)" if truth else "detections -> fusion -> events -> rules"
    click.echo(json.dumps(summary, indent=2, sort_keys=True))
    if json_out:
        _write_json(json_out, {k: summary[k] for k in ("multi_view", "single_view")})
    if failures:
        _write_json(failures, [{"scene": r.scene, "kind": r.kind, "query": repr(r.query), "expected": r.expected,
                                "answer": r.answer, "diagnosis": r.diagnosis, "needs_state": r.needs_state}
                                for r in rows if not r.correct])  # fmt: skip


@click.command("ask-box")
@click.argument("script")
@click.option("--seed", type=int, default=0, show_default=True, help="Noise seed of the simulated scene.")
@click.option("--views", type=int, default=4, show_default=True)
@click.option("--object", "obj", required=True, help="VIEW:FRAME:x,y,w,h of the object.")
@click.option("--person", required=True, help="VIEW:FRAME:x,y,w,h of the person.")
@click.option("--at", "t_q", type=int, required=True, help="Query frame t_q.")
@click.option("--truth", is_flag=True, help="Ground-truth tracks instead of the detections.")
@click.option("--draw", type=click.Path(dir_okay=False), help="PNG of the query (object, person, answer).")
def ask_box(script, seed, views, obj, person, t_q, truth, draw):  # type: ignore[no-untyped-def]
    """Where does PERSON think OBJECT is at frame --at? (the paper's multi-view box query)

    \b
    $ beliefkb ask-box fig3_twin_cups --object 0:100:300,200,12,20 --person 0:100:250,150,60,200 --at 900
    """
    from perception.sim import build_scene
    from queries.boxquery import BoxQA
    from queries.exp2_parse import parse_from_fusion, parse_from_truth

    def spec(text: str) -> tuple[int, int, tuple]:
        parts = text.split(":")
        if len(parts) != 3 or not parts[0].isdigit() or not parts[1].isdigit():
            raise PerceptionInputError(f"'{text}': expected VIEW:FRAME:x,y,w,h")
        return int(parts[0]), int(parts[1]), _box(parts[2])

    (k_o, t_o, b_o), (k_h, t_h, b_h) = spec(obj), spec(person)
    scene = build_scene(script, seed=seed, views=views)
    if not 0 <= t_q < scene.n_frames or max(t_o, t_h) >= scene.n_frames:
        raise PerceptionInputError(f"frames {t_o}, {t_h}, {t_q}: expected 0..{scene.n_frames - 1}")
    if max(k_o, k_h) >= views:
        raise PerceptionInputError(f"views {k_o}, {k_h}: expected 0..{views - 1}")
    parse = parse_from_truth(scene) if truth else parse_from_fusion(scene)
    query = (k_o, t_o, b_o, k_h, t_h, b_h, t_q)
    ans = BoxQA(scene.world, parse, scene.objects, scene.poses).multi_view([query])[0]
    if draw:
        import cv2

        from perception.fileio import atomic_write_bytes
        from queries.exp2_draw import draw_query

        ok, png = cv2.imencode(".png", draw_query(scene, query, ans))
        atomic_write_bytes(draw, png.tobytes())
    click.echo(json.dumps({"view": ans.view, "box": ans.box, "place": ans.place, "object": ans.obj,
                           "person": ans.agent, "why": ans.why}))  # fmt: skip


COMMANDS: list[click.Command] = [ask_box]
BENCH_COMMANDS: list[click.Command] = [bench_exp2]
