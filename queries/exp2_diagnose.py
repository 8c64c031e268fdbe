"""Failure diagnosis for Experiment 2 listings: which real object / person a parse entity is.

For debugging only (``beliefkb bench exp2 --failures``): the simulator's ``truth`` columns of
the detections assigned to each fused entity give its majority ground-truth identity, so a
wrong answer can be classified (wrong person located, wrong object located, no belief, wrong
place, wrong box). Nothing here is read by the system's answers.
"""

from __future__ import annotations

import logging
from collections import Counter

import numpy as np

log = logging.getLogger(__name__)

__all__ = ["EntityTruth", "classify"]


class EntityTruth:
    """Majority true identity of each named parse entity (objects and agents)."""

    def __init__(self, scene, parse) -> None:  # type: ignore[no-untyped-def]
        self.objects: dict[str, str] = {}
        self.agents: dict[str, str] = {}
        asg = parse.assigned
        if parse.source == "truth" or len(asg) == 0:
            self.objects = {n: n for n in parse.names if n}
            self.agents = {n: n for n in parse.agent_names if n}
            return
        w = scene.world
        for kind, tables, names, out, world_names in (
            (0, scene.objects, parse.names, self.objects, [o.name for o in w.objects]),
            (1, scene.poses, parse.agent_names, self.agents, [a.name for a in w.agents]),
        ):
            votes: dict[int, Counter] = {}
            for v, table in enumerate(tables):
                rows = asg[(asg[:, 0] == v) & (asg[:, 2] == kind)]
                if len(rows) == 0:
                    continue
                truth = table.truth[np.searchsorted(table.frame, rows[:, 1]) + rows[:, 3]]
                for e, t in zip(rows[:, 4].tolist(), truth.tolist(), strict=True):
                    votes.setdefault(e, Counter())[t] += 1
            for e, c in votes.items():
                if e < len(names) and names[e]:
                    t = c.most_common(1)[0][0]
                    out[names[e]] = world_names[t] if t >= 0 else "false-positive"

    def obj(self, name: str | None) -> str:
        return "-" if name is None else self.objects.get(name, "?")

    def agent(self, name: str | None) -> str:
        return "-" if name is None else self.agents.get(name, "?")


def classify(ans, place: str, true_obj: str, true_agent: str, located_obj: str | None,
             located_agent: str | None, truth: EntityTruth) -> str:  # type: ignore[no-untyped-def]
    """Class of a wrong belief answer (first failing step)."""
    if located_obj is None or located_agent is None:
        return "locate: nothing matched"
    if truth.agent(located_agent) != true_agent:
        return "locate: wrong person"
    if truth.obj(located_obj) != true_obj:
        return "locate: wrong object"
    if ans.place is None:
        return "belief: none"
    if ans.place != place:
        return "belief: wrong place"
    return "answer: wrong box"
