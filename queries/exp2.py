"""Experiment 2 harness: belief and helping queries sampled from ground truth, scored.

Multi-view: ``queries`` (200) Sally-Anne-type queries over the random 4-view scenes of a
dataset seed (scene seeds ``seed * 1000 + i``), half of them false beliefs where available.
Single-view: 100 queries over the paper's single-view scripts (one camera): true-belief,
false-belief and helping. Each query is built from the ground truth (what the person really
believes, per the simulator's belief model) and answered by :class:`queries.boxquery.BoxQA`
from a parse (the detections pipeline by default; ``truth=True`` is the labelled upper
bound with ground-truth tracks).

Scoring (belief): correct when the believed place of the answer equals the true believed
place and, if a look-alike of the object really rests there at ``t_q`` visible in the answer's
view, the answer box has IoU > 0.5 with one such box. Helping: IoU > 0.5 with the box of the
object the rule base's semantics gives under the true beliefs. Random baseline: a uniformly
chosen object with the query object's attributes at ``t_q``; its *expected* accuracy (share
of look-alikes resting at the believed place) is reported, so it has no sampling noise.
"""

from __future__ import annotations

import logging
from collections.abc import Callable, Iterator
from dataclasses import dataclass

import numpy as np

from perception.sim.beliefs import true_token
from queries.boxquery import BoxQA
from queries.exp2_parse import parse_from_fusion, parse_from_truth, places_of

log = logging.getLogger(__name__)

__all__ = ["Outcome", "iou", "run_exp2", "score_multi_view", "score_single_view"]

VIS = 0.3


@dataclass(frozen=True, slots=True)
class Outcome:
    """One scored query: its form, kind, the query tuple, truth, answer, and scores."""

    scene: str
    kind: str  # "multi_view", "true_belief", "false_belief", "helping"
    query: tuple
    expected: str
    answer: str
    correct: bool
    random: float


def iou(a, b) -> float:  # type: ignore[no-untyped-def]
    """Intersection over union of two ``(x, y, w, h)`` boxes.

    >>> iou((0, 0, 2, 2), (1, 0, 2, 2))
    0.3333333333333333
    """
    ax, ay, aw, ah = a
    bx, by, bw, bh = b
    w = max(0.0, min(ax + aw, bx + bw) - max(ax, bx))
    h = max(0.0, min(ay + ah, by + bh) - max(ay, by))
    inter = w * h
    union = aw * ah + bw * bh - inter
    return inter / union if union > 0 else 0.0


def _lookalikes(scene, o: int) -> list[int]:  # type: ignore[no-untyped-def]
    w = scene.world
    return [j for j, s in enumerate(w.objects) if s.appearance == w.objects[o].appearance]


def _belief_candidates(scene, rng, views: list[int], n: int, per_agent_view: bool):  # type: ignore[no-untyped-def]
    """Yield (o, a, k_o, t_o, k_h, t_h, t_q, place, false?) from ground truth, n draws tried."""
    tl, w = scene.timeline, scene.world
    T, O = tl.held_by.shape
    for _ in range(n):
        o, a, t_q = int(rng.integers(O)), int(rng.integers(len(w.agents))), int(rng.integers(T))
        tok = scene.beliefs.location(w.agents[a].name, w.objects[o].name, t_q)
        if tok is None or tok[0] != "at":
            continue
        k_o = int(rng.choice(views))
        vis_o = np.flatnonzero(scene.truths[k_o].obj_vis[:, o] >= VIS)
        k_h = k_o if per_agent_view else int(rng.choice(views))
        vis_h = np.flatnonzero(scene.truths[k_h].agent_vis[:, a] >= 0.5)
        if len(vis_o) == 0 or len(vis_h) == 0:
            continue
        t_h = t_q if per_agent_view else int(rng.choice(vis_h))
        if per_agent_view and scene.truths[k_h].agent_vis[t_q, a] < 0.5:
            continue
        yield o, a, k_o, int(rng.choice(vis_o)), k_h, t_h, t_q, tok[1], tok != true_token(tl, o, t_q)


def _expected_boxes(scene, o: int, place: str, t: int) -> tuple[list[tuple[int, tuple]], float]:  # type: ignore[no-untyped-def]
    """Visible boxes (view, box) of look-alikes of ``o`` at ``place`` at ``t``; random baseline."""
    tl, w = scene.timeline, scene.world
    p = [pl.name for pl in w.places].index(place)
    like = [j for j in _lookalikes(scene, o) if tl.held_by[t, j] < 0]
    there = [j for j in like if tl.place_of[t, j] == p]
    boxes = [(k, tuple(float(x) for x in vt.obj_box[t, j])) for k, vt in enumerate(scene.truths)
             for j in there if vt.obj_vis[t, j] >= VIS]  # fmt: skip
    return boxes, (len(there) / len(like) if like else 0.0)


def _judge(ans, place: str, boxes: list[tuple[int, tuple]]) -> bool:  # type: ignore[no-untyped-def]
    if ans.place != place:
        return False
    if not boxes:
        return True
    return ans.box is not None and any(k == ans.view and iou(ans.box, b) > 0.5 for k, b in boxes)


def _belief_outcomes(scene, qa: BoxQA, picks: list[tuple], kind_of: Callable) -> list[Outcome]:  # type: ignore[no-untyped-def]
    w = scene.world
    boxes_q = [tuple(float(x) for x in scene.truths[k_o].obj_box[t_o, o]) for o, _, k_o, t_o, *_ in picks]
    boxes_h = [tuple(float(x) for x in scene.truths[k_h].agent_box[t_h, a]) for o, a, _, _, k_h, t_h, *_ in picks]
    queries = [(k_o, t_o, bo, k_h, t_h, bh, t_q)
               for (o, a, k_o, t_o, k_h, t_h, t_q, *_), bo, bh in zip(picks, boxes_q, boxes_h, strict=True)]
    answers = qa.multi_view(queries)
    out = []
    for (o, a, _k, _to, _kh, _th, t_q, place, false), q, ans in zip(picks, queries, answers, strict=True):
        boxes, rnd = _expected_boxes(scene, o, place, t_q)
        ok = _judge(ans, place, boxes)
        exp = f"{w.agents[a].name} believes {w.objects[o].name} at {place} ({len(boxes)} boxes)"
        out.append(Outcome(scene.name, kind_of(false), q, exp, f"view {ans.view} box {ans.box}: {ans.why}",
                           ok, rnd))  # fmt: skip
    return out


def _stratified(cands: Iterator[tuple], n: int) -> list[tuple]:
    """Up to n picks, half false beliefs when there are enough of them."""
    false, true = [], []
    seen = set()
    for c in cands:
        key = (c[0], c[1], c[6])
        if key in seen:
            continue
        seen.add(key)
        (false if c[-1] else true).append(c)
    n_false = min(len(false), n // 2)
    return false[:n_false] + true[: n - n_false]


def score_multi_view(scenes, n_queries: int, seed: int, truth: bool = False) -> list[Outcome]:  # type: ignore[no-untyped-def]
    """Multi-view queries spread evenly over the scenes."""
    scenes = list(scenes)
    out: list[Outcome] = []
    for i, scene in enumerate(scenes):
        n = n_queries // len(scenes) + (1 if i < n_queries % len(scenes) else 0)
        rng = np.random.default_rng([seed, i, 2])
        views = list(range(len(scene.world.cameras)))
        picks = _stratified(_belief_candidates(scene, rng, views, 4000, False), n)
        qa = _qa(scene, truth)
        out += _belief_outcomes(scene, qa, picks, lambda f: "multi_view")
    return out


def _qa(scene, truth: bool) -> BoxQA:  # type: ignore[no-untyped-def]
    parse = parse_from_truth(scene) if truth else parse_from_fusion(scene)
    return BoxQA(scene.world, parse, scene.objects, scene.poses)


def gt_should_give(scene, a: int, x: int, t: int) -> int | None:  # type: ignore[no-untyped-def]
    """The semantics' ``should_give`` (docs/semantics.md, Helping) under the true beliefs."""
    tl, w = scene.timeline, scene.world
    agent = w.agents[a].name
    site = true_token(tl, x, t)
    like = _lookalikes(scene, x)
    intended = x
    if scene.beliefs.location(agent, w.objects[x].name, t) != site:
        alts = sorted((w.objects[j].name, j) for j in like if scene.beliefs.location(agent, w.objects[j].name, t) == site)
        intended = alts[0][1] if alts else x
    keys = [k for k, _ in w.objects[intended].attributes if k not in ("colour", "material")]
    wanted = {k: scene.beliefs.value(agent, w.objects[intended].name, k, t, tl.attributes_at(intended, 0)[k])
              for k in keys}  # fmt: skip
    suitable = [j for j in _lookalikes(scene, intended) if tl.held_by[t, j] < 0
                and all(tl.attributes_at(j, t).get(k) == v for k, v in wanted.items())]  # fmt: skip
    if x in suitable:
        return x
    if not suitable:
        return None
    _, specs = places_of(w)
    px = specs[site[1]].pos if site[0] == "at" else None

    def dist(j: int) -> tuple:
        pj = specs[w.places[int(tl.place_of[t, j])].name].pos
        d = (pj[0] - px[0]) ** 2 + (pj[1] - px[1]) ** 2 if px and pj else 2
        return (d, w.objects[j].name)

    return min(suitable, key=dist)


def _helping_picks(scene, rng, n: int) -> list[tuple[int, int, int]]:  # type: ignore[no-untyped-def]
    """(agent, target, t_q) with the arm out towards the target, the person and the answer
    visible in view 0."""
    tl, w, vt = scene.timeline, scene.world, scene.truths[0]
    cands = []
    for e in scene.events:
        if e.name != "reach":
            continue
        a, x = w.agent_index(e.args[0]), w.object_index(e.args[1])
        held = np.flatnonzero(tl.held_by[e.frame:, x] >= 0)
        end = e.frame + (int(held[0]) if len(held) else 30)
        for t in range(e.frame + 16, end):
            give = gt_should_give(scene, a, x, t)
            if give is not None and vt.agent_vis[t, a] >= 0.5 and vt.obj_vis[t, give] >= VIS:
                cands.append((a, x, t, give))
    if not cands:
        return []
    idx = rng.choice(len(cands), size=min(n, len(cands)), replace=False)
    return [cands[i] for i in sorted(idx.tolist())]


def _helping_outcomes(scene, qa: BoxQA, picks) -> list[Outcome]:  # type: ignore[no-untyped-def]
    w, vt = scene.world, scene.truths[0]
    out = []
    for a, x, t, give in picks:
        b_h = tuple(float(v) for v in vt.agent_box[t, a])
        ans = qa.helping(b_h, t, scene.poses[0])
        truth_box = tuple(float(v) for v in vt.obj_box[t, give])
        ok = ans.box is not None and ans.view == 0 and iou(ans.box, truth_box) > 0.5
        like = [j for j in _lookalikes(scene, x) if scene.timeline.held_by[t, j] < 0]
        exp = f"{w.agents[a].name} reaches {w.objects[x].name}: give {w.objects[give].name} {truth_box}"
        out.append(Outcome(scene.name, "helping", (b_h, t), exp, f"box {ans.box}: {ans.why}", ok,
                           (give in like) / max(len(like), 1)))  # fmt: skip
    return out


def score_single_view(scenes, n_queries: int, seed: int, truth: bool = False) -> list[Outcome]:  # type: ignore[no-untyped-def]
    """Single-view belief (40 %% true, 40 %% false where available) and helping (20 %%) queries."""
    scenes = list(scenes)
    out: list[Outcome] = []
    for i, scene in enumerate(scenes):
        n = n_queries // len(scenes) + (1 if i < n_queries % len(scenes) else 0)
        rng = np.random.default_rng([seed, i, 1])
        n_help = n // 5
        helping = _helping_picks(scene, rng, n_help)
        picks = _stratified(_belief_candidates(scene, rng, [0], 4000, True), n - len(helping))
        qa = _qa(scene, truth)
        out += _belief_outcomes(scene, qa, picks, lambda f: "false_belief" if f else "true_belief")
        out += _helping_outcomes(scene, qa, helping)
    return out


def _acc(rows: list[Outcome]) -> float | None:
    return sum(r.correct for r in rows) / len(rows) if rows else None


def summarise(multi: list[Outcome], single: list[Outcome]) -> dict:
    """The harness's JSON summary (layout of the issue)."""
    by = {k: [r for r in single if r.kind == k] for k in ("true_belief", "false_belief", "helping")}
    return {
        "multi_view": {"joint": _acc(multi), "random": float(np.mean([r.random for r in multi])) if multi else None,
                       "queries": len(multi)},
        "single_view": {**{k: _acc(v) for k, v in by.items()}, "overall": _acc(single),
                        "random": float(np.mean([r.random for r in single])) if single else None,
                        "queries": len(single)},
    }  # fmt: skip


def run_exp2(multi_scenes, single_scenes, seed: int, truth: bool = False,
             n_multi: int = 200, n_single: int = 100) -> tuple[dict, list[Outcome]]:  # type: ignore[no-untyped-def]
    """Score both parts; returns the summary and every outcome."""
    multi = score_multi_view(multi_scenes, n_multi, seed, truth) if n_multi else []
    single = score_single_view(single_scenes, n_single, seed, truth) if n_single else []
    return summarise(multi, single), multi + single
