"""Drawing primitives of the renderer: furniture boxes, shaded objects, articulated people.

Everything draws into a BGR uint8 image with OpenCV, deterministically (no random
calls: textures are functions of position). Colours are fixed BGR triples chosen to be
physically plausible under a warm ceiling light: a pixel detector can learn them.

Material looks (cups):

- ``ceramic``: glossy: strong Lambert shading plus a bright specular stripe, a handle.
- ``plastic``: medium gloss: softer stripe, two moulded ribs, a light rim.
- ``paper``: matte: flat shading, tapered wall, a sleeve band of darker tone.
"""

from __future__ import annotations

import logging

import cv2
import numpy as np

from perception.calibration import Camera
from perception.sim.skeleton import CAPSULES, HEAD
from perception.sim.world import KINDS, AgentSpec, ObjectSpec, Place

log = logging.getLogger(__name__)

__all__ = ["BGR", "LIGHT", "draw_box_solid", "draw_object", "draw_person"]

#: Base BGR colours of the object colour names.
BGR: dict[str, tuple[int, int, int]] = {
    "red": (38, 36, 196), "blue": (170, 84, 28), "white": (232, 234, 236), "black": (38, 36, 34),
}
#: Direction towards the ceiling light (world, unit).
LIGHT = np.array([0.3, -0.4, 0.87]) / np.linalg.norm([0.3, -0.4, 0.87])
_SHIFT = 4  # fixed-point bits for sub-pixel polygons
_SCALE = 1 << _SHIFT


def _pts(uv: np.ndarray) -> np.ndarray:
    return np.round(uv * _SCALE).astype(np.int32).reshape(-1, 1, 2)


def _shade(colour: tuple[int, int, int], k: float) -> tuple[int, int, int]:
    b, g, r = colour
    return (min(max(int(b * k), 0), 255), min(max(int(g * k), 0), 255), min(max(int(r * k), 0), 255))


def _mix(a: tuple[int, int, int], b: tuple[int, int, int], w: float) -> tuple[int, int, int]:
    return tuple(int(x * (1 - w) + y * w + 0.5) for x, y in zip(a, b, strict=True))  # type: ignore[return-value]


def draw_box_solid(img: np.ndarray, cam: Camera, body: tuple[float, ...], colour: tuple[int, int, int],
                   glass: bool = False) -> None:
    """A solid axis-aligned box: the faces turned to the camera, Lambert-shaded."""
    x0, y0, z0, x1, y1, z1 = body
    c = cam.centre
    faces = [  # (corner list, outward normal)
        ([(x0, y0, z1), (x1, y0, z1), (x1, y1, z1), (x0, y1, z1)], (0, 0, 1)),
        ([(x0, y0, z0), (x1, y0, z0), (x1, y0, z1), (x0, y0, z1)], (0, -1, 0)),
        ([(x0, y1, z0), (x1, y1, z0), (x1, y1, z1), (x0, y1, z1)], (0, 1, 0)),
        ([(x0, y0, z0), (x0, y1, z0), (x0, y1, z1), (x0, y0, z1)], (-1, 0, 0)),
        ([(x1, y0, z0), (x1, y1, z0), (x1, y1, z1), (x1, y0, z1)], (1, 0, 0)),
    ]
    for corners, n in faces:
        p = np.asarray(corners, float)
        nv = np.asarray(n, float)
        if np.dot(nv, c - p.mean(0)) <= 0:
            continue
        uv, d = cam.project(p)
        if np.any(d <= 0.05):
            continue
        k = 0.55 + 0.45 * max(float(nv @ LIGHT), 0.0)
        cv2.fillConvexPoly(img, _pts(uv), _shade(colour, k), cv2.LINE_AA, _SHIFT)
        cv2.polylines(img, [_pts(uv)], True, _shade(colour, 0.6), 1, cv2.LINE_AA, _SHIFT)
        if glass and n[1] == -1:  # a dark glass door with a frame, on the front face
            inner = p.mean(0) + (p - p.mean(0)) * 0.75
            uv2, _ = cam.project(inner)
            cv2.polylines(img, [_pts(uv2)], True, (90, 90, 95), 1, cv2.LINE_AA, _SHIFT)


def _ring(centre: np.ndarray, r: float, z: float, n: int = 16) -> np.ndarray:
    a = np.linspace(0, 2 * np.pi, n, endpoint=False)
    return np.stack([centre[0] + r * np.cos(a), centre[1] + r * np.sin(a), np.full(n, centre[2] + z)], 1)


def _cylinder(img: np.ndarray, cam: Camera, base: np.ndarray, r_bot: float, r_top: float, h: float,
              colour: tuple[int, int, int], gloss: float, inside: tuple[int, int, int] | None) -> None:
    """A shaded vertical cylinder (frustum), front strips back to front, then the top."""
    n = 16
    bot, top = _ring(base, r_bot, 0.0, n), _ring(base, r_top, h, n)
    ub, _ = cam.project(bot)
    ut, _ = cam.project(top)
    view = cam.centre - base
    ang = np.linspace(0, 2 * np.pi, n, endpoint=False) + np.pi / n
    normals = np.stack([np.cos(ang), np.sin(ang), np.zeros(n)], 1)
    facing = normals @ view > 0
    lam = np.clip(normals @ LIGHT, 0, None)
    half = (view / np.linalg.norm(view) + LIGHT)
    half /= np.linalg.norm(half)
    spec = np.clip(normals @ half, 0, None) ** 24 * gloss
    for i in np.flatnonzero(facing):
        j = (i + 1) % n
        quad = np.array([ub[i], ub[j], ut[j], ut[i]])
        k = 0.5 + 0.6 * lam[i]
        col = _mix(_shade(colour, k), (255, 255, 255), float(min(spec[i], 0.85)))
        cv2.fillConvexPoly(img, _pts(quad), col, cv2.LINE_AA, _SHIFT)
    if inside is not None and cam.centre[2] > base[2] + h:
        cv2.fillConvexPoly(img, _pts(ut), inside, cv2.LINE_AA, _SHIFT)
        cv2.polylines(img, [_pts(ut)], True, _shade(colour, 1.15), 1, cv2.LINE_AA, _SHIFT)


def _band(img: np.ndarray, cam: Camera, base: np.ndarray, r0: float, r1: float, z0: float, z1: float,
          colour: tuple[int, int, int]) -> None:
    """A horizontal band on the camera-facing half of a cylinder (label, sleeve, rib)."""
    n = 16
    lo, hi = _ring(base, r0, z0, n), _ring(base, r1, z1, n)
    view = cam.centre - base
    ang = np.linspace(0, 2 * np.pi, n, endpoint=False) + np.pi / n
    normals = np.stack([np.cos(ang), np.sin(ang), np.zeros(n)], 1)
    ul, _ = cam.project(lo)
    uh, _ = cam.project(hi)
    lam = np.clip(normals @ LIGHT, 0, None)
    for i in np.flatnonzero(normals @ view > 0):
        j = (i + 1) % n
        cv2.fillConvexPoly(img, _pts(np.array([ul[i], ul[j], uh[j], uh[i]])), _shade(colour, 0.55 + 0.5 * lam[i]),
                           cv2.LINE_AA, _SHIFT)


def draw_object(img: np.ndarray, cam: Camera, obj: ObjectSpec, base: np.ndarray) -> None:
    """Draw one object with its bottom centre at ``base`` (3,) world metres."""
    shape, r, h, _ = KINDS[obj.kind]
    colour = BGR[obj.attr("colour")]
    material = obj.attr("material")
    base = np.asarray(base, float)
    if obj.kind == "cup":
        _cup(img, cam, base, r, h, colour, material)
    elif obj.kind == "noodle":
        _cylinder(img, cam, base, r * 0.85, r, h, (225, 228, 230), 0.3, None)
        _band(img, cam, base, r * 0.9, r * 0.97, h * 0.3, h * 0.75, colour)
        cv2.fillConvexPoly(img, _pts(cam.project(_ring(base, r, h))[0]), (200, 205, 210), cv2.LINE_AA, _SHIFT)
    elif shape == "cuboid":
        body = (base[0] - r, base[1] - r, base[2], base[0] + r, base[1] + r, base[2] + h)
        draw_box_solid(img, cam, body, (228, 230, 232))
        band = (base[0] - r * 1.01, base[1] - r * 1.01, base[2] + h * 0.55, base[0] + r * 1.01, base[1] + r * 1.01,
                base[2] + h * 0.75)
        draw_box_solid(img, cam, band, colour)
    else:  # sphere
        uv, d = cam.project(base + np.array([0.0, 0.0, r]))
        rad = max(1, int(np.rint(cam.K[0, 0] * r / max(float(d), 0.1))))
        centre = (int(np.rint(uv[0])), int(np.rint(uv[1])))
        cv2.circle(img, centre, rad, _shade(colour, 0.75), -1, cv2.LINE_AA)
        cv2.circle(img, (centre[0] - rad // 3, centre[1] - rad // 3), max(1, rad // 3), _mix(colour, (255, 255, 255), 0.6),
                   -1, cv2.LINE_AA)


def _cup(img: np.ndarray, cam: Camera, base: np.ndarray, r: float, h: float, colour: tuple[int, int, int],
         material: str) -> None:
    inside = _shade(colour, 0.45)
    if material == "paper":
        _cylinder(img, cam, base, r * 0.8, r * 1.05, h, colour, 0.05, inside)
        _band(img, cam, base, r * 0.88, r * 0.97, h * 0.3, h * 0.65, _mix(colour, (60, 110, 150), 0.2))
    elif material == "plastic":
        _cylinder(img, cam, base, r * 0.92, r, h, colour, 0.35, _mix(inside, (255, 255, 255), 0.15))
        for z in (0.25, 0.7):
            _band(img, cam, base, r * 0.935 + 0.08 * r * z, r * 0.94 + 0.08 * r * z, h * z, h * (z + 0.05),
                  _shade(colour, 1.25))
    else:  # ceramic, with a handle on the +x side
        handle = base + np.array([r * 1.25, 0.0, h * 0.5])
        uv, d = cam.project(handle)
        rad = max(1, int(np.rint(cam.K[0, 0] * r * 0.4 / max(float(d), 0.1))))
        behind = np.dot(cam.centre - base, [1.0, 0.0, 0.0]) < 0
        if behind:
            cv2.circle(img, (int(uv[0]), int(uv[1])), rad, _shade(colour, 0.7), max(1, rad // 2), cv2.LINE_AA)
        _cylinder(img, cam, base, r, r, h, colour, 0.9, inside)
        if not behind:
            cv2.circle(img, (int(uv[0]), int(uv[1])), rad, _shade(colour, 0.9), max(1, rad // 2), cv2.LINE_AA)


_CAP_A = np.array([c[0] for c in CAPSULES])
_CAP_B = np.array([c[1] for c in CAPSULES])
_CAP_R = np.array([c[2] for c in CAPSULES])


def draw_person(img: np.ndarray, cam: Camera, spec: AgentSpec, body: np.ndarray) -> None:
    """An articulated figure: body capsules as thick round-capped lines, far parts first.

    Each limb is an anti-aliased line in a darker tone with a lighter core (a cheap
    cylinder shading); the head is a disc with hair on top.
    """
    uv, depth = cam.project(body.astype(np.float64))
    if np.any(depth <= 0.1):
        return
    f = cam.K[0, 0]
    dcap = (depth[_CAP_A] + depth[_CAP_B]) / 2
    thick = np.maximum(1, np.round(2 * _CAP_R * f / dcap)).astype(int)
    pa = np.round(uv[_CAP_A] * _SCALE).astype(int)
    pb = np.round(uv[_CAP_B] * _SCALE).astype(int)
    colours = {"shirt": spec.shirt, "trousers": spec.trousers, "skin": spec.skin}
    for i in np.argsort(-dcap, kind="stable"):
        a, _, r, part = CAPSULES[i]
        col = colours[part]
        p0, p1, t = (int(pa[i, 0]), int(pa[i, 1])), (int(pb[i, 0]), int(pb[i, 1])), int(thick[i])
        if a == HEAD:
            d = float(dcap[i])
            cv2.circle(img, p0, int(r * f / d * _SCALE), _shade(col, 0.95), -1, cv2.LINE_AA, _SHIFT)
            uh, _ = cam.project((body[HEAD] + [0.0, 0.0, r * 0.45]).astype(np.float64))
            cv2.circle(img, (int(uh[0] * _SCALE), int(uh[1] * _SCALE)), int(r * 0.8 * f / d * _SCALE), spec.hair, -1,
                       cv2.LINE_AA, _SHIFT)
            continue
        cv2.line(img, p0, p1, _shade(col, 0.7), t, cv2.LINE_AA, _SHIFT)
        if t >= 4:
            cv2.line(img, p0, p1, col, max(1, int(t * 0.55)), cv2.LINE_8, _SHIFT)


def place_colour(p: Place) -> tuple[int, int, int]:
    return p.colour
