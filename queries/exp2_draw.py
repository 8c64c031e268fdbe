"""Pictures of Experiment 2 queries: the person, the object, the believed and the true box.

:func:`draw_query` renders the simulator frames of a multi-view query and draws on them:
panel 1 the object (view ``k_o`` at ``t_o``, yellow), panel 2 the person (view ``k_h`` at
``t_h``, magenta), panel 3 the answer (the believed box, cyan) and, when given, the true box
(green) at ``t_q``. Returns one BGR image (H, 3 W, 3) uint8.
"""

from __future__ import annotations

import logging

import cv2
import numpy as np

log = logging.getLogger(__name__)

__all__ = ["draw_query"]

YELLOW, MAGENTA, CYAN, GREEN = (0, 220, 255), (255, 0, 255), (255, 255, 0), (0, 200, 0)


def _rect(img: np.ndarray, box, colour, label: str) -> None:  # type: ignore[no-untyped-def]
    x, y, w, h = (int(round(v)) for v in box)
    cv2.rectangle(img, (x, y), (x + w, y + h), colour, 2)
    cv2.putText(img, label, (x, max(12, y - 4)), cv2.FONT_HERSHEY_SIMPLEX, 0.45, colour, 1, cv2.LINE_AA)


def draw_query(scene, query: tuple, answer, truth: tuple[int, tuple] | None = None) -> np.ndarray:  # type: ignore[no-untyped-def]
    """Three panels for ``query = (k_o, t_o, b_o, k_h, t_h, b_h, t_q)`` and its BoxAnswer."""
    from perception.sim.render import ViewRenderer

    k_o, t_o, b_o, k_h, t_h, b_h, t_q = query
    renderers: dict[int, ViewRenderer] = {}

    def frame(view: int, t: int) -> np.ndarray:
        if view not in renderers:
            renderers[view] = ViewRenderer(scene.timeline, view)
        return renderers[view].frame(t).copy()

    p1, p2 = frame(k_o, t_o), frame(k_h, t_h)
    _rect(p1, b_o, YELLOW, f"object view {k_o} t={t_o}")
    _rect(p2, b_h, MAGENTA, f"person view {k_h} t={t_h}")
    view = answer.view if answer.view >= 0 else (truth[0] if truth else k_o)
    p3 = frame(view, t_q)
    if truth is not None and truth[0] == view:
        _rect(p3, truth[1], GREEN, "true")
    if answer.box is not None:
        _rect(p3, answer.box, CYAN, f"believed: {answer.place}")
    cv2.putText(p3, f"view {view} t_q={t_q}", (8, 20), cv2.FONT_HERSHEY_SIMPLEX, 0.55, CYAN, 1, cv2.LINE_AA)
    return np.concatenate([p1, p2, p3], axis=1)
