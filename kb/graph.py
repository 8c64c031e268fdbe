"""The temporal knowledge graph: entities as nodes, time-stamped relations as edges.

A :class:`networkx.MultiDiGraph` whose nodes are agents, objects, places and rooms (node
attribute ``sort``; objects also carry ``appearance`` and initial ``state`` mappings) and whose edges are relations valid over a
half-open interval of time points ``[start, end)``: ``at`` (object -> place), ``held``
(object -> agent), ``in`` (agent -> room) for reality, and ``believes`` (believer -> object or
agent) carrying the whole ``chain`` and the believed ``fluent``. Intervals store runs of
unchanged state, never one record per time point.
"""

from __future__ import annotations

from collections import defaultdict
from collections.abc import Iterable

import clingo
import networkx as nx

from kb.facts import chain_agents, symbol_to_term
from kb.model import Scenario, Term
from kb.scenario import fluent_key

__all__ = ["END", "KIND", "RELATION", "START", "build_graph", "intervals", "relation_at"]

#: Graph attribute keys (keyword parameters of the functions below default to these).
KIND, RELATION, START, END, CHAIN, FLUENT = "sort", "relation", "start", "end", "chain", "fluent"


def intervals(points: Iterable[tuple[int, str]], horizon: int) -> list[tuple[str, int, int]]:
    """Merge ``(time, value)`` samples into runs ``(value, start, end)``, end exclusive.

    >>> intervals([(0, "a"), (3, "a"), (5, "b")], 8)
    [('a', 0, 5), ('b', 5, 9)]
    """
    runs: list[tuple[str, int, int]] = []
    for time, value in sorted(points):
        if runs and runs[-1][0] == value:
            continue
        if runs:
            runs[-1] = (runs[-1][0], runs[-1][1], time)
        runs.append((value, time, horizon + 1))
    return runs


def build_graph(scenario: Scenario, atoms: Iterable[clingo.Symbol]) -> nx.MultiDiGraph:
    """Build the graph from a solve that showed ``holds/2``, ``bv/4`` and ``bpoint/2``."""
    g = nx.MultiDiGraph(scenario=scenario.name, horizon=scenario.horizon)
    for a in scenario.agents:
        g.add_node(a, **{KIND: "agent"})
    for r in scenario.rooms:
        g.add_node(r, **{KIND: "room"})
    for name, p in scenario.places.items():
        g.add_node(name, **{KIND: "place", "open": p.open, "pos": list(p.pos) if p.pos else None})
        g.add_edge(name, p.room, **{RELATION: "in_room"})
    for name, o in scenario.objects.items():
        g.add_node(name, **{KIND: "object", "appearance": dict(o.appearance), "state": dict(o.state)})
    real: dict[str, list[tuple[int, str]]] = defaultdict(list)
    beliefs: dict[tuple[str, str], list[tuple[int, str]]] = defaultdict(list)
    for atom in atoms:
        if atom.name == "holds":
            fluent_sym, time_sym = atom.arguments
            fluent_term = symbol_to_term(fluent_sym)
            if isinstance(fluent_term, Term):
                real[fluent_key(fluent_term)].append((time_sym.number, str(fluent_sym)))
        elif atom.name == "bv":
            chain_sym, key_sym, value_sym, time_sym = atom.arguments
            beliefs[(str(chain_sym), str(key_sym))].append((time_sym.number, str(value_sym)))
    for samples in real.values():
        for fluent, start, end in intervals(samples, scenario.horizon):
            _add_fluent_edge(g, fluent, start, end)
    for (chain, _key_text), samples in beliefs.items():
        agents = list(chain_agents(clingo.parse_term(chain)))
        for value, start, end in intervals(samples, scenario.horizon):
            if value != "unknown":
                target = str(clingo.parse_term(value).arguments[0])
                g.add_edge(agents[0], target, **{RELATION: "believes", CHAIN: agents,
                                                 FLUENT: value, START: start, END: end})
    return g


def _add_fluent_edge(g: nx.MultiDiGraph, fluent: str, start: int, end: int) -> None:
    sym = clingo.parse_term(fluent)
    args = [str(a) for a in sym.arguments]
    if sym.name in ("at", "held", "in"):
        g.add_edge(args[0], args[1], **{RELATION: sym.name, START: start, END: end})
    elif sym.name == "val":
        g.add_edge(args[0], args[0], **{RELATION: "val", "key": args[1], "value": args[2],
                                        START: start, END: end})


def relation_at(g: nx.MultiDiGraph, node: str, relation: str, time: int,
                chain: list[str] | None = None) -> list[str]:
    """Targets of ``relation`` edges out of ``node`` valid at ``time`` (beliefs: of ``chain``).

    For ``believes`` the result is the believed fluents about ``node``'s targets.
    """
    out = []
    for _, target, data in g.out_edges(node, data=True):
        if data.get(RELATION) != relation or not data[START] <= time < data[END]:
            continue
        if relation == "believes":
            if chain is None or data[CHAIN] == chain:
                out.append(data[FLUENT])
        else:
            out.append(target)
    return sorted(out)
