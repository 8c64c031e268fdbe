"""Ground and solve an assembled program once, with a time limit; return the shown atoms.

Solver options reach :class:`clingo.Control` here and nowhere else. The rule base is
deterministic (one answer set); user rules that open choices are answered by their
cautious consequences (what holds in every answer set).
"""

from __future__ import annotations

import logging
import time
from dataclasses import dataclass

import clingo
import clingo.ast as cast

from kb.errors import InconsistentRulesError, RuleFileError, SolveTimeoutError
from rules.loader import RuleFile

__all__ = ["SolveResult", "solve"]

log = logging.getLogger(__name__)


@dataclass(frozen=True, slots=True)
class SolveResult:
    """The shown atoms of the (cautious) model and the time split in seconds."""

    atoms: tuple[clingo.Symbol, ...]
    ground_s: float
    solve_s: float
    models: int


def solve(files: tuple[RuleFile, ...] | list[RuleFile], program: str, *, timeout: float = 60.0,
          user_files: tuple[str, ...] = ()) -> SolveResult:
    """Ground ``files`` plus the text ``program`` (facts, queries, #show) and solve.

    Raises :class:`InconsistentRulesError` when there is no answer set and
    :class:`SolveTimeoutError` when solving exceeds ``timeout`` seconds.
    """
    messages: list[str] = []

    def on_message(_code: clingo.MessageCode, msg: str) -> None:
        messages.append(msg)

    ctl = clingo.Control(["--enum-mode=cautious", "0", "--warn=none"], logger=on_message)
    t0 = time.perf_counter()
    with cast.ProgramBuilder(ctl) as builder:
        for rule_file in files:
            for stm in rule_file.statements:
                builder.add(stm)
    try:
        ctl.add("base", [], program)
        ctl.ground([("base", [])])
    except RuntimeError as err:
        where = ", ".join(user_files) or "the rule files"
        detail = messages[-1].strip() if messages else str(err)
        raise RuleFileError(f"grounding failed ({where}): {detail}") from None
    t1 = time.perf_counter()
    last: list[clingo.Symbol] = []
    count = 0

    def on_model(model: clingo.Model) -> None:
        nonlocal last, count
        last = list(model.symbols(shown=True))
        count += 1

    with ctl.solve(on_model=on_model, async_=True) as handle:
        if not handle.wait(timeout):
            handle.cancel()
            raise SolveTimeoutError(
                f"solving did not finish within {timeout:g} s; raise the limit with --timeout "
                "or simplify the rules")
        result = handle.get()
    t2 = time.perf_counter()
    if result.unsatisfiable:
        where = f" (see constraints in {', '.join(user_files)})" if user_files else ""
        raise InconsistentRulesError(
            f"no answer set: the rules are inconsistent for this scenario{where}")
    log.debug("ground %.3f s, solve %.3f s, %d model(s)", t1 - t0, t2 - t1, count)
    return SolveResult(atoms=tuple(last), ground_s=t1 - t0, solve_s=t2 - t1, models=count)
