"""Simulated detector: ground truth of one view + a :class:`NoiseModel` -> detection tables.

Fully vectorised over all frames of a view. Randomness comes from one
``numpy.random.Generator`` seeded by ``(seed, view, crc32(scene name))``, so the same
seed gives the same detections. Outputs are rounded to the precision of the export
formats (boxes 0.01 px, scores and probabilities 1e-4, keypoints 0.01 px) so that
writing and reading the files gives back exactly the same tables. The ``content`` state
readings come from a second generator (``(seed, view, crc32(scene name), 1)``), drawn after
everything else, so adding them left every other column unchanged.
"""

from __future__ import annotations

import logging
import zlib

import numpy as np

from perception.sim.groundtruth import VISIBLE, ViewTruth
from perception.sim.noise import NoiseModel
from perception.sim.tables import CONTENTS, LABELS, ObjectTable, PoseTable, sort_by_frame
from perception.sim.timeline import Timeline
from perception.sim.world import COLOURS, KINDS, MATERIALS, World

log = logging.getLogger(__name__)

__all__ = ["detect_view", "embedding"]


def embedding(key: str, dim: int) -> np.ndarray:
    """(dim,) float32 unit vector fixed by ``key`` (identity or appearance class)."""
    rng = np.random.default_rng(zlib.crc32(key.encode("utf-8")))
    v = rng.standard_normal(dim)
    return (v / np.linalg.norm(v)).astype(np.float32)


def _noisy_features(base: np.ndarray, sigma: float, rng: np.random.Generator) -> np.ndarray:
    """Rows of ``base`` (N, D) plus isotropic noise of expected norm ``sigma``, renormalised."""
    if sigma <= 0 or len(base) == 0:
        return base.astype(np.float32)
    noisy = base + rng.standard_normal(base.shape) * (sigma / np.sqrt(base.shape[1]))
    return (noisy / np.linalg.norm(noisy, axis=1, keepdims=True)).astype(np.float32)


def _p_detect(h: np.ndarray, vis: np.ndarray, miss: float, mid: float, nm: NoiseModel) -> np.ndarray:
    size = 1.0 / (1.0 + np.exp(-(h - mid) / nm.size_scale))
    occ = np.clip((vis - nm.vis_min) / (1.0 - nm.vis_min), 0.0, 1.0) ** nm.vis_power
    return (1.0 - miss) * size * occ


def _latent(T: int, n: int, rho: float, rng: np.random.Generator) -> np.ndarray:
    """(T, n) stationary AR(1) series of unit variance, correlation ``rho`` between frames."""
    eps = rng.standard_normal((T, n))
    z = np.empty((T, n))
    z[0] = eps[0]
    c = np.sqrt(1.0 - rho * rho)
    for t in range(1, T):
        z[t] = rho * z[t - 1] + c * eps[t]
    return z


def _bad_spells(T: int, n: int, fraction: float, length: float, rng: np.random.Generator) -> np.ndarray:
    """(T, n) bool two-state Markov chains: True in a "bad spell" (stationary share
    ``fraction``, mean spell ``length`` frames), started from the stationary distribution."""
    leave = 1.0 / max(length, 1.0)
    enter = fraction * leave / max(1.0 - fraction, 1e-9)
    u = rng.random((T, n))
    bad = np.empty((T, n), dtype=bool)
    bad[0] = u[0] < fraction
    for t in range(1, T):
        bad[t] = np.where(bad[t - 1], u[t] >= leave, u[t] < enter)
    return bad


def _bursty(p: np.ndarray, t_i: np.ndarray, e_i: np.ndarray, n_ent: int, T: int, nm: NoiseModel,
            rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray | None]:
    """Detection probabilities lowered during each entity's bad spells, and persistent
    jitter offsets (N, 2), when the model asks for temporally correlated errors."""
    persistent = None
    if nm.burst_fraction > 0:
        bad = _bad_spells(T, n_ent, nm.burst_fraction, nm.burst_length, rng)[t_i, e_i]
        p = np.where(bad, p * (1.0 - nm.burst_miss), p)
    if nm.jitter_persistence > 0:
        zx = _latent(T, n_ent, nm.jitter_corr, rng)[t_i, e_i]
        zy = _latent(T, n_ent, nm.jitter_corr, rng)[t_i, e_i]
        persistent = np.stack([zx, zy], axis=1)
    return p, persistent


def _jitter(box: np.ndarray, nm: NoiseModel, rng: np.random.Generator, w: int, h: int,
            persistent: np.ndarray | None = None) -> np.ndarray:
    n = len(box)
    ex, ey = rng.standard_normal(n), rng.standard_normal(n)
    if persistent is not None:  # part of the offset stays with the object from frame to frame
        a = np.sqrt(nm.jitter_persistence)
        b = np.sqrt(1.0 - nm.jitter_persistence)
        ex, ey = b * ex + a * persistent[:, 0], b * ey + a * persistent[:, 1]
    cx = box[:, 0] + box[:, 2] / 2 + ex * nm.jitter_centre * box[:, 2]
    cy = box[:, 1] + box[:, 3] / 2 + ey * nm.jitter_centre * box[:, 3]
    bw = box[:, 2] * np.exp(rng.standard_normal(n) * nm.jitter_scale)
    bh = box[:, 3] * np.exp(rng.standard_normal(n) * nm.jitter_scale)
    x0, y0 = np.clip(cx - bw / 2, 0, w), np.clip(cy - bh / 2, 0, h)
    x1, y1 = np.clip(cx + bw / 2, 0, w), np.clip(cy + bh / 2, 0, h)
    return np.round(np.stack([x0, y0, x1 - x0, y1 - y0], 1), 2).astype(np.float32)


def _attribute_probs(true_idx: np.ndarray, confusion: np.ndarray, nm: NoiseModel,
                     rng: np.random.Generator) -> np.ndarray:
    """(N, C) probabilities: a class drawn from the confusion row gets a confidence in
    ``attr_confidence``, the rest is spread over the other classes like the row."""
    n, c = len(true_idx), confusion.shape[0]
    cum = np.cumsum(confusion[true_idx], axis=1)
    pred = np.minimum((rng.random(n)[:, None] > cum).sum(1), c - 1)
    lo, hi = nm.attr_confidence
    conf = lo + (hi - lo) * rng.random(n)
    rest = confusion[true_idx].copy()
    rest[np.arange(n), pred] = 0.0
    rest_sum = rest.sum(1, keepdims=True)
    rest = np.where(rest_sum > 0, rest / np.where(rest_sum > 0, rest_sum, 1.0), 0.0) * (1.0 - conf)[:, None]
    rest[np.arange(n), pred] = conf + np.where(rest_sum[:, 0] > 0, 0.0, 1.0 - conf)
    return np.round(rest, 4).astype(np.float32)


def _scores(n: int, vis: np.ndarray, nm: NoiseModel, rng: np.random.Generator) -> np.ndarray:
    s = nm.score_mean - 0.25 * (1.0 - vis) + rng.standard_normal(n) * nm.score_sigma
    return np.round(np.clip(s, 0.0, 0.9999), 4).astype(np.float32)


def _object_rows(world: World, vt: ViewTruth, nm: NoiseModel, rng: np.random.Generator) -> dict[str, np.ndarray]:
    t_i, o_i = np.nonzero(vt.obj_reason == VISIBLE)
    box, vis = vt.obj_box[t_i, o_i], vt.obj_vis[t_i, o_i]
    p, persistent = _bursty(_p_detect(box[:, 3], vis, nm.miss_base, nm.size_mid, nm), t_i, o_i,
                            vt.obj_reason.shape[1], vt.obj_reason.shape[0], nm, rng)
    keep = rng.random(len(t_i)) < p
    t_i, o_i, box, vis = t_i[keep], o_i[keep], box[keep], vis[keep]
    persistent = persistent[keep] if persistent is not None else None
    n = len(t_i)
    cam = world.cameras[vt.view]
    score = _scores(n, vis, nm, rng)
    colour_idx = np.array([COLOURS.index(o.attr("colour")) for o in world.objects], dtype=np.int64)
    mat_idx = np.array([MATERIALS.index(o.attr("material")) for o in world.objects], dtype=np.int64)
    label_idx = np.array([LABELS.index(KINDS[o.kind][3]) for o in world.objects], dtype=np.int8)
    base = np.stack([embedding("object:" + "/".join(o.appearance), nm.feature_dim) for o in world.objects])
    return {
        "frame": t_i.astype(np.int32),
        "box": _jitter(box, nm, rng, cam.width, cam.height, persistent),
        "score": score,
        "label": label_idx[o_i],
        "colour": _attribute_probs(colour_idx[o_i], np.asarray(nm.colour_confusion), nm, rng),
        "material": _attribute_probs(mat_idx[o_i], np.asarray(nm.material_confusion), nm, rng),
        "feature": _noisy_features(base[o_i], nm.feature_noise, rng),
        "truth": o_i.astype(np.int32),
    }


def _false_positives(T: int, world: World, view: int, nm: NoiseModel, rng: np.random.Generator) -> dict[str, np.ndarray]:
    counts = rng.poisson(nm.fp_rate, T)
    t_i = np.repeat(np.arange(T), counts).astype(np.int32)
    n = len(t_i)
    cam = world.cameras[view]
    h = rng.uniform(8.0, 28.0, n)
    w = h * rng.uniform(0.6, 1.0, n)
    x = rng.uniform(0, cam.width - w)
    y = rng.uniform(cam.height * 0.2, cam.height - h)
    box = np.round(np.stack([x, y, w, h], 1), 2).astype(np.float32)
    lo, hi = nm.fp_score
    uniform4 = np.full((4, 4), 0.25)
    uniform3 = np.full((3, 3), 1.0 / 3.0)
    return {
        "frame": t_i,
        "box": box,
        "score": np.round(rng.uniform(lo, hi, n), 4).astype(np.float32),
        "label": np.full(n, LABELS.index("cup"), np.int8),
        "colour": _attribute_probs(rng.integers(0, 4, n), uniform4, nm, rng),
        "material": _attribute_probs(rng.integers(0, 3, n), uniform3, nm, rng),
        "feature": _noisy_features(rng.standard_normal((n, nm.feature_dim)) / np.sqrt(nm.feature_dim),
                                   1e-9, rng),
        "truth": np.full(n, -1, np.int32),
    }


def _pose_rows(world: World, vt: ViewTruth, nm: NoiseModel, rng: np.random.Generator) -> dict[str, np.ndarray]:
    t_i, a_i = np.nonzero(vt.agent_reason == VISIBLE)
    box, vis = vt.agent_box[t_i, a_i], vt.agent_vis[t_i, a_i]
    keep = rng.random(len(t_i)) < _p_detect(box[:, 3], vis, nm.person_miss_base, nm.person_size_mid, nm)
    t_i, a_i, box, vis = t_i[keep], a_i[keep], box[keep], vis[keep]
    n = len(t_i)
    cam = world.cameras[vt.view]
    kp = vt.keypoints[t_i, a_i].copy()
    seen = kp[:, :, 2] > 0
    sigma = nm.keypoint_sigma * box[:, 3][:, None] * np.where(seen, 1.0, 3.0)
    kp[:, :, 0] += rng.standard_normal((n, 17)) * sigma
    kp[:, :, 1] += rng.standard_normal((n, 17)) * sigma
    conf = np.where(seen, rng.uniform(0.6, 0.98, (n, 17)), rng.uniform(0.02, 0.35, (n, 17)))
    if nm.clean:
        conf = seen.astype(np.float64)
    kp[:, :, 2] = conf
    kp = np.round(kp, 2).astype(np.float32)
    kp[:, :, 2] = np.round(conf, 4)
    base = np.stack([embedding("agent:" + a.name, nm.feature_dim) for a in world.agents])
    return {
        "frame": t_i.astype(np.int32),
        "box": _jitter(box, nm, rng, cam.width, cam.height),
        "score": _scores(n, vis, nm, rng),
        "keypoints": kp,
        "feature": _noisy_features(base[a_i], nm.feature_noise, rng),
        "truth": a_i.astype(np.int32),
    }


def _true_contents(tl: Timeline) -> np.ndarray:
    """(T, O) int index into :data:`CONTENTS` of each object's content per frame, -1 for
    objects without a ``content`` attribute."""
    out = np.full((tl.n_frames, len(tl.world.objects)), -1, dtype=np.int64)
    for o, spec in enumerate(tl.world.objects):
        value = dict(spec.attributes).get("content")
        if value in CONTENTS:
            out[:, o] = CONTENTS.index(value)
    for f, o, k, v in tl.attr_changes:  # sorted by frame: later changes overwrite
        if k == "content" and v in CONTENTS and out[0, o] >= 0:
            out[f:, o] = CONTENTS.index(v)
    return out


def _content_readings(tl: Timeline, frame: np.ndarray, truth: np.ndarray, nm: NoiseModel,
                      rng: np.random.Generator) -> np.ndarray:
    """(N, 2) float32 content probabilities of detection rows (``frame``, ``truth``): the
    assumed state classifier's reading (``nm.content_confusion``) for objects that have a
    content, zeros for the others and for false positives."""
    out = np.zeros((len(frame), len(CONTENTS)), np.float32)
    true = np.full(len(frame), -1, dtype=np.int64)
    obj = truth >= 0
    true[obj] = _true_contents(tl)[frame[obj], truth[obj]]
    has = true >= 0
    if has.any():
        out[has] = _attribute_probs(true[has], np.asarray(nm.content_confusion), nm, rng)
    return out


def detect_view(tl: Timeline, vt: ViewTruth, nm: NoiseModel, seed: int, scene: str = "") -> tuple[ObjectTable, PoseTable]:
    """Object and person detections of one view over the whole scene."""
    rng = np.random.default_rng([seed, vt.view, zlib.crc32(scene.encode("utf-8"))])
    objs = _object_rows(tl.world, vt, nm, rng)
    fps = _false_positives(tl.n_frames, tl.world, vt.view, nm, rng)
    cols = {k: np.concatenate([objs[k], fps[k]]) for k in objs}
    keep = cols["score"] >= nm.score_threshold
    cols = sort_by_frame({k: v[keep] for k, v in cols.items()})
    poses = _pose_rows(tl.world, vt, nm, rng)
    keep = poses["score"] >= nm.score_threshold
    poses = sort_by_frame({k: v[keep] for k, v in poses.items()})
    state_rng = np.random.default_rng([seed, vt.view, zlib.crc32(scene.encode("utf-8")), 1])
    cols["content"] = _content_readings(tl, cols["frame"], cols["truth"], nm, state_rng)
    return ObjectTable(view=vt.view, **cols), PoseTable(view=vt.view, **poses)
