"""Compile parsed queries into ASP: demand facts, answer rules, explanation rules.

A query about a fluent, believed (``believes(...)`` of any depth) or real, is *direct*: it
compiles to demand facts only -- ``need(Chain, T)`` and ``query_chain(Chain)`` for each
chain it can name, ``xq_real(T)`` for reality -- and :func:`match_direct` reads its
answers off the shown ``believes/3`` and ``holds/2`` atoms (one non-ground rule per query
would cost the grounder an index per query). Other queries compile to one answer rule
``answer(I, (V1,...,Vn))``, true for every binding of query I's variables, plus its demand.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence
from itertools import product

import clingo

from kb.errors import QuerySyntaxError
from kb.facts import chain_term, symbol_to_value
from queries.language import FLUENTS, QTerm, Query, split_believes

__all__ = ["EXPLAIN_RULES", "SHOW_ANSWERS", "SHOW_DIRECT", "SHOW_EXPLAIN", "chain_choices", "compile_parts",
           "compile_query", "direct_demand", "is_direct", "match_direct", "plain", "plain_text", "query_chains"]

SHOW_ANSWERS = "#show answer/2. #show failed/3."
#: What direct queries are answered from (beliefs exist only where demanded).
SHOW_DIRECT = "#show believes/3. #show holds(F,T) : holds(F,T), xq_real(T)."
SHOW_EXPLAIN = (
    "#show xbecause/4. #show xmissed/5. #show xmissed_by/4. #show xwhere/3. #show xkept/4."
    " #show xcause/4. #show false_about/4. #show target/3. #show intended/4. #show wants/4."
    " #show suitable/3. #show help_dist/4. #show xrealkey/3."
)

#: Rules that collect, for each demanded belief, what it rests on and what was missed.
EXPLAIN_RULES = """
xwhy(C,F,T,P) :- believes(C,F,T), rep(C,R), P = #max{ P2 : bwhy(R,F,P2,_), P2 <= T }, P >= 0.
xbecause(C,F,T,W) :- xwhy(C,F,T,P), rep(C,R), bwhy(R,F,P,W).
xmissed(C,F,T,E,S) :- xwhy(C,F,T,P), key(F,K), effect(E,F2,S), key(F2,K), P <= S, S < T,
                      not all_witness(C,E,S).
xmissed_by(C,E,S,A) :- xmissed(C,_,_,E,S), chain_agent(C,A), not witnesses(A,E,S).
xwhere(A,S,R) :- xmissed_by(_,_,S,A), room_of(A,R,S).
xkept(C,O,X,P) :- xwhy(C,at(O,X),T,_), rep(C,R), kept_lookalike(R,O,X,P), P <= T.
xreal(F,T) :- xq_real(T), holds(F,T).
xcause(F,T,E,S) :- xreal(F,T), S = #max{ S2 : effect(_,F,S2), S2 < T }, effect(E,F,S).
xrealkey(F,T,F2) :- false_about(_,_,F,T), key(F,K), holds(F2,T), key(F2,K).
"""


def _text(term: QTerm) -> str:
    if term.kind == "var":
        return term.name
    return str(term)


def _chain_text(agents: tuple[QTerm, ...]) -> str:
    return chain_term([_text(a) for a in agents])


def _chain_guards(agents: tuple[QTerm, ...]) -> list[str]:
    """``agent(V)`` for each variable believer (the rule base normalises repeats)."""
    return [f"agent({a.name})" for a in agents if a.kind == "var"]


def compile_query(index: int, query: Query, time: int) -> str:
    """The ASP text for query ``index`` asked at time point ``time``."""
    return "\n".join(compile_parts(index, query, time))


def query_chains(query: Query, agents: Sequence[str] = ()) -> str:
    """What makes the rule base track the chains ``query`` names (any time point): facts
    for a direct query (``agents``: the scenario's), else a rule."""
    if not query.chain:
        return ""
    if is_direct(query) and agents:
        return "\n".join(sorted({f"query_chain({c})." for _, c in chain_choices(query, agents)}))
    return _rule(f"query_raw({_chain_text(query.chain)})", _chain_guards(query.chain))


def is_direct(query: Query) -> bool:
    """A fluent query, believed or real: answered by :func:`match_direct`."""
    core = query.core
    return core.kind == "fn" and core.name in FLUENTS


def chain_choices(query: Query, agents: Sequence[str],
                  chain_terms: tuple[QTerm, ...] | None = None) -> list[tuple[dict[str, str], str]]:
    """Each assignment of the chain's variables to agents, with the chain term it names
    (a believer repeated in a row counts once: [a,a] is [a]); ``chain_terms``: the
    query's chain, if already split off."""
    chain_terms = query.chain if chain_terms is None else chain_terms
    # a variable's binding key: its name; each anonymous one (_...) is a variable of its own
    keys = [None if a.kind != "var" else a.name if not a.name.startswith("_") else f"_{i}"
            for i, a in enumerate(chain_terms)]
    distinct = list(dict.fromkeys(k for k in keys if k is not None))
    out = []
    for values in product(agents, repeat=len(distinct)):
        binding = dict(zip(distinct, values, strict=True))
        chain: list[str] = []
        for a, key in zip(chain_terms, keys, strict=True):
            name = a.name if key is None else binding[key]
            if not chain or chain[-1] != name:
                chain.append(name)
        out.append(({k: v for k, v in binding.items() if not k.startswith("_")}, chain_term(chain)))
    return out


def direct_demand(query: Query, time: int, agents: Sequence[str]) -> str:
    """The demand facts of a direct query at (window-local) ``time``."""
    chain_terms, core = split_believes(query.term)
    if not chain_terms:
        return f"xq_real({time})."
    facts = set()
    for binding, chain in chain_choices(query, agents, chain_terms):
        key = _key(core, binding)
        facts.add(f"need_key({chain},{key},{time})." if key else f"need({chain},{time}).")
    return "\n".join(sorted(facts))


def _key(core: QTerm, binding: Mapping[str, str]) -> str | None:
    """The one key a fluent pattern can be about (its object or agent named), or None."""
    def name(arg: QTerm) -> str | None:
        if arg.kind == "const":
            return arg.name
        return binding.get(arg.name) if arg.kind == "var" else None
    first = name(core.args[0]) if core.args else None
    if first is None or not first.isidentifier() or not first[0].islower():
        return None
    if core.name in ("at", "held"):
        return f"loc({first})"
    if core.name in ("in", "out"):
        return f"room({first})"
    second = name(core.args[1]) if len(core.args) > 1 else None
    if core.name == "val" and second is not None and second.isidentifier() and second[0].islower():
        return f"val({first},{second})"
    return None


Plain = str | tuple[str, ...] | clingo.Symbol


def plain(sym: clingo.Symbol) -> Plain:
    """A shown fluent (or any symbol) in a form cheap to match: its text for a constant,
    ``(name, arg, ...)`` for a term of constants; the symbol itself otherwise (nested
    terms, strings)."""
    got = plain_text(str(sym))
    return sym if got is None else got


def plain_text(text: str) -> str | tuple[str, ...] | None:
    """:func:`plain` of the symbol spelled ``text`` (as clingo prints it), or None where
    :func:`plain` keeps the symbol itself (nested terms, strings, tuples).

    >>> plain_text("at(cup,table)"), plain_text("nil"), plain_text("at(cup,f(x))")
    (('at', 'cup', 'table'), 'nil', None)
    """
    if '"' in text:
        return None
    start = text.find("(")
    if start < 0:
        return text
    inner = text[start + 1:-1]
    if start == 0 or "(" in inner:
        return None
    return (text[:start], *inner.split(","))


def match_direct(query: Query, time: int, agents: Sequence[str],
                 beliefs: Mapping[tuple[str, int], Iterable[Plain]],
                 real: Mapping[int, Iterable[Plain]]) -> set[tuple[str, ...]]:
    """The answer rows of a direct query: its variables' values, in order, for every
    believed (``beliefs``: fluents by chain term and time) or real (``real``: by time)
    fluent that matches its core (fluents as given by :func:`plain`)."""
    rows: set[tuple[str, ...]] = set()
    chain, core = split_believes(query.term)
    if chain:
        cases = [(b, beliefs.get((c, time), ())) for b, c in chain_choices(query, agents, chain)]
    else:
        cases = [({}, real.get(time, ()))]
    for binding, fluents in cases:
        for value in fluents:
            got = _unify(core, value, binding)
            if got is not None:
                rows.add(tuple(got[v] for v in query.variables))
    return rows


def _unify(term: QTerm, value: Plain, bound: dict[str, str]) -> dict[str, str] | None:
    """``bound`` extended so that ``term`` matches ``value``, or None. ``value`` is a fluent or
    one of its arguments as :func:`plain` gives it (text or tuple), or a symbol (nested terms,
    strings), matched alike: a variable binds to the value's text as users write it."""
    if term.kind == "var":
        if term.name.startswith("_"):
            return bound
        text = value if isinstance(value, str) else _value_text(value)
        if term.name in bound:
            return bound if bound[term.name] == text else None
        return {**bound, term.name: text}
    if term.kind == "const":
        return bound if (value if isinstance(value, str) else _value_text(value)) == term.name else None
    parts = _parts(value)
    if parts is None or parts[0] != term.name or len(parts[1]) != len(term.args):
        return None
    for arg, sub in zip(term.args, parts[1], strict=True):
        got = _unify(arg, sub, bound)
        if got is None:
            return None
        bound = got
    return bound


def _value_text(value: Plain) -> str:
    """A value's text as users write it (strings unquoted)."""
    if isinstance(value, str):
        return value
    if isinstance(value, tuple):
        return f"{value[0]}({','.join(value[1:])})"
    return symbol_to_value(value)


def _parts(value: Plain) -> tuple[str, Sequence[Plain]] | None:
    """``(name, arguments)`` of a compound value; None for a constant or a number."""
    if isinstance(value, str):
        return None
    if isinstance(value, tuple):
        return value[0], value[1:]
    if value.type != clingo.SymbolType.Function:
        return None
    return value.name, value.arguments


def compile_parts(index: int, query: Query, time: int) -> tuple[str, ...]:
    """The answer rule of query ``index`` at ``time``, then its demand rules."""
    chain, core = query.chain, query.core
    head_vars = ",".join(query.variables) + ("," if len(query.variables) == 1 else "")
    head = f"answer({index},({head_vars}))"
    demand: list[str] = []
    if chain:
        if core.name not in FLUENTS:
            raise QuerySyntaxError(f"query: believes(...) wraps a fluent ({', '.join(FLUENTS)}), found '{core}'")
        ct = _chain_text(chain)
        guards = _chain_guards(chain)
        body = [*guards, f"norm({ct},N__)", f"believes(N__,{_text(core)},{time})"]
        demand.append(_rule(f"query_raw({ct})", guards))
        demand.append(_rule(f"need_raw({ct},{time})", guards))
    elif core.name in FLUENTS:
        body = [f"holds({_text(core)},{time})"]
        demand.append(f"xreal({_text(core)},{time}) :- holds({_text(core)},{time}).")
    elif core.name in ("false_belief", "should_give"):
        agent = core.args[0]
        body = [f"{core.name}({','.join(_text(a) for a in core.args)},{time})"]
        demand.append(_rule(f"need(c({_text(agent)},nil),{time})",
                            [f"agent({agent.name})"] if agent.kind == "var" else []))
    elif core.name == "failed":
        args = [_text(a) for a in core.args] + ["_"] * (3 - len(core.args))
        if len(core.args) not in (1, 2):
            raise QuerySyntaxError(f"query: failed takes an event and optionally its step, found '{core}'")
        body = [f"failed({','.join(args)})"]
    else:
        body = [f"{core.name}({','.join([_text(a) for a in core.args] + [str(time)])})"]
    return (_rule(head, body), *demand)


def _rule(head: str, body: list[str]) -> str:
    return f"{head} :- {', '.join(body)}." if body else f"{head}."
