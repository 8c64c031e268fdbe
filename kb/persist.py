"""Saving and loading: the versioned JSON file of a built KB (atomic writes via perception.fileio).

A KB file holds the scenario (as data), the text of its extra rule files and the temporal
graph (``networkx`` node-link data), so it can be queried later without the original files.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import networkx as nx

from kb.errors import ScenarioError
from kb.model import Event, ObjectSpec, PlaceSpec, Scenario, ScenarioQuery
from perception.fileio import atomic_write_text

__all__ = ["FORMAT", "VERSION", "read_kb_file", "scenario_from_dict", "scenario_to_dict",
           "write_atomic", "write_kb_file"]

FORMAT, VERSION = "beliefkb-kb", 1


write_atomic = atomic_write_text


def scenario_to_dict(sc: Scenario) -> dict[str, Any]:
    """A JSON-ready dict of a scenario (terms as text)."""
    return {
        "name": sc.name, "agents": list(sc.agents), "rooms": list(sc.rooms),
        "places": {n: {"room": p.room, "open": p.open, "pos": list(p.pos) if p.pos else None}
                   for n, p in sc.places.items()},
        "objects": {n: {"appearance": o.appearance, "state": o.state} for n, o in sc.objects.items()},
        "init": [str(t) for t in sc.init],
        "beliefs": [{"chain": list(c), "believe": str(f)} for c, f in sc.beliefs],
        "events": [{"t": e.time, "event": str(e.term), "where": e.where} for e in sc.events],
        "queries": [{"query": q.text, "expect": list(q.expect) if q.expect is not None else None,
                     "where": q.where} for q in sc.queries],
        "appearance_keys": list(sc.appearance_keys), "source": sc.source,
    }


def scenario_from_dict(data: dict[str, Any]) -> Scenario:
    """Inverse of :func:`scenario_to_dict`."""
    from kb.scenario import parse_term

    def pos(p: dict[str, Any]) -> tuple[int, int] | None:
        return (int(p["pos"][0]), int(p["pos"][1])) if p.get("pos") else None

    return Scenario(
        name=data["name"], agents=tuple(data["agents"]), rooms=tuple(data["rooms"]),
        places={n: PlaceSpec(p["room"], p["open"], pos(p)) for n, p in data["places"].items()},
        objects={n: ObjectSpec(o["appearance"], o["state"]) for n, o in data["objects"].items()},
        init=tuple(parse_term(t) for t in data["init"]),
        beliefs=tuple((tuple(b["chain"]), parse_term(b["believe"])) for b in data["beliefs"]),
        events=tuple(Event(e["t"], parse_term(e["event"]), e.get("where", "")) for e in data["events"]),
        queries=tuple(ScenarioQuery(q["query"], tuple(q["expect"]) if q["expect"] is not None else None,
                                    q.get("where", "")) for q in data["queries"]),
        appearance_keys=tuple(data["appearance_keys"]), source=data.get("source", ""))


def write_kb_file(path: str | Path, scenario: Scenario, rules: list[tuple[str, str]],
                  graph: nx.MultiDiGraph) -> None:
    """Save a KB: scenario, extra rule texts ``(name, text)`` and graph, atomically."""
    doc = {"format": FORMAT, "version": VERSION, "scenario": scenario_to_dict(scenario),
           "rules": [{"name": n, "text": t} for n, t in rules],
           "graph": nx.node_link_data(graph, edges="edges")}
    write_atomic(path, json.dumps(doc, sort_keys=True, indent=1) + "\n")


def read_kb_file(path: str | Path) -> tuple[Scenario, list[tuple[str, str]], nx.MultiDiGraph]:
    """Load a KB file written by :func:`write_kb_file`; errors name the file and field."""
    path = Path(path)
    try:
        doc = json.loads(path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise ScenarioError(f"{path}: no such KB file") from None
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as err:
        raise ScenarioError(f"{path}: not a beliefkb KB file ({err})") from None
    if not isinstance(doc, dict) or doc.get("format") != FORMAT:
        raise ScenarioError(f"{path}: format: expected '{FORMAT}', found {doc.get('format') if isinstance(doc, dict) else 'no object'!r}")
    if doc.get("version") != VERSION:
        raise ScenarioError(f"{path}: version: expected {VERSION}, found {doc.get('version')!r}")
    try:
        scenario = scenario_from_dict(doc["scenario"])
        rules = [(r["name"], r["text"]) for r in doc["rules"]]
        graph = nx.node_link_graph(doc["graph"], directed=True, multigraph=True, edges="edges")
    except (KeyError, TypeError, ValueError) as err:
        raise ScenarioError(f"{path}: malformed KB file: missing or bad field {err}") from None
    return scenario, rules, graph
