"""``beliefkb run``: the video pipeline of :mod:`queries.demo` on a user's own data.

Inputs: one video file or image folder per view (the built-in detector runs on them), or a
JSON Lines records file written by ``beliefkb perception detect`` (detections and poses of
any detector; then the videos are optional and only used for the report's frames); the
calibration (``calibration.json``) and the place map (``place_map.json``) in the formats of
``docs/simulator.md`` (``beliefkb sim export`` writes both; so does ``beliefkb demo``);
optional rule files. Writes ``OUT/kb.json`` (:meth:`queries.engine.KB.save`) and
``OUT/report.html``. Identities are named ``o<k>`` / ``a<k>``.
"""

from __future__ import annotations

import json
import logging
import time
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from kb.errors import PerceptionInputError
from perception.records import Detection, Pose
from queries.demo import (
    Pipeline,
    ask_query,
    default_names,
    fuse,
    progress,
    read_and_detect,
    reason,
    scenario_places,
)

log = logging.getLogger(__name__)

__all__ = ["RunOptions", "read_records", "run_user"]


@dataclass(frozen=True, slots=True)
class RunOptions:
    """Options of ``beliefkb run``."""

    out: Path
    calibration: Path
    places: Path
    views: tuple[Path, ...] = ()
    detections: Path | None = None
    rules: tuple[Path, ...] = ()
    queries: tuple[str, ...] = ()
    sync: str = "index"
    strict: bool = False
    fps: float = 30.0
    hide_progress: bool = False


def _record(row: dict, where: str) -> Detection | Pose:  # type: ignore[type-arg]
    try:
        feature = np.asarray(row["feature"], np.float32) if "feature" in row else None
        box = tuple(float(v) for v in row["box"])
        if row["kind"] == "pose":
            return Pose(
                int(row["view"]),
                int(row["frame"]),
                box,
                float(row["score"]),  # type: ignore[arg-type]
                np.asarray(row["keypoints"], np.float32).reshape(17, 3),
                feature,
            )
        return Detection(
            int(row["view"]),
            int(row["frame"]),
            box,
            float(row["score"]),  # type: ignore[arg-type]
            str(row.get("label", "object")),
            dict(row.get("attributes", {})),
            feature,
        )
    except (KeyError, TypeError, ValueError) as err:
        raise PerceptionInputError(
            f"{where}: bad record ({type(err).__name__}: {err}); expected kind, view, "
            "frame, box [x, y, w, h], score (and keypoints for poses)"
        ) from err


def read_records(
    path: Path, n_views: int
) -> tuple[list[list[list[Detection]]], list[list[list[Pose]]]]:
    """[step][view] cups (every non-person detection) and poses of a JSON Lines records file."""
    records = []
    try:
        lines = Path(path).read_text().splitlines()
    except OSError as err:
        raise PerceptionInputError(f"{path}: cannot read the records file ({err})") from err
    for i, line in enumerate(lines, 1):
        if line.strip():
            try:
                records.append(_record(json.loads(line), f"{path}:{i}"))
            except json.JSONDecodeError as err:
                raise PerceptionInputError(
                    f"{path}:{i}: not JSON ({err}); expected one record per line"
                ) from err
    bad = [r for r in records if not 0 <= r.view < n_views]
    if bad:
        raise PerceptionInputError(
            f"{path}: record of view {bad[0].view}; the calibration has {n_views} views"
        )
    steps = 1 + max((r.frame for r in records), default=-1)
    cups: list[list[list[Detection]]] = [[[] for _ in range(n_views)] for _ in range(steps)]
    poses: list[list[list[Pose]]] = [[[] for _ in range(n_views)] for _ in range(steps)]
    for r in records:
        if isinstance(r, Pose):
            poses[r.frame][r.view].append(r)
        elif r.label != "person":
            cups[r.frame][r.view].append(r)
    return cups, poses


def run_user(opt: RunOptions) -> Pipeline:
    """The pipeline on user data; writes ``kb.json`` and ``report.html`` into ``opt.out``."""
    from perception.sim.formats.worldmap import read_calibration, read_place_map
    from queries.report import write_report

    cameras, _ = read_calibration(opt.calibration)
    rooms_t, _, places = read_place_map(opt.places)
    if opt.views and len(opt.views) != len(cameras):
        raise PerceptionInputError(
            f"{opt.calibration}: {len(cameras)} calibrated views, but {len(opt.views)} "
            "videos given; expected one video or image folder per view, in view order"
        )
    if not opt.views and opt.detections is None:
        raise PerceptionInputError(
            "run: no input; expected videos / image folders or --detections FILE"
        )
    pipe = Pipeline(
        name=Path(opt.out).name or "run", stride=1, cameras=cameras, videos=list(opt.views)
    )
    if opt.detections is not None:
        start = time.perf_counter()
        pipe.cups, pipe.poses = read_records(opt.detections, len(cameras))
        pipe.timings.read = time.perf_counter() - start
        pipe.sync = f"{len(pipe.cups)} steps read from {opt.detections}"
    else:
        policy = "strict" if opt.strict else "truncate"
        read_and_detect(pipe, opt.hide_progress, by=opt.sync, policy=policy, fps=opt.fps)
    if not pipe.cups:
        raise PerceptionInputError("run: the input has no frames; expected at least one")
    place_specs, regions = scenario_places(places)
    fuse(pipe, np.array([[*p.region, p.z] for p in places]).reshape(-1, 5), opt.hide_progress)
    default_names(pipe)
    rooms = [(r.name, r.x0, r.y0, r.x1, r.y1) for r in rooms_t]
    reason(pipe, pipe.name, rooms, place_specs, regions, [str(p) for p in opt.rules])
    queries: Sequence[str] = opt.queries or [f"at({o}, P)" for o in pipe.kb.scenario.objects]
    for q in progress(queries, len(queries), "ask      ", opt.hide_progress):
        ask_query(pipe, q)
    start = time.perf_counter()
    Path(opt.out).mkdir(parents=True, exist_ok=True)
    pipe.kb.save(Path(opt.out) / "kb.json")
    write_report(pipe, Path(opt.out) / "report.html", rooms)
    pipe.timings.report = time.perf_counter() - start
    return pipe
