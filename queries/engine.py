"""The knowledge base facade: a scenario, its rule files, one solve, answers with explanations.

>>> from queries.engine import KB                              # doctest: +SKIP
>>> kb = KB.from_scenario("scenarios/classic/sally_anne.yaml")   # doctest: +SKIP
>>> [a.bindings for a in kb.ask("believes(sally, at(marble, P))")]  # doctest: +SKIP
[{'P': 'basket'}]
"""

from __future__ import annotations

import logging
import re
from dataclasses import dataclass, field, replace
from pathlib import Path

import clingo
import networkx as nx

from kb.errors import QuerySyntaxError
from kb.facts import chain_agents, scenario_facts, symbol_to_term, symbol_to_value
from kb.graph import build_graph
from kb.model import ObjectSpec, Scenario, Term
from kb.persist import read_kb_file, write_kb_file
from kb.scenario import load_scenario, validate
from queries.compile import (EXPLAIN_RULES, SHOW_ANSWERS, SHOW_DIRECT, SHOW_EXPLAIN, compile_parts, direct_demand,
                             is_direct, match_direct, plain, plain_text, Plain, query_chains)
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
    #: Steps solved at once; longer scenarios are solved window by window (bounded memory).
    window: int = 1000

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
        if self._graph is None:
            horizon, atoms, carried = self.scenario.horizon, [], None
            spans = self._spans(horizon)
            for start, end in spans:
                part = self._window(start, end, carried)
                program = [scenario_facts(part), "carried." if carried else "",
                           "#show holds/2. #show bv/4. #show final_holds/1. #show final_bv/3."]
                result = solve((*core_rules(), *self.rule_files), "\n".join(program),
                               timeout=self.timeout, user_files=tuple(f.name for f in self.rule_files))
                atoms += [_shifted(a, start) for a in result.atoms
                          if a.name in ("holds", "bv") and (a.arguments[-1].number < end - start or end == horizon)]
                carried = self._carry(part, result, start, end)
            self._graph = build_graph(self.scenario, atoms)
        return self._graph

    def ask(self, query: str, *, explain: bool = True) -> list[Answer]:
        """Answer one query (see :mod:`queries.language`)."""
        return self.ask_many([query], explain=explain)[0]

    def ask_many(self, queries: list[str] | tuple[str, ...], *, explain: bool = True) -> list[list[Answer]]:
        """Answer several queries from one solve per window; answers sorted by their bindings.

        A scenario longer than :attr:`window` steps is solved window by window: each window
        starts from the real state and every tracked chain's beliefs at the end of the
        previous one (``carried``), so memory stays bounded however long the scenario.
        """
        horizon = self.scenario.horizon
        parsed = [self._parse(q, horizon) for q in queries]
        times = [horizon if q.time is None else q.time for q in parsed]
        agents = self.scenario.agents
        chains = "\n".join(dict.fromkeys(filter(None, (query_chains(q, agents) for q in parsed))))
        spans = self._spans(horizon)
        out: list[list[Answer]] = [[] for _ in parsed]
        self.failures = []
        carried: Scenario | None = None
        ground_s = solve_s = 0.0
        for w, (start, end) in enumerate(spans):
            last = w == len(spans) - 1
            mine = [i for i, t in enumerate(times) if start <= t < end or (last and t == end)]
            part = self._window(start, end, carried)
            program = [scenario_facts(part), SHOW_ANSWERS, SHOW_DIRECT, chains, "carried." if carried else ""]
            program += [direct_demand(parsed[i], times[i] - start, agents) if is_direct(parsed[i])
                        else "\n".join(compile_parts(i, parsed[i], times[i] - start)) for i in mine]
            if explain:
                program += [EXPLAIN_RULES, SHOW_EXPLAIN]
            if not last:
                program.append("#show final_holds/1. #show final_bv/3. #show final_reach/2.")
            result = solve((*core_rules(), *self.rule_files), "\n".join(program), timeout=self.timeout,
                           user_files=tuple(f.name for f in self.rule_files))
            ground_s, solve_s = ground_s + result.ground_s, solve_s + result.solve_s
            self._collect(result, parsed, times, mine, start, explain, out)
            carried = None if last else self._carry(part, result, start, end)
        self.last = SolveResult(atoms=result.atoms, ground_s=ground_s, solve_s=solve_s,
                                models=result.models)
        self.failures.sort(key=lambda f: (f[1], f[0], f[2]))
        return out

    def _spans(self, horizon: int) -> list[tuple[int, int]]:
        """The windows ``(start, end)`` to solve. Rule files may name absolute steps (saw/3,
        also_observes/3, ...) that a window cannot shift, so with rule files one solve."""
        if self.rule_files or horizon <= self.window:
            return [(0, horizon)]
        return [(s, min(s + self.window, horizon)) for s in range(0, horizon, self.window)]

    def _window(self, start: int, end: int, carried: Scenario | None) -> Scenario:
        """The scenario of steps ``start..end-1``, from the carried state when not the first."""
        base = carried if carried is not None else self.scenario
        events = tuple(replace(e, time=e.time - start) for e in self.scenario.events
                       if start <= e.time < end)
        return replace(base, events=events, steps=end - start)

    def _carry(self, part: Scenario, result: SolveResult, start: int, end: int) -> Scenario:
        """The next window's starting point: real state and beliefs at ``end``."""
        init, beliefs = [], []
        for atom in result.atoms:
            text = str(atom)
            if text.startswith("final_holds("):
                got = _term(text[12:-1])
                init.append(symbol_to_term(atom.arguments[0]) if got is None else got)
            elif text.startswith("final_bv("):
                beliefs.append(_carried_belief(atom, text))
        objects = {n: ObjectSpec(o.appearance, {}) for n, o in part.objects.items()}
        reaches = tuple((str(a.arguments[0]), str(a.arguments[1]))
                        for a in result.atoms if a.name == "final_reach")
        return replace(part, objects=objects, init=tuple(init), beliefs=tuple(beliefs),  # type: ignore[arg-type]
                       carried_reaches=reaches)

    def _collect(self, result: SolveResult, parsed: list[Query], times: list[int], mine: list[int],
                 start: int, explain: bool, out: list[list[Answer]]) -> None:
        rows: dict[int, set[tuple[str, ...]]] = {i: set() for i in mine}
        beliefs: dict[tuple[str, int], list[Plain]] = {}
        real: dict[int, list[Plain]] = {}
        for atom in result.atoms:
            text = str(atom)
            if text.startswith(("believes(", "holds(")):
                got = _split_shown(text)
                if got is not None:
                    chain, fluent, time = got
                    if chain is None:
                        real.setdefault(time, []).append(fluent)
                    else:
                        beliefs.setdefault((chain, time), []).append(fluent)
                    continue
            name = atom.name
            if name == "believes" or name == "holds":
                args = atom.arguments
                if name == "believes" and len(args) == 3:
                    beliefs.setdefault((str(args[0]), args[2].number), []).append(plain(args[1]))
                elif name == "holds" and len(args) == 2:
                    real.setdefault(args[1].number, []).append(plain(args[0]))
            elif name == "answer":
                index, binding = atom.arguments
                rows[index.number].add(tuple(symbol_to_value(v) for v in binding.arguments))
            elif name == "failed":
                event, step, why = atom.arguments
                self.failures.append((str(event), step.number + start, str(why)))
        for i in mine:
            if is_direct(parsed[i]):
                rows[i] = match_direct(parsed[i], times[i] - start, self.scenario.agents, beliefs, real)
            for row in sorted(rows[i]):
                bindings = dict(zip(parsed[i].variables, row, strict=True))
                expl = (explain_answer(parsed[i], bindings, times[i] - start, result.atoms, start)
                        if explain else None)
                out[i].append(Answer(bindings=bindings, explanation=expl))

    def _parse(self, text: str, horizon: int) -> Query:
        query = parse_query(text)
        check_query(query, self.scenario)
        if query.time is not None and query.time > horizon:
            raise QuerySyntaxError(
                f"query '{text}': time {query.time} is past the end of the scenario "
                f"(last time point {horizon})")
        return query



def _chain_end(text: str, pos: int) -> int:
    """The end of the chain term ``c(A1,c(A2,...nil))`` of names starting at ``text[pos]``
    (-1 if there is none: the caller then reads the symbol instead)."""
    depth = 0
    while text.startswith("c(", pos):
        pos = text.find(",", pos) + 1
        if pos == 0:
            return -1
        depth += 1
    end = pos + 3 + depth
    return end if depth and text[pos:end] == "nil" + ")" * depth else -1


def _split_shown(text: str) -> tuple[str | None, Plain, int] | None:
    """``(chain, fluent, time)`` of a shown ``believes(C,F,T)`` (``holds(F,T)``: chain None),
    read from the atom's text, with the fluent as :func:`~queries.compile.plain` gives it;
    None for anything else (nested terms, strings, other arities): read the symbol.

    >>> _split_shown("believes(c(anne,c(sally,nil)),at(m,box),4)")
    ('c(anne,c(sally,nil))', ('at', 'm', 'box'), 4)
    >>> _split_shown("holds(in(anne,room),0)"), _split_shown("holds(a,b,0)")
    ((None, ('in', 'anne', 'room'), 0), None)
    """
    head, _, tail = text.rpartition(",")
    if not tail.endswith(")") or not tail[:-1].isdigit():
        return None
    chain: str | None = None
    if head.startswith("holds("):
        fluent = head[6:]
    else:
        end = _chain_end(head, 9)
        if end < 0 or head[end:end + 1] != ",":
            return None
        chain, fluent = head[9:end], head[end + 1:]
    flat = fluent.find(")") == len(fluent) - 1 if "(" in fluent else "," not in fluent
    got = plain_text(fluent) if flat else None
    return None if got is None else (chain, got, int(tail[:-1]))


def _term(text: str) -> Term | str | int | None:
    """:func:`~kb.facts.symbol_to_term` of a flat term spelled ``text`` (None otherwise)."""
    got = plain_text(text) if "(" not in text[text.find("(") + 1:] else None
    if got is None:
        return None
    parts = (got,) if isinstance(got, str) else got[1:]
    if not all(_NAME.fullmatch(p) for p in parts) or (isinstance(got, tuple) and not _NAME.fullmatch(got[0])):
        return None
    if isinstance(got, str):
        return int(got) if got[0] in "-0123456789" else got
    return Term(got[0], tuple(int(a) if a[0] in "-0123456789" else a for a in got[1:]))


_NAME = re.compile(r"[a-z_][A-Za-z0-9_']*|-?[0-9]+")


def _carried_belief(atom: clingo.Symbol, text: str) -> tuple[tuple[str, ...], Term | str | int]:
    """``(chain agents, value)`` of a ``final_bv(C,K,V)`` atom spelled ``text``."""
    end = _chain_end(text, 9)
    key_end = text.find("),", end) if end > 0 and text[end:end + 1] == "," else -1
    key = text[end + 1:key_end + 1]
    value = _term(text[key_end + 2:-1]) if key_end > 0 and _term(key) is not None else None
    if value is None:
        return chain_agents(atom.arguments[0]), symbol_to_term(atom.arguments[2])
    return tuple(_CHAIN_AGENT.findall(text, 9, end)), value


_CHAIN_AGENT = re.compile(r"c\(([^,()]+),")


def _shifted(atom: clingo.Symbol, offset: int) -> clingo.Symbol:
    """``atom`` with its last argument (a time point) moved by ``offset``."""
    *args, time = atom.arguments
    return clingo.Function(atom.name, [*args, clingo.Number(time.number + offset)])
