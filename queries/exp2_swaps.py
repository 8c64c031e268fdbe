"""Identity switches between a carried object and its resting look-alike (Experiment 2 parse).

When a person carrying an object comes within reach of a look-alike resting on a place, the
fusion can switch the two identities: the resting entity X becomes "held" and the carried
entity Y is "put" on the place in the same moment, although nothing changed hands
(fig4_noodle_same: h01 carries noodle n01 past the microwave holding n00, 80 frames before
really taking n00; dataset seed 3 scene_03: h01 carries c10 past counter1, where its
look-alike c00 rests). :func:`undo_switches` finds

    X: at P until t1, then held by A;
    Y: held before (by anyone: the fusion's holder of a carried object flickers), at P from
       t2, -SWITCH_BEFORE <= t2 - t1 <= SWITCH_FRAMES;

and exchanges the two entity ids on every row and assignment from ``t1`` on. A real exchange
of look-alikes (the simulator's ``swap``: Y is put where X was and X is carried to where Y
came from) is left alone: X's next place is Y's previous one. When A then takes Y back from P
while still holding X (t3, at most RETAKE_FRAMES after t2: fig4, where A really takes the
look-alike), the exchange stops at t3: from then on both are in A's hands and the fusion's
ids are kept (an exchange to the end of the scene undid the fusion's own choice at the next
put in fig4_noodle_same, seed 1001). Random scripts never have anyone take while holding, so
"take X, put Y at one place in one moment" is an exchange or such a switch. Only the
fusion's output is read; the rule was written from development seeds 1-3.
"""

from __future__ import annotations

import logging
from dataclasses import replace

import numpy as np

from kb.fusion.states import UNKNOWN, StateRun, merge_runs

log = logging.getLogger(__name__)

__all__ = ["find_switch", "undo_switches"]

#: The carried object is "put" at most this many frames after the resting one's "take"
#: (or ``SWITCH_BEFORE`` frames before it: a real put and take of a look-alike at one place
#: by one person are at least a reach apart, about 25 frames).
SWITCH_FRAMES = 30
SWITCH_BEFORE = 10
#: ... and taken back from the place within this many frames of being "put".
RETAKE_FRAMES = 120
#: Runs shorter than this are tracking flicker, merged into their neighbours first.
FLICKER = 10


def _clean(runs: list[StateRun]) -> list[StateRun]:
    """Runs of one entity without ``unknown`` and flicker, equal neighbours merged."""
    return merge_runs([r for r in runs if not (r.relation == "at" and r.value == UNKNOWN) and r.end - r.start >= FLICKER])


def _held_at(runs: list[StateRun], agent: str, frame: int) -> bool:
    return any(r.relation == "held" and r.value == agent and r.start <= frame < r.end for r in runs)


def _place_before(runs: list[StateRun], i: int) -> str | None:
    """Place of the ``at`` run right before run ``i`` (None: none)."""
    return runs[i - 1].value if i > 0 and runs[i - 1].relation == "at" else None


def _place_after(runs: list[StateRun], i: int) -> str | None:
    """Place of the first ``at`` run after run ``i`` (None: none)."""
    return next((r.value for r in runs[i + 1:] if r.relation == "at"), None)


def find_switch(by_entity: dict[int, list[StateRun]], alike, horizon: int) -> tuple[int, int, int, int] | None:  # type: ignore[no-untyped-def]
    """The earliest switch ``(t1, end, X, Y)`` in cleaned runs per entity (see the module
    docstring); ``alike(x, y)`` says whether two entities look the same. None if none."""
    best = None
    for x, rx in by_entity.items():
        for i in range(len(rx) - 1):
            a, b = rx[i], rx[i + 1]
            if not (a.relation == "at" and b.relation == "held"):
                continue
            place, agent, t1 = a.value, b.value, b.start
            for y, ry in by_entity.items():
                if y == x or not alike(x, y) or (best is not None and t1 >= best[0]):
                    continue
                for k in range(1, len(ry)):
                    c, d = ry[k - 1], ry[k]
                    if not (c.relation == "held" and d.relation == "at" and d.value == place
                            and -SWITCH_BEFORE <= d.start - t1 <= SWITCH_FRAMES):
                        continue
                    origin = _place_before(ry, k - 1)
                    if origin is not None and _place_after(rx, i + 1) == origin:
                        continue  # X goes where Y came from: a real exchange (swap)
                    e = ry[k + 1] if k + 1 < len(ry) else None
                    retake = (e is not None and e.relation == "held" and e.value == agent
                              and e.start - d.start <= RETAKE_FRAMES and _held_at(rx, agent, e.start))
                    best = (t1, e.start if retake else horizon + 1, x, y)  # type: ignore[union-attr]
    return best


def _exchange(res, x: int, y: int, t: int, end: int):  # type: ignore[no-untyped-def]
    """``res`` with entity ids x and y exchanged on rows and object assignments of frames
    ``t <= frame < end``."""
    ent = res.entity.copy()
    late = (res.frame >= t) & (res.frame < end)
    ent[late & (res.entity == x)] = y
    ent[late & (res.entity == y)] = x
    order = np.lexsort((ent, res.frame))
    asg = res.assigned.copy()
    sel = (asg[:, 1] >= t) & (asg[:, 1] < end) & (asg[:, 2] == 0)
    col = res.assigned[:, 4]
    asg[sel & (col == x), 4] = y
    asg[sel & (col == y), 4] = x
    return replace(res, frame=res.frame[order], entity=ent[order], position=res.position[order],
                   holder=res.holder[order], assigned=asg)


def undo_switches(res, runs_of, horizon: int, alike, limit: int = 20):  # type: ignore[no-untyped-def]
    """``res`` with up to ``limit`` carried / resting look-alike switches undone, earliest
    first, each found on ``runs_of(res)`` (the state runs, e.g. with unseen put-downs
    corrected: the fusion rests an object put into a basket on the nearest table, which
    made a switch look like a swap) after the previous one is undone."""
    for _ in range(limit):
        by: dict[int, list[StateRun]] = {}
        for r in runs_of(res):
            by.setdefault(r.entity, []).append(r)
        hit = find_switch({e: _clean(rs) for e, rs in by.items()}, alike, horizon)
        if hit is None:
            break
        t1, t3, x, y = hit
        log.debug("identity switch undone on frames %d-%d: entities %d <-> %d", t1, t3, x, y)
        res = _exchange(res, x, y, t1, t3)
    return res
