"""The knowledge base facade: a scenario, its rule files, one solve, answers with explanations.

>>> from queries.engine import KB                              # doctest: +SKIP
>>> kb = KB.from_scenario("scenarios/classic/sally_anne.yaml")   # doctest: +SKIP
>>> [a.bindings for a in kb.ask("believes(sally, at(marble, P))")]  # doctest: +SKIP
[{'P': 'basket'}]
"""

from __future__ import annotations

import logging
from dataclasses import dataclass, field
from pathlib import Path

import clingo

from kb.errors import QuerySyntaxError
from kb.facts import scenario_facts, symbol_to_value
from kb.model import Scenario
from kb.scenario import load_scenario, validate
from queries.compile import EXPLAIN_RULES, SHOW_ANSWERS, SHOW_EXPLAIN, compile_query
from queries.explain import Explanation, explain_answer
from queries.language import Query, check_query, parse_query
from rules.loader import RuleFile, core_rules, load_rule_file
from rules.solve import SolveResult, solve

__all__ = ["KB", "Answer"]

log = logging.getLogger(__name__)


@dataclass(frozen=True, slots=True)
class Answer:
    """One binding of a query's variables, with the explanation it rests on."""

    bindings: dict[str, str]
    explanation: Explanation | None = None


@dataclass
class KB:
    """A scenario with its assembled rule base; solved on demand, once per set of queries."""

    scenario: Scenario
    rule_files: tuple[RuleFile, ...] = ()
    timeout: float = 60.0
    failures: list[tuple[str, int, str]] = field(default_factory=list)
    last: SolveResult | None = None

    @classmethod
    def from_scenario(cls, scenario: Scenario | str | Path, rules: tuple | list = (), *,
                      allow_scripts: bool = False, timeout: float = 60.0) -> KB:
        """Build a KB from a scenario (a file or a :class:`~kb.model.Scenario`) and rule files.

        Rule files named by the scenario come first, then ``rules`` (user files).
        """
        if not isinstance(scenario, Scenario):
            scenario = load_scenario(scenario)
        else:
            validate(scenario)
        paths = [*scenario.rule_files, *map(str, rules)]
        files = tuple(load_rule_file(p, allow_scripts=allow_scripts) for p in paths)
        return cls(scenario=scenario, rule_files=files, timeout=timeout)

    def ask(self, query: str, *, explain: bool = True) -> list[Answer]:
        """Answer one query (see :mod:`queries.language`)."""
        return self.ask_many([query], explain=explain)[0]

    def ask_many(self, queries: list[str] | tuple[str, ...], *, explain: bool = True) -> list[list[Answer]]:
        """Answer several queries from one solve; answers are sorted by their bindings."""
        parsed = [self._parse(q) for q in queries]
        times = [self.scenario.horizon if q.time is None else q.time for q in parsed]
        program = [scenario_facts(self.scenario), SHOW_ANSWERS]
        program += [compile_query(i, q, t) for i, (q, t) in enumerate(zip(parsed, times, strict=True))]
        if explain:
            program += [EXPLAIN_RULES, SHOW_EXPLAIN]
        result = solve((*core_rules(), *self.rule_files), "\n".join(program), timeout=self.timeout,
                       user_files=tuple(f.name for f in self.rule_files))
        self.last = result
        rows: dict[int, list[tuple[str, ...]]] = {i: [] for i in range(len(parsed))}
        self.failures = []
        for atom in result.atoms:
            if atom.name == "answer":
                index, values = atom.arguments
                rows[index.number].append(tuple(symbol_to_value(v) for v in values.arguments))
            elif atom.name == "failed":
                event, step, why = atom.arguments
                self.failures.append((str(event), step.number, str(why)))
        self.failures.sort(key=lambda f: (f[1], f[0]))
        out: list[list[Answer]] = []
        for i, query in enumerate(parsed):
            answers = []
            for values in sorted(set(rows[i])):
                bindings = dict(zip(query.variables, values, strict=True))
                expl = explain_answer(query, bindings, times[i], result.atoms) if explain else None
                answers.append(Answer(bindings=bindings, explanation=expl))
            out.append(answers)
        return out

    def _parse(self, text: str) -> Query:
        query = parse_query(text)
        check_query(query, self.scenario)
        if query.time is not None and query.time > self.scenario.horizon:
            raise QuerySyntaxError(
                f"query '{text}': time {query.time} is past the end of the scenario "
                f"(last time point {self.scenario.horizon})")
        return query


def symbols_named(atoms: tuple[clingo.Symbol, ...], name: str) -> list[clingo.Symbol]:
    """The atoms of one predicate."""
    return [a for a in atoms if a.name == name]
