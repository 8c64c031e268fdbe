"""``beliefkb run``: the video pipeline of :mod:`queries.demo` on a user's own data.

Inputs: one video file or image folder per view (the built-in detector runs on them), or a
JSON Lines records file written by ``beliefkb perception detect`` (detections and poses of
any detector), or detection files per view (COCO results, AlphaPose JSON, MOTChallenge det,
:mod:`perception.detection_files`); with records or detection files the videos are optional
and only used for the report's frames; the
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
from perception.detection_files import ViewFiles, read_view_files
from perception.records import Detection, Pose
from queries.demo import (
    Pipeline,
    default_names,
    fuse,
    progress,
    read_and_detect,
    reason,
    scenario_places,
)
from queries.demo_answers import ask_query

log = logging.getLogger(__name__)

__all__ = ["RunOptions", "read_detection_files", "read_records", "run_user", "view_files"]


@dataclass(frozen=True, slots=True)
class RunOptions:
    """Options of ``beliefkb run``."""

    out: Path
    calibration: Path
    places: Path
    views: tuple[Path, ...] = ()
    detections: Path | None = None
    view_files: tuple[ViewFiles, ...] = ()  # per view, in view order (perception.detection_files)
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


def _steps(
    objects: list[Detection], people: list[Pose], n_views: int
) -> tuple[list[list[list[Detection]]], list[list[list[Pose]]]]:
    """[step][view] cups and poses; the step is the record's frame index."""
    steps = 1 + max((r.frame for r in (*objects, *people)), default=-1)
    cups: list[list[list[Detection]]] = [[[] for _ in range(n_views)] for _ in range(steps)]
    poses: list[list[list[Pose]]] = [[[] for _ in range(n_views)] for _ in range(steps)]
    for d in objects:
        cups[d.frame][d.view].append(d)
    for p in people:
        poses[p.frame][p.view].append(p)
    return cups, poses


def _consistent_features(records: list, what: str, notes: list[str]) -> list:  # type: ignore[type-arg]
    """The records, without features unless every one has a feature of the same length
    (the fusion compares features across views)."""
    from dataclasses import replace

    dims = {None if r.feature is None else len(r.feature) for r in records}
    if len(dims) <= 1:
        return records
    note = (f"{what}: appearance features of lengths {sorted(map(str, dims))} across the files; "
            "features left out (the fusion needs one length for all)")
    log.warning(note)
    notes.append(note)
    return [replace(r, feature=None) for r in records]


def read_detection_files(
    files: Sequence[ViewFiles], n_views: int, notes: list[str]
) -> tuple[list[list[list[Detection]]], list[list[list[Pose]]]]:
    """[step][view] cups (every non-person object) and poses of each view's detection files."""
    objects: list[Detection] = []
    people: list[Pose] = []
    for f in files:
        o, p = read_view_files(f)
        objects += o
        people += p
    if people and all(not p.keypoints[:, 2].any() for p in people):
        notes.append("people have boxes but no keypoints (no AlphaPose file)")
    objects = _consistent_features(objects, "objects", notes)
    people = _consistent_features(people, "people", notes)
    return _steps(objects, people, n_views)


def view_files(
    coco: Sequence[Path] = (),
    alphapose: Sequence[Path] = (),
    mot: Sequence[Path] = (),
    mot_people: Sequence[Path] = (),
) -> tuple[ViewFiles, ...]:
    """One :class:`ViewFiles` per view from the repeated options (each given in view order)."""
    given = {"--coco": coco, "--alphapose": alphapose, "--mot": mot, "--mot-people": mot_people}
    counts = {k: len(v) for k, v in given.items() if v}
    if len(set(counts.values())) > 1:
        shown = ", ".join(f"{k} x{n}" for k, n in counts.items())
        raise PerceptionInputError(
            f"run: {shown}; expected the same number of files (one per view, in view order) "
            "for each kind given"
        )
    n = max(counts.values(), default=0)

    def at(files: Sequence[Path], v: int) -> Path | None:
        return Path(files[v]) if files else None

    return tuple(ViewFiles(v, at(coco, v), at(mot, v), at(alphapose, v), at(mot_people, v))
                 for v in range(n))  # fmt: skip


def _read_inputs(pipe: Pipeline, opt: RunOptions, n_views: int) -> None:
    """Records file, detection files, or the built-in detector on the views."""
    start = time.perf_counter()
    if opt.detections is not None:
        pipe.cups, pipe.poses = read_records(opt.detections, n_views)
        pipe.sync = f"{len(pipe.cups)} steps read from {opt.detections}"
    elif opt.view_files:
        if opt.sync != "index" or opt.strict:
            note = "detection files are synchronised by their frame numbers; --sync/--strict ignored"
            log.warning(note)
            pipe.notes.append(note)
        pipe.cups, pipe.poses = read_detection_files(opt.view_files, n_views, pipe.notes)
        pipe.sync = f"{len(pipe.cups)} steps (frame indices) read from detection files of {n_views} views"
    else:
        policy = "strict" if opt.strict else "truncate"
        read_and_detect(pipe, opt.hide_progress, by=opt.sync, policy=policy, fps=opt.fps)
        return
    pipe.timings.read = time.perf_counter() - start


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
    if opt.detections is not None and opt.view_files:
        raise PerceptionInputError(
            f"run: --detections {opt.detections} and per-view detection files given; "
            "expected one of them"
        )
    if opt.view_files and len(opt.view_files) != len(cameras):
        raise PerceptionInputError(
            f"{opt.calibration}: {len(cameras)} calibrated views, but detection files for "
            f"{len(opt.view_files)} views; expected one file per view of each kind, in view order"
        )
    if not opt.views and opt.detections is None and not opt.view_files:
        raise PerceptionInputError(
            "run: no input; expected videos / image folders, --detections FILE, or per-view "
            "--coco / --alphapose / --mot / --mot-people files"
        )
    pipe = Pipeline(
        name=Path(opt.out).name or "run", stride=1, cameras=cameras, videos=list(opt.views)
    )
    _read_inputs(pipe, opt, len(cameras))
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
