"""Compile parsed queries into ASP: one answer rule each, the demand it needs, explanation rules.

``answer(I, (V1,...,Vn))`` holds for every binding of query I's variables. Demand facts
``need(Chain, T)`` and ``query_chain(Chain)`` make the rule base ground just the chains
and time points the queries ask about.
"""

from __future__ import annotations

from kb.errors import QuerySyntaxError
from kb.facts import chain_term
from queries.language import FLUENTS, QTerm, Query

__all__ = ["EXPLAIN_RULES", "SHOW_ANSWERS", "SHOW_EXPLAIN", "compile_parts", "compile_query", "query_chains"]

SHOW_ANSWERS = "#show answer/2. #show failed/3."
SHOW_EXPLAIN = (
    "#show xbecause/4. #show xmissed/5. #show xmissed_by/4. #show xwhere/3. #show xkept/4."
    " #show xcause/4. #show false_about/4. #show target/3. #show intended/4. #show wants/4."
    " #show suitable/3. #show help_dist/4. #show xrealkey/3."
)

#: Rules that collect, for each demanded belief, what it rests on and what was missed.
EXPLAIN_RULES = """
xwhy(C,F,T,P) :- believes(C,F,T), P = #max{ P2 : bwhy(C,F,P2,_), P2 <= T }, P >= 0.
xbecause(C,F,T,W) :- xwhy(C,F,T,P), bwhy(C,F,P,W).
xmissed(C,F,T,E,S) :- xwhy(C,F,T,P), key(F,K), effect(E,F2,S), key(F2,K), P <= S, S < T,
                      not all_witness(C,E,S).
xmissed_by(C,E,S,A) :- xmissed(C,_,_,E,S), chain_agent(C,A), not witnesses(A,E,S).
xwhere(A,S,R) :- xmissed_by(_,_,S,A), room_of(A,R,S).
xkept(C,O,X,P) :- xwhy(C,at(O,X),T,_), kept_lookalike(C,O,X,P), P <= T.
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


def query_chains(query: Query) -> str:
    """Rules that make the rule base track the chains ``query`` names (any time point)."""
    if not query.chain:
        return ""
    return _rule(f"query_raw({_chain_text(query.chain)})", _chain_guards(query.chain))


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
