"""Hand-drawn test frames for the built-in detector (not the simulator's renderer).

A 640 x 480 room: beige wall, grey-brown floor, a dark wooden table; cups are
small vertically shaded rectangles with an elliptic rim; a person is drawn as
thick line capsules (torso, legs, arms, head), one arm optionally stretched out.
"""

from __future__ import annotations

import cv2
import numpy as np

# White cups look grey under the room light (as in the simulator renderer): V about 110-195.
CUP_BGR = {"red": (40, 40, 200), "blue": (180, 70, 30), "white": (168, 170, 171), "black": (35, 35, 38)}


def background() -> np.ndarray:
    image = np.zeros((480, 640, 3), np.uint8)
    image[:200] = (150, 175, 190)           # wall
    image[200:] = (95, 110, 120)            # floor
    cv2.rectangle(image, (200, 250), (480, 330), (40, 70, 110), -1)   # table top
    cv2.rectangle(image, (210, 330), (225, 420), (30, 55, 90), -1)    # legs
    cv2.rectangle(image, (455, 330), (470, 420), (30, 55, 90), -1)
    return image


def draw_cup(image: np.ndarray, x: int, y: int, colour: str, w: int = 10, h: int = 14) -> tuple[int, int, int, int]:
    """Draw a cup with top-left (x, y); return its true box (x, y, w, h)."""
    base = np.array(CUP_BGR[colour], np.float32)
    for col in range(w):
        shade = 0.75 + 0.35 * np.sin(np.pi * (col + 0.5) / w)      # cylinder shading
        image[y:y + h, x + col] = np.clip(base * shade, 0, 255).astype(np.uint8)
    return (x, y, w, h)


def draw_person(image: np.ndarray, cx: int, top: int, height: int, shirt=(60, 140, 40), trousers=(90, 50, 30),
                reach: int = 0) -> dict[str, tuple[int, int]]:
    """Draw a standing person; ``reach`` > 0 stretches the image-right arm. Returns key points."""
    skin = (110, 140, 190)
    u = height
    pts = {
        "head": (cx, top + int(0.06 * u)), "neck": (cx, top + int(0.17 * u)), "pelvis": (cx, top + int(0.48 * u)),
        "r_sh": (cx + int(0.11 * u), top + int(0.185 * u)), "l_sh": (cx - int(0.11 * u), top + int(0.185 * u)),
        "l_hand": (cx - int(0.12 * u), top + int(0.5 * u)),
        "r_foot": (cx + int(0.06 * u), top + u - 3), "l_foot": (cx - int(0.06 * u), top + u - 3),
    }
    pts["r_hand"] = (cx + int(0.12 * u) + reach, top + int(0.5 * u) - (reach // 2 if reach else 0))
    t = max(2, int(0.07 * u))
    cv2.line(image, pts["neck"], pts["pelvis"], shirt, 2 * t)
    for foot in ("r_foot", "l_foot"):
        cv2.line(image, (pts[foot][0], pts["pelvis"][1]), pts[foot], trousers, t)
    for sh, hand in (("r_sh", "r_hand"), ("l_sh", "l_hand")):
        cv2.line(image, pts[sh], hand and pts[hand], shirt, max(2, t // 2))
        cv2.circle(image, pts[hand], max(2, t // 3), skin, -1)
    cv2.line(image, pts["l_sh"], pts["r_sh"], shirt, t)
    cv2.circle(image, pts["head"], int(0.06 * u), skin, -1)
    return pts
