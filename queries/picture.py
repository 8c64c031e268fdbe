"""Pictures of a KB: a self-contained HTML page of reality and each agent's belief over time.

One timeline per object: a row for reality and one per agent, a column per time point, each
cell coloured by the site (place or holder) believed or true then; a belief that differs from
reality is outlined in red. No scripts, no external resources.
"""

from __future__ import annotations

import hashlib
import html

import networkx as nx

from kb.graph import CHAIN, END, FLUENT, KIND, RELATION, START

__all__ = ["timeline_html"]

PALETTE = ("#8dd3c7", "#ffffb3", "#bebada", "#fb8072", "#80b1d3", "#fdb462", "#b3de69",
           "#fccde5", "#d9d9d9", "#bc80bd", "#ccebc5", "#ffed6f")


def _colour(site: str) -> str:
    return PALETTE[int(hashlib.sha1(site.encode()).hexdigest(), 16) % len(PALETTE)] if site else "#ffffff"


def _site(fluent: str) -> str:
    # at(o,p) / held(o,a) -> p / a
    return fluent[fluent.index(",") + 1:-1] if "," in fluent else ""


def _row(samples: dict[int, str], horizon: int, truth: dict[int, str] | None) -> str:
    cells = []
    for t in range(horizon + 1):
        site = samples.get(t, "")
        wrong = truth is not None and site and truth.get(t) != site
        style = f"background:{_colour(site)}" + (";outline:2px solid #d00;outline-offset:-2px" if wrong else "")
        cells.append(f'<td style="{style}" title="t={t}: {html.escape(site or "no belief")}">{html.escape(site)}</td>')
    return "".join(cells)


def _timeline(g: nx.MultiDiGraph, obj: str, horizon: int) -> dict[str, dict[int, str]]:
    rows: dict[str, dict[int, str]] = {"reality": {}}
    for _, target, d in g.out_edges(obj, data=True):
        if d.get(RELATION) in ("at", "held"):
            for t in range(d[START], min(d[END], horizon + 1)):
                rows["reality"][t] = target
    for agent, data in g.nodes(data=True):
        if data.get(KIND) != "agent":
            continue
        row = rows.setdefault(agent, {})
        for _, target, d in g.out_edges(agent, data=True):
            if d.get(RELATION) == "believes" and d[CHAIN] == [agent] and target == obj \
                    and d[FLUENT].split("(")[0] in ("at", "held"):
                for t in range(d[START], min(d[END], horizon + 1)):
                    row[t] = _site(d[FLUENT])
    return rows


def timeline_html(g: nx.MultiDiGraph, events: list[tuple[int, str]]) -> str:
    """The whole page for graph ``g`` (see :func:`kb.graph.build_graph`) and its events."""
    horizon = g.graph["horizon"]
    head = "".join(f"<th>{t}</th>" for t in range(horizon + 1))
    parts = [f"<h1>{html.escape(str(g.graph['scenario']))}: reality and beliefs over time</h1>",
             "<p>Each cell: where the object is (reality) or where the agent believes it is at that "
             "time point; red outline: a false belief; blank: no belief.</p>"]
    for obj in sorted(n for n, d in g.nodes(data=True) if d.get(KIND) == "object"):
        rows = _timeline(g, obj, horizon)
        body = [f"<tr><th>reality</th>{_row(rows['reality'], horizon, None)}</tr>"]
        body += [f"<tr><th>{html.escape(a)} believes</th>{_row(r, horizon, rows['reality'])}</tr>"
                 for a, r in sorted(rows.items()) if a != "reality"]
        parts.append(f"<h2>{html.escape(obj)}</h2><table><tr><th>t</th>{head}</tr>{''.join(body)}</table>")
    items = "".join(f"<li>step {t}: <code>{html.escape(e)}</code></li>" for t, e in events)
    parts.append(f"<h2>Events</h2><ul>{items}</ul>")
    style = ("body{font-family:sans-serif;margin:2em}table{border-collapse:collapse;margin-bottom:1em}"
             "td,th{border:1px solid #999;padding:2px 6px;font-size:12px;text-align:center}"
             "th{background:#eee}")
    return f"<!doctype html><html><head><meta charset='utf-8'><title>beliefkb</title><style>{style}</style></head><body>{''.join(parts)}</body></html>\n"
