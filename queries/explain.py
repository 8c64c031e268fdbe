"""Explanations: the observation an answer rests on and what the believer missed.

Built from the explanation atoms of ``queries.compile.EXPLAIN_RULES`` (``xbecause``,
``xmissed``, ...), turned into short English sentences.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass

import clingo

from kb.facts import chain_term, symbol_to_value
from queries.language import FLUENTS, QTerm, Query

__all__ = ["Explanation", "explain_answer"]


@dataclass(frozen=True, slots=True)
class Explanation:
    """Why an answer holds: what it rests on, and what the believer(s) missed."""

    rests_on: tuple[str, ...] = ()
    missed: tuple[str, ...] = ()

    def __str__(self) -> str:
        parts = list(self.rests_on)
        if self.missed:
            parts.append("missed: " + "; ".join(self.missed))
        return ". ".join(parts)


@functools.lru_cache(maxsize=4)
def _index(atoms: tuple[clingo.Symbol, ...]) -> dict[str, list[clingo.Symbol]]:
    out: dict[str, list[clingo.Symbol]] = {}
    for atom in atoms:
        out.setdefault(atom.name, []).append(atom)
    return out


def _fill(term: QTerm, bindings: dict[str, str]) -> str:
    if term.kind == "var":
        return bindings.get(term.name, term.name)
    if term.kind == "const" or not term.args:
        return term.name
    return f"{term.name}({','.join(_fill(a, bindings) for a in term.args)})"


def _why(sym: clingo.Symbol, offset: int) -> str:
    name, args = sym.name, sym.arguments
    if name == "saw":
        return f"saw {args[0]} at step {args[1].number + offset}"
    if name == "heard":
        return f"heard {args[0]} (from {args[1]}) at step {args[2].number + offset}"
    if name == "observed":
        return f"looked at {args[0]} at time {args[1].number + offset}"
    if name == "peeked":
        return f"peeked into {args[0]} at time {args[1].number + offset}"
    if name == "initial":
        return f"already believed it at time {offset}" if offset else "believed it from the start"
    return str(sym)


def explain_answer(query: Query, bindings: dict[str, str], time: int,
                   atoms: tuple[clingo.Symbol, ...], offset: int = 0) -> Explanation:
    """Explain one answer of ``query`` at (window-local) ``time`` from the explanation atoms;
    ``offset`` is the first step of the window, added to every step shown."""
    idx = _index(atoms)
    core, chain = query.core, [_fill(a, bindings) for a in query.chain]
    if chain and core.name in FLUENTS:
        return _explain_belief(chain_term(chain), " thinks ".join(chain), _fill(core, bindings), time,
                               idx, offset)
    if core.name in FLUENTS:
        fluent = _fill(core, bindings)
        for sym in idx.get("xcause", []):
            if str(sym.arguments[0]) == fluent and sym.arguments[1].number == time:
                return Explanation(rests_on=(f"{sym.arguments[2]} at step {sym.arguments[3].number + offset}",))
        return Explanation(rests_on=(f"so since time {offset}" if offset else "so from the start",))
    if core.name == "false_belief":
        return _explain_false((_fill(core.args[0], bindings), _fill(core.args[1], bindings)), time, idx)
    if core.name == "should_give":
        return _explain_help(_fill(core.args[0], bindings), time, idx)
    return Explanation(rests_on=(f"{_fill(core, bindings)} holds at {time}",))


def _explain_belief(chain: str, who: str, fluent: str, time: int,
                    idx: dict[str, list[clingo.Symbol]], offset: int) -> Explanation:
    def mine(sym: clingo.Symbol, n: int = 2) -> bool:
        return (str(sym.arguments[0]) == chain and str(sym.arguments[1]) == fluent
                and sym.arguments[n].number == time)

    rests = [f"{who} {_why(s.arguments[3], offset)}" for s in idx.get("xbecause", []) if mine(s)]
    for sym in idx.get("xkept", []):
        obj, site, when = (symbol_to_value(a) for a in sym.arguments[1:])
        if str(sym.arguments[0]) == chain and fluent.startswith(f"at({obj},{site})"):
            rests.append(f"at time {int(when) + offset} a look-alike stood at {site}, so the belief about {obj} was kept")
    missed = []
    for sym in sorted(idx.get("xmissed", []), key=lambda s: (s.arguments[4].number, str(s.arguments[3]))):
        if mine(sym):
            event, step = sym.arguments[3], sym.arguments[4].number
            away = [_away(s.arguments[3], step, idx) for s in idx.get("xmissed_by", [])
                    if str(s.arguments[0]) == chain and s.arguments[1] == event and s.arguments[2].number == step]
            missed.append(f"{event} at step {step + offset} ({'; '.join(away)})")
    return Explanation(rests_on=tuple(rests), missed=tuple(missed))


def _away(agent: clingo.Symbol, step: int, idx: dict[str, list[clingo.Symbol]]) -> str:
    for sym in idx.get("xwhere", []):
        if sym.arguments[0] == agent and sym.arguments[1].number == step:
            return f"{agent} was in {sym.arguments[2]} and did not see it"
    return f"{agent} was in no room"


def _explain_false(pair: tuple[str, str], time: int, idx: dict[str, list[clingo.Symbol]]) -> Explanation:
    agent, obj = pair
    rests = []
    for sym in idx.get("false_about", []):
        if str(sym.arguments[0]) == agent and str(sym.arguments[1]) == obj and sym.arguments[3].number == time:
            fluent = sym.arguments[2]
            real = [str(s.arguments[2]) for s in idx.get("xrealkey", [])
                    if s.arguments[0] == fluent and s.arguments[1].number == time]
            rests.append(f"{agent} believes {fluent} but in reality {', '.join(real) or 'not so'}")
    return Explanation(rests_on=tuple(rests))


def _explain_help(agent: str, time: int, idx: dict[str, list[clingo.Symbol]]) -> Explanation:
    def at_t(name: str) -> list[clingo.Symbol]:
        return [s for s in idx.get(name, []) if str(s.arguments[0]) == agent and s.arguments[-1].number == time]

    rests = [f"{agent} reaches for {s.arguments[1]}" for s in at_t("target")]
    rests += [f"{agent} takes it for {s.arguments[2]}" for s in at_t("intended") if s.arguments[1] != s.arguments[2]]
    rests += [f"{agent} believes it has {s.arguments[1]}={s.arguments[2]}" for s in at_t("wants")]
    suitable = sorted(str(s.arguments[1]) for s in at_t("suitable"))
    rests.append(f"suitable objects: {', '.join(suitable) or 'none'}")
    return Explanation(rests_on=tuple(rests))
