"""Helpers for rule-file tests: ground named core files with a tiny instance, list every model."""

from __future__ import annotations

from importlib import resources

import clingo
import pytest

BAD = (clingo.MessageCode.AtomUndefined, clingo.MessageCode.VariableUnbounded,
       clingo.MessageCode.OperationUndefined)


def models(files: list[str], instance: str, show: str) -> list[list[str]]:
    """All answer sets (sorted atom strings) of ``files`` + ``instance`` + ``show``.

    Fails the test on any undefined atom or unbounded variable message: that is how a
    typo in a predicate name shows up.
    """
    problems: list[str] = []

    def on_message(code: clingo.MessageCode, msg: str) -> None:
        if code in BAD:
            problems.append(msg)

    ctl = clingo.Control(["0"], logger=on_message)
    base = resources.files("rules")
    for name in files:
        ctl.add("base", [], base.joinpath(name).read_text(encoding="utf-8"))
    ctl.add("base", [], instance + "\n#show.\n" + show)
    ctl.ground([("base", [])])
    found: list[list[str]] = []
    ctl.solve(on_model=lambda m: found.append(sorted(str(s) for s in m.symbols(shown=True))))
    if problems:
        pytest.fail("clingo reported: " + " | ".join(problems))
    return sorted(found)


WORLD = ["world.lp"]
PERCEPTION = ["world.lp", "perception.lp"]
BELIEF = ["world.lp", "perception.lp", "communication.lp", "belief.lp"]
ALL = [*BELIEF, "false_belief.lp", "helping.lp"]
