"""The paper's helping query (Experiment 2), part of :class:`queries.boxquery.BoxQA`.

``q = (b_h, t_q)``: the object the person reaches for at ``t_q`` (right wrist pushed along the
forearm, nearest object in pixels), a ``reach`` event added at that step, and the rule base's
``should_give(A, O)``; the answer is that object's box. Moved out of queries/boxquery.py on
2026-12-13 (same code; module size).
"""

from __future__ import annotations

import logging
from dataclasses import replace

import numpy as np

from kb.model import Event, Term
from queries.engine import KB

log = logging.getLogger(__name__)

__all__ = ["HelpingQueries"]

WRIST, ELBOW = 10, 8  # COCO-17 right wrist and elbow


class HelpingQueries:
    """Helping queries; mixed into :class:`queries.boxquery.BoxQA` (uses its ``parse``,
    ``kb``, ``locate_agent``, ``_project``, ``_own_box`` and ``_draw``)."""

    @staticmethod
    def _pose_of(poses, frame: int, box) -> int | None:  # type: ignore[no-untyped-def]
        """Row of the person detection matching ``box`` (IoU > ``MATCH_IOU``) at ``frame``,
        else at the nearest frame up to ``WINDOW`` away (a missed detection); None if none."""
        from queries.boxquery import MATCH_IOU, WINDOW
        from queries.exp2 import iou

        for dt in sorted(range(-WINDOW, WINDOW + 1), key=abs):
            sel = np.flatnonzero(poses.frame == frame + dt)
            if len(sel) == 0:
                continue
            scores = [iou(box, tuple(float(v) for v in poses.box[i])) for i in sel]
            k = int(np.argmax(scores))
            if scores[k] > MATCH_IOU:
                return int(sel[k])
        return None

    def reach_target(self, view: int, frame: int, box, poses, agent: str | None = None) -> str | None:  # type: ignore[no-untyped-def]
        """The object nearest the person's right hand pushed along the forearm (pixels):
        a free object or one ``agent`` already holds (the grasp may be seen early)."""
        i = self._pose_of(poses, frame, box)
        if i is None:
            return None
        kp = poses.keypoints[i].astype(np.float64)
        hand = kp[WRIST, :2] + 0.5 * (kp[WRIST, :2] - kp[ELBOW, :2])
        ent, pos, holder = self.parse.objects_at(frame)
        if len(ent) == 0:
            return None
        uv, ok = self._project(view, pos)
        mine = self.parse.agent_names.index(agent) + 1 if agent in self.parse.agent_names else 0
        d = np.where(ok & ((holder == 0) | (holder == mine)), np.linalg.norm(uv - hand, axis=1), np.inf)
        j = int(d.argmin())
        return self.parse.names[ent[j]] if np.isfinite(d[j]) else None

    def helping(self, b_h, t_q: int, poses, view: int = 0):  # type: ignore[no-untyped-def]
        """Which object to give the person at ``b_h`` at ``t_q``: ``should_give`` after a reach."""
        from queries.boxquery import BoxAnswer

        agent = self.locate_agent(view, t_q, b_h)
        target = self.reach_target(view, t_q, b_h, poses, agent)
        if not (agent and target):
            return BoxAnswer(-1, None, None, target, agent, f"step 1: agent {agent}, target {target}")
        ex = self.parse.extraction
        step = ex.step_at(t_q)
        events = [e if e.time < step else replace(e, time=e.time + 1) for e in ex.scenario.events]
        events.append(Event(step, Term("reach", (agent, target)), f"frame {t_q}"))
        scen = replace(ex.scenario, events=tuple(sorted(events, key=lambda e: e.time)))
        answers = KB.from_scenario(scen, timeout=self.kb.timeout).ask(f"should_give({agent}, O) @ {step + 1}",
                                                                       explain=False)
        if not answers:
            return BoxAnswer(-1, None, None, target, agent, f"{agent} reaches {target}; no should_give")
        give = sorted(a.bindings["O"] for a in answers)[0]
        ent, pos, _ = self.parse.objects_at(t_q)
        names = [self.parse.names[e] for e in ent]
        if give not in names:
            return BoxAnswer(-1, None, None, give, agent, f"give {give}: not live at {t_q}")
        i = names.index(give)
        view_a, box = self._own_box(int(ent[i]), t_q) or self._draw(pos[i], t_q, give)
        return BoxAnswer(view_a, box, None, give, agent, f"{agent} reaches {target}; give {give}")
