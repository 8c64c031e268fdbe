"""The query language: parse ``TERM [@ T]`` into a :class:`Query`, checked against a scenario.

Clingo's own parser reads the term (so there is no second grammar here); its error
column is mapped back to the user's text. A query term is one of

- a fluent: ``at(O,P)``, ``held(O,A)``, ``in(A,R)``, ``out(A)``, ``val(O,K,V)``;
- ``believes(A, Q)`` with Q a fluent or another ``believes`` (any depth);
- ``false_belief(A, O)``, ``should_give(A, O)``, ``failed(E)``;
- any other predicate ``p(X1..Xn)``, read as the rule base's ``p(X1..Xn, T)``.

Capitalised names are variables; ``_`` is anonymous.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

import clingo
import clingo.ast as cast

from kb.errors import QuerySyntaxError, UnknownEntityError, did_you_mean
from kb.model import Scenario

__all__ = ["SORTS", "QTerm", "Query", "parse_query"]

#: The sort of each argument of the fluents and derived predicates users query.
SORTS: dict[str, tuple[str, ...]] = {
    "at": ("object", "place"), "held": ("object", "agent"), "in": ("agent", "room"),
    "out": ("agent",), "val": ("object", "key", "value"),
    "false_belief": ("agent", "object"), "should_give": ("agent", "object"),
}
FLUENTS = ("at", "held", "in", "out", "val")
_PREFIX = "__q("


@dataclass(frozen=True, slots=True)
class QTerm:
    """A query term: ``kind`` is ``fn`` (name, args), ``var`` (name) or ``const`` (name)."""

    kind: str
    name: str
    args: tuple[QTerm, ...] = ()

    def __str__(self) -> str:
        if self.kind != "fn" or not self.args:
            return self.name
        return f"{self.name}({','.join(str(a) for a in self.args)})"

    def variables(self) -> list[str]:
        """Named variables in order of first appearance."""
        if self.kind == "var":
            return [] if self.name.startswith("_") else [self.name]
        seen: list[str] = []
        for arg in self.args:
            seen += [v for v in arg.variables() if v not in seen]
        return seen


@dataclass(frozen=True, slots=True)
class Query:
    """A parsed query: the term, the time point asked about (None: the last), its variables."""

    text: str
    term: QTerm
    time: int | None
    variables: tuple[str, ...]

    @property
    def chain(self) -> tuple[QTerm, ...]:
        """The believers of a ``believes`` query, outermost first (empty otherwise)."""
        return split_believes(self.term)[0]

    @property
    def core(self) -> QTerm:
        """The term inside all ``believes`` wrappers."""
        return split_believes(self.term)[1]


def split_believes(term: QTerm) -> tuple[tuple[QTerm, ...], QTerm]:
    """Peel ``believes(A, ...)`` wrappers; consecutive repeats of one agent collapse."""
    chain: list[QTerm] = []
    while term.kind == "fn" and term.name == "believes" and len(term.args) == 2:
        agent, term = term.args
        if not (chain and chain[-1] == agent and agent.kind == "const"):
            chain.append(agent)
    return tuple(chain), term


def _split_time(text: str) -> tuple[str, int | None]:
    depth, at = 0, -1
    for i, ch in enumerate(text):
        depth += ch == "("
        depth -= ch == ")"
        if ch == "@" and depth == 0:
            at = i
    if at < 0:
        return text, None
    when = text[at + 1:].strip()
    if not re.fullmatch(r"\d+", when):
        raise QuerySyntaxError(
            f"query column {at + 2}: expected a time step (a non-negative integer) after '@', "
            f"found '{when}'; e.g. at(marble, P) @ 3")
    return text[:at], int(when)


def _convert(node: cast.AST, text: str) -> QTerm:
    if node.ast_type == cast.ASTType.Variable:
        return QTerm("var", node.name)
    if node.ast_type == cast.ASTType.SymbolicTerm:
        sym = node.symbol
        return QTerm("const", sym.string if sym.type == clingo.SymbolType.String else str(sym))
    if node.ast_type == cast.ASTType.Function and not node.external:
        return QTerm("fn", node.name, tuple(_convert(a, text) for a in node.arguments))
    col = node.location.begin.column - len(_PREFIX)
    raise QuerySyntaxError(
        f"query column {col}: unsupported expression in '{text.strip()}'; "
        "a query is a term of names, variables and nested terms, e.g. believes(sally, at(marble, P))")


_VARIABLE = re.compile(r'"(?:[^"\\]|\\.)*"|\b(_*[A-Z][A-Za-z0-9_\']*|_(?![A-Za-z0-9_\']))')
_MARK = "?var:"
_STRING = re.compile(r'"(?:[^"\\]|\\.)*"')
_KEYWORD = re.compile(r"\bnot\b")


_SIMPLE = re.compile(
    r"\s*(?:([a-z][A-Za-z0-9_]*)|(_*[A-Z][A-Za-z0-9_']*|_(?![A-Za-z0-9_']))|(0|[1-9][0-9]{0,8})|([(),]))")


def _simple_term(body: str) -> QTerm | None:
    """Read a term of plain names, variables, small numbers and parentheses directly;
    None for anything else (clingo's parser then reads it)."""
    tokens: list[tuple[str, str]] = []
    pos, end = 0, len(body.rstrip())
    while pos < end:
        m = _SIMPLE.match(body, pos)
        if m is None:
            return None
        kind = "name" if m.group(1) else "var" if m.group(2) else "num" if m.group(3) else m.group(4)
        tokens.append((kind, m.group(m.lastindex or 0)))
        pos = m.end()
    if any(v == "not" for k, v in tokens if k == "name"):
        return None
    at = 0

    def term() -> QTerm | None:
        nonlocal at
        if at >= len(tokens):
            return None
        kind, text = tokens[at]
        at += 1
        if kind == "var":
            return QTerm("var", text)
        if kind == "num":
            return QTerm("const", text)
        if kind != "name":
            return None
        if at < len(tokens) and tokens[at][0] == "(":
            at += 1
            args = []
            while True:
                arg = term()
                if arg is None or at >= len(tokens):
                    return None
                args.append(arg)
                sep = tokens[at][0]
                at += 1
                if sep == ")":
                    return QTerm("fn", text, tuple(args))
                if sep != ",":
                    return None
        return QTerm("const", text)

    out = term()
    return out if out is not None and at == len(tokens) else None


def _fast_term(body: str) -> QTerm | None:
    """Read a well-formed query term directly (:func:`_simple_term`) or through clingo's term
    parser (variables as marked strings); None when both refuse it, and the AST path
    reports the error."""
    simple = _simple_term(body)
    if simple is not None:
        return simple
    if _KEYWORD.search(_STRING.sub("", body)):
        return None  # clingo's term parser reads `not` as a name; its program parser does not

    def mark(m: re.Match[str]) -> str:
        return f'"{_MARK}{m.group(1)}"' if m.group(1) else m.group(0)

    try:
        sym = clingo.parse_term(_VARIABLE.sub(mark, body), logger=lambda _c, _m: None)
    except RuntimeError:
        return None
    return _from_symbol(sym)


def _from_symbol(sym: clingo.Symbol) -> QTerm | None:
    if sym.type == clingo.SymbolType.String:
        text = sym.string
        return QTerm("var", text[len(_MARK):]) if text.startswith(_MARK) else QTerm("const", text)
    if sym.type == clingo.SymbolType.Number:
        return QTerm("const", str(sym.number))
    if sym.type != clingo.SymbolType.Function or not sym.name or sym.negative:
        return None  # tuples, classical negation and the like: leave them to the AST path
    args = tuple(_from_symbol(a) for a in sym.arguments)
    if any(a is None for a in args):
        return None
    return QTerm("fn" if args else "const", sym.name, args)  # type: ignore[arg-type]


def parse_query(text: str) -> Query:
    """Parse a query; syntax errors name the column.

    >>> q = parse_query("believes(anne, believes(sally, at(marble, P))) @ 4")
    >>> [str(a) for a in q.chain], str(q.core), q.time, q.variables
    (['anne', 'sally'], 'at(marble,P)', 4, ('P',))
    """
    body, when = _split_time(text)
    if not body.strip():
        raise QuerySyntaxError("query column 1: empty query; e.g. believes(sally, at(marble, P))")
    term = _fast_term(body)
    if term is None or term.kind != "fn":
        term = _ast_term(body)
    if term.kind != "fn":
        raise QuerySyntaxError(
            f"query column 1: expected a predicate such as at(marble, P), found '{body.strip()}'")
    return Query(text=text.strip(), term=term, time=when, variables=tuple(term.variables()))


def _ast_term(body: str) -> QTerm:
    """Read ``body`` as one term with clingo's program parser; errors name the column."""
    found: list[cast.AST] = []
    errors: list[str] = []

    def on_message(_code: clingo.MessageCode, msg: str) -> None:
        errors.append(msg)

    def on_stm(stm: cast.AST) -> None:
        if stm.ast_type == cast.ASTType.Rule:
            found.append(stm.head)

    try:
        cast.parse_string(f"{_PREFIX}{body}).", on_stm, logger=on_message, message_limit=1)
    except RuntimeError:
        raise QuerySyntaxError(_syntax_message(errors, body)) from None
    head = found[0] if found else None
    if head is None or head.ast_type != cast.ASTType.Literal:
        raise QuerySyntaxError(f"query column 1: expected a term, found '{body.strip()}'")
    atom = head.atom.symbol
    if len(atom.arguments) != 1:
        raise QuerySyntaxError(f"query column 1: expected one term, found '{body.strip()}'")
    return _convert(atom.arguments[0], body)


def _syntax_message(errors: list[str], body: str) -> str:
    msg = errors[0] if errors else "syntax error"
    m = re.search(r":(\d+):(\d+)(?:-\d+)?: error: (.*)", msg)
    if not m:
        return f"query: {msg.strip()}"
    col = max(1, int(m.group(2)) - len(_PREFIX))
    what = m.group(3).strip()
    if col > len(body.rstrip()):
        col = len(body.rstrip()) + 1
        what = f"expected ')' after '{body.strip()}'"
    return f"query column {col}: {what}; e.g. believes(sally, at(marble, P))"


def check_query(query: Query, scenario: Scenario) -> None:
    """Raise :class:`UnknownEntityError` for constants that name nothing of the right sort."""
    known = {
        "agent": set(scenario.agents), "object": set(scenario.objects),
        "place": set(scenario.places), "room": set(scenario.rooms),
        "key": {k for o in scenario.objects.values() for k in o.state},
    }
    known["value"] = {v for o in scenario.objects.values() for v in o.state.values()}
    for agent in query.chain:
        _check(agent, "agent", known)
    core = query.core
    sorts = SORTS.get(core.name)
    if sorts is None or core.kind != "fn":
        return
    if len(core.args) != len(sorts):
        raise QuerySyntaxError(
            f"query: {core.name} takes {len(sorts)} argument(s) ({', '.join(sorts)}), "
            f"found {len(core.args)} in '{core}'")
    if query.chain and core.name not in FLUENTS:
        raise QuerySyntaxError(
            f"query: believes(...) wraps a fluent ({', '.join(FLUENTS)}), found '{core.name}'")
    for arg, sort in zip(core.args, sorts, strict=True):
        if sort != "value":
            _check(arg, sort, known)


def _check(arg: QTerm, sort: str, known: dict[str, set[str]]) -> None:
    if arg.kind == "const" and arg.name not in known[sort]:
        raise UnknownEntityError(did_you_mean(arg.name, known[sort], sort))
    if arg.kind == "fn":
        raise QuerySyntaxError(f"query: expected a {sort} name or a variable, found '{arg}'")
