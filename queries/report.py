"""``report.html`` of a video pipeline run: one self-contained page, one section per item.

Sections (ids): ``answers`` (each question, the pipeline's answer, its explanation, and the
truth when known), ``frames`` (annotated frames per view: boxes labelled with global
identities, and each identity's track in that view as a trail), ``tracks`` (top-down map of
the fused world tracks), ``timeline`` (reality against each person's belief per object,
:func:`queries.picture.timeline_html` in an iframe), ``parse-graph`` (the joint parse graph
at the last time point as an SVG), ``events`` (extracted against true events) and
``timings``. Images are JPEG embedded as base64; no scripts, no external resources.
"""

from __future__ import annotations

import base64
import hashlib
import html
import logging
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import cv2
import numpy as np

from kb.graph import END, KIND, RELATION, START
from kb.persist import write_atomic

log = logging.getLogger(__name__)

__all__ = ["SECTIONS", "write_report"]

SECTIONS = ("answers", "frames", "tracks", "timeline", "parse-graph", "events", "timings")
SNAPSHOTS = 5  # annotated frames per view
TRAIL = 40  # steps of track drawn behind each box


def _bgr(name: str) -> tuple[int, int, int]:
    h = int(hashlib.sha1(name.encode()).hexdigest(), 16)
    hue = h % 180
    hsv = np.array([[[hue, 200, 230]]], dtype=np.uint8)
    b, g, r = cv2.cvtColor(hsv, cv2.COLOR_HSV2BGR)[0, 0].tolist()
    return int(b), int(g), int(r)


def _hex(name: str) -> str:
    b, g, r = _bgr(name)
    return f"#{r:02x}{g:02x}{b:02x}"


def _jpeg(img: np.ndarray, width: int = 480) -> str:
    scale = width / img.shape[1]
    small = cv2.resize(img, (width, round(img.shape[0] * scale)), interpolation=cv2.INTER_AREA)
    ok, buf = cv2.imencode(".jpg", small, [cv2.IMWRITE_JPEG_QUALITY, 80])
    return f"data:image/jpeg;base64,{base64.b64encode(buf.tobytes()).decode()}" if ok else ""


def _assigned_boxes(pipe: Any, view: int) -> dict[int, list[tuple[str, tuple[float, ...]]]]:
    """Step -> [(identity name, box)] in ``view``, objects and agents."""
    out: dict[int, list[tuple[str, tuple[float, ...]]]] = {}
    for v, frame, kind, prop, ent in pipe.fusion.assigned.tolist():
        if v != view:
            continue
        names = pipe.agent_names if kind else pipe.object_names
        rec = (pipe.poses if kind else pipe.cups)[frame][v][prop]
        out.setdefault(frame, []).append((names.get(ent, f"{'a' if kind else 'o'}{ent}?"), rec.box))
    return out


def _annotate(
    img: np.ndarray, boxes: dict[int, list[tuple[str, tuple[float, ...]]]], step: int
) -> np.ndarray:
    img = img.copy()
    for s in range(max(0, step - TRAIL), step):  # trails: bottom centres of earlier boxes
        for name, (x, y, w, h) in boxes.get(s, []):
            cv2.circle(img, (round(x + w / 2), round(y + h)), 1, _bgr(name), -1)
    for name, (x, y, w, h) in boxes.get(step, []):
        col = _bgr(name)
        cv2.rectangle(img, (round(x), round(y)), (round(x + w), round(y + h)), col, 1)
        cv2.putText(
            img,
            name,
            (round(x), max(10, round(y) - 3)),
            cv2.FONT_HERSHEY_SIMPLEX,
            0.4,
            col,
            1,
            cv2.LINE_AA,
        )
    cv2.putText(
        img, f"step {step}", (6, 16), cv2.FONT_HERSHEY_SIMPLEX, 0.5, (255, 255, 255), 1, cv2.LINE_AA
    )
    return img


def _snapshot_steps(pipe: Any) -> list[int]:
    n = len(pipe.cups)
    steps = {int(s) for s in np.linspace(0, n - 1, SNAPSHOTS).round()}
    return sorted(steps)


def frames_section(pipe: Any) -> str:
    """Annotated frames per view, read back from the views' videos."""
    if not pipe.videos:
        return "<p>No videos were given (detections only), so no frames can be shown.</p>"
    steps = _snapshot_steps(pipe)
    rows = []
    for v, path in enumerate(pipe.videos):
        boxes = _assigned_boxes(pipe, v)
        cap = cv2.VideoCapture(str(path))
        cells = []
        for s in steps:
            cap.set(cv2.CAP_PROP_POS_FRAMES, pipe.frame_index[s][v] if pipe.frame_index else s)
            ok, img = cap.read()
            if ok:
                cells.append(
                    f'<img alt="view {v} step {s}" src="{_jpeg(_annotate(img, boxes, s))}">'
                )
        cap.release()
        rows.append(
            f"<h3>view {v} ({html.escape(Path(path).name)})</h3><div class='strip'>{''.join(cells)}</div>"
        )
    return (
        "<p>Boxes are labelled with the global identity the fusion assigned them; dots are the "
        f"bottom centres of the same identity's boxes over the previous {TRAIL} steps.</p>"
        + "".join(rows)
    )


def tracks_section(
    pipe: Any, rooms: Sequence[tuple[str, float, float, float, float]], px: int = 60
) -> str:
    """Top-down map of every named identity's fused world track (cv2-drawn, embedded)."""
    x1 = max(r[3] for r in rooms) if rooms else 10.0
    y1 = max(r[4] for r in rooms) if rooms else 4.0
    img = np.full((round(y1 * px) + 20, round(x1 * px) + 20, 3), 255, np.uint8)

    def pt(x: float, y: float) -> tuple[int, int]:
        return round(10 + x * px), round(10 + (y1 - y) * px)

    for name, a, b, c, d in rooms:
        cv2.rectangle(img, pt(a, d), pt(c, b), (120, 120, 120), 1)
        cv2.putText(
            img,
            name,
            pt(a + 0.1, d - 0.25),
            cv2.FONT_HERSHEY_SIMPLEX,
            0.45,
            (80, 80, 80),
            1,
            cv2.LINE_AA,
        )
    res = pipe.fusion
    for ids, pos, names in ((res.entity, res.position, pipe.object_names),
                            (res.agent, res.agent_position, pipe.agent_names)):  # fmt: skip
        for ent, name in names.items():
            xy = pos[ids == ent, :2]
            if len(xy) == 0:
                continue
            pts = np.array([pt(x, y) for x, y in xy], np.int32)
            cv2.polylines(img, [pts], False, _bgr(name), 1, cv2.LINE_AA)
            cv2.putText(
                img,
                name,
                tuple(pts[-1] + 3),
                cv2.FONT_HERSHEY_SIMPLEX,
                0.35,
                _bgr(name),
                1,
                cv2.LINE_AA,
            )
    return (
        f"<p>Fused world positions over all {len(pipe.cups)} steps (x to the right, y up, "
        f'{px} px per metre); the label is at the last position.</p><img alt="tracks" '
        f'src="{_jpeg(img, img.shape[1])}">'
    )


def _final_edges(g: Any) -> list[tuple[str, str, str]]:
    t = g.graph["horizon"]
    out = []
    for u, v, d in g.edges(data=True):
        rel = d.get(RELATION)
        if rel == "in_room" or (START in d and d[START] <= t < d[END]):
            if rel == "believes" and (
                len(d["chain"]) != 1 or d["fluent"].split("(")[0] not in ("at", "held")
            ):
                continue
            label = rel if rel != "believes" else f"believes {d['fluent']}"
            out.append((u, v, label))
    return out


def parse_graph_svg(g: Any) -> str:
    """The graph at its last time point: rooms, places, objects, agents in columns; edges
    ``in_room``, ``at``, ``held``, ``in`` (grey), first-order location beliefs (dashed, agent colour)."""
    cols = {"room": 0, "place": 1, "object": 2, "agent": 3}
    nodes: dict[str, list[str]] = {k: [] for k in cols}
    for n, d in g.nodes(data=True):
        nodes.setdefault(d.get(KIND, "object"), []).append(n)
    edges = _final_edges(g)
    used = {n for e in edges for n in e[:2]}
    xy = {}
    for kind, col in cols.items():
        keep = sorted(n for n in nodes[kind] if n in used or kind != "place")
        for i, n in enumerate(keep):
            xy[n] = (90 + col * 230, 30 + i * 26)
    h = 40 + 26 * max((len(v) for v in nodes.values()), default=1)
    parts = []
    for u, v, label in edges:
        if u not in xy or v not in xy:
            continue
        belief = label.startswith("believes")
        style = f'stroke="{_hex(u)}" stroke-dasharray="4 3"' if belief else 'stroke="#999"'
        (x0, y0), (x1, y1) = xy[u], xy[v]
        parts.append(
            f'<line x1="{x0}" y1="{y0}" x2="{x1}" y2="{y1}" {style}><title>{html.escape(u)} '
            f"{html.escape(label)} {html.escape(v)}</title></line>"
        )
    for n, (x, y) in xy.items():
        parts.append(
            f'<rect x="{x - 60}" y="{y - 10}" width="120" height="20" rx="4" fill="{_hex(n)}" '
            f'stroke="#333"/><text x="{x}" y="{y + 4}" text-anchor="middle" font-size="11">'
            f"{html.escape(n)}</text>"
        )
    return (
        f'<svg xmlns="http://www.w3.org/2000/svg" width="{90 + 3 * 230 + 70}" height="{h}">'
        + "".join(parts)
        + "</svg>"
    )


def answers_section(pipe: Any) -> str:
    """Each question with the pipeline's answer, explanation and verdict."""
    items = []
    for qa in pipe.answers:
        verdict = {True: "<b class='ok'>correct</b>", False: "<b class='bad'>WRONG</b>",
                   None: "(no ground truth)"}[qa.correct]  # fmt: skip
        answers = "".join(
            f"<li><code>{html.escape(a)}</code><br><small>because: {html.escape(w)}</small></li>"
            for a, w in zip(qa.answers, qa.explanations, strict=False)
        )
        queries = ", ".join(f"<code>{html.escape(q)}</code>" for q in qa.queries) or "none"
        truth = html.escape(qa.truth) if qa.truth else "unknown"
        items.append(
            f"<h3>{html.escape(qa.question)}</h3><p>queries: {queries}</p><ul>{answers}</ul>"
            f"<p>ground truth: <code>{truth}</code> &mdash; {verdict}</p>"
        )
    note = (
        "<p>Questions marked <i>[true events]</i> are asked of a KB built from the simulator's "
        "true events instead of the perceived ones: the rule base alone, without perception.</p>"
    )
    if not items:
        return "<p>No questions were asked.</p>"
    return (
        note if any(qa.question.startswith("[true events]") for qa in pipe.answers) else ""
    ) + "".join(items)


def events_section(pipe: Any, truth_events: Sequence[tuple[int, str]] | None) -> str:
    """Extracted events (frame, confidence) beside the true events."""
    ex = pipe.extraction
    rows = "".join(
        f"<tr><td>{f * pipe.stride}</td><td><code>{html.escape(str(e.term))}</code></td>"
        f"<td>{c:.2f}</td></tr>"
        for f, e, c in zip(ex.frames, ex.scenario.events, ex.confidence, strict=True)
    )
    out = (
        f"<h3>extracted ({len(ex.scenario.events)})</h3><table><tr><th>frame</th><th>event</th>"
        f"<th>confidence</th></tr>{rows}</table>"
    )
    fails = "".join(
        f"<li>step {s}: <code>{html.escape(e)}</code> ({html.escape(w)})</li>"
        for e, s, w in pipe.kb.failures
    )
    if fails:
        out += f"<p>Events the rule base found impossible:</p><ul>{fails}</ul>"
    if truth_events is not None:
        rows = "".join(
            f"<tr><td>{f}</td><td><code>{html.escape(t)}</code></td></tr>" for f, t in truth_events
        )
        out += f"<h3>ground truth ({len(truth_events)})</h3><table><tr><th>frame</th><th>event</th></tr>{rows}</table>"
    return out


def timings_section(pipe: Any) -> str:
    """Seconds per step, the sync report and the notes."""
    rows = "".join(
        f"<tr><td>{k}</td><td>{v:.2f}</td></tr>" for k, v in pipe.timings.as_dict().items()
    )
    named = ", ".join(sorted(pipe.truth_named)) or "none"
    notes = "".join(f"<li>{html.escape(n)}</li>" for n in pipe.notes)
    return (
        f"<table><tr><th>step</th><th>seconds</th></tr>{rows}</table><p>{html.escape(pipe.sync)}</p>"
        f"<p>Every {pipe.stride}th simulator frame is processed. Identities named from the ground "
        f"truth (naming only): {html.escape(named)}; others are <code>o&lt;k&gt;</code> / "
        f"<code>a&lt;k&gt;</code>.</p><ul>{notes}</ul>"
    )


STYLE = (
    "body{font-family:sans-serif;margin:2em;max-width:1400px}img{margin:2px}.strip{overflow-x:auto;"
    "white-space:nowrap}table{border-collapse:collapse}td,th{border:1px solid #999;padding:2px 6px;"
    "font-size:12px}.ok{color:#080}.bad{color:#c00}iframe{width:100%;height:600px;border:1px solid #999}"
)


def write_report(
    pipe: Any,
    path: Path,
    rooms: Sequence[tuple[str, float, float, float, float]] = (),
    truth_events: Sequence[tuple[int, str]] | None = None,
) -> None:
    """Write the whole page atomically."""
    from queries.picture import timeline_html

    g = pipe.kb.graph()
    events = [(e.time, str(e.term)) for e in pipe.kb.scenario.events]
    timeline = html.escape(timeline_html(g, events), quote=True)
    body = {
        "answers": answers_section(pipe),
        "frames": frames_section(pipe),
        "tracks": tracks_section(pipe, rooms or [("scene", 0.0, 0.0, 10.0, 4.0)]),
        "timeline": (
            "<p>Time points are steps of the extracted scenario (one per event, see Events).</p>"
            f'<iframe title="timeline" srcdoc="{timeline}"></iframe>'
        ),
        "parse-graph": (
            "<p>At the last time point. Grey: reality (place in room, object at place or "
            "held, agent in room); dashed: each person's belief where an object is.</p>"
            + parse_graph_svg(g)
        ),
        "events": events_section(pipe, truth_events),
        "timings": timings_section(pipe),
    }
    titles = {"answers": "Answers", "frames": "Annotated frames per view", "tracks": "Tracks",
              "timeline": "Belief timeline", "parse-graph": "Parse graph", "events": "Events",
              "timings": "Timings and notes"}  # fmt: skip
    sections = "".join(
        f'<section id="{k}"><h2>{titles[k]}</h2>{body[k]}</section>' for k in SECTIONS
    )
    page = (
        f"<!doctype html><html><head><meta charset='utf-8'><title>beliefkb report: "
        f"{html.escape(pipe.name)}</title><style>{STYLE}</style></head><body><h1>{html.escape(pipe.name)}"
        f"</h1>{sections}</body></html>\n"
    )
    write_atomic(path, page)
    Path(path).chmod(0o644)
    log.info("wrote %s", path)
