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

import networkx as nx

from kb.errors import QuerySyntaxError
from kb.facts import scenario_facts, symbol_to_value
from kb.graph import build_graph
from kb.model import Scenario
from kb.persist import read_kb_file, write_kb_file
from kb.scenario import load_scenario, validate
from queries.compile import EXPLAIN_RULES, SHOW_ANSWERS, SHOW_EXPLAIN, compile_query
from queries.explain import Explanation, explain_answer
from queries.language import Query, check_query, parse_query
from rules.loader import RuleFile, core_rules, load_rule_file, parse_rule_text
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
    _graph: nx.MultiDiGraph | None = field(default=None, repr=False)

    @classmethod
    def from_scenario(cls, scenario: Scenario | str | Path,
                      rules: tuple[str | Path, ...] | list[str | Path] = (), *,
                      allow_scripts: bool = False, timeout: float = 60.0) -> KB:
        """Build a KB from a scenario (a file or a :class:`~kb.model.Scenario`) and rule files.

        Rule files named by the scenario come first, then ``rules`` (user files).
        """
        if not isinstance(scenario, Scenario) and str(scenario).endswith(".json"):
            kb = cls.load(scenario, allow_scripts=allow_scripts, timeout=timeout)
            extra = tuple(load_rule_file(p, allow_scripts=allow_scripts) for p in map(str, rules))
            if extra:
                kb.rule_files += extra
                kb._graph = None
            return kb
        if not isinstance(scenario, Scenario):
            scenario = load_scenario(scenario)
        else:
            validate(scenario)
        paths = [*scenario.rule_files, *map(str, rules)]
        files = tuple(load_rule_file(p, allow_scripts=allow_scripts) for p in paths)
        return cls(scenario=scenario, rule_files=files, timeout=timeout)

    @classmethod
    def load(cls, path: str | Path, *, allow_scripts: bool = False, timeout: float = 60.0) -> KB:
        """Load a KB saved by :meth:`save`; its queries re-solve the saved program."""
        scenario, rules, graph = read_kb_file(path)
        files = tuple(parse_rule_text(text, name, allow_scripts=allow_scripts) for name, text in rules)
        return cls(scenario=scenario, rule_files=files, timeout=timeout, _graph=graph)

    def save(self, path: str | Path) -> None:
        """Write the KB (scenario, rule texts, temporal graph) as versioned JSON, atomically."""
        write_kb_file(path, self.scenario, [(f.name, f.text) for f in self.rule_files], self.graph())

    def graph(self) -> nx.MultiDiGraph:
        """The temporal knowledge graph: reality and every first-order (and queried) belief."""
        if getattr(self, "_graph", None) is None:
            program = "\n".join([scenario_facts(self.scenario), "#show holds/2. #show bv/4."])
            result = solve((*core_rules(), *self.rule_files), program, timeout=self.timeout,
                           user_files=tuple(f.name for f in self.rule_files))
            self._graph = build_graph(self.scenario, result.atoms)
        return self._graph

    def ask(self, query: str, *, explain: bool = True) -> list[Answer]:
        """Answer one query (see :mod:`queries.language`)."""
        return self.ask_many([query], explain=explain)[0]

    def ask_many(self, queries: list[str] | tuple[str, ...], *, explain: bool = True) -> list[list[Answer]]:
        """Answer several queries from one solve; answers are sorted by their bindings."""
        horizon = self.scenario.horizon
        parsed = [self._parse(q, horizon) for q in queries]
        times = [horizon if q.time is None else q.time for q in parsed]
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
                index, binding = atom.arguments
                rows[index.number].append(tuple(symbol_to_value(v) for v in binding.arguments))
            elif atom.name == "failed":
                event, step, why = atom.arguments
                self.failures.append((str(event), step.number, str(why)))
        self.failures.sort(key=lambda f: (f[1], f[0]))
        out: list[list[Answer]] = []
        for i, query in enumerate(parsed):
            answers = []
            for row in sorted(set(rows[i])):
                bindings = dict(zip(query.variables, row, strict=True))
                expl = explain_answer(query, bindings, times[i], result.atoms) if explain else None
                answers.append(Answer(bindings=bindings, explanation=expl))
            out.append(answers)
        return out

    def _parse(self, text: str, horizon: int) -> Query:
        query = parse_query(text)
        check_query(query, self.scenario)
        if query.time is not None and query.time > horizon:
            raise QuerySyntaxError(
                f"query '{text}': time {query.time} is past the end of the scenario "
                f"(last time point {horizon})")
        return query

