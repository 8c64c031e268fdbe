"""The symbol bridge: scenarios to solver facts, and solver symbols back to terms.

This is the only module that knows how a :class:`~kb.model.Scenario` is spelled as
facts of ``rules/README.md``'s vocabulary. Chains are nested terms
``c(A1, c(A2, ... c(Ak, nil)))``, outermost believer first.
"""

from __future__ import annotations

import clingo

from kb.model import Scenario, Term

__all__ = ["chain_agents", "chain_term", "scenario_facts", "symbol_to_term", "symbol_to_value", "term_text"]


def term_text(term: Term | str | int) -> str:
    """Spell a term in clingo syntax.

    >>> term_text(Term("at", ("marble", "basket")))
    'at(marble,basket)'
    """
    if isinstance(term, Term):
        if not term.args:
            return term.name
        return f"{term.name}({','.join(term_text(a) for a in term.args)})"
    return str(term)


def chain_term(agents: tuple[str, ...] | list[str]) -> str:
    """Spell a belief chain, outermost believer first.

    >>> chain_term(("anne", "sally"))
    'c(anne,c(sally,nil))'
    """
    text = "nil"
    for agent in reversed(agents):
        text = f"c({agent},{text})"
    return text


def scenario_facts(scenario: Scenario) -> str:
    """Return the scenario as one block of ASP facts."""
    out: list[str] = [f"horizon({scenario.horizon})."]
    out += [f"agent({a})." for a in scenario.agents]
    out += [f"room({r})." for r in scenario.rooms]
    for name, place in scenario.places.items():
        out.append(f"place({name}). in_room({name},{place.room}).")
        if place.open:
            out.append(f"open({name}).")
        if place.pos is not None:
            out.append(f"pos({name},{int(place.pos[0])},{int(place.pos[1])}).")
    for name, obj in scenario.objects.items():
        out.append(f"object({name}).")
        out += [f"attr({name},{k},{v})." for k, v in obj.appearance.items()]
        out += [f"init(val({name},{k},{v}))." for k, v in obj.state.items()]
    out += [f"init({term_text(f)})." for f in scenario.init]
    out += [f"init_believes({chain_term(c)},{term_text(f)})." for c, f in scenario.beliefs]
    out += [f"happens({term_text(e.term)},{e.time})." for e in scenario.events]
    out += [f"carried_reach({a},{x})." for a, x in scenario.carried_reaches]
    return "\n".join(out)


def symbol_to_value(sym: clingo.Symbol) -> str:
    """The text of a symbol as users write it (strings unquoted)."""
    if sym.type == clingo.SymbolType.String:
        return sym.string
    return str(sym)


def chain_agents(sym: clingo.Symbol) -> tuple[str, ...]:
    """The believers of a chain symbol, outermost first (inverse of :func:`chain_term`)."""
    out = []
    while sym.type == clingo.SymbolType.Function and sym.name == "c":
        out.append(str(sym.arguments[0]))
        sym = sym.arguments[1]
    return tuple(out)


def symbol_to_term(sym: clingo.Symbol) -> Term | str | int:
    """A clingo symbol as a :class:`~kb.model.Term` (names and numbers stay plain)."""
    if sym.type == clingo.SymbolType.Number:
        return sym.number
    if sym.type == clingo.SymbolType.String:
        return sym.string
    if sym.type == clingo.SymbolType.Function and sym.name and not sym.arguments:
        return sym.name
    return Term(sym.name, tuple(symbol_to_term(a) for a in sym.arguments))
