"""communication.lp: a listener (and whoever witnessed the claim) takes it in, unless distrusted."""

from tests.rules.conftest import BELIEF, models

BASE = """agent(a). agent(b). agent(c). room(r). place(p). place(q). in_room(p,r). in_room(q,r).
object(o). init(at(o,p)). init(in(a,r)). init(in(b,r)). horizon(1).
query_chain(c(a,c(b,nil))). query_chain(c(b,c(a,nil))).
need(c(a,nil),1). need(c(b,nil),1). need(c(c,nil),1). need(c(a,c(b,nil)),1). need(c(b,c(a,nil)),1).
"""
SHOW = "#show believes(C,at(o,P),1) : believes(C,at(o,P),1)."


def test_private_tell_changes_the_listener_and_the_speakers_model_of_them():
    got = models(BELIEF, BASE + "happens(tell(a,b,at(o,q)),0).", SHOW)
    assert got == [["believes(c(a,c(b,nil)),at(o,q),1)", "believes(c(b,nil),at(o,q),1)"]]


def test_public_announcement_reaches_every_listener_in_the_room():
    got = models(BELIEF, BASE + "happens(announce(a,at(o,q)),0).", SHOW)
    assert got == [["believes(c(a,c(b,nil)),at(o,q),1)", "believes(c(b,nil),at(o,q),1)"]]


def test_a_distrusted_speaker_changes_nothing():
    got = models(BELIEF, BASE + "happens(tell(a,b,at(o,q)),0). distrust(b,a,0).", SHOW)
    assert got == [[]]
