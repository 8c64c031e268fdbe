"""The temporal knowledge graph, its versioned JSON file, and the graph picture."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from kb.errors import ScenarioError
from kb.graph import END, RELATION, START, relation_at
from queries.engine import KB

SALLY = Path(__file__).parent / "data" / "sally_anne.yaml"


def test_graph_holds_intervals_of_reality_and_belief():
    g = KB.from_scenario(SALLY).graph()
    at_edges = sorted((v, d[START], d[END]) for _, v, d in g.out_edges("marble", data=True)
                      if d[RELATION] == "at")
    # put at step 0 -> basket from 1; take at 2 -> held 3..3; put at 3 -> box from 4 (horizon 5).
    assert at_edges == [("basket", 1, 3), ("box", 4, 6)]
    assert relation_at(g, "marble", "held", 3) == ["anne"]
    assert "at(marble,basket)" in relation_at(g, "sally", "believes", 5, ["sally"])
    assert "at(marble,box)" in relation_at(g, "anne", "believes", 5, ["anne"])


def test_saved_kb_round_trips_and_answers_queries(tmp_path):
    kb = KB.from_scenario(SALLY)
    path = tmp_path / "sally.json"
    kb.save(path)
    doc = json.loads(path.read_text())
    assert doc["format"] == "beliefkb-kb"
    assert doc["version"] == 1
    loaded = KB.load(path)
    assert loaded.scenario == kb.scenario
    assert [a.bindings for a in loaded.ask("believes(sally, at(marble, P))")] == [{"P": "basket"}]
    def edges(g):
        return sorted(json.dumps([u, v, d], sort_keys=True) for u, v, d in g.edges(data=True))

    assert edges(loaded.graph()) == edges(kb.graph())


@pytest.mark.parametrize(("content", "message"), [
    ("{not json", "not a beliefkb KB file"),
    ('{"format": "other"}', "format: expected 'beliefkb-kb'"),
    ('{"format": "beliefkb-kb", "version": 9}', "version: expected 1, found 9"),
])
def test_bad_kb_files_are_named(tmp_path, content, message):
    path = tmp_path / "kb.json"
    path.write_text(content)
    with pytest.raises(ScenarioError, match=message):
        KB.load(path)


def test_graph_command_writes_a_page_and_a_kb(script_runner, tmp_path):
    out, kb_file = tmp_path / "g.html", tmp_path / "kb.json"
    result = script_runner.run(["beliefkb", "graph", str(SALLY), "--out", str(out), "--kb", str(kb_file)])
    assert result.returncode == 0
    page = out.read_text()
    assert "<h2>marble</h2>" in page
    assert "sally believes" in page
    assert "outline:2px solid #d00" in page
    again = script_runner.run(["beliefkb", "query", str(kb_file), "believes(sally, at(marble, P))"])
    assert again.stdout == "P = basket\n"
