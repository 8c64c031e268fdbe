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
from queries.exp2_diagnose import EntityTruth, classify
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
    diagnosis: str = ""
    needs_state: bool = False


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


def _moved(scene) -> np.ndarray:
    """(T, O) bool: object o has left its initial place (held or elsewhere) at or before t."""
    tl = scene.timeline
    changed = (tl.held_by >= 0) | (tl.place_of != tl.place_of[0])
    return np.maximum.accumulate(changed, axis=0)


def _belief_candidates(scene, rng, views: list[int], n: int, per_agent_view: bool,  # type: ignore[no-untyped-def]
                       sampling: str = "sally-anne"):
    """Yield (o, a, k_o, t_o, k_h, t_h, t_q, place, false?) from ground truth, n draws tried.

    ``sampling="sally-anne"``: only objects that have been moved by ``t_q`` (the question
    of the Sally-Anne task); ``"all"``: any object (the harness before 2026-12-13)."""
    tl, w = scene.timeline, scene.world
    T, O = tl.held_by.shape
    moved = _moved(scene) if sampling == "sally-anne" else np.ones((T, O), dtype=bool)
    for _ in range(n):
        o, a, t_q = int(rng.integers(O)), int(rng.integers(len(w.agents))), int(rng.integers(T))
        tok = scene.beliefs.location(w.agents[a].name, w.objects[o].name, t_q)
        if tok is None or tok[0] != "at" or not moved[t_q, o]:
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


def _belief_outcomes(scene, qa: BoxQA, picks: list[tuple], kind_of: Callable,  # type: ignore[no-untyped-def]
                     on_answer: Callable | None = None) -> list[Outcome]:
    w = scene.world
    boxes_q = [tuple(float(x) for x in scene.truths[k_o].obj_box[t_o, o]) for o, _, k_o, t_o, *_ in picks]
    boxes_h = [tuple(float(x) for x in scene.truths[k_h].agent_box[t_h, a]) for o, a, _, _, k_h, t_h, *_ in picks]
    queries = [(k_o, t_o, bo, k_h, t_h, bh, t_q)
               for (o, a, k_o, t_o, k_h, t_h, t_q, *_), bo, bh in zip(picks, boxes_q, boxes_h, strict=True)]
    answers = qa.multi_view(queries)
    truth = EntityTruth(scene, qa.parse)
    out = []
    for (o, a, _k, _to, _kh, _th, t_q, place, false), q, ans in zip(picks, queries, answers, strict=True):
        boxes, rnd = _expected_boxes(scene, o, place, t_q)
        ok = _judge(ans, place, boxes)
        exp = f"{w.agents[a].name} believes {w.objects[o].name} at {place} ({len(boxes)} boxes)"
        why = ""
        if not ok:
            lo, la = qa.locate_object(q[0], q[1], q[2]), qa.locate_agent(q[3], q[4], q[5])
            why = (f"{classify(ans, place, w.objects[o].name, w.agents[a].name, lo, la, truth)}; "
                   f"located {lo}={truth.obj(lo)} {la}={truth.agent(la)}; answered {ans.obj}={truth.obj(ans.obj)}")
        out.append(Outcome(scene.name, kind_of(false), q, exp, f"view {ans.view} box {ans.box}: {ans.why}",
                           ok, rnd, why))  # fmt: skip
        if on_answer is not None:
            on_answer(scene, out[-1], ans, boxes[0] if boxes else None)
    return out


def _diverse(cands: list[tuple], n: int) -> list[tuple]:
    """Up to n candidates, round-robin over (object, agent, believed place): the first draw of
    every such belief, then the second, ... (so one long-held belief does not fill a scene)."""
    by: dict[tuple, list[tuple]] = {}
    for c in cands:
        by.setdefault((c[0], c[1], c[7]), []).append(c)
    out: list[tuple] = []
    depth = 0
    while len(out) < n and any(len(v) > depth for v in by.values()):
        out += [v[depth] for v in by.values() if len(v) > depth][: n - len(out)]
        depth += 1
    return out


def _stratified(cands: Iterator[tuple], n: int, diverse: bool = True) -> list[tuple]:
    """Up to n picks, half false beliefs when there are enough of them; distinct
    (object, agent, t_q); with ``diverse``, spread over distinct beliefs (:func:`_diverse`)."""
    false, true = [], []
    seen = set()
    for c in cands:
        key = (c[0], c[1], c[6])
        if key in seen:
            continue
        seen.add(key)
        (false if c[-1] else true).append(c)
    take = _diverse if diverse else (lambda rows, k: rows[:k])
    picked_false = take(false, n // 2)
    return picked_false + take(true, n - len(picked_false))


def _split(n: int, k: int) -> list[int]:
    """n spread over k parts, the first ones one larger."""
    return [n // k + (1 if i < n % k else 0) for i in range(k)] if k else []


def score_multi_view(scenes, n_queries: int, seed: int, truth: bool = False,  # type: ignore[no-untyped-def]
                     sampling: str = "sally-anne", on_answer: Callable | None = None) -> list[Outcome]:
    """Multi-view queries spread evenly over the scenes."""
    scenes = list(scenes)
    out: list[Outcome] = []
    for i, (scene, n) in enumerate(zip(scenes, _split(n_queries, len(scenes)), strict=True)):
        rng = np.random.default_rng([seed, i, 2])
        views = list(range(len(scene.world.cameras)))
        picks = _stratified(_belief_candidates(scene, rng, views, 4000, False, sampling), n, sampling != "all")
        qa = _qa(scene, truth)
        out += _belief_outcomes(scene, qa, picks, lambda f: "multi_view", on_answer)
    return out


def _qa(scene, truth: bool) -> BoxQA:  # type: ignore[no-untyped-def]
    parse = parse_from_truth(scene) if truth else parse_from_fusion(scene)
    return BoxQA(scene.world, parse, scene.objects, scene.poses)


def gt_should_give(scene, a: int, x: int, t: int, states: bool = True) -> int | None:  # type: ignore[no-untyped-def]
    """The semantics' ``should_give`` (docs/semantics.md, Helping) under the true beliefs
    (``states=False``: as if objects' mutable states, a milk box's content, were not known)."""
    tl, w = scene.timeline, scene.world
    agent = w.agents[a].name
    site = true_token(tl, x, t)
    like = _lookalikes(scene, x)
    intended = x
    if scene.beliefs.location(agent, w.objects[x].name, t) != site:
        alts = sorted((w.objects[j].name, j) for j in like if scene.beliefs.location(agent, w.objects[j].name, t) == site)
        intended = alts[0][1] if alts else x
    keys = [k for k, _ in w.objects[intended].attributes if states and k not in ("colour", "material")]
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


def _helping_cands(scene) -> list[tuple[int, int, int, int]]:  # type: ignore[no-untyped-def]
    """(agent, target, t_q, give) with the arm out towards the target (from 16 frames into the
    reach until the grasp), the person and the object to give visible in view 0."""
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
    return cands


def _helping_picks(scene, rng, n: int, cands: list | None = None) -> list[tuple[int, int, int, int]]:  # type: ignore[no-untyped-def]
    """Up to n of :func:`_helping_cands`, drawn without replacement, in frame order."""
    cands = _helping_cands(scene) if cands is None else cands
    if not cands:
        return []
    idx = rng.choice(len(cands), size=min(n, len(cands)), replace=False)
    return [cands[i] for i in sorted(idx.tolist())]


def needs_state(scene, a: int, x: int, t: int) -> bool:  # type: ignore[no-untyped-def]
    """Whether the helping answer depends on objects' mutable state (a milk box emptied):
    :func:`gt_should_give` differs when states are ignored. From the detections such an
    answer needs the milk boxes' ``content`` readings (queries/exp2_state.py)."""
    return gt_should_give(scene, a, x, t) != gt_should_give(scene, a, x, t, states=False)


def _helping_outcomes(scene, qa: BoxQA, picks) -> list[Outcome]:  # type: ignore[no-untyped-def]
    w, vt = scene.world, scene.truths[0]
    truth = EntityTruth(scene, qa.parse)
    out = []
    for a, x, t, give in picks:
        b_h = tuple(float(v) for v in vt.agent_box[t, a])
        ans = qa.helping(b_h, t, scene.poses[0])
        truth_box = tuple(float(v) for v in vt.obj_box[t, give])
        ok = ans.box is not None and ans.view == 0 and iou(ans.box, truth_box) > 0.5
        like = [j for j in _lookalikes(scene, x) if scene.timeline.held_by[t, j] < 0]
        exp = f"{w.agents[a].name} reaches {w.objects[x].name}: give {w.objects[give].name} {truth_box}"
        why = "" if ok else f"agent {ans.agent}={truth.agent(ans.agent)}; give {ans.obj}={truth.obj(ans.obj)}"
        out.append(Outcome(scene.name, "helping", (b_h, t), exp, f"box {ans.box}: {ans.why}", ok,
                           (give in like) / max(len(like), 1), why, needs_state(scene, a, x, t)))  # fmt: skip
    return out


def score_single_view(scenes, n_queries: int, seed: int, truth: bool = False,  # type: ignore[no-untyped-def]
                      sampling: str = "sally-anne", on_answer: Callable | None = None) -> list[Outcome]:
    """Single-view helping (a fifth of the queries, spread over the scenes that have a reach
    to ask about) and belief queries (the rest, spread over every scene; half false beliefs
    where available). ``sampling="all"``: the harness before 2026-12-13 (a fifth helping per
    scene, belief about any object)."""
    scenes = list(scenes)
    rngs = [np.random.default_rng([seed, i, 1]) for i in range(len(scenes))]
    if sampling == "all":
        per_scene = _split(n_queries, len(scenes))
        helping = [_helping_picks(sc, rng, n // 5) for sc, rng, n in zip(scenes, rngs, per_scene, strict=True)]
    else:
        pools = [_helping_cands(sc) for sc in scenes]
        with_reach = [i for i, p in enumerate(pools) if p]
        quota = dict(zip(with_reach, _split(n_queries // 5, len(with_reach)), strict=True))
        helping = [_helping_picks(sc, rng, quota.get(i, 0), pool)
                   for i, (sc, rng, pool) in enumerate(zip(scenes, rngs, pools, strict=True))]  # fmt: skip
    cands = [list(_belief_candidates(sc, rng, [0], 4000, True, sampling)) for sc, rng in zip(scenes, rngs, strict=True)]
    if sampling == "all":
        n_belief = [n - len(h) for n, h in zip(per_scene, helping, strict=True)]
    else:  # every scene its share, the share of scenes with too few candidates to the others
        room = [len(_stratified(iter(c), n_queries)) for c in cands]
        n_belief = _fill(n_queries - sum(len(h) for h in helping), room)
    out: list[Outcome] = []
    for scene, c, h, n in zip(scenes, cands, helping, n_belief, strict=True):
        picks = _stratified(iter(c), n, sampling != "all")
        qa = _qa(scene, truth)
        out += _belief_outcomes(scene, qa, picks, lambda f: "false_belief" if f else "true_belief", on_answer)
        out += _helping_outcomes(scene, qa, h)
    return out


def _fill(n: int, room: list[int]) -> list[int]:
    """n spread as evenly as possible over parts of capacity ``room``.

    >>> _fill(10, [0, 2, 50])
    [0, 2, 8]
    """
    got = [0] * len(room)
    while n > 0:
        open_ = [i for i in range(len(room)) if got[i] < room[i]]
        if not open_:
            break
        for i, k in zip(open_, _split(n, len(open_)), strict=True):
            add = min(k, room[i] - got[i])
            got[i] += add
            n -= add
    return got


def _acc(rows: list[Outcome]) -> float | None:
    return sum(r.correct for r in rows) / len(rows) if rows else None


def summarise(multi: list[Outcome], single: list[Outcome]) -> dict:
    """The harness's JSON summary (layout of the issue), plus the helping queries whose answer
    needs a perceived state change (``helping_needs_state``: how many) and the single-view
    accuracy without them (``overall_perceivable``)."""
    by = {k: [r for r in single if r.kind == k] for k in ("true_belief", "false_belief", "helping")}
    seeable = [r for r in single if not r.needs_state]
    return {
        "multi_view": {"joint": _acc(multi), "random": float(np.mean([r.random for r in multi])) if multi else None,
                       "queries": len(multi)},
        "single_view": {**{k: _acc(v) for k, v in by.items()}, "overall": _acc(single),
                        "random": float(np.mean([r.random for r in single])) if single else None,
                        "queries": len(single), "helping_needs_state": len(single) - len(seeable),
                        "overall_perceivable": _acc(seeable)},
    }  # fmt: skip


def run_exp2(multi_scenes, single_scenes, seed: int, truth: bool = False, n_multi: int = 200,  # type: ignore[no-untyped-def]
             n_single: int = 100, sampling: str = "sally-anne",
             on_answer: Callable | None = None) -> tuple[dict, list[Outcome]]:
    """Score both parts; returns the summary and every outcome (``sampling``: see
    :func:`score_single_view`; ``on_answer(scene, outcome, answer, true_box)`` is called
    after each belief query, e.g. to draw it)."""
    multi = score_multi_view(multi_scenes, n_multi, seed, truth, sampling, on_answer) if n_multi else []
    single = score_single_view(single_scenes, n_single, seed, truth, sampling, on_answer) if n_single else []
    return summarise(multi, single), multi + single
