"""The paper's box-based queries (Experiment 2), answered from a parse and the rule base.

- multi-view ``q = (k_o, t_o, b_o, k_h, t_h, b_h, t_q)``: where does the person seen in view
  ``k_h`` at box ``b_h`` at ``t_h`` think the object seen in view ``k_o`` at box ``b_o`` at
  ``t_o`` is at ``t_q``? Three steps (paper, Section V-D): (1) locate the object and the person
  in the joint parse graph; (2) read the person's belief from the rule base
  (``believes(A, at(O, P)) @ step(t_q)``); (3) answer with the box, in a view, of the object
  with the same attributes nearest the believed place at ``t_q``;
- single-view ``q = (t_o, b_o, b_h, t_q)``: the same in one view, the person's box at ``t_q``;
- helping ``q = (b_h, t_q)``: the object the person reaches for at ``t_q`` (right wrist pushed
  along the forearm, nearest object), a ``reach`` event added at that step, and the rule
  base's ``should_give(A, O)``; the answer is that object's box.

Boxes are ``(x, y, w, h)`` pixels; frames 0-based. Pixel positions of joint entities come from
projecting their world positions through the view's calibration.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass

import numpy as np

from kb.fusion.regions import region_distance
from queries.engine import KB
from queries.exp2_helping import HelpingQueries
from queries.exp2_parse import Parse

log = logging.getLogger(__name__)

__all__ = ["BoxAnswer", "BoxQA"]

CUP_HEIGHT = 0.12  # metres, for boxes drawn from a projected position
GATE_PX = 40.0  # locating a query box: farthest projected entity accepted, pixels
HIP_Z = 0.9  # metres, height of the point matched to a person's box centre
SNAP_PX = 12.0
MATCH_IOU = 0.3  # a query box and a detection of the same thing
WINDOW = 10  # frames either side of t_o searched for the query object's detection
NEAR_IOU = 0.5  # ... with this IoU
#: ... and, when neither that nor a projection matched, any IoU over this (0: off).
LOOSE_IOU = 0.15
#: Frames either side of ``t_h`` searched for the query person's detection (0: ``t_h`` only).
AGENT_WINDOW = 10
#: Step 2 fallback: without a belief about the located entity, ask about its predecessors.
PREDECESSORS = True
#: A predecessor's track ends at most this many frames after its successor's birth.
PREDECESSOR_OVERLAP = 30
#: A predecessor's track ends at its last detection (the fusion keeps unseen objects alive).
SEEN_TRACKS = True
#: Step 2, last fallback: without a belief at ``t_q`` (e.g. the object still "held" because
#: the parse's put comes late), the belief at the nearest event frame up to this many frames
#: before or after ``t_q`` (0: off).
TIME_SLACK = 60
#: Step 3: when the look-alike nearest the believed place has no detection at ``t_q`` (its
#: box would be drawn), another look-alike on the same place (within ``ON_PLACE`` m of its
#: region) that has one is answered instead: both rest where the person thinks.
SEEN_FIRST = True
ON_PLACE = 0.1
#: Step 3 without a free look-alike in the parse at ``t_q``: a detection with the object's
#: attributes on the believed place (:meth:`BoxQA._detected_on`).
DETECTED_ON = True


@dataclass(frozen=True, slots=True)
class BoxAnswer:
    """An answer: box ``box`` in view ``view`` of object ``obj``, believed at ``place``.

    ``box`` is None when the belief was read but nothing can be drawn; ``why`` says what
    happened at each step (for failure listings).
    """

    view: int
    box: tuple[float, float, float, float] | None
    place: str | None
    obj: str | None
    agent: str | None
    why: str


def _seen_frames(parse: Parse, entity: int) -> np.ndarray | None:
    """Frames with a detection assigned to ``entity`` (None: no assignments, as in the truth
    parse, or ``SEEN_TRACKS`` off)."""
    asg = parse.assigned
    if not SEEN_TRACKS or len(asg) == 0:
        return None
    return asg[(asg[:, 2] == 0) & (asg[:, 4] == entity), 1]


def _bottom(box) -> np.ndarray:  # type: ignore[no-untyped-def]
    x, y, w, h = box
    return np.array([x + w / 2.0, y + h], dtype=np.float64)


class BoxQA(HelpingQueries):
    """Box queries over one scene: its world (cameras, places), a parse, and its KB."""

    def __init__(self, world, parse: Parse, detections=(), poses=(), timeout: float = 120.0) -> None:  # type: ignore[no-untyped-def]
        """``detections`` / ``poses``: per-view object / person tables (``frame``, ``box``
        columns). A query box is first matched to the detection of best IoU (> ``MATCH_IOU``)
        and so to the entity the fusion gave it (``parse.assigned``); answers snap to the
        detected box nearest their projection. Empty: projection only."""
        self.world = world
        self.predecessors = PREDECESSORS
        self.detections = tuple(detections)
        self.poses = tuple(poses)
        self.parse = parse
        self.kb = KB.from_scenario(parse.extraction.scenario, timeout=timeout)
        self.rooms = {p.name: p.room for p in world.places}
        self.regions = {p.name: p for p in world.places}

    # step 1 ------------------------------------------------------------------
    def _project(self, view: int, pos: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        cam = self.world.cameras[view]
        uv, depth = cam.project(pos)
        ok = (depth > 0) & (uv[:, 0] >= 0) & (uv[:, 0] < cam.width) & (uv[:, 1] >= 0) & (uv[:, 1] < cam.height)
        ok &= self._camera_room(view).contains(pos[:, :2])
        return uv, ok

    def _camera_room(self, view: int):  # type: ignore[no-untyped-def]
        """The room camera ``view`` looks into."""
        return next(r for r in self.world.rooms if r.name == self.world.camera_rooms[view])

    def _by_detection(self, tables, kind: int, view: int, frame: int, box,  # type: ignore[no-untyped-def]
                      threshold: float = MATCH_IOU) -> int | None:
        """Entity assigned to the detection of best IoU (> ``threshold``) with ``box`` (None:
        no such match)."""
        from queries.exp2 import iou

        if view >= len(tables) or len(self.parse.assigned) == 0 or frame < 0:
            return None
        table = tables[view]
        a, b = np.searchsorted(table.frame, [frame, frame + 1])
        if a == b:
            return None
        scores = [iou(box, tuple(r)) for r in table.box[a:b].astype(np.float64)]
        p = int(np.argmax(scores))
        if scores[p] <= threshold:
            return None
        asg = self.parse.assigned
        hit = asg[(asg[:, 0] == view) & (asg[:, 1] == frame) & (asg[:, 2] == kind) & (asg[:, 3] == p)]
        return int(hit[0, 4]) if len(hit) else None

    def locate_object(self, view: int, frame: int, box) -> str | None:  # type: ignore[no-untyped-def]
        """The entity most often given the matching detection (IoU > ``MATCH_IOU`` at
        ``frame``, counted twice; > ``NEAR_IOU`` up to ``WINDOW`` frames away), else the joint
        object whose projection is nearest the box's bottom centre (within ``GATE_PX``), else
        :meth:`_loose_match`."""
        # robust to a missed or misassigned detection at t_o: the box a few frames away
        voted = self._voted(self.detections, 0, self.parse.names, view, frame, box, WINDOW, MATCH_IOU, NEAR_IOU, 2)
        if voted is not None:
            return voted
        ent, pos, _ = self.parse.objects_at(frame)
        if len(ent):
            uv, ok = self._project(view, pos)
            d = np.where(ok, np.linalg.norm(uv - _bottom(box), axis=1), np.inf)
            i = int(d.argmin())
            if d[i] < GATE_PX:
                return self.parse.names[ent[i]]
        return self._loose_match(view, frame, box) if LOOSE_IOU else None

    def _loose_match(self, view: int, frame: int, box) -> str | None:  # type: ignore[no-untyped-def]
        """Last resort of :meth:`locate_object`: the entity most often given a detection of IoU >
        ``LOOSE_IOU`` with the box in the ``WINDOW`` frames either side (an object carried in a
        hand moves between frames and the detection at ``t_o`` may be missed)."""
        return self._voted(self.detections, 0, self.parse.names, view, frame, box, WINDOW, LOOSE_IOU, LOOSE_IOU, 1)

    def _voted(self, tables, kind: int, names: tuple[str, ...], view: int, frame: int, box,  # type: ignore[no-untyped-def]
               window: int, iou_at: float, iou_near: float, weight_at: int) -> str | None:
        """The named entity most often given a detection matching ``box`` in the ``window``
        frames either side of ``frame`` (IoU > ``iou_at`` at ``frame``, counted ``weight_at``
        times; > ``iou_near`` elsewhere, counted once); ties to the first name; None if none."""
        votes: dict[str, int] = {}
        for dt in range(-window, window + 1):
            e = self._by_detection(tables, kind, view, frame + dt, box, iou_at if dt == 0 else iou_near)
            if e is not None and e < len(names) and names[e]:
                votes[names[e]] = votes.get(names[e], 0) + (weight_at if dt == 0 else 1)
        return max(sorted(votes), key=lambda n: votes[n]) if votes else None

    def locate_agent(self, view: int, frame: int, box) -> str | None:  # type: ignore[no-untyped-def]
        """The entity most often given the matching person detection (IoU > ``MATCH_IOU`` at
        ``frame``, counted twice; > ``NEAR_IOU`` up to ``AGENT_WINDOW`` frames away), else the
        joint agent in the view's room whose hip point (``HIP_Z`` above its floor position)
        projects nearest the box centre (robust to boxes clipped by the image)."""
        voted = self._voted(self.poses, 1, self.parse.agent_names, view, frame, box, AGENT_WINDOW, MATCH_IOU,
                            NEAR_IOU, 2)  # fmt: skip
        if voted is not None:
            return voted
        ag, pos = self.parse.agents_at(frame)
        keep = np.array([bool(self.parse.agent_names[a]) for a in ag], dtype=bool)
        ag, pos = ag[keep], pos[keep].copy()
        if len(ag) == 0:
            return None
        pos[:, 2] = HIP_Z
        uv, _ = self._project(view, pos)
        b = np.asarray(box, dtype=np.float64)
        d = np.where(self._camera_room(view).contains(pos[:, :2]), np.linalg.norm(uv - (b[:2] + b[2:] / 2), axis=1), np.inf)
        i = int(d.argmin())
        return self.parse.agent_names[ag[i]] if np.isfinite(d[i]) else None

    # step 2 ------------------------------------------------------------------
    def beliefs(self, asks: list[tuple[str, str, int]]) -> list[str | None]:
        """Believed place of each (agent, object, frame), from one solve; None if none."""
        ex = self.parse.extraction
        texts = [f"believes({a}, at({o}, P)) @ {ex.step_at(t)}" for a, o, t in asks]
        if not texts:
            return []
        out = []
        for answers in self.kb.ask_many(texts, explain=False):
            places = sorted(a.bindings["P"] for a in answers)
            out.append(places[0] if places else None)
        return out

    # step 3 ------------------------------------------------------------------
    def answer_box(self, obj: str, place: str, frame: int) -> tuple[int, tuple | None, str | None]:
        """(view, box, object) of the look-alike of ``obj`` nearest ``place`` at ``frame`` (one
        with a detection of its own first among those on the place, see ``SEEN_FIRST``)."""
        attrs = self.parse.attrs[obj]
        ent, pos, holder = self.parse.objects_at(frame)
        like = np.array([self.parse.attrs[self.parse.names[e]] == attrs for e in ent], dtype=bool)
        like &= holder == 0
        if not like.any():
            found = self._detected_on(attrs, place, frame) if DETECTED_ON else None
            return (*found, None) if found else (-1, None, None)
        reg = self.regions[place]
        centre = np.array([(reg.region[0] + reg.region[2]) / 2, (reg.region[1] + reg.region[3]) / 2, reg.z])
        d = np.where(like, np.linalg.norm(pos - centre, axis=1), np.inf)
        i = int(d.argmin())
        own = self._own_box(int(ent[i]), frame)
        if own is None and SEEN_FIRST:  # a look-alike on the same place with a detection of its own
            outside = region_distance(pos, np.array([reg.region], dtype=np.float64))[:, 0]
            for j in np.argsort(d, kind="stable").tolist():
                if not np.isfinite(d[j]) or outside[j] > ON_PLACE:
                    break
                seen = self._own_box(int(ent[j]), frame)
                if seen is not None and outside[i] <= ON_PLACE:
                    i, own = j, seen
                    break
        return (*(own or self._draw(pos[i], frame, self.parse.names[ent[i]])), self.parse.names[ent[i]])

    def _detected_on(self, attrs: dict[str, str], place: str, frame: int) -> tuple[int, tuple] | None:
        """(view, box) of a detection at ``frame`` whose arg-max attributes are ``attrs`` and
        whose bottom centre, back-projected to the place's height, is on ``place`` (within
        ``ON_PLACE`` m of its region), nearest the region's centre; None if none. For when
        the parse has no free look-alike there (its entity held or not live)."""
        from queries.exp2_parse import CLASSES

        reg = self.regions[place]
        centre = np.array([(reg.region[0] + reg.region[2]) / 2, (reg.region[1] + reg.region[3]) / 2])
        best = None
        for view, table in enumerate(self.detections):
            a, b = np.searchsorted(table.frame, [frame, frame + 1])
            if a == b or self.world.camera_rooms[view] != reg.room:
                continue
            cols = {"colour": table.colour[a:b], "material": table.material[a:b],
                    "kind": np.eye(len(CLASSES["kind"]))[table.label[a:b]]}
            ok = np.ones(b - a, dtype=bool)
            for key, value in attrs.items():
                ok &= np.array([CLASSES[key][int(i)] == value for i in cols[key].argmax(axis=1)], dtype=bool)
            boxes = table.box[a:b].astype(np.float64)
            xy = self.world.cameras[view].backproject_to_plane(boxes[:, :2] + boxes[:, 2:] * [0.5, 1.0], reg.z)[:, :2]
            near = region_distance(xy, np.array([reg.region], dtype=np.float64))[:, 0]
            for i in np.flatnonzero(ok & (near <= ON_PLACE)).tolist():
                d = float(np.linalg.norm(xy[i] - centre))
                if best is None or d < best[0]:
                    best = (d, view, tuple(float(v) for v in boxes[i]))
        return None if best is None else (best[1], best[2])

    def _own_box(self, entity: int, frame: int) -> tuple[int, tuple] | None:
        """(view, box) of the detection the fusion assigned to ``entity`` at ``frame`` (the
        view with the tallest box, the nearest camera), None without one."""
        asg = self.parse.assigned
        if len(asg) == 0 or not self.detections:
            return None
        hit = asg[(asg[:, 1] == frame) & (asg[:, 2] == 0) & (asg[:, 4] == entity)]
        best = None
        for view, _, _, prop, _ in hit.tolist():
            table = self.detections[view]
            box = tuple(float(v) for v in table.box[int(np.searchsorted(table.frame, frame)) + prop])
            if best is None or box[3] > best[1][3]:
                best = (view, box)
        return best

    def _shape(self, obj: str | None) -> tuple[float, float]:
        """(height m, width / height) of a box drawn for ``obj``: its voted detector class's
        size in the simulator's object kinds (a cup's when unknown), heights 20 % up."""
        from perception.sim.world import KINDS

        label = self.parse.attrs.get(obj or "", {}).get("kind")
        for kind, (_, radius, height, name) in KINDS.items():
            if label in (kind, name):  # truth parse: kind; fusion parse: detector label
                return 1.2 * height, 2 * radius / height
        return CUP_HEIGHT, 0.8

    def _draw(self, pos: np.ndarray, frame: int, obj: str | None = None) -> tuple[int, tuple | None]:
        """A view that sees ``pos`` and a box there. Views where a detected box has its bottom
        centre within ``SNAP_PX`` of the projection come first (the object is seen there) and
        give that box; otherwise a box drawn from the projection (``obj``'s size, see
        :meth:`_shape`). Ties: nearest camera."""
        best = None
        height, ratio = self._shape(obj)
        for k, cam in enumerate(self.world.cameras):
            pts = np.array([pos, pos + np.array([0.0, 0.0, height])])
            uv, ok = self._project(k, pts)
            if not ok[0]:
                continue
            depth = float(np.linalg.norm(pos + cam.R.T @ cam.t))
            h = max(float(uv[0, 1] - uv[1, 1]), 4.0)
            box = (float(uv[0, 0] - ratio * h / 2), float(uv[0, 1] - h), ratio * h, h)
            snapped = self._snap(k, frame, uv[0])
            rank = (snapped is None, depth)
            if best is None or rank < best[0]:
                best = (rank, k, snapped or box)
        return (-1, None) if best is None else (best[1], best[2])

    def _snap(self, view: int, frame: int, uv: np.ndarray) -> tuple | None:
        if view >= len(self.detections):
            return None
        table = self.detections[view]
        a, b = np.searchsorted(table.frame, [frame, frame + 1])
        if a == b:
            return None
        boxes = table.box[a:b].astype(np.float64)
        d = np.linalg.norm(boxes[:, :2] + boxes[:, 2:] * [0.5, 1.0] - uv, axis=1)
        i = int(d.argmin())
        return tuple(float(v) for v in boxes[i]) if d[i] < SNAP_PX else None

    # the three query forms ---------------------------------------------------
    def multi_view(self, queries: list[tuple]) -> list[BoxAnswer]:
        """Answer ``(k_o, t_o, b_o, k_h, t_h, b_h, t_q)`` queries (one solve for all)."""
        located = [(self.locate_object(k_o, t_o, b_o), self.locate_agent(k_h, t_h, b_h), t_q)
                   for k_o, t_o, b_o, k_h, t_h, b_h, t_q in queries]  # fmt: skip
        asks = [(a, o, t) for o, a, t in located if o and a]
        places = self.beliefs(asks)
        if self.predecessors:
            places = self._via_predecessors(asks, places)
        if TIME_SLACK:
            places = self._near_in_time(asks, places)
        read = iter(places)
        out = []
        for o, a, t_q in located:
            if not (o and a):
                out.append(BoxAnswer(-1, None, None, o, a, f"step 1: object {o}, agent {a}"))
                continue
            place = next(read)
            if place is None:
                out.append(BoxAnswer(-1, None, None, o, a, f"step 2: {a} has no belief about {o}"))
                continue
            view, box, got = self.answer_box(o, place, t_q)
            out.append(BoxAnswer(view, box, place, got, a, f"{a} believes {o} at {place}; answer {got}"))
        return out

    def _predecessor(self, obj: str) -> str | None:
        """The look-alike entity that was last seen nearest where ``obj`` was born, before
        its birth, and whose track ended then (within ``PREDECESSOR_OVERLAP`` frames): the
        same physical object under an earlier identity (a track broken by a carry or an
        occlusion). None if no look-alike track ended there. A track ends at its last
        detection (``SEEN_TRACKS``)."""
        names = self.parse.names
        e = names.index(obj)
        rows = np.flatnonzero(self.parse.entity == e)
        born = int(self.parse.frame[rows].min())
        start = self.parse.position[rows[np.argmin(self.parse.frame[rows])]]
        attrs = self.parse.attrs[obj]
        best = None
        for x, name in enumerate(names):
            if not name or x == e or self.parse.attrs[name] != attrs:
                continue
            rows_x = self.parse.entity == x
            seen_x = _seen_frames(self.parse, x)
            if seen_x is not None:  # a track the fusion keeps without detections is over when last seen
                rows_x &= self.parse.frame <= (seen_x.max() if len(seen_x) else -1)
            sel = np.flatnonzero(rows_x & (self.parse.frame <= born))
            if len(sel) == 0 or self.parse.frame[rows_x].max() > born + PREDECESSOR_OVERLAP:
                continue  # not live before, or still live after: another object
            last = sel[np.argmax(self.parse.frame[sel])]
            d = float(np.linalg.norm(self.parse.position[last, :2] - start[:2]))
            if best is None or d < best[0]:
                best = (d, name)
        return None if best is None else best[1]

    def _via_predecessors(self, asks: list[tuple[str, str, int]], places: list[str | None]) -> list[str | None]:
        """For asks without a belief, follow the object's predecessor chain (up to 3 links)."""
        places = list(places)
        current = {i: o for i, ((_, o, _), p) in enumerate(zip(asks, places, strict=True)) if p is None}
        for _ in range(3):
            current = {i: self._predecessor(o) for i, o in current.items()}
            current = {i: o for i, o in current.items() if o}
            if not current:
                break
            got = self.beliefs([(asks[i][0], o, asks[i][2]) for i, o in current.items()])
            for (i, _), p in zip(list(current.items()), got, strict=True):
                if p is not None:
                    places[i] = p
            current = {i: o for (i, o), p in zip(list(current.items()), got, strict=True) if p is None}
        return places

    def _near_in_time(self, asks: list[tuple[str, str, int]], places: list[str | None]) -> list[str | None]:
        """For asks without a belief, the belief just before the nearest extracted event at most
        ``TIME_SLACK`` frames before ``t_q``, or just after one at most that far after it,
        nearest first: a tolerance for the parse's event timing (puts seen late, takes early)."""
        places = list(places)
        frames = np.asarray(self.parse.extraction.frames, dtype=np.int64)
        todo = {i: a for i, (a, p) in enumerate(zip(asks, places, strict=True)) if p is None}
        tries: list[tuple[int, int, int]] = []  # (distance, ask, frame)
        for i, (_, _, t) in todo.items():
            near = frames[(frames >= t - TIME_SLACK) & (frames <= t + TIME_SLACK)]
            for f in sorted(set(near.tolist())):
                tries.append((abs(f - t), i, f if f > t else f - 1))
        tries.sort()
        got = self.beliefs([(todo[i][0], todo[i][1], f) for _, i, f in tries])
        for (_, i, _), p in zip(tries, got, strict=True):
            if p is not None and places[i] is None:
                places[i] = p
        return places

    def single_view(self, queries: list[tuple], view: int = 0) -> list[BoxAnswer]:
        """Answer ``(t_o, b_o, b_h, t_q)`` queries in one view (person's box at ``t_q``)."""
        return self.multi_view([(view, t_o, b_o, view, t_q, b_h, t_q) for t_o, b_o, b_h, t_q in queries])
