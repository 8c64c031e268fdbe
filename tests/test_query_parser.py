"""The query parser's fast paths (queries/language.py) against clingo's own parser.

`parse_query` reads plain terms with a small tokenizer (`_simple_term`) and other terms with
`clingo.parse_term` (`_fast_term`), and falls back to clingo's full AST parser for the rest.
The tokenizer must either refuse a text or read it exactly as the AST parser does; clingo's
term parser must read every term the AST parser reads the same way (it also accepts a few the
AST path refuses, e.g. negative numbers, which are terms).
"""

from __future__ import annotations

import re

import clingo
from hypothesis import given, settings
from hypothesis import strategies as st

from kb.errors import QuerySyntaxError
from queries.language import QTerm, _ast_term, _fast_term, _simple_term


def _by_ast(body: str) -> QTerm | None:
    """The term clingo's program parser reads from ``body`` (None if it refuses it)."""
    try:
        return _ast_term(body)
    except QuerySyntaxError:
        return None


def _canon(term: QTerm | None) -> QTerm | None:
    """``f()`` is the constant ``f`` in clingo; the AST keeps it a function of no arguments."""
    if term is None or term.kind == "var":
        return term
    if not term.args:
        return QTerm("const", term.name)
    return QTerm(term.kind, term.name, tuple(_canon(a) for a in term.args))  # type: ignore[misc]


NAMES = st.sampled_from(["at", "sally", "marble", "believes", "b1", "x_y", "not", "a'"])
VARS = st.sampled_from(["P", "A", "_", "_X", "Obj2", "X'"])
NUMS = st.sampled_from(["0", "3", "42", "007", "-1", "123456789", "1234567890"])
SIGNS = st.sampled_from(["", "", "-"])
SPACE = st.sampled_from(["", "", " ", "  ", "\t"])


def _terms() -> st.SearchStrategy[str]:
    leaf = st.one_of(NAMES, VARS, NUMS, st.just('"str"'))

    def extend(inner: st.SearchStrategy[str]) -> st.SearchStrategy[str]:
        args = st.lists(st.tuples(SPACE, inner, SPACE), min_size=0, max_size=3)
        return st.builds(lambda m, f, a: m + f + "(" + ",".join(s + t + e for s, t, e in a) + ")",
                         SIGNS, NAMES, args)

    return st.recursive(leaf, extend, max_leaves=8)


JUNK = st.text(alphabet="abPX_(),0 1'\"-.;:", max_size=20)


@settings(max_examples=400, derandomize=True, deadline=None)
@given(st.one_of(_terms(), JUNK))
def test_fast_paths_agree_with_the_ast_parser(body: str) -> None:
    reference = _canon(_by_ast(body))
    simple = _simple_term(body)
    if simple is not None:
        assert _canon(simple) == reference
    fast = _fast_term(body)
    if fast is not None and reference is not None:
        assert _canon(fast) == reference
    if fast is not None and reference is None:
        # only negative numbers (terms the AST path calls unsupported expressions) may differ
        unsigned = _canon(_by_ast(_NEGATIVE_NUMBER.sub("", body)))
        assert _canon(_unsigned(fast)) == unsigned, body
    if fast is not None:
        assert all(_CLINGO_VARIABLE.fullmatch(v) for v in _variables(fast)), body


_NEGATIVE_NUMBER = re.compile(r"-\s*(?=[0-9])")


def _unsigned(term: QTerm) -> QTerm:
    if term.kind == "const" and term.name.startswith("-"):
        return QTerm("const", term.name[1:])
    return QTerm(term.kind, term.name, tuple(_unsigned(a) for a in term.args))


_CLINGO_VARIABLE = re.compile(r"_*[A-Z][A-Za-z0-9_']*|_")


def _variables(term: QTerm) -> list[str]:
    if term.kind == "var":
        return [term.name]
    return [v for a in term.args for v in _variables(a)]


def test_plain_terms_take_the_simple_path() -> None:
    body = "believes(anne, believes(sally, at(marble, P)))"
    expected = QTerm("fn", "believes", (
        QTerm("const", "anne"),
        QTerm("fn", "believes", (
            QTerm("const", "sally"),
            QTerm("fn", "at", (QTerm("const", "marble"), QTerm("var", "P"))))),
    ))
    assert _simple_term(body) == expected
    assert _by_ast(body) == expected


def test_terms_beyond_the_simple_tokenizer_are_left_to_clingo() -> None:
    for body in ("at(o, -1)", "val(o, \"k\", V)", "p(a')", "f(not)", "g(())", "f(-a(X))"):
        assert _simple_term(body) is None, body
    assert clingo.parse_term("val(o,\"k\",1)").arguments[1].string == "k"
    assert _fast_term("f(-a(X))") is None  # classical negation is not dropped
