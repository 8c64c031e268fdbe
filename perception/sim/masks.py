"""Instance label images: which entity each pixel of a rendered frame shows.

:func:`label_frame` draws the same geometry as the renderer (cylinder and cuboid
silhouettes, body capsules, furniture faces), in the same far-to-near order, with flat
labels instead of colours. Labels (uint16): 0 floor or wall, the ``gt.txt`` ids for
people (1..) and objects (101..), ``1000 + place index`` for furniture. Edges differ from
the anti-aliased colour image by at most a pixel.
"""

from __future__ import annotations

import logging

import cv2
import numpy as np

from perception.sim.api import track_id
from perception.sim.geometry import bound_points
from perception.sim.render import ViewRenderer
from perception.sim.skeleton import CAPSULES, HEAD

log = logging.getLogger(__name__)

__all__ = ["FURNITURE_BASE", "label_frame", "visible_boxes"]

FURNITURE_BASE = 1000


def _fill_hull(img: np.ndarray, uv: np.ndarray, label: int) -> None:
    hull = cv2.convexHull(np.round(uv * 16).astype(np.int32))
    cv2.fillConvexPoly(img, hull, label, cv2.LINE_8, 4)


def _furniture(img: np.ndarray, r: ViewRenderer, i: int) -> None:
    x0, y0, z0, x1, y1, z1 = r.tl.world.places[i].body
    corners = np.array([[x, y, z] for x in (x0, x1) for y in (y0, y1) for z in (z0, z1)], float)
    uv, d = r.cam.project(corners)
    if np.all(d > 0.05):
        _fill_hull(img, uv, FURNITURE_BASE + i)


def _object(img: np.ndarray, r: ViewRenderer, f: int, o: int) -> None:
    tl, w = r.tl, r.tl.world
    p = int(tl.place_of[f, o])
    if p >= 0 and not w.places[p].visible_inside:
        return
    uv, d = r.cam.project(tl.obj_pos[f, o].astype(np.float64) + bound_points(w.objects[o].kind))
    if np.all(d > 0.1):
        _fill_hull(img, uv, track_id(w, "object", o))


def _person(img: np.ndarray, r: ViewRenderer, f: int, a: int) -> None:
    body = r.tl.body[f, a].astype(np.float64)
    uv, depth = r.cam.project(body)
    if np.any(depth <= 0.1):
        return
    label = track_id(r.tl.world, "agent", a)
    fx = r.cam.K[0, 0]
    order = sorted(range(len(CAPSULES)), key=lambda i: -(depth[CAPSULES[i][0]] + depth[CAPSULES[i][1]]))
    for i in order:
        ia, ib, rad, _ = CAPSULES[i]
        d = (depth[ia] + depth[ib]) / 2
        pa = (int(uv[ia, 0] * 16), int(uv[ia, 1] * 16))
        if ia == HEAD:
            cv2.circle(img, pa, int(rad * fx / d * 16), label, -1, cv2.LINE_8, 4)
            continue
        pb = (int(uv[ib, 0] * 16), int(uv[ib, 1] * 16))
        cv2.line(img, pa, pb, label, max(1, int(np.rint(2 * rad * fx / d))), cv2.LINE_8, 4)


def label_frame(r: ViewRenderer, f: int) -> np.ndarray:
    """(H, W) uint16 labels of frame ``f`` of the renderer's view."""
    img = np.zeros((r.H, r.W), np.int32)
    for _, kind, i in r._items(f):
        if kind == "place":
            _furniture(img, r, i)
        elif kind == "object":
            _object(img, r, f, i)
        else:
            _person(img, r, f, i)
    return img.astype(np.uint16)





def visible_boxes(labels: np.ndarray, min_pixels: int = 1) -> dict[int, tuple[float, float, float, float]]:
    """Boxes ``(x, y, w, h)`` of the *visible* pixels of each person and object label.

    ``gt.txt`` boxes are amodal (the whole body or cup, as in MOTChallenge); these are what
    a pixel detector can see, e.g. a person's box without the legs a table hides.

    >>> lab = np.zeros((4, 6), np.uint16); lab[1:3, 2:5] = 101
    >>> visible_boxes(lab)
    {101: (2.0, 1.0, 3.0, 2.0)}
    """
    out: dict[int, tuple[float, float, float, float]] = {}
    for lab in np.unique(labels):
        if lab == 0 or lab >= FURNITURE_BASE:
            continue
        ys, xs = np.nonzero(labels == lab)
        if len(ys) >= min_pixels:
            out[int(lab)] = (float(xs.min()), float(ys.min()), float(xs.max() - xs.min() + 1), float(ys.max() - ys.min() + 1))
    return out
