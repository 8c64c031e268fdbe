"""Scene scripts: the YAML format, its validation, and the :class:`Script` record.

A script names a cast (objects, agents), an initial state and a list of steps, one
action of one agent each. The format is documented in ``docs/simulator.md``; in short::

    name: fig3_twin_cups
    frames: 2272                 # optional: pad (idle) or cut the scene to this length
    objects:                     # optional; default: the 14 default cups
      - {name: c00, kind: cup, colour: red, material: plastic}
    agents: [h00, h01, h02]      # default agents by name
    initial:
      at:   {c00: table1}        # object -> place
      held: {c01: h01}           # object -> agent
      agents: {h00: room1, h01: outside, h02: {room: room2, xy: [7.0, 1.0]}}
    steps:
      - {agent: h00, do: put, object: c00, place: table1}
      - {agent: h00, do: exit}
      - {agent: h01, do: enter, room: room1, at: 300}

Actions (``do``): ``enter`` (room), ``exit``, ``goto`` (room, optional xy), ``take``
(object), ``put`` (object, place), ``move`` (object, place), ``swap`` (objects: [a, b]),
``empty`` (object), ``set`` (object, key, value), ``reach`` (object, frames), ``wait``
(frames). ``at`` is the earliest start frame of a step.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml

from kb.errors import ScenarioError
from perception.sim.world import COLOURS, KINDS, MATERIALS, ObjectSpec

log = logging.getLogger(__name__)

__all__ = ["ACTIONS", "Script", "Step", "load_script", "parse_script", "script_to_dict"]

#: action -> (required fields, optional fields)
ACTIONS: dict[str, tuple[tuple[str, ...], tuple[str, ...]]] = {
    "enter": (("room",), ("xy",)),
    "exit": ((), ()),
    "goto": (("room",), ("xy",)),
    "take": (("object",), ()),
    "put": (("object", "place"), ()),
    "move": (("object", "place"), ()),
    "swap": (("objects",), ()),
    "empty": (("object",), ()),
    "set": (("object", "key", "value"), ()),
    "reach": (("object",), ("frames",)),
    "wait": (("frames",), ()),
}
_COMMON = ("agent", "do", "at")


@dataclass(frozen=True, slots=True)
class Step:
    """One action of one agent (fields unused by the action are empty)."""

    agent: str
    do: str
    object: str = ""
    objects: tuple[str, ...] = ()
    place: str = ""
    room: str = ""
    xy: tuple[float, float] | None = None
    key: str = ""
    value: str = ""
    frames: int = 0
    at: int = 0


@dataclass(frozen=True, slots=True)
class Script:
    """A validated scene script (names are checked against the world at simulation)."""

    name: str
    objects: tuple[ObjectSpec, ...] | None
    agents: tuple[str, ...] | None
    initial_at: tuple[tuple[str, str], ...]
    initial_held: tuple[tuple[str, str], ...]
    initial_agents: tuple[tuple[str, str, tuple[float, float] | None], ...]
    steps: tuple[Step, ...]
    frames: int = 0
    description: str = ""


def load_script(path: str | Path) -> Script:
    """Read and validate a script file; errors name the file and the field."""
    p = Path(path)
    try:
        data = yaml.safe_load(p.read_text(encoding="utf-8"))
    except (OSError, yaml.YAMLError) as err:
        msg = f"{p}: cannot read scene script: {err}"
        raise ScenarioError(msg) from err
    return parse_script(data, where=str(p))


def _need(cond: bool, where: str, what: str) -> None:
    if not cond:
        msg = f"{where}: {what}"
        raise ScenarioError(msg)


def _mapping(data: Any, where: str) -> dict[str, Any]:
    _need(isinstance(data, dict), where, f"expected a mapping, found {type(data).__name__}")
    return data


def parse_script(data: Any, where: str = "script") -> Script:
    """Validate a script given as parsed YAML (see the module docstring for the format)."""
    top = _mapping(data, where)
    known = {"name", "description", "frames", "objects", "agents", "initial", "steps"}
    extra = sorted(set(top) - known)
    _need(not extra, where, f"unknown keys {extra}; expected some of {sorted(known)}")
    objects = None
    if top.get("objects") is not None:
        objs = top["objects"]
        _need(isinstance(objs, list), f"{where}: objects", "expected a list")
        objects = tuple(_parse_object(o, f"{where}: objects[{i}]") for i, o in enumerate(objs))
    agents = None
    if top.get("agents") is not None:
        ag = top["agents"]
        _need(isinstance(ag, list) and all(isinstance(a, str) for a in ag), f"{where}: agents",
              "expected a list of agent names")
        agents = tuple(ag)
    init = _mapping(top.get("initial") or {}, f"{where}: initial")
    steps_raw = top.get("steps") or []
    _need(isinstance(steps_raw, list), f"{where}: steps", "expected a list")
    frames = top.get("frames", 0)
    _need(isinstance(frames, int) and frames >= 0, f"{where}: frames", "expected an integer >= 0")
    return Script(
        name=str(top.get("name", Path(where).stem)),
        objects=objects,
        agents=agents,
        initial_at=tuple(sorted(_str_map(init.get("at"), f"{where}: initial.at").items())),
        initial_held=tuple(sorted(_str_map(init.get("held"), f"{where}: initial.held").items())),
        initial_agents=_parse_agents(init.get("agents"), f"{where}: initial.agents"),
        steps=tuple(_parse_step(s, f"{where}: steps[{i}]") for i, s in enumerate(steps_raw)),
        frames=frames,
        description=str(top.get("description", "")),
    )


def _str_map(data: Any, where: str) -> dict[str, str]:
    if data is None:
        return {}
    m = _mapping(data, where)
    _need(all(isinstance(v, str) for v in m.values()), where, "expected name: name pairs")
    return {str(k): v for k, v in m.items()}


def _parse_object(o: Any, where: str) -> ObjectSpec:
    m = _mapping(o, where)
    for key in ("name", "kind", "colour", "material"):
        _need(isinstance(m.get(key), str), f"{where}.{key}", "missing or not a string")
    _need(m["kind"] in KINDS, f"{where}.kind", f"found '{m['kind']}', expected one of {sorted(KINDS)}")
    _need(m["colour"] in COLOURS, f"{where}.colour", f"found '{m['colour']}', expected one of {list(COLOURS)}")
    _need(m["material"] in MATERIALS, f"{where}.material",
          f"found '{m['material']}', expected one of {list(MATERIALS)}")
    attrs = [("colour", m["colour"]), ("material", m["material"])]
    for k, v in sorted(m.items()):
        if k not in ("name", "kind", "colour", "material"):
            attrs.append((str(k), str(v)))
    return ObjectSpec(m["name"], m["kind"], tuple(attrs))


def _parse_agents(data: Any, where: str) -> tuple[tuple[str, str, tuple[float, float] | None], ...]:
    if data is None:
        return ()
    out = []
    for name, v in sorted(_mapping(data, where).items()):
        if isinstance(v, str):
            out.append((str(name), v, None))
            continue
        m = _mapping(v, f"{where}.{name}")
        _need(isinstance(m.get("room"), str), f"{where}.{name}.room", "missing room name")
        out.append((str(name), m["room"], _xy(m.get("xy"), f"{where}.{name}.xy")))
    return tuple(out)


def _xy(v: Any, where: str) -> tuple[float, float] | None:
    if v is None:
        return None
    ok = isinstance(v, list) and len(v) == 2 and all(isinstance(c, int | float) for c in v)
    _need(ok, where, f"found {v!r}, expected [x, y] in metres")
    return (float(v[0]), float(v[1]))


def _parse_step(s: Any, where: str) -> Step:
    m = _mapping(s, where)
    do = m.get("do")
    _need(do in ACTIONS, f"{where}.do", f"found {do!r}, expected one of {sorted(ACTIONS)}")
    required, optional = ACTIONS[do]
    _need(isinstance(m.get("agent"), str), f"{where}.agent", "missing agent name")
    allowed = set(required) | set(optional) | set(_COMMON)
    extra = sorted(set(m) - allowed)
    _need(not extra, where, f"'{do}' does not take {extra}; it takes {sorted(allowed)}")
    for key in required:
        _need(key in m, f"{where}.{key}", f"'{do}' needs '{key}'")
    objects = m.get("objects", ())
    if "objects" in m:
        ok = isinstance(objects, list) and len(objects) == 2 and all(isinstance(o, str) for o in objects)
        _need(ok, f"{where}.objects", "expected two object names")
    for key in ("frames", "at"):
        v = m.get(key, 0)
        _need(isinstance(v, int) and v >= 0, f"{where}.{key}", f"found {v!r}, expected an integer >= 0")
    return Step(
        agent=m["agent"], do=do, object=str(m.get("object", "")), objects=tuple(objects),
        place=str(m.get("place", "")), room=str(m.get("room", "")), xy=_xy(m.get("xy"), f"{where}.xy"),
        key=str(m.get("key", "")), value=str(m.get("value", "")), frames=int(m.get("frames", 0)),
        at=int(m.get("at", 0)),
    )


def script_to_dict(script: Script) -> dict[str, Any]:
    """The YAML-ready form of a script (inverse of :func:`parse_script`)."""
    steps = []
    for s in script.steps:
        d: dict[str, Any] = {"agent": s.agent, "do": s.do}
        required, optional = ACTIONS[s.do]
        for key in required + optional:
            v = getattr(s, key)
            if key == "objects":
                v = list(v)
            elif key == "xy" and v is not None:
                v = [v[0], v[1]]
            if v not in (None, "", 0, ()) or key in required:
                d[key] = v
        if s.at:
            d["at"] = s.at
        steps.append(d)
    out: dict[str, Any] = {"name": script.name}
    if script.description:
        out["description"] = script.description
    if script.frames:
        out["frames"] = script.frames
    if script.objects is not None:
        out["objects"] = [dict([("name", o.name), ("kind", o.kind), *o.attributes]) for o in script.objects]
    if script.agents is not None:
        out["agents"] = list(script.agents)
    init: dict[str, Any] = {}
    if script.initial_at:
        init["at"] = dict(script.initial_at)
    if script.initial_held:
        init["held"] = dict(script.initial_held)
    if script.initial_agents:
        init["agents"] = {n: (r if xy is None else {"room": r, "xy": list(xy)})
                          for n, r, xy in script.initial_agents}
    out["initial"] = init
    out["steps"] = steps
    return out
