"""Solve many stories in one clingo Control, with the rule base indexed by a story argument.

Grounding the core rule base costs about 10-20 ms per ``clingo.Control`` before a single
fact is read (clingo's per-rule setup for ~360 statements), which is most of a ToMi
story's time. This module pays it once per batch instead of once per story:

1. :func:`index_rules` rewrites every rule of the rule files (once per process): each atom
   gets a first argument ``S`` and each rule the guard ``story(S)``. No rule instance can then
   join atoms of two stories, so the ground program of a batch is the disjoint union of
   the stories' ground programs, and its (cautious) model the union of their models.
2. :func:`batch_program` writes each story's facts with its batch index as first argument,
   plus one ``ask``/``ask_real`` fact per question, answered by the indexed rules
   :data:`ASK_RULES`. These mirror what ``queries.compile.compile_query`` emits for a
   ``believes(...)`` or fluent query (demand ``query_chain``/``need``, answer from
   ``believes/3`` or ``holds/2``); ``tests/stories/test_batch.py`` checks that both give
   the same answers.

Explanations are not collected here: ``--explain`` solves its story through
:class:`queries.engine.KB`.
"""

from __future__ import annotations

import functools
import logging
import re
from collections.abc import Iterator, Sequence
from concurrent.futures import ProcessPoolExecutor

import clingo
import clingo.ast as cast

from kb.errors import InconsistentRulesError, RuleFileError
from kb.facts import chain_term, scenario_facts, symbol_to_value
from kb.scenario import validate
from queries.stories.answer import StoryAnswer, rules_once
from queries.stories.model import Story
from rules.loader import RuleFile, core_rules

__all__ = ["ASK_RULES", "answer_batch", "answer_batches", "batch_program", "index_rules"]

log = logging.getLogger(__name__)

_LOC = cast.Location(cast.Position("<index>", 1, 1), cast.Position("<index>", 1, 1))
_S = cast.Variable(_LOC, "S__")

#: Question rules, already indexed (S = story): belief questions and reality questions.
ASK_RULES = """
answer(S,I,P) :- ask(S,I,C,O,T), believes(S,C,at(O,P),T).
answer(S,I,P) :- ask_real(S,I,O,T), holds(S,at(O,P),T).
query_chain(S,C) :- ask(S,_,C,_,_).
need(S,C,T) :- ask(S,_,C,_,T).
#show answer/3.
"""


class _AddStory(cast.Transformer):
    """Prefix every atom with the story variable; guard every rule with ``story(S)``."""

    def visit_SymbolicAtom(self, node: cast.AST) -> cast.AST:
        term = node.symbol
        if term.ast_type == cast.ASTType.Function:
            return node.update(symbol=term.update(arguments=[_S, *term.arguments]))
        if term.ast_type == cast.ASTType.SymbolicTerm:
            return node.update(symbol=cast.Function(_LOC, str(term.symbol), [_S], 0))
        return node

    def visit_Rule(self, node: cast.AST) -> cast.AST:
        guard = cast.Literal(_LOC, cast.Sign.NoSign,
                             cast.SymbolicAtom(cast.Function(_LOC, "story", [_S], 0)))
        return node.update(head=self(node.head), body=[guard, *(self(b) for b in node.body)])

    def visit_ShowSignature(self, node: cast.AST) -> cast.AST:
        return node.update(arity=node.arity + 1)

    def visit_Defined(self, node: cast.AST) -> cast.AST:
        return node.update(arity=node.arity + 1)


def index_rules(files: Sequence[RuleFile]) -> tuple[cast.AST, ...]:
    """The core rules plus ``files``, every statement indexed by a story argument."""
    transform = _AddStory()
    return tuple(transform(stm) for f in (*core_rules(), *files) for stm in f.statements
                 if stm.ast_type != cast.ASTType.Program)


@functools.cache
def _indexed(files: tuple[RuleFile, ...]) -> tuple[cast.AST, ...]:
    return index_rules(files)


def _indexed_facts(index: int, text: str) -> list[str]:
    """Each fact of ``text`` (``p(a,b).``, one or more per line) with ``index`` prepended."""
    out = []
    for line in text.splitlines():
        for stm in line.split(". "):
            stm = stm.strip().rstrip(".")
            if stm:
                sym = clingo.parse_term(stm)
                out.append(f"{clingo.Function(sym.name, [clingo.Number(index), *sym.arguments])}.")
    return out


_BELIEVER = re.compile(r"believes\((\w+), ")
_TARGET = re.compile(r"at\((\w+), P\)")
_WHEN = re.compile(r" @ (\d+)$")


def _parts(query: str) -> tuple[list[str], str, int | None]:
    """Chain, object and time of a story query (the front ends' own, fixed spelling)."""
    target, when = _TARGET.search(query), _WHEN.search(query)
    if target is None:
        raise ValueError(f"not a story query: {query!r}")
    return _BELIEVER.findall(query), target.group(1), None if when is None else int(when[1])


def batch_program(stories: Sequence[Story]) -> str:
    """Facts and question facts of a batch of stories, story ``k`` indexed by ``k``."""
    out = []
    for k, story in enumerate(stories):
        out.append(f"story({k}).")
        out += _indexed_facts(k, scenario_facts(story.scenario))
        horizon = story.scenario.horizon
        for i, question in enumerate(story.questions):
            agents, obj, when = _parts(question.query)
            time = horizon if when is None else when
            if agents:
                out.append(f"ask({k},{i},{chain_term(agents)},{obj},{time}).")
            else:
                out.append(f"ask_real({k},{i},{obj},{time}).")
    return "\n".join(out)


def answer_batch(stories: Sequence[Story], rules: Sequence[RuleFile] = ()) -> list[StoryAnswer]:
    """Answers to every question of ``stories``, in order, from one ground-and-solve."""
    for story in stories:
        validate(story.scenario)
    messages: list[str] = []
    ctl = clingo.Control(["--enum-mode=cautious", "0", "--warn=none"],
                         logger=lambda _code, msg: messages.append(msg))
    try:
        with cast.ProgramBuilder(ctl) as builder:
            for stm in _indexed(tuple(rules)):
                builder.add(stm)
        ctl.add("base", [], ASK_RULES + batch_program(stories))
        ctl.ground([("base", [])])
    except RuntimeError:
        names = ", ".join(f.name for f in rules) or "the core rule files"
        detail = " ".join(m.strip().replace("\n", " ") for m in messages) or "clingo error"
        raise RuleFileError(f"grounding failed ({names}): {detail}") from None
    found: dict[tuple[int, int], set[str]] = {}
    last: list[clingo.Symbol] = []
    result = ctl.solve(on_model=lambda m: last.__setitem__(slice(None), m.symbols(shown=True)))
    if result.unsatisfiable:
        raise InconsistentRulesError(
            f"no answer set for the batch of stories {stories[0].scenario.name} .. "
            f"{stories[-1].scenario.name}: the rules are inconsistent for one of them "
            "(solve them one by one, without --batch, to find which)")
    for atom in last:
        if atom.name != "answer" or len(atom.arguments) != 3:
            continue  # atoms a user's rule file shows
        k, i, value = atom.arguments
        found.setdefault((k.number, i.number), set()).add(symbol_to_value(value))
    answers = []
    for k, story in enumerate(stories):
        for i, question in enumerate(story.questions):
            values = sorted(found.get((k, i), ()))
            if len(values) > 1:
                log.warning("%s: %d answers %s; taking the first", question.where, len(values),
                            values)
            value = values[0] if values else None
            answers.append(StoryAnswer(question, story.spelling.get(value, value)
                                       if value else None))
    return answers


def _batch_in_worker(stories: Sequence[Story], paths: tuple[str, ...]) -> list[StoryAnswer]:
    return answer_batch(stories, rules_once(paths))


def answer_batches(stories: Sequence[Story], paths: Sequence[str], size: int, jobs: int = 1
                   ) -> Iterator[list[StoryAnswer]]:
    """Each story's answers, in input order, solved ``size`` stories per Control.

    With ``jobs`` > 1 the batches are shared out to that many worker processes.
    """
    chunks = [list(stories[i:i + size]) for i in range(0, len(stories), size)]
    work = functools.partial(_batch_in_worker, paths=tuple(paths))
    if jobs > 1:
        with ProcessPoolExecutor(max_workers=jobs) as pool:
            results = list(pool.map(work, chunks))
    else:
        results = (work(chunk) for chunk in chunks)
    for chunk, answers in zip(chunks, results, strict=True):
        start = 0
        for story in chunk:
            yield answers[start:start + len(story.questions)]
            start += len(story.questions)
