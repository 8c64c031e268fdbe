"""Run scenario files as test cases: every query's answers against its hand-written expectation."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from kb.errors import BeliefKBError, ScenarioError
from queries.engine import KB

__all__ = ["CaseResult", "run_case", "scenario_files"]


@dataclass(frozen=True, slots=True)
class CaseResult:
    """The outcome of one scenario file: passed, and a diff line per mismatch."""

    path: str
    passed: bool
    queries: int
    diffs: tuple[str, ...]
    warnings: tuple[str, ...] = ()


def scenario_files(directory: str | Path) -> list[Path]:
    """Every ``*.yaml`` / ``*.yml`` file under ``directory``, sorted."""
    root = Path(directory)
    if not root.is_dir():
        raise ScenarioError(f"{root}: not a directory of scenario files")
    return sorted(p for p in root.rglob("*") if p.suffix in (".yaml", ".yml") and p.is_file())


def _fmt(answers: set[tuple[tuple[str, str], ...]]) -> str:
    if not answers:
        return "no"
    if answers == {()}:
        return "yes"
    return ", ".join("{" + ", ".join(f"{k}: {v}" for k, v in a) + "}" for a in sorted(answers))


def run_case(path: str | Path, rules: tuple[str, ...] = (), *, allow_scripts: bool = False,
             timeout: float = 60.0) -> CaseResult:
    """Solve one scenario once and compare every query with its expectation."""
    try:
        kb = KB.from_scenario(path, rules, allow_scripts=allow_scripts, timeout=timeout)
        queries = [q for q in kb.scenario.queries if q.expect is not None]
        results = kb.ask_many([q.text for q in queries], explain=False)
    except BeliefKBError as err:
        return CaseResult(str(path), False, 0, (f"error: {err}",))
    diffs = []
    for query, answers in zip(queries, results, strict=True):
        got = {tuple(sorted(a.bindings.items())) for a in answers}
        want = {tuple(sorted(e.items())) for e in query.expect or ()}
        if got != want:
            diffs.append(f"{query.where}: {query.text}\n    expected: {_fmt(want)}\n    got:      {_fmt(got)}")
    expected_failures = kb.scenario.expect_failures
    warnings: tuple[str, ...] = ()
    if expected_failures is not None:
        got_f = sorted(f[0] for f in kb.failures)
        if got_f != sorted(expected_failures):
            diffs.append(f"{path}: expect_failures\n    expected: {sorted(expected_failures)}\n    got:      {got_f}")
    else:
        warnings = tuple(f"step {step}: {event} failed ({why})" for event, step, why in kb.failures)
    return CaseResult(str(path), not diffs, len(queries), tuple(diffs), warnings)
