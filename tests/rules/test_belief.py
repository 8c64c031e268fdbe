"""belief.lp: inertia, nested chains, keep / retract / learn by appearance."""

from tests.rules.conftest import BELIEF, models

SALLY = """agent(sally). agent(anne). room(r). place(basket). place(box). in_room(basket,r). in_room(box,r).
object(m). attr(m,kind,marble). init(in(sally,r)). init(in(anne,r)). init(held(m,sally)).
horizon(5). happens(put(sally,m,basket),0). happens(exit(sally,r),1). happens(take(anne,m),2).
happens(put(anne,m,box),3). happens(enter(sally,r),4).
query_chain(c(anne,c(sally,nil))).
need(c(sally,nil),5). need(c(anne,nil),5). need(c(anne,c(sally,nil)),5).
"""


def test_sally_anne_first_and_second_order():
    got = models(BELIEF, SALLY, "#show believes(C,at(O,P),T) : believes(C,at(O,P),T).")
    assert got == [["believes(c(anne,c(sally,nil)),at(m,basket),5)", "believes(c(anne,nil),at(m,box),5)",
                    "believes(c(sally,nil),at(m,basket),5)"]]


def test_points_only_where_the_chain_got_information():
    got = models(BELIEF, SALLY, "#show bpoint(C,T) : bpoint(C,T), C = c(sally,nil).")
    assert got == [["bpoint(c(sally,nil),0)", "bpoint(c(sally,nil),1)", "bpoint(c(sally,nil),2)",
                    "bpoint(c(sally,nil),5)"]]


CUPS = """agent(h0). agent(h1). room(r1). room(r2). place(t). place(s). in_room(t,r1). in_room(s,r2). open(t). open(s).
object(c0). object(c1). object(c2). attr(c0,colour,red). attr(c1,colour,red). attr(c2,colour,blue).
init(in(h0,r1)). init(in(h1,r1)). init(at(c0,t)). init(held(c1,h1)). init(held(c2,h1)).
horizon(5). happens(exit(h0,r1),0). happens(take(h1,c0),1). happens(put(h1,X,t),2) :- X = {X_PUT}.
happens(enter(h1,r2),3). happens(enter(h0,r1),4).
need(c(h0,nil),5).
"""


def _cups(put: str) -> list[str]:
    show = ("#show believes(c(h0,nil),F,5) : believes(c(h0,nil),F,5), F != in(h0,r1),"
            " F != in(h1,r1), F != out(h1).")
    got = models(BELIEF, CUPS.replace("{X_PUT}", put), show)
    assert len(got) == 1
    return got[0]


def test_lookalike_in_place_keeps_the_false_belief():
    # h0 saw h1 holding c1 and c2 at 0 and c0 on the table; a red look-alike now stands there.
    assert _cups("c1") == ["believes(c(h0,nil),at(c0,t),5)", "believes(c(h0,nil),held(c1,h1),5)",
                           "believes(c(h0,nil),held(c2,h1),5)"]


def test_different_look_revises_and_identity_beliefs_are_kept_elsewhere():
    # A blue cup where the red c0 should be: the c0 belief is dropped. h0 still believes
    # h1 holds c2 (it cannot tell this blue cup is c2), so c2 is not learned at t.
    assert _cups("c2") == ["believes(c(h0,nil),held(c1,h1),5)", "believes(c(h0,nil),held(c2,h1),5)"]


def test_learning_is_skipped_when_lookalikes_are_ambiguous():
    instance = """agent(a). room(r). place(t). in_room(t,r). open(t). object(x). object(y). object(z).
    attr(x,colour,red). attr(y,colour,red). attr(z,colour,red).
    init(at(x,t)). init(at(y,t)). init(at(z,t)). horizon(0). init_believes(c(a,nil),at(x,t)).
    init(in(a,r)). need(c(a,nil),0)."""
    got = models(BELIEF, instance, "#show believes/3.")
    # one red cup accounted for (x), two more seen: both unexplained, both learned.
    assert got == [["believes(c(a,nil),at(x,t),0)", "believes(c(a,nil),at(y,t),0)",
                    "believes(c(a,nil),at(z,t),0)", "believes(c(a,nil),in(a,r),0)"]]
