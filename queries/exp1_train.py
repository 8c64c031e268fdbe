"""Training data for ``beliefkb fit``: the appearance of the training scenes' detections.

:func:`training_appearance` reads the simulator's ``truth`` columns (the look of each object
detection, the person of each pose), so it must only be given training scenes.
"""

from __future__ import annotations

import logging

import numpy as np

log = logging.getLogger(__name__)

__all__ = ["training_appearance"]


def training_appearance(scenes):  # type: ignore[no-untyped-def]
    """:class:`kb.fusion.fit.Appearance` of TRAINING scenes: detection features and true identities.

    Objects are identified by their look (kind, colour, material: look-alike cups share an
    embedding), agents by the person's name; false positives get -1. Reads the ``truth``
    columns, so pass training scenes only.
    """
    from kb.fusion.fit import Appearance

    names: dict[str, int] = {}
    feats: dict[str, list[np.ndarray]] = {"o": [], "a": []}
    ids: dict[str, list[np.ndarray]] = {"o": [], "a": []}
    for scene in scenes:
        look = [names.setdefault("object:" + "/".join(o.appearance), len(names)) for o in scene.world.objects]
        person = [names.setdefault("agent:" + a.name, len(names)) for a in scene.world.agents]
        for key, tables, ident in (("o", scene.objects, look), ("a", scene.poses, person)):
            table = np.array([*ident, -1], np.int64)  # truth -1 (false positive) -> -1
            for t in tables:
                feats[key].append(np.asarray(t.feature, np.float64))
                ids[key].append(table[np.asarray(t.truth, np.int64)])
    return Appearance(np.concatenate(feats["o"]), np.concatenate(ids["o"]),
                      np.concatenate(feats["a"]), np.concatenate(ids["a"]))  # fmt: skip
