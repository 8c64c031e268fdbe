"""Experiment 1 of the paper: cross-view object localisation queries (Table I).

A query ``q = (k, t, b, t_q)`` names the object shown in view ``k`` at frame ``t`` in
box ``b`` and asks where it is at frame ``t_q``; the answer is ``(k_a, b_a)``, a view and
a box. Queries are sampled from the simulator's ground-truth tracks
(:func:`sample_queries`); the joint parse graph is built by :class:`kb.fusion.JointFusion`
from detections only (the ``truth`` columns are used here, for sampling and scoring).

Answering (:func:`answer_queries`) follows the paper's two steps:

1. the object ``i`` of the robot parse graph of view ``k`` at ``t`` nearest to ``b``
   (box centre distance, pixels): the entity of the nearest detection that the fusion
   assigned, or of an entity projected into the view (entities not detected there);
2. the box of ``i`` at ``t_q``: a detection of view ``k'`` assigned to ``i`` at ``t_q``
   (highest score if several views have one); if none, ``i``'s joint position at
   ``t_q`` projected into the view where ``i`` was detected most recently (box size of
   that detection), snapped to that view's nearest detection within half a box height;
   a held ``i`` is answered by a box on its holder's carrying wrist in a view where the
   holder's own torso does not hide it (:mod:`queries.exp1_held`), else snapped to the
   detection nearest its hand-height position in any view.

Scoring (:func:`score`): correct when the answered view is one where the object is
visible at ``t_q`` (``obj_reason == VISIBLE``) and the IoU with its ground-truth box in
*that* view exceeds 0.5. An object visible in two views may be answered in either. An
object visible in no view at ``t_q`` (held out of view, in a closed box, in the other
room's blind spot) has no ground-truth box, so such ``t_q`` are never sampled: ``t_q``
is drawn among frames where the object is at least 30 % visible in some view, and
``(k, t)`` among frames where it is at least 30 % visible in view ``k``.

The number of interactions of a query (Table I's columns 0, 1, 2, 3+) is, by default
(``bin_by="scene"``), the number of times the object is grasped in the whole scene
(:meth:`perception.sim.api.Scene.interactions`), the paper's "how many times the object
was interacted by agents"; ``bin_by="between"`` counts only the grasps between
``min(t, t_q)`` and ``max(t, t_q)``, the ones the answer has to follow.
"""

from __future__ import annotations

import logging
from collections.abc import Sequence
from dataclasses import dataclass, replace

import numpy as np

from kb.fusion.batch import CameraRig, ViewBatch
from kb.fusion.config import FusionConfig
from kb.fusion.joint import FusionResult, JointFusion
from queries.exp1_held import held_snap, wrist_box

log = logging.getLogger(__name__)

__all__ = ["BINS", "Queries", "answer_queries", "fuse_scene", "run_scene", "sample_queries", "score",
           "table", "training_appearance"]  # fmt: skip

BINS = ("0", "1", "2", "3")  # "3" = 3 or more
MIN_VISIBILITY = 0.3
IOU_MIN = 0.5
VISIBLE = 0  # perception.sim.groundtruth.VISIBLE


@dataclass(frozen=True, slots=True)
class Queries:
    """Sampled queries of one scene, one row each.

    Attributes
    ----------
    view, obj, t, t_q : numpy.ndarray
        (Q,) int64 query view ``k``, true object index, query frame ``t``, asked frame ``t_q``.
    box : numpy.ndarray
        (Q, 4) float64 ground-truth box ``b`` (x, y, w, h pixels) of the object in view ``k`` at ``t``.
    interactions : numpy.ndarray
        (Q,) int64 grasps of the object between ``t`` and ``t_q``.
    scene_interactions : numpy.ndarray
        (Q,) int64 grasps of the object over the whole scene.
    """

    view: np.ndarray
    obj: np.ndarray
    t: np.ndarray
    t_q: np.ndarray
    box: np.ndarray
    interactions: np.ndarray
    scene_interactions: np.ndarray

    def __len__(self) -> int:
        return len(self.view)


def _grasps_before(held_by: np.ndarray) -> np.ndarray:
    """(T + 1, O) int64: grasps of each object in frames ``< f`` (row f)."""
    held = held_by >= 0
    start = np.concatenate([held[:1], held[1:] & ~held[:-1]]).astype(np.int64)
    return np.concatenate([np.zeros((1, held.shape[1]), np.int64), np.cumsum(start, axis=0)])


def sample_queries(scene, n: int, rng: np.random.Generator) -> Queries:  # type: ignore[no-untyped-def]
    """Draw ``n`` queries uniformly over (view, frame, object) shown at least 30 % (see module doc)."""
    vis = np.stack([vt.obj_vis for vt in scene.truths])  # (V, T, O)
    shown = vis >= MIN_VISIBILITY
    cand = np.argwhere(shown)  # (k, t, o)
    anywhere = shown.any(axis=0)  # (T, O)
    if len(cand) == 0 or n <= 0:
        z = np.zeros(0, np.int64)
        return Queries(z, z, z, z, np.zeros((0, 4)), z, z)
    pick = cand[rng.integers(len(cand), size=n)]
    k, t, o = pick[:, 0], pick[:, 1], pick[:, 2]
    t_q = np.empty(n, np.int64)
    for i, obj in enumerate(o.tolist()):
        frames = np.flatnonzero(anywhere[:, obj])
        t_q[i] = frames[rng.integers(len(frames))]
    grasps = _grasps_before(scene.timeline.held_by)
    lo, hi = np.minimum(t, t_q), np.maximum(t, t_q)
    inter = grasps[hi + 1, o] - grasps[lo + 1, o]
    box = np.stack([scene.truths[kk].obj_box[tt, oo] for kk, tt, oo in zip(k, t, o, strict=True)])
    return Queries(k.astype(np.int64), o.astype(np.int64), t.astype(np.int64), t_q, box.astype(np.float64),
                   inter.astype(np.int64), grasps[-1, o].astype(np.int64))  # fmt: skip


def _empty(batch: ViewBatch) -> ViewBatch:
    """The same batch with no proposals (the ablation without human parsing)."""
    return ViewBatch(view=batch.view[:0], uv=batch.uv[:0], height=batch.height[:0], score=batch.score[:0],
                     feature=batch.feature[:0], attr_prob=tuple(a[:0] for a in batch.attr_prob),
                     index=batch.index[:0])  # fmt: skip


def fuse_scene(scene, config: FusionConfig, humans: bool = True) -> FusionResult:  # type: ignore[no-untyped-def]
    """Joint parse graph of a simulated scene; ``humans=False`` drops every person proposal."""
    from queries.fusion_sim import scene_batches, surfaces_of

    cfg = replace(config, surfaces=surfaces_of(scene.world), hiding=hiding_of(scene.world))
    fusion = JointFusion(scene.world.cameras, cfg, n_attr=2)
    for t, (objects, agents) in enumerate(scene_batches(scene)):
        fusion.step_batch(t, objects, agents if humans else _empty(agents))
    return fusion.result()


def hiding_of(world) -> np.ndarray:  # type: ignore[no-untyped-def]
    """(S,) bool over :func:`queries.fusion_sim.surfaces_of`'s places: the containers (contents may be unseen)."""
    return np.array([p.kind == "container" for p in world.places], dtype=bool)


class _Index:
    """Lookup of the fusion's assigned object detections and joint positions by frame."""

    def __init__(self, scene, res: FusionResult) -> None:  # type: ignore[no-untyped-def]
        a = res.assigned[res.assigned[:, 2] == 0]
        rows = [
            np.searchsorted(scene.objects[v].frame, f) + i
            for v, f, i in zip(a[:, 0], a[:, 1], a[:, 3], strict=True)
        ]
        boxes = [scene.objects[v].box for v in range(len(scene.objects))]
        scores = [scene.objects[v].score for v in range(len(scene.objects))]
        order = np.lexsort((a[:, 0], a[:, 1]))
        self.view, self.frame, self.entity = a[order, 0], a[order, 1], a[order, 4]
        rows_arr = np.asarray(rows, np.int64)[order] if rows else np.zeros(0, np.int64)
        self.box = np.array([boxes[v][r] for v, r in zip(self.view, rows_arr, strict=True)],
                            np.float64).reshape(-1, 4)  # fmt: skip
        self.score = np.array(
            [scores[v][r] for v, r in zip(self.view, rows_arr, strict=True)], np.float64
        )
        self.res = res
        g = res.assigned[res.assigned[:, 2] == 1]
        self.a_view, self.a_frame, self.a_ent = g[:, 0], g[:, 1], g[:, 4]
        self.a_row = np.array([np.searchsorted(scene.poses[v].frame, f) + i
                               for v, f, i in zip(g[:, 0], g[:, 1], g[:, 3], strict=True)], np.int64)  # fmt: skip
        self.poses = scene.poses
        self.rig = CameraRig(scene.world.cameras)
        self.tables = scene.objects
        self.snap = True

    def raw_boxes(self, view: int, frame: int) -> np.ndarray:
        """(M, 4) every detection box of ``view`` at ``frame`` (assigned or not)."""
        table = self.tables[view]
        lo, hi = np.searchsorted(table.frame, [frame, frame + 1])
        return np.asarray(table.box[lo:hi], np.float64)

    def at(self, frame: int) -> slice:
        lo, hi = np.searchsorted(self.frame, [frame, frame + 1])
        return slice(int(lo), int(hi))

    def held(self, frame: int, row: int) -> bool:
        """Whether the ``row``-th joint-track row of ``frame`` is held by an agent."""
        return self.holder(frame, row) > 0

    def holder(self, frame: int, row: int) -> int:
        """``s`` of the ``row``-th joint-track row of ``frame`` (0 free, j held by agent j - 1)."""
        lo = int(np.searchsorted(self.res.frame, frame))
        return int(self.res.holder[lo + row])

    def positions(self, frame: int) -> tuple[np.ndarray, np.ndarray]:
        lo, hi = np.searchsorted(self.res.frame, [frame, frame + 1])
        return self.res.entity[lo:hi], self.res.position[lo:hi]

    def project(self, points: np.ndarray, view: int) -> np.ndarray:
        """(N, 2) pixel of world points (N, 3) in ``view``; NaN outside the image."""
        uvw = self.rig.P[view, :, :3] @ points.T + self.rig.P[view, :, 3:]
        uv = (uvw[:2] / uvw[2]).T
        ok = self.rig.visible(points)[view]
        uv[~ok] = np.nan
        return uv


def _centre(box: np.ndarray) -> np.ndarray:
    return box[..., :2] + box[..., 2:] / 2


def _locate(ix: _Index, view: int, t: int, box: np.ndarray) -> int:
    """Step 1: the entity of view ``view``'s parse graph at ``t`` nearest to ``box``; -1 if none."""
    s = ix.at(t)
    here = ix.view[s] == view
    ents = [ix.entity[s][here]]
    cents = [_centre(ix.box[s][here])]
    ent, pos = ix.positions(t)
    extra = ~np.isin(ent, ents[0])
    if extra.any():
        uv = ix.project(pos[extra], view)
        ok = np.isfinite(uv[:, 0])
        ents.append(ent[extra][ok])
        cents.append(uv[ok] - np.array([0.0, 8.0]))  # ground point -> about a cup's box centre
    e, c = np.concatenate(ents), np.concatenate(cents)
    if len(e) == 0:
        return -1
    return int(e[np.argmin(np.sum((c - _centre(box)) ** 2, axis=1))])


def _recent_box(ix: _Index, entity: int, t_q: int) -> tuple[int, np.ndarray] | None:
    """View and box of the detection of ``entity`` nearest in time to ``t_q``, at or before it first."""
    mine = np.flatnonzero(ix.entity == entity)
    if len(mine) == 0:
        return None
    before = mine[ix.frame[mine] <= t_q]
    j = before[-1] if len(before) else mine[0]
    return int(ix.view[j]), ix.box[j]


def _answer_one(ix: _Index, entity: int, t_q: int) -> tuple[int, np.ndarray]:
    """Step 2: ``(k_a, b_a)`` of ``entity`` at ``t_q``; view -1 when nothing can be said."""
    s = ix.at(t_q)
    mine = np.flatnonzero(ix.entity[s] == entity)
    if len(mine):
        j = mine[np.argmax(ix.score[s][mine])]
        return int(ix.view[s][j]), ix.box[s][j]
    recent = _recent_box(ix, entity, t_q)
    ent, pos = ix.positions(t_q)
    at = np.flatnonzero(ent == entity)
    if recent is None or len(at) == 0:
        return -1, np.zeros(4)
    if ix.snap and ix.held(t_q, int(at[0])):
        found = wrist_box(ix, ix.holder(t_q, int(at[0])) - 1, t_q, entity)
        if found is not None:
            return found
        found = held_snap(ix, pos[at[0]], t_q, recent[1][3])
        if found is not None:
            return found
    view, box = recent
    uv = ix.project(pos[at], view)[0]
    if not np.isfinite(uv[0]):
        return -1, np.zeros(4)
    w, h = box[2], box[3]
    guess = np.array([uv[0] - w / 2, uv[1] - h, w, h])
    if ix.snap:
        cand = ix.raw_boxes(view, t_q)
        if len(cand):
            d = np.linalg.norm(_centre(cand) - _centre(guess), axis=1)
            if d.min() <= 0.5 * h:
                return view, cand[int(d.argmin())]
    return view, guess


def answer_queries(scene, res: FusionResult, q: Queries) -> tuple[np.ndarray, np.ndarray]:  # type: ignore[no-untyped-def]
    """(Q,) answered views (-1 = no answer) and (Q, 4) boxes by the paper's two steps."""
    ix = _Index(scene, res)
    views = np.full(len(q), -1, np.int64)
    boxes = np.zeros((len(q), 4))
    for i in range(len(q)):
        entity = _locate(ix, int(q.view[i]), int(q.t[i]), q.box[i])
        if entity >= 0:
            views[i], boxes[i] = _answer_one(ix, entity, int(q.t_q[i]))
    return views, boxes


def score(scene, q: Queries, views: np.ndarray, boxes: np.ndarray) -> np.ndarray:  # type: ignore[no-untyped-def]
    """(Q,) bool: answered view shows the object at ``t_q`` and IoU with its true box > 0.5."""
    from perception.sim.calibrate import iou

    ok = np.zeros(len(q), bool)
    for i in np.flatnonzero(views >= 0).tolist():
        vt = scene.truths[int(views[i])]
        tq, o = int(q.t_q[i]), int(q.obj[i])
        if vt.obj_reason[tq, o] == VISIBLE:
            ok[i] = bool(iou(boxes[i], vt.obj_box[tq, o].astype(np.float64)) > IOU_MIN)
    return ok


def run_scene(scene, n: int, config: FusionConfig, seed: int,  # type: ignore[no-untyped-def]
              joint_only: bool = False, mot: bool = False, failures: bool = False) -> dict:  # fmt: skip
    """Sample ``n`` queries of one scene and score joint parsing and the ablation without humans.

    With ``mot``, also ``"mot_<model>"``: :func:`mot_metrics` of each model's parse graph; with
    ``failures``, ``"failures"``: why the joint model's wrong answers failed
    (:func:`queries.exp1_failures.failure_reasons`, reads the truth: training scenes).
    """
    q = sample_queries(scene, n, np.random.default_rng(seed))
    out = {"between": q.interactions, "scene": q.scene_interactions}
    models = (("joint", True),) if joint_only else (("joint", True), ("without_humans", False))
    for name, humans in models:
        res = fuse_scene(scene, config, humans)
        out[name] = score(scene, q, *answer_queries(scene, res, q))
        if mot:
            out[f"mot_{name}"] = mot_metrics(scene, res)
        if failures and humans:
            from queries.exp1_failures import failure_reasons

            out["failures"] = failure_reasons(scene, res, q, out[name])
    return out


def table(parts: Sequence[dict[str, np.ndarray]], bin_by: str = "scene") -> dict[str, object]:
    """Table I: accuracy per interaction bin and overall, both models, and the query count."""
    inter = np.concatenate([p[bin_by] for p in parts]) if parts else np.zeros(0, np.int64)
    out: dict[str, object] = {"queries": len(inter)}
    bins = np.minimum(inter, 3)
    out["counts"] = {b: int(np.sum(bins == int(b))) for b in BINS}
    for name in ("joint", "without_humans"):
        if parts and name not in parts[0]:
            continue
        ok = np.concatenate([p[name] for p in parts]) if parts else np.zeros(0, bool)
        row = {
            b: (float(ok[bins == int(b)].mean()) if np.any(bins == int(b)) else float("nan"))
            for b in BINS
        }
        row["overall"] = float(ok.mean()) if len(ok) else float("nan")
        out[name] = row
    return out


def dataset_spec(path: str):  # type: ignore[no-untyped-def]
    """The :class:`perception.sim.dataset.DatasetSpec` recorded in ``DIR/index.json``.

    A dataset directory is rebuilt from its spec (the simulator is deterministic: the
    same spec gives byte-identical detection files), so the harness reads the scene's
    own detections and ground truth without re-parsing every file.
    """
    import json
    from pathlib import Path

    from kb.errors import BeliefKBError
    from perception.sim.dataset import DatasetSpec

    index = Path(path) / "index.json"
    try:
        spec = json.loads(index.read_text(encoding="utf-8"))["spec"]
        return DatasetSpec(**spec)
    except (OSError, KeyError, TypeError, json.JSONDecodeError) as err:
        msg = (f"{index}: cannot read the dataset spec ({err!r}); expected a directory written by "
               "`beliefkb sim dataset --out DIR`")  # fmt: skip
        raise BeliefKBError(msg) from err


def run_set(scenes, n_scenes: int, n_queries: int, config: FusionConfig,  # type: ignore[no-untyped-def]
            on_scene=None, joint_only: bool = False, mot: bool = False,
            failures: bool = False) -> list[dict]:  # fmt: skip
    """Score ``n_queries`` queries spread evenly over ``n_scenes`` scenes (an iterable); one part each."""
    parts = []
    for i, scene in enumerate(scenes):
        n = n_queries // n_scenes + (1 if i < n_queries % n_scenes else 0)
        parts.append(run_scene(scene, n, config, seed=scene.seed, joint_only=joint_only, mot=mot,
                               failures=failures))  # fmt: skip
        if on_scene is not None:
            on_scene(scene, parts[-1])
    return parts


def mot_metrics(scene, res: FusionResult) -> dict[str, dict[str, float]]:  # type: ignore[no-untyped-def]
    """MOTA / IDF1 / IDSW per view and global: :func:`queries.exp1_mot.mot_metrics`."""
    from queries.exp1_mot import mot_metrics as metrics

    return metrics(scene, res)


def training_appearance(scenes):  # type: ignore[no-untyped-def]
    """Training detections' appearance: :func:`queries.exp1_train.training_appearance`."""
    from queries.exp1_train import training_appearance as appearance

    return appearance(scenes)
