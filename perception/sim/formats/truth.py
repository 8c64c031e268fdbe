"""Scene-level ground truth JSON: identities, held-by and place intervals, events, beliefs.

``truth.json`` of a scene directory (all frames 0-based, intervals ``[start, end)``)::

    {"scene", "frames", "fps",
     "identities": [{"id", "name", "kind", "label", "attributes"}],   # ids as in gt.txt
     "initial": {"at": {obj: place}, "held": {obj: agent}, "in": {agent: room}},
     "final":   {... same ...},
     "held_by": [{"object", "agent", "start", "end"}],
     "places":  [{"object", "place", "start", "end"}],
     "rooms":   [{"agent", "room", "start", "end"}],
     "attribute_changes": [{"frame", "object", "key", "value"}],
     "events":  [{"frame", "event": "take(h02,c00)", "name", "args", "witnesses"}],
     "beliefs": [{"frame", "agent", "object", "location": ["at", "table1"] | ["held", "h00"] | null}
                 or {"frame", "agent", "object", "key", "value"}]}
"""

from __future__ import annotations

import logging
from pathlib import Path
from typing import Any

import numpy as np

from kb.errors import PerceptionInputError
from perception.sim.formats.fileio import atomic_write_text, dumps_lines, load_json
from perception.sim.world import KINDS

log = logging.getLogger(__name__)

__all__ = ["read_truth", "state_at", "truth_dict", "write_truth"]


def _runs(col: np.ndarray) -> list[tuple[int, int, int]]:
    """(value, start, end) runs of a 1-D integer array."""
    if len(col) == 0:
        return []
    cut = np.flatnonzero(col[1:] != col[:-1]) + 1
    starts = np.concatenate([[0], cut])
    ends = np.concatenate([cut, [len(col)]])
    return [(int(col[s]), int(s), int(e)) for s, e in zip(starts, ends, strict=True)]


def state_at(scene: Any, frame: int) -> dict[str, dict[str, str]]:
    """``{"at": {obj: place}, "held": {obj: agent}, "in": {agent: room}}`` at a frame."""
    tl, w = scene.timeline, scene.world
    at = {o.name: w.places[int(tl.place_of[frame, i])].name for i, o in enumerate(w.objects) if tl.place_of[frame, i] >= 0}
    held = {o.name: w.agents[int(tl.held_by[frame, i])].name for i, o in enumerate(w.objects) if tl.held_by[frame, i] >= 0}
    inn = {a.name: w.rooms[int(tl.agent_room[frame, i])].name for i, a in enumerate(w.agents) if tl.agent_room[frame, i] >= 0}
    return {"at": at, "held": held, "in": inn}


def _identities(scene: Any) -> list[dict[str, Any]]:
    from perception.sim.api import track_id

    w = scene.world
    out: list[dict[str, Any]] = []
    for i, a in enumerate(w.agents):
        out.append({"id": track_id(w, "agent", i), "name": a.name, "kind": "agent", "label": "person",
                    "attributes": {"height": str(a.height), "shirt": list(a.shirt), "trousers": list(a.trousers)}})
    for i, o in enumerate(w.objects):
        out.append({"id": track_id(w, "object", i), "name": o.name, "kind": o.kind, "label": KINDS[o.kind][3],
                    "attributes": dict(o.attributes)})
    return out


def truth_dict(scene: Any) -> dict[str, Any]:
    """The JSON-ready ground truth of a :class:`perception.sim.api.Scene`."""
    tl, w = scene.timeline, scene.world
    held, places, rooms = [], [], []
    for i, o in enumerate(w.objects):
        held += [{"object": o.name, "agent": w.agents[v].name, "start": s, "end": e}
                 for v, s, e in _runs(tl.held_by[:, i]) if v >= 0]
        places += [{"object": o.name, "place": w.places[v].name, "start": s, "end": e}
                   for v, s, e in _runs(tl.place_of[:, i]) if v >= 0]
    for i, a in enumerate(w.agents):
        rooms += [{"agent": a.name, "room": w.rooms[v].name, "start": s, "end": e}
                  for v, s, e in _runs(tl.agent_room[:, i]) if v >= 0]
    beliefs: list[dict[str, Any]] = []
    for c in scene.beliefs.changes:
        d: dict[str, Any] = {"frame": c.frame, "agent": c.agent, "object": c.obj}
        if c.key:
            d.update(key=c.key, value=c.value)
        else:
            d["location"] = list(c.token) if c.token is not None else None
        beliefs.append(d)
    return {
        "scene": scene.name, "frames": tl.n_frames, "fps": w.fps,
        "identities": _identities(scene),
        "initial": state_at(scene, 0), "final": state_at(scene, tl.n_frames - 1),
        "held_by": held, "places": places, "rooms": rooms,
        "attribute_changes": [{"frame": f, "object": w.objects[o].name, "key": k, "value": v}
                              for f, o, k, v in tl.attr_changes],
        "events": [{"frame": e.frame, "event": e.term, "name": e.name, "args": list(e.args),
                    "witnesses": list(e.witnesses)} for e in scene.events],
        "beliefs": beliefs,
    }


_LISTS = ("identities", "held_by", "places", "rooms", "attribute_changes", "events", "beliefs")


def write_truth(path: str | Path, scene: Any) -> None:
    """Write ``truth.json``: small header keys, then one list element per line."""
    d = truth_dict(scene)
    import json

    head = {k: v for k, v in d.items() if k not in _LISTS}
    parts = [json.dumps(k) + ":" + json.dumps(v, sort_keys=True, separators=(",", ":")) for k, v in sorted(head.items())]
    parts += [json.dumps(k) + ":" + dumps_lines(d[k]).rstrip("\n") for k in _LISTS]
    atomic_write_text(path, "{\n" + ",\n".join(parts) + "\n}\n")


def read_truth(path: str | Path) -> dict[str, Any]:
    """Read ``truth.json`` back as the dict :func:`truth_dict` produced."""
    d = load_json(path)
    missing = [k for k in (*_LISTS, "initial", "final", "frames") if not isinstance(d, dict) or k not in d]
    if missing:
        msg = f"{path}: missing keys {missing}; expected a simulator truth.json"
        raise PerceptionInputError(msg)
    return d
