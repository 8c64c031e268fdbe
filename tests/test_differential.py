"""Differential property test: the rule base (queries.engine) against the reference tracker.

For each random story (tests/strategies.py) the engine answers, in one ``ask_many``, the
full relations (every binding) of reality (``at/held/in/out/val``), of the beliefs of every
chain of order 1 and 2 (chain variables, ``believes(C1, believes(C2, at(O,P)))``), of
``false_belief`` and ``should_give`` of every agent, and of a seeded sample of order-3/4
chains (constants), plus the failed events; every answer set must equal the oracle's
(tests/oracle.py). About a third of the stories also get ``distrust/3`` facts and a quarter
video perception hooks (``saw/3``, ``blind/3``, rarely ``perception_given``), handed to the
engine as a user rule file and to the oracle as arguments. With default perception, the two
invariants of issue 2 are checked on the engine's own answers: an agent who witnessed every
event (and heard only truths) believes only what is real (and every real ``val``), and a
chain's beliefs do not change over a step none of its agents witnessed.

Time points: in CI (:func:`plan` with ``full=False``) 0, the end and a random pair t, t+1;
with ``--full`` every time point and order 3 with variables too. CI runs ``DIFF_EXAMPLES``
(default 500) Hypothesis examples, derandomized; stories that hit a known, reported
disagreement (``MASKS``) are skipped there, each with a strict-xfail reproduction. For a
report of *every* disagreement over many seeded stories (no shrinking), run this file as a
script: ``python tests/test_differential.py --stories 2000 --start 0 [--full] [--mask P2]``.
"""

from __future__ import annotations

import os
import random
import sys
import tempfile
from collections.abc import Iterable
from dataclasses import dataclass
from itertools import product
from pathlib import Path

import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

sys.path.insert(0, str(Path(__file__).parents[1]))  # when run as a script
from kb.model import Event, ObjectSpec, PlaceSpec, Scenario, Term
from tests.oracle import (
    OracleModel,
    Perception,
    State,
    track,
    witnessed_everything,
)
from tests.strategies import random_story, stories, term, to_yaml

pytest.importorskip("queries.engine")
from queries.engine import KB

FLUENT_QUERIES = {"at": ("O", "P"), "held": ("O", "A"), "in": ("A", "R"), "out": ("A",),
                  "val": ("O", "K", "V")}
Answers = frozenset[frozenset[tuple[str, str]]]


@dataclass(frozen=True, slots=True)
class Mismatch:
    """One query on which the engine and the oracle disagree."""

    query: str
    oracle: list[dict[str, str]]
    engine: list[dict[str, str]]


def _fl(name: str) -> str:
    """``at(O,P)``: a fluent with every argument a variable."""
    return f"{name}({','.join(FLUENT_QUERIES[name])})"


def _nest(chain: Iterable[str], inner: str) -> str:
    for agent in reversed(tuple(chain)):
        inner = f"believes({agent}, {inner})"
    return inner


CHAIN_VARS = ("C1", "C2", "C3", "C4")


def _rows(state: State, name: str) -> set[frozenset[tuple[str, str]]]:
    """The bindings of ``name(Vars) @ t`` given a (real or believed) state."""
    names = FLUENT_QUERIES[name]
    return {frozenset(zip(names, map(str, f.args), strict=True))
            for f in state.values() if f.name == name}


def all_chains(agents: Iterable[str], k: int) -> list[tuple[str, ...]]:
    """Every chain of ``k`` agents (no agent twice in a row)."""
    out: list[tuple[str, ...]] = [()]
    for _ in range(k):
        out = [(*c, a) for c in out for a in agents if not c or c[-1] != a]
    return out


@dataclass(frozen=True, slots=True)
class Plan:
    """Which queries to ask about a story: time points per kind of query."""

    low: tuple[int, ...]  # reality, chains of order 1-2 (variables), false_belief, should_give
    order3: tuple[int, ...]  # every chain of order 3 (variables)
    deep: tuple[tuple[tuple[str, ...], int], ...]  # sampled order-3/4 chains (constants)


def plan(sc: Scenario, seed: int, full: bool) -> Plan:
    """All time points when ``full``; in CI, 0, the end and one random step (t, t+1)."""
    rng, n = random.Random(seed), sc.horizon
    t = rng.randint(0, max(0, n - 1))
    some = tuple(sorted({0, t, min(t + 1, n), n}))
    deep = all_chains(sc.agents, 3) + all_chains(sc.agents, 4)
    picked = rng.sample(deep, min(len(deep), 6 if full else 2))
    if full:
        return Plan(tuple(range(n + 1)), some, tuple((c, u) for c in picked for u in some))
    return Plan(some, (), tuple((c, rng.choice(some)) for c in picked))


def expected_answers(sc: Scenario, m: OracleModel, seed: int = 0, full: bool = False
                     ) -> dict[str, Answers]:
    """Every query of a story (see :func:`plan`), with the oracle's set of answers."""
    p = plan(sc, seed, full)
    out: dict[str, Answers] = {}

    def chains_query(k: int, t: int) -> None:
        for name in FLUENT_QUERIES:
            # chain variables range over every k-tuple; [a,a] is [a] (semantics.md, D3)
            rows = {r | frozenset(zip(CHAIN_VARS, c, strict=False)) for c in product(sc.agents, repeat=k)
                    for r in _rows(m.beliefs(c, t), name)}
            out[f"{_nest(CHAIN_VARS[:k], _fl(name))} @ {t}"] = frozenset(rows)

    for t in p.low:
        for name in FLUENT_QUERIES:
            out[f"{_fl(name)} @ {t}"] = frozenset(_rows(m.state(t), name))
        chains_query(1, t)
        chains_query(2, t)
        out[f"false_belief(C1, O) @ {t}"] = frozenset(
            frozenset({("C1", a), ("O", o)}) for a in sc.agents for o in sc.objects
            if m.false_belief(a, o, t))
        out[f"should_give(C1, O) @ {t}"] = frozenset(
            frozenset({("C1", a), ("O", g)}) for a in sc.agents
            if (g := m.should_give(a, t)) is not None)
    for t in p.order3:
        chains_query(3, t)
    for c, t in p.deep:
        for name in FLUENT_QUERIES:
            out[f"{_nest(c, _fl(name))} @ {t}"] = frozenset(_rows(m.beliefs(c, t), name))
    a, n = sc.agents[0], sc.horizon  # a repeated believer collapses: [a, a] is [a]
    out[f"{_nest((a, a), _fl('at'))} @ {n}"] = frozenset(_rows(m.beliefs((a,), n), "at"))
    return out


def _as_set(answers: list) -> Answers:
    return frozenset(frozenset((k, str(v)) for k, v in a.bindings.items()) for a in answers)


def _listed(answers: Answers) -> list[dict[str, str]]:
    return sorted((dict(sorted(a)) for a in answers), key=lambda d: sorted(d.items()))


Distrust = frozenset[tuple[str, str, int]]


def random_distrust(sc: Scenario, seed: int) -> Distrust:
    """Now and then, a listener who distrusts a speaker (at every step or at some steps),
    given to the engine as ``distrust/3`` facts of a user rule file (issue 3's hook)."""
    rng = random.Random(7919 * seed + 1)
    if len(sc.agents) < 2 or not sc.horizon or rng.random() > 0.35:
        return frozenset()
    out: set[tuple[str, str, int]] = set()
    for _ in range(rng.randint(1, 2)):
        listener, speaker = rng.sample(sc.agents, 2)
        steps = (range(sc.horizon) if rng.random() < 0.5
                 else rng.sample(range(sc.horizon), min(2, sc.horizon)))
        out |= {(listener, speaker, t) for t in steps}
    return frozenset(out)


def random_perception(sc: Scenario, seed: int) -> Perception:
    """Now and then, video witnessing facts: ``blind`` and ``saw`` for some events (implied
    exits included), rarely with ``perception_given`` (then each agent saw each event with
    probability 1/2)."""
    rng = random.Random(104729 * seed + 3)
    judged = [j for t in range(sc.horizon) for j in track(sc).step(t)]
    if not judged or rng.random() > 0.25:
        return Perception()

    def some(k: int) -> frozenset[tuple[str, Term, int]]:
        return frozenset((rng.choice(sc.agents), j.term, j.time)
                         for j in rng.sample(judged, min(k, len(judged))))

    if rng.random() < 0.15:
        saw = frozenset((a, j.term, j.time) for j in judged for a in sc.agents if rng.random() < 0.5)
        return Perception(saw=saw, blind=some(1), given=True)
    return Perception(saw=some(rng.randint(0, 2)), blind=some(rng.randint(1, 2)))


def hook_facts(distrust: Distrust, perception: Perception) -> list[str]:
    """The hooks as facts of a user rule file."""
    out = [f"distrust({a},{b},{t})." for a, b, t in sorted(distrust)]
    out += [f"saw({a},{e},{t})." for a, e, t in sorted(perception.saw, key=str)]
    out += [f"blind({a},{e},{t})." for a, e, t in sorted(perception.blind, key=str)]
    return out + (["perception_given."] if perception.given else [])


def _engine(sc: Scenario, texts: list[str], facts: list[str]) -> tuple[list, list]:
    """The engine's answers and failures, with ``facts`` as a user rule file."""
    with tempfile.TemporaryDirectory() as tmp:
        rules = []
        if facts:
            path = Path(tmp) / "hooks.lp"
            path.write_text("\n".join(facts) + "\n", encoding="utf-8")
            rules.append(path)
        kb = KB.from_scenario(sc, rules)
        return kb.ask_many(texts, explain=False), kb.failures


def compare(sc: Scenario, seed: int = 0, full: bool = False, distrust: Distrust = frozenset(),
            perception: Perception | None = None) -> tuple[list[Mismatch], int]:
    """Ask the engine every query of :func:`expected_answers`; return the disagreements and
    the number of queries compared."""
    perception = perception or Perception()
    m = track(sc, lambda listener, speaker, t: (listener, speaker, t) in distrust, perception)
    expected = expected_answers(sc, m, seed, full)
    texts = list(expected)
    got, failures = _engine(sc, texts, hook_facts(distrust, perception))
    engine = {q: _as_set(a) for q, a in zip(texts, got, strict=True)}
    bad = [Mismatch(q, _listed(expected[q]), _listed(engine[q])) for q in texts
           if engine[q] != expected[q]]
    failed_oracle = sorted((str(e), t) for e, t, _ in m.failed())
    failed_engine = sorted({(e, t) for e, t, _ in failures})  # one line per reason
    if failed_oracle != failed_engine:
        bad.append(Mismatch("failed(E, T)", [{"E": e, "T": str(t)} for e, t in failed_oracle],
                            [{"E": e, "T": str(t)} for e, t in failed_engine]))
    if perception == Perception():  # the invariants are about co-presence witnessing
        bad += _engine_invariants(sc, m, engine, plan(sc, seed, full).low)
    return bad, len(texts) + 1


def _engine_invariants(sc: Scenario, m: OracleModel, engine: dict[str, Answers],
                       times: tuple[int, ...]) -> list[Mismatch]:
    """The two invariants of issue 2, checked on the engine's answers alone (witnessing by
    co-presence is taken from the oracle's judged steps)."""
    def beliefs(c: tuple[str, ...], t: int) -> dict[str, Answers]:
        tag = frozenset(zip(CHAIN_VARS, c, strict=False))
        return {n: frozenset(r - tag for r in engine[f"{_nest(CHAIN_VARS[:len(c)], _fl(n))} @ {t}"]
                             if tag <= r) for n in FLUENT_QUERIES}

    def real(t: int) -> dict[str, Answers]:
        return {n: engine[f"{_fl(n)} @ {t}"] for n in FLUENT_QUERIES}

    bad: list[Mismatch] = []
    for c in all_chains(sc.agents, 1) + all_chains(sc.agents, 2):
        for t in times:
            if t + 1 in times and not any(set(c) & j.witnesses for j in m.step(t)) and (
                    beliefs(c, t) != beliefs(c, t + 1)):
                bad.append(Mismatch(f"invariant: {c} unchanged over unwitnessed step {t}", [], []))
    for a in sc.agents:
        for t in times:
            if not witnessed_everything(m, a, t):
                break
            b, r = beliefs((a,), t), real(t)
            if any(not b[n] <= r[n] for n in b) or not r["val"] <= b["val"]:
                bad.append(Mismatch(f"invariant: {a} witnessed all before {t}, believes reality",
                                    [], []))
    return bad


def report(sc: Scenario, bad: list[Mismatch], facts: Iterable[str] = (), limit: int = 12) -> str:
    """A readable account of the disagreements of one story (YAML scenario + queries)."""
    rule_file = " ".join(facts)
    lines = [to_yaml(sc), f"# rule file: {rule_file}" if rule_file else "", f"{len(bad)} disagreement(s):"]
    for mm in bad[:limit]:
        lines.append(f"  {mm.query}\n    oracle: {mm.oracle}\n    engine: {mm.engine}")
    return "\n".join(lines)


#: Known, reported disagreements (notes/differential.md) that the CI property test skips
#: while they are open (name -> predicate on (story, perception)), each with a strict-xfail
#: reproduction. None is open: D1, D6, P2 and P3 were resolved, and their reproductions
#: below are now plain regression tests.
MASKS: dict = {}
N_EXAMPLES = int(os.environ.get("DIFF_EXAMPLES", "500"))


@settings(max_examples=N_EXAMPLES, derandomize=True, deadline=None, database=None,
          suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large,
                                 HealthCheck.filter_too_much])
@given(stories(), st.integers(0, 2**16))
def test_engine_agrees_with_oracle(sc: Scenario, seed: int) -> None:
    distrust, perception = random_distrust(sc, seed), random_perception(sc, seed)
    assume(not any(masked(sc, perception) for masked in MASKS.values()))
    bad, _ = compare(sc, seed, distrust=distrust, perception=perception)
    assert not bad, report(sc, bad, hook_facts(distrust, perception))


def _two_rooms(events: list[str]) -> Scenario:
    return Scenario("p", ("ann", "bob"), ("r1", "r2"), {"p1": PlaceSpec("r1"), "p2": PlaceSpec("r2")},
                    {"o1": ObjectSpec({"kind": "cup"})},
                    init=(term("in(ann,r1)"), term("in(bob,r1)"), term("at(o1,p1)")),
                    events=tuple(Event(t, term(e)) for t, e in enumerate(events)))


def test_p2_blind_to_an_implied_exit() -> None:
    sc = _two_rooms(["enter(ann,r2)"])
    hooks = Perception(blind=frozenset({("bob", term("exit(ann,r1)"), 0)}))
    bad, _ = compare(sc, full=True, perception=hooks)
    assert not bad, report(sc, bad, hook_facts(frozenset(), hooks))


def test_p3_saw_a_reveal_from_outside() -> None:
    sc = _two_rooms(["enter(bob,r2)", "reveal(p1)"])
    hooks = Perception(saw=frozenset({("bob", term("reveal(p1)"), 1)}))
    bad, _ = compare(sc, full=True, perception=hooks)
    assert not bad, report(sc, bad, hook_facts(frozenset(), hooks))


def test_d6_implied_exit_wins_over_a_claim_at_the_same_step() -> None:
    sc = Scenario("d6", ("ann", "bob", "cat"), ("r1", "r2"), {"p1": PlaceSpec("r1")}, {},
                  init=(term("in(ann,r1)"), term("in(bob,r1)"), term("in(cat,r1)")),
                  events=(Event(0, term("announce(bob,in(ann,r1))")),
                          Event(0, term("enter(ann,r2)"))))
    bad, _ = compare(sc, full=True)
    assert not bad, report(sc, bad)


def _d1_story() -> Scenario:
    return Scenario("d1", ("dan", "bob"), ("r1",), {"p1": PlaceSpec("r1")},
                    {"o4": ObjectSpec({"kind": "cup"}, {"content": "empty"})},
                    init=(term("in(dan,r1)"), term("in(bob,r1)"), term("at(o4,p1)")),
                    events=(Event(0, term("tell(dan,bob,val(o4,content,water))")),))


def test_d1_claimed_novel_value_is_believed() -> None:
    bad, _ = compare(_d1_story(), full=True)
    assert not bad, report(_d1_story(), bad)


def main(argv: list[str]) -> int:
    """Script mode: compare seeded stories, print every disagreeing story as markdown."""
    import argparse

    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--stories", type=int, default=500)
    ap.add_argument("--start", type=int, default=0)
    ap.add_argument("--full", action="store_true", help="every time point, order 3 too")
    ap.add_argument("--mask", action="append", default=[], choices=sorted(MASKS),
                    help="skip stories that trigger a known, reported disagreement")
    ns = ap.parse_args(argv)
    n_bad = n_queries = n_masked = 0
    for seed in range(ns.start, ns.start + ns.stories):
        sc = random_story(seed)
        if any(MASKS[k](sc, random_perception(sc, seed)) for k in ns.mask):
            n_masked += 1
            continue
        distrust, perception = random_distrust(sc, seed), random_perception(sc, seed)
        bad, n = compare(sc, seed, full=ns.full, distrust=distrust, perception=perception)
        n_queries += n
        if bad:
            n_bad += 1
            facts = hook_facts(distrust, perception)
            print(f"### seed {seed}\n```\n{report(sc, bad, facts)}\n```\n")
    print(f"{ns.stories - n_masked} stories compared ({n_masked} masked), {n_queries} queries, "
          f"{n_bad} stories with disagreements", file=sys.stderr)
    return 1 if n_bad else 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
