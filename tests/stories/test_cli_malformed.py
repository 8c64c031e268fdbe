"""``beliefkb tomi`` / ``beliefkb hitom`` on malformed files: exit 2, one line naming the line.

These fail while parsing, before any solving, so they need no rule base.
"""

from __future__ import annotations

from pathlib import Path

import pytest


@pytest.mark.parametrize(("name", "text", "message"), [
    ("notab.txt", "1 Ella entered the garage.\n2 Where is the x really? box 1\n",
     "notab.txt:2: question line without a tab"),
    ("unknown.txt", "1 Ella entered the garage.\n2 Ella sang.\n3 Where is the x really?\tbox\t1\n",
     "unknown.txt:2: unknown sentence 'Ella sang.'"),
])
def test_tomi_malformed_exits_2(script_runner, tmp_path: Path, name: str, text: str,
                                message: str) -> None:
    path = tmp_path / name
    path.write_text(text)
    result = script_runner.run(["beliefkb", "tomi", str(path)])
    assert result.returncode == 2
    assert result.stdout == ""
    assert message in result.stderr
    assert len(result.stderr.strip().splitlines()) == 1
    assert "Traceback" not in result.stderr


@pytest.mark.parametrize(("text", "message"), [
    ('{"id": "a", "question": "Where is the x really?", "story": "1 x"}\n{"id": \n',
     "bad.jsonl:2: bad JSON"),
    ('{"id": "a", "question": "Where is the x really?", "story": "1 Ann sang."}\n',
     "bad.jsonl:1: story line 1: unknown sentence 'Ann sang.'"),
])
def test_hitom_malformed_exits_2(script_runner, tmp_path: Path, text: str, message: str) -> None:
    path = tmp_path / "bad.jsonl"
    path.write_text(text)
    result = script_runner.run(["beliefkb", "hitom", str(path)])
    assert result.returncode == 2
    assert result.stdout == ""
    assert message in result.stderr
    assert "Traceback" not in result.stderr


@pytest.mark.parametrize("batch", ["1", "200"])
def test_unsafe_rule_file_exits_2(script_runner, tmp_path: Path, batch: str) -> None:
    rules = tmp_path / "unsafe.lp"
    rules.write_text("foo(X) :- not bar(X).\n")
    story = tmp_path / "s.txt"
    story.write_text("1 Ann entered the den.\n2 The x is in the box.\n"
                     "3 Where is the x really?\tbox\t1\n")
    result = script_runner.run(["beliefkb", "tomi", str(story), "--rules", str(rules),
                                "--batch", batch])
    assert result.returncode == 2
    assert "unsafe" in result.stderr
    assert "Traceback" not in result.stderr
