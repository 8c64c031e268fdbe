"""The Figure 3 explanation names the people who really moved c00.

The explanation of "Where does h00 think c00 is?" cites the events h00 saw and missed
(``put(A,c00,P)``, ``take(A,c00)``). Every such event must name the person who did it in the
simulated scene: h00 put c00 on table1, h02 took it and put it on table2; h01 never touched
c00 (h01 put the look-alike c01 beside it).

The first test asks the rule base over the simulator's true events (no perception), fast. The
second runs the whole ``beliefkb demo`` (about 25 s). Until 2026-12-13 the fusion swapped the two
look-alike cups at h01's put (free_rows_of_held lifted the resting cup's own table row when its
carried twin's detection gave it one held pair), and the explanation read
"h00 saw put(h01,c00,table1)"; the rule is now applied only to objects already held.
"""

from __future__ import annotations

import re
from pathlib import Path

import pytest

pytest.importorskip("cv2")

CITED = re.compile(r"\b(put|take|move)\((\w+),c00\b")


def _true_actors(scene) -> set[tuple[str, str]]:  # type: ignore[no-untyped-def]
    """(event name, agent) of every take / put / move of c00 in the scene's script."""
    return {(e.name, e.args[0]) for e in scene.events
            if e.name in {"take", "put", "move"} and e.args[1] == "c00"}  # fmt: skip


def _cited(text: str) -> list[tuple[str, str]]:
    return [(m.group(1), m.group(2)) for m in CITED.finditer(text)]


def test_cited_events_are_parsed_from_an_explanation():
    text = "h00 saw put(h01,c00,table1) at step 4. missed: take(h02,c00) at step 18 (h00 was in no room)"
    assert _cited(text) == [("put", "h01"), ("take", "h02")]


def test_true_events_explanation_names_h00_for_her_put():
    from perception.sim.api import build_scene
    from queries.demo import Pipeline
    from queries.demo_answers import ask_where
    from queries.demo_sim import truth_scenario
    from queries.engine import KB

    scene = build_scene("fig3_twin_cups", seed=0)
    kb = KB.from_scenario(truth_scenario(scene, scene.n_frames - 1))
    pipe = Pipeline(name=scene.name, stride=1, cameras=scene.world.cameras, videos=[])
    qa = ask_where(pipe, "Where does h00 think c00 is?", "c00", "h00", "at table1", kb)
    assert qa.answers == ("at table1",)
    (why,) = qa.explanations
    assert why.startswith("h00 saw put(h00,c00,table1) at step 0.")
    cited = _cited(why)
    assert ("put", "h00") in cited
    assert set(cited) <= _true_actors(scene)


@pytest.mark.slow
def test_demo_explanation_names_the_person_who_put_c00(tmp_path: Path):
    from perception.sim.api import build_scene
    from queries.demo_sim import DemoOptions, run_demo

    pipe = run_demo(DemoOptions(out=tmp_path, hide_progress=True))
    (qa,) = [a for a in pipe.answers if a.question == "Where does h00 think c00 is?"]
    assert qa.answers == ("at table1",)
    cited = [c for why in qa.explanations for c in _cited(why)]
    true = _true_actors(build_scene("fig3_twin_cups", seed=0))
    assert cited, "the explanation cites no event of c00"
    assert set(cited) <= true, f"cited {cited}; the scene's events of c00 are {sorted(true)}"
