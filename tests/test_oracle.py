"""Unit tests of the reference tracker (tests/oracle.py) on tiny hand-made stories.

Every expected value below was worked out by hand from docs/semantics.md (the comment
above each assertion says which rule gives it), never copied from the oracle's output.
"""

from __future__ import annotations

from collections.abc import Iterable

import pytest

from kb.model import Event, ObjectSpec, PlaceSpec, Scenario
from tests.oracle import normalize_chain, track, witnessed_everything
from tests.strategies import StoryConfig, random_story, term

CUP = {"colour": "red", "kind": "cup"}


def story(places: dict[str, tuple[str, bool] | PlaceSpec], objects: dict[str, dict[str, str]],
          init: Iterable[str], events: Iterable[str | tuple[int, str]], agents=("sally", "anne"),
          beliefs: Iterable[tuple[tuple[str, ...], str]] = (), state=None) -> Scenario:
    """A scenario from short strings; events without a step take the next one."""
    specs = {p: v if isinstance(v, PlaceSpec) else PlaceSpec(v[0], open=v[1])
             for p, v in places.items()}
    evs, step = [], 0
    for e in events:
        t, text = e if isinstance(e, tuple) else (step, e)
        evs.append(Event(t, term(text)))
        step = t + 1
    objs = {o: ObjectSpec(dict(a), dict((state or {}).get(o, {}))) for o, a in objects.items()}
    return Scenario("t", tuple(agents), tuple(sorted({s.room for s in specs.values()})), specs,
                    objs, init=tuple(term(f) for f in init),
                    beliefs=tuple((c, term(f)) for c, f in beliefs), events=tuple(evs))


def loc(model, chain, obj, t):
    """The believed location fluent of ``obj`` as a string ('' for no belief)."""
    f = model.believes(chain, ("loc", obj), t)
    return str(f) if f else ""


SALLY_ANNE = dict(
    places={"basket": ("room", False), "box": ("room", False)},
    objects={"marble": {"colour": "blue", "kind": "marble"}},
    init=["in(sally,room)", "in(anne,room)", "held(marble,sally)"],
)


def sally_anne(stay: bool = False) -> Scenario:
    leave = ["exit(sally,room)"] if not stay else ["reach(sally,marble)"]
    back = ["enter(sally,room)"] if not stay else ["reach(sally,marble)"]
    events = ["put(sally,marble,basket)", *leave, "move(anne,marble,box)", *back]
    return story(**SALLY_ANNE, events=events)


def test_classic_sally_anne() -> None:
    m = track(sally_anne())
    assert m.failed() == []
    assert m.holds(term("at(marble,box)"), 4)
    # Sally saw the put, not the move; closed places are not seen on entering.
    assert loc(m, ("sally",), "marble", 4) == "at(marble,basket)"
    assert loc(m, ("anne",), "marble", 4) == "at(marble,box)"
    assert m.false_belief("sally", "marble", 4)
    assert not m.false_belief("anne", "marble", 4)
    assert not m.false_belief("sally", "marble", 2)  # before the move her belief is true
    # Second order: each chain saw the put together; neither has Sally seeing the move.
    assert loc(m, ("anne", "sally"), "marble", 4) == "at(marble,basket)"
    assert loc(m, ("sally", "anne"), "marble", 4) == "at(marble,basket)"
    assert loc(m, ("sally", "anne", "sally", "anne"), "marble", 4) == "at(marble,basket)"
    # a witnessed exit: out(sally) for everyone who saw it; her re-entry sets in() again.
    assert m.believes(("anne",), term("out(sally)"), 2)
    assert m.holds(term("out(sally)"), 2)
    assert m.believes(("anne",), ("room", "sally"), 4) == term("in(sally,room)")
    assert m.believes(("sally",), term("in(anne,room)"), 2)  # inertia from the look-around at 0


def test_sally_anne_true_belief_control() -> None:
    m = track(sally_anne(stay=True))
    assert loc(m, ("sally",), "marble", 4) == "at(marble,box)"
    assert loc(m, ("anne", "sally"), "marble", 4) == "at(marble,box)"
    assert not m.false_belief("sally", "marble", 4)


def test_chain_notation() -> None:
    assert normalize_chain(["a", "a", "b", "b", "a"]) == ("a", "b", "a")
    m = track(sally_anne())
    assert m.beliefs(("sally", "sally"), 4) == m.beliefs(("sally",), 4)


def cups(events: list[str], n: int = 2, **kw) -> Scenario:
    return story(places={"t1": ("r1", True), "t2": ("r1", True), "bin": ("r1", False),
                         "hall": ("r2", True)},
                 objects={f"c{i}": CUP for i in range(1, n + 1)} | kw.pop("extra", {}),
                 init=kw.pop("init", ["in(sally,r1)", "in(anne,r1)", "at(c1,t1)", "at(c2,t2)"]),
                 events=events, **kw)


def test_lookalike_swap_keeps_false_belief() -> None:
    m = track(cups(["exit(sally,r1)", "swap(anne,c1,c2)", "enter(sally,r1)"]))
    assert m.holds(term("at(c1,t2)"), 3)
    # keep: at t1 she sees one red cup where she believes one (|S| >= |B|).
    assert loc(m, ("sally",), "c1", 3) == "at(c1,t1)"
    assert loc(m, ("sally",), "c2", 3) == "at(c2,t2)"
    assert m.false_belief("sally", "c1", 3)
    assert loc(m, ("anne",), "c1", 3) == "at(c1,t2)"  # she did the swap
    # [anne, sally]: sally missed the swap; the chain looks around too (sally entered and both
    # are in r1) and keeps c1 at t1 for the same reason.
    assert loc(m, ("anne", "sally"), "c1", 3) == "at(c1,t1)"


def test_different_looking_substitute_revises() -> None:
    noodle = {"colour": "red", "kind": "noodle"}
    s = story(places={"mw": ("kitchen", True)}, objects={"n1": noodle, "b1": {"colour": "blue", "kind": "cup"}},
              init=["in(sally,kitchen)", "in(anne,kitchen)", "at(n1,mw)", "held(b1,anne)"],
              events=["exit(sally,kitchen)", "take(anne,n1)", "put(anne,b1,mw)", "enter(sally,kitchen)"])
    m = track(s)
    assert loc(m, ("sally",), "b1", 0) == "held(b1,anne)"  # hands are seen at 0
    # at mw: no noodle where one is believed -> retract n1; a blue cup unaccounted for -> learn b1.
    # anne's hands: a noodle appears (learnable after n1's retraction) and b1 is gone.
    assert loc(m, ("sally",), "n1", 4) == "held(n1,anne)"
    assert loc(m, ("sally",), "b1", 4) == "at(b1,mw)"
    assert not m.false_belief("sally", "n1", 4)


def test_same_look_substitute_keeps_belief_about_the_wrong_object() -> None:
    # the paper's cup noodle, replaced by one that looks the same while sally is out
    noodle = {"colour": "red", "kind": "noodle"}
    s = story(places={"mw": ("kitchen", True), "cb": ("kitchen", False), "desk": ("office", True)},
              objects={"n1": noodle, "n2": noodle},
              init=["in(sally,kitchen)", "in(anne,kitchen)", "at(n1,mw)", "at(n2,cb)"],
              events=["exit(sally,kitchen)", "take(anne,n1)", "move(anne,n2,mw)",
                      "enter(anne,office)", "enter(sally,kitchen)"])
    m = track(s)
    # keep: a noodle is where she believes n1, so she takes n2 for n1: n2 is not learnt.
    assert loc(m, ("sally",), "n1", 5) == "at(n1,mw)"
    assert m.false_belief("sally", "n1", 5)
    assert m.believes(("sally",), ("loc", "n2"), 5) is None
    # anne is believed in the kitchen until the look-around shows her absent.
    assert m.believes(("sally",), term("in(anne,kitchen)"), 4)
    assert m.believes(("sally",), ("room", "anne"), 5) is None


def test_a_remaining_lookalike_keeps_both_beliefs() -> None:
    # sally saw c1 and c2 on t1; one of them (c1) goes to the closed bin while she is out.
    init = ["in(sally,r1)", "in(anne,r1)", "at(c1,t1)", "at(c2,t1)"]
    m = track(cups(["exit(sally,r1)", "move(anne,c1,bin)", "enter(sally,r1)"], init=init))
    assert loc(m, ("sally",), "c1", 0) == "at(c1,t1)"
    # A cup that looks like c1 stands on t1 (c2): the c1 belief is kept (semantics: keep).
    assert loc(m, ("sally",), "c1", 3) == "at(c1,t1)"
    assert loc(m, ("sally",), "c2", 3) == "at(c2,t1)"
    # control: both cups go to the bin, nothing red on t1: both beliefs are retracted.
    m2 = track(cups(["exit(sally,r1)", "move(anne,c1,bin)", "move(anne,c2,bin)", "enter(sally,r1)"],
                    init=init))
    assert m2.believes(("sally",), ("loc", "c1"), 4) is None
    assert m2.believes(("sally",), ("loc", "c2"), 4) is None


def test_unknown_lookalikes_are_taken_for_the_kept_object() -> None:
    init = ["in(sally,r1)", "in(anne,r1)", "at(c1,t1)", "at(c2,bin)", "at(c3,bin)"]
    ev = ["exit(sally,r1)", "move(anne,c1,bin)", "move(anne,c2,t1)", "move(anne,c3,t1)",
          "enter(sally,r1)"]
    m = track(cups(ev, n=3, init=init))
    # t1: c1 is kept by its look-alikes, so sally takes c2 and c3 for it: learn nothing.
    assert loc(m, ("sally",), "c1", 5) == "at(c1,t1)"
    assert m.believes(("sally",), ("loc", "c2"), 5) is None
    assert m.believes(("sally",), ("loc", "c3"), 5) is None
    # control: c2 comes out of the bin beside c1: c1 is confirmed, nothing is taken for
    # a missing look-alike, so c2 is learnt.
    m2 = track(cups([ev[0], "move(anne,c2,t1)", "enter(sally,r1)"], n=3, init=init))
    assert loc(m2, ("sally",), "c2", 3) == "at(c2,t1)"
    assert loc(m2, ("sally",), "c1", 3) == "at(c1,t1)"


def test_learning_two_unknown_lookalikes_at_once() -> None:
    init = ["in(sally,r2)", "in(anne,r1)", "at(c1,t1)", "at(c2,t1)"]
    m = track(cups(["enter(sally,r1)"], init=init))
    assert m.believes(("sally",), ("loc", "c1"), 0) is None  # another room at 0
    # no beliefs about either: both are learnt.
    assert loc(m, ("sally",), "c1", 1) == "at(c1,t1)"
    assert loc(m, ("sally",), "c2", 1) == "at(c2,t1)"
    assert m.believes(("sally",), term("in(anne,r1)"), 1)
    # [anne, sally]: sally entered and both are in r1 at 1, so the chain looks around too.
    assert loc(m, ("anne", "sally"), "c1", 1) == "at(c1,t1)"
    assert m.believes(("anne",), ("loc", "c1"), 1) == term("at(c1,t1)")  # seen at 0


def test_enter_from_another_room_implies_exit() -> None:
    s = cups(["enter(sally,r2)"], agents=("sally", "anne", "bob"),
             init=["in(sally,r1)", "in(anne,r1)", "in(bob,r2)", "at(c1,t1)"])
    m = track(s)
    assert m.holds(term("in(sally,r2)"), 1)
    assert [str(j.term) for j in m.step(0)] == ["exit(sally,r1)", "enter(sally,r2)"]
    assert m.believes(("anne",), ("room", "sally"), 1) is None  # saw the implied exit only
    assert m.believes(("bob",), term("in(sally,r2)"), 1)  # saw the enter
    assert m.believes(("sally",), term("in(sally,r2)"), 1)
    assert m.believes(("sally",), term("in(bob,r2)"), 1)  # look-around of r2
    assert m.believes(("sally",), term("in(anne,r1)"), 1)  # kept by inertia
    # [anne, sally]: both saw the exit, not the enter; no look-around (anne is not in r2).
    assert m.believes(("anne", "sally"), term("in(sally,r1)"), 0)
    assert m.believes(("anne", "sally"), ("room", "sally"), 1) is None
    # [bob, sally]: both saw the enter, and both are in r2 at 1: look-around.
    assert m.believes(("bob", "sally"), term("in(sally,r2)"), 1)
    assert m.believes(("bob", "sally"), term("in(bob,r2)"), 1)
    assert m.believes(("bob", "sally"), ("loc", "c1"), 1) is None


def test_look_around_clears_absent_agents() -> None:
    s = cups(["exit(sally,r1)", "exit(anne,r1)", "enter(sally,r1)"])
    m = track(s)
    assert m.believes(("sally",), term("in(anne,r1)"), 2)  # she was gone when anne left
    assert m.believes(("sally",), ("room", "anne"), 3) is None


def test_peek_is_private() -> None:
    events = ["put(sally,marble,basket)", "exit(sally,room)", "move(anne,marble,box)",
              "enter(sally,room)", "peek(sally,basket)", "peek(sally,box)"]
    m = track(story(**SALLY_ANNE, events=events))
    assert loc(m, ("sally",), "marble", 5) == ""  # basket seen empty -> retract
    assert loc(m, ("sally",), "marble", 6) == "at(marble,box)"  # no belief left -> learn
    assert loc(m, ("anne", "sally"), "marble", 6) == "at(marble,basket)"
    # peeking the box first would not help: the marble is still believed in the basket
    m2 = track(story(**SALLY_ANNE, events=[*events[:4], "peek(sally,box)"]))
    assert loc(m2, ("sally",), "marble", 5) == "at(marble,basket)"


def test_reveal_shows_a_closed_place_to_everyone_in_its_room() -> None:
    events = ["put(sally,marble,basket)", "exit(sally,room)", "move(anne,marble,box)",
              "enter(sally,room)", "reveal(box)"]
    m = track(story(**SALLY_ANNE, events=events))
    # box: B = {}, S = {marble}, but sally still believes the marble in the basket: cand = {}.
    assert loc(m, ("sally",), "marble", 5) == "at(marble,basket)"
    m2 = track(story(**SALLY_ANNE, events=[*events[:4], "reveal(basket)"]))
    assert loc(m2, ("sally",), "marble", 5) == ""
    assert loc(m2, ("anne", "sally"), "marble", 5) == ""  # the chain observed it together


BASE = ["put(sally,marble,basket)", "exit(sally,room)", "move(anne,marble,box)"]
THREE = dict(SALLY_ANNE, init=[*SALLY_ANNE["init"], "in(bob,room)"])


def test_private_tell() -> None:
    m = track(story(**THREE, agents=("sally", "anne", "bob"),
                    events=[*BASE, "tell(anne,sally,at(marble,box))"]))
    assert loc(m, ("sally",), "marble", 4) == "at(marble,box)"
    assert loc(m, ("anne", "sally"), "marble", 4) == "at(marble,box)"
    # the last agent must be the listener: anne's own chain about herself is unchanged
    assert loc(m, ("sally", "anne"), "marble", 4) == "at(marble,basket)"
    # bob did not witness the private tell
    assert loc(m, ("bob", "sally"), "marble", 4) == "at(marble,basket)"
    assert loc(m, ("bob",), "marble", 4) == "at(marble,box)"  # he saw the move


def test_tell_needs_no_copresence_and_may_be_false() -> None:
    m = track(story(**SALLY_ANNE, agents=("sally", "anne", "bob"),
                    events=[*BASE, "tell(bob,anne,at(marble,basket))"]))
    # bob is in no room, so he never saw the marble; anne believes his lie.
    assert loc(m, ("anne",), "marble", 4) == "at(marble,basket)"
    assert m.false_belief("anne", "marble", 4)
    assert loc(m, ("bob", "anne"), "marble", 4) == "at(marble,basket)"
    assert loc(m, ("anne", "bob"), "marble", 4) == ""
    assert loc(m, ("bob",), "marble", 4) == ""


def announce_story() -> Scenario:
    return story(**THREE, agents=("sally", "anne", "bob"),
                 events=[*BASE, "enter(sally,room)", "announce(anne,at(marble,box))"])


def test_public_announce() -> None:
    m = track(announce_story())
    assert loc(m, ("sally",), "marble", 4) == "at(marble,basket)"
    assert loc(m, ("sally",), "marble", 5) == "at(marble,box)"
    assert loc(m, ("bob", "sally"), "marble", 5) == "at(marble,box)"
    assert loc(m, ("sally", "bob"), "marble", 5) == "at(marble,box)"
    assert loc(m, ("sally", "anne"), "marble", 5) == "at(marble,basket)"  # speaker unchanged


def test_distrust_hook() -> None:
    m = track(announce_story(), distrust=lambda listener, speaker, t: listener == "sally")
    assert loc(m, ("sally",), "marble", 5) == "at(marble,basket)"
    assert loc(m, ("bob", "sally"), "marble", 5) == "at(marble,basket)"
    assert loc(m, ("sally", "bob"), "marble", 5) == "at(marble,box)"


def test_announce_fails_outside_every_room() -> None:
    m = track(story(**SALLY_ANNE, events=[*BASE[:2], "announce(sally,at(marble,box))"]))
    assert [(str(e), t) for e, t, _ in m.failed()] == [("announce(sally,at(marble,box))", 2)]
    assert loc(m, ("anne",), "marble", 3) == "at(marble,basket)"


def test_witnessed_effect_wins_over_a_claim_at_the_same_step() -> None:
    lie = "tell(bob,sally,held(marble,bob))"
    inside = story(**THREE, agents=("sally", "anne", "bob"),
                   events=["put(sally,marble,basket)", (1, "move(anne,marble,box)"), (1, lie)])
    assert loc(track(inside), ("sally",), "marble", 2) == "at(marble,box)"
    outside = story(**THREE, agents=("sally", "anne", "bob"),
                    events=["put(sally,marble,basket)", "exit(sally,room)",
                            (2, "move(anne,marble,box)"), (2, lie)])
    assert loc(track(outside), ("sally",), "marble", 3) == "held(marble,bob)"


def test_failed_events_change_nothing() -> None:
    events = ["put(sally,marble,basket)", "exit(sally,room)", "take(sally,marble)",
              "enter(anne,room)", "move(anne,marble,box)"]
    m = track(story(**SALLY_ANNE, events=events))
    assert [(str(e), t) for e, t, _ in m.failed()] == [("take(sally,marble)", 2), ("enter(anne,room)", 3)]
    assert m.state(4) == m.state(2)
    for chain in (("anne",), ("sally",), ("anne", "sally")):
        assert m.beliefs(chain, 4) == m.beliefs(chain, 2)
    assert loc(m, ("anne",), "marble", 5) == "at(marble,box)"


def test_unexpected_contents_initial_belief() -> None:
    s = story(places={"table": ("room", True)}, objects={"tube": {"kind": "tube"}},
              init=["in(sally,room)", "in(anne,room)", "at(tube,table)"],
              state={"tube": {"content": "pencils"}}, events=["peek(sally,tube)"],
              beliefs=[(("sally",), "val(tube,content,smarties)")])
    m = track(s)
    assert m.believes(("sally",), term("val(tube,content,smarties)"), 0)
    assert m.believes(("anne",), term("val(tube,content,pencils)"), 0)  # common knowledge
    assert m.believes(("anne", "sally"), term("val(tube,content,pencils)"), 0)  # not [sally]'s
    assert m.false_belief("sally", "tube", 0)
    assert m.believes(("sally",), term("val(tube,content,pencils)"), 1)  # the peek
    assert not m.false_belief("sally", "tube", 1)


def milk(events: list[str], with_pos: bool = True) -> Scenario:
    box = {"kind": "box", "colour": "white"}
    places = {p: PlaceSpec("kitchen", open=True, pos=xy if with_pos else None)
              for p, xy in (("table", (0, 0)), ("shelf", (5, 0)), ("counter", (1, 1)))}
    places["fridge"] = PlaceSpec("cellar", open=False)
    return story(places=places, objects={"m1": box, "m2": box, "m3": box, "m4": box},
                 init=["in(sally,kitchen)", "in(anne,kitchen)", "at(m1,table)", "at(m2,shelf)",
                       "at(m3,counter)", "at(m4,fridge)"],
                 state={m: {"content": "milk"} for m in ("m1", "m2", "m3", "m4")}, events=events)


def test_helping_the_milk_box() -> None:
    away = ["exit(sally,kitchen)", "set(anne,m1,content,empty)", "enter(sally,kitchen)",
            "reach(sally,m1)"]
    m = track(milk(away))
    assert m.should_give("sally", 2) is None  # no reach yet
    # she wants milk; m2 (distance 25) and m3 (2) and m4 (no pos) have it: m3 is closest.
    assert m.should_give("sally", 3) == "m3"
    assert m.should_give("sally", 4) == "m3"
    # without positions: same room (1) for m2 and m3, another room (2) for m4; m2 by name.
    assert track(milk(away, with_pos=False)).should_give("sally", 4) == "m2"
    watching = ["set(anne,m1,content,empty)", "reach(sally,m1)"]
    assert track(milk(watching)).should_give("sally", 2) == "m1"  # she wants it empty


def test_helping_a_lookalike_taken_for_another() -> None:
    s = cups(["exit(sally,r1)", "swap(anne,c1,c2)", "enter(sally,r1)", "reach(sally,c2)"],
             state={"c1": {"content": "milk"}, "c2": {"content": "water"}})
    m = track(s)
    # c2 is really at t1, where she believes c1: she takes c2 for c1 and wants milk, which
    # only c1 (now at t2) has.
    assert m.should_give("sally", 4) == "c1"
    assert m.should_give("anne", 4) is None


def test_a_failed_reach_does_not_ask_for_help() -> None:
    s = cups(["exit(sally,r1)", "reach(sally,c1)"])
    m = track(s)
    assert [str(e) for e, _, _ in m.failed()] == ["reach(sally,c1)"]
    assert m.should_give("sally", 2) is None


@pytest.mark.parametrize("seed", range(0, 400, 40))
def test_invariant_witness_of_everything_believes_reality(seed: int) -> None:
    checked = 0
    for s in range(seed, seed + 40):
        sc = random_story(s, StoryConfig(max_rooms=2))
        m = track(sc)
        for a in sc.agents:
            for t in range(sc.horizon + 1):
                if not witnessed_everything(m, a, t):
                    break
                checked += 1
                b, real = m.beliefs((a,), t), m.state(t)
                assert all(real.get(k) == f for k, f in b.items()), (s, a, t)
                assert all(b.get(k) == f for k, f in real.items() if k[0] == "val"), (s, a, t)
                assert {k for k in m.beliefs((a,), 0) if k[0] == "loc"} <= set(b), (s, a, t)
    assert checked > 40


@pytest.mark.parametrize("seed", range(0, 400, 40))
def test_invariant_unwitnessed_steps_change_no_belief(seed: int) -> None:
    checked = 0
    for s in range(seed, seed + 40):
        sc = random_story(s)
        m = track(sc)
        chains = [(a,) for a in sc.agents] + [(a, b) for a in sc.agents for b in sc.agents if a != b]
        chains += [(*c, x) for c in chains if len(c) == 2 for x in sc.agents if x != c[-1]]
        for c in chains:
            for t in range(sc.horizon):
                if not any(set(c) & j.witnesses for j in m.step(t)):
                    checked += 1
                    assert m.beliefs(c, t + 1) == m.beliefs(c, t), (s, c, t)
    assert checked > 20


def test_initial_beliefs_then_look_around_at_zero() -> None:
    init = ["in(sally,r1)", "in(anne,r1)", "at(c1,t1)"]
    wrong_open = [(("sally",), "at(c1,t2)")]
    m = track(cups([], n=1, init=init, beliefs=wrong_open))
    # t2 (open) is seen empty: retract; then c1, unaccounted for on t1, is learned.
    assert loc(m, ("sally",), "c1", 0) == "at(c1,t1)"
    m2 = track(cups([], n=1, init=init, beliefs=[(("sally",), "at(c1,bin)")]))
    # the bin is closed: B = {} at t1, S = {c1}, but c1 is believed elsewhere: kept.
    assert loc(m2, ("sally",), "c1", 0) == "at(c1,bin)"
    assert m2.false_belief("sally", "c1", 0)
    assert loc(m2, ("anne",), "c1", 0) == "at(c1,t1)"


def test_agents_without_a_room_are_out() -> None:
    m = track(cups(["enter(bob,r2)"], agents=("sally", "anne", "bob")))
    assert m.holds(term("out(bob)"), 0)
    assert m.holds(term("in(bob,r2)"), 1)
    assert m.believes(("sally",), ("room", "bob"), 0) is None  # nobody sees who is nowhere
    assert m.believes(("bob",), term("in(bob,r2)"), 1)


def test_taking_for_a_kept_lookalike_is_per_site_and_per_look() -> None:
    # sally saw c1 on t1; c2, c3 (red cups like c1) and b1 (blue) were in the closed bin.
    blue = {"b1": {"colour": "blue", "kind": "cup"}}
    init = ["in(sally,r1)", "in(anne,r1)", "at(c1,t1)", "at(c2,bin)", "at(c3,bin)", "at(b1,bin)"]
    ev = ["exit(sally,r1)", "move(anne,c1,bin)", "move(anne,c2,t1)", "move(anne,b1,t1)",
          "move(anne,c3,t2)", "enter(sally,r1)"]
    m = track(cups(ev, n=3, init=init, extra=blue))
    # t1: c1 kept (c2 looks like it); c2 is taken for c1 (not learnt); b1 looks different: learnt.
    assert loc(m, ("sally",), "c1", 6) == "at(c1,t1)"
    assert m.believes(("sally",), ("loc", "c2"), 6) is None
    assert loc(m, ("sally",), "b1", 6) == "at(b1,t1)"
    # t2: nothing is kept there, so c3 is learnt although it looks like c1.
    assert loc(m, ("sally",), "c3", 6) == "at(c3,t2)"


def test_perception_hooks_blind_and_saw() -> None:
    from tests.oracle import Perception

    move = term("move(anne,marble,box)")
    s = story(**SALLY_ANNE, events=["put(sally,marble,basket)", "reach(sally,marble)",
                                    "move(anne,marble,box)"])
    blind = track(s, perception=Perception(blind=frozenset({("sally", move, 2)})))
    assert loc(blind, ("sally",), "marble", 3) == "at(marble,basket)"  # in the room, not seeing
    assert loc(blind, ("anne", "sally"), "marble", 3) == "at(marble,basket)"
    assert loc(blind, ("anne",), "marble", 3) == "at(marble,box)"
    out = story(**SALLY_ANNE, events=["put(sally,marble,basket)", "exit(sally,room)",
                                      "move(anne,marble,box)"])
    window = track(out, perception=Perception(saw=frozenset({("sally", move, 2)})))
    assert loc(window, ("sally",), "marble", 3) == "at(marble,box)"  # seen from outside
    assert loc(window, ("anne", "sally"), "marble", 3) == "at(marble,box)"
    # perception_given: only saw/3 counts, the actor included: nobody saw anything but the move
    given = track(s, perception=Perception(saw=frozenset({("anne", move, 2)}), given=True))
    assert loc(given, ("anne",), "marble", 3) == "at(marble,box)"
    assert loc(given, ("sally",), "marble", 3) == "held(marble,sally)"  # her own put unseen


def test_blind_wins_over_saw_and_reveals_reach_their_witnesses() -> None:
    from tests.oracle import Perception

    move = term("move(anne,marble,box)")
    s = story(**SALLY_ANNE, events=["put(sally,marble,basket)", "reach(sally,marble)",
                                    "move(anne,marble,box)"])
    both = Perception(saw=frozenset({("sally", move, 2)}), blind=frozenset({("sally", move, 2)}))
    assert loc(track(s, perception=both), ("sally",), "marble", 3) == "at(marble,basket)"
    # a reveal is observed by its witnesses: sally, outside, saw the basket shown empty
    out = story(**SALLY_ANNE, events=["put(sally,marble,basket)", "exit(sally,room)",
                                      "move(anne,marble,box)", "reveal(basket)"])
    shown = Perception(saw=frozenset({("sally", term("reveal(basket)"), 3)}))
    m = track(out, perception=shown)
    assert loc(m, ("sally",), "marble", 4) == ""  # retracted: nothing like it in the basket
    assert loc(m, ("anne", "sally"), "marble", 4) == ""
    assert loc(track(out), ("sally",), "marble", 4) == "at(marble,basket)"  # default: not seen
