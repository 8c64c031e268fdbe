"""perception.lp: witnessing by co-presence, look-alikes, look-around."""

from tests.rules.conftest import PERCEPTION, models

BASE = """agent(a). agent(b). agent(c). room(r1). room(r2). place(t). place(box). place(s).
in_room(t,r1). in_room(box,r1). in_room(s,r2). open(t).
object(c1). object(c2). object(c3). attr(c1,colour,red). attr(c2,colour,red). attr(c3,colour,blue).
init(in(a,r1)). init(in(b,r1)). init(in(c,r2)). init(at(c1,t)). init(at(c2,box)). init(at(c3,s)).
"""


def test_co_present_agents_witness_and_others_do_not():
    got = models(PERCEPTION, BASE + "horizon(1). happens(move(a,c1,box),0).", "#show witnesses/3.")
    assert got == [["witnesses(a,move(a,c1,box),0)", "witnesses(b,move(a,c1,box),0)"]]


def test_private_tell_is_witnessed_by_speaker_and_listener_only():
    got = models(PERCEPTION, BASE + "horizon(1). happens(tell(a,c,at(c1,box)),0).", "#show witnesses/3.")
    assert got == [["witnesses(a,tell(a,c,at(c1,box)),0)", "witnesses(c,tell(a,c,at(c1,box)),0)"]]


def test_look_classes_group_identical_appearance():
    got = models(PERCEPTION, BASE + "horizon(0).", "#show look/2.")
    assert got == [["look(c1,c1)", "look(c2,c1)", "look(c3,c3)"]]


def test_entering_looks_at_open_places_and_hands_not_closed_ones():
    instance = BASE + "horizon(1). happens(enter(c,r1),0). query_chain(c(c,c(a,nil)))."
    got = models(PERCEPTION, instance, "#show obs_site(C,X,1) : obs_site(C,X,1).")
    assert got == [["obs_site(c(c,c(a,nil)),a,1)", "obs_site(c(c,c(a,nil)),b,1)",
                    "obs_site(c(c,c(a,nil)),c,1)", "obs_site(c(c,c(a,nil)),t,1)",
                    "obs_site(c(c,nil),a,1)", "obs_site(c(c,nil),b,1)", "obs_site(c(c,nil),c,1)",
                    "obs_site(c(c,nil),t,1)"]]


def test_chains_alike_in_agents_last_agent_and_hooks_share_one_representative():
    # [a,b,a] and [b,a] have agents {a,b} and last agent a; [b,a,b] and [a,b] end with b.
    # [c,a] has an init_believes/2 fact of its own, so it does not share with [a,c,a].
    chains = ("query_chain(c(a,c(b,c(a,nil)))). query_chain(c(b,c(a,nil))). query_chain(c(a,c(b,nil))). "
              "query_chain(c(b,c(a,c(b,nil)))). query_chain(c(a,c(c,c(a,nil)))). "
              "init_believes(c(c,c(a,nil)),at(c1,t)).")
    got = models(PERCEPTION, BASE + "horizon(0). " + chains, "#show rep(C,R) : rep(C,R), C != R.")
    assert got == [["rep(c(b,c(a,c(b,nil))),c(a,c(b,nil)))", "rep(c(b,c(a,nil)),c(a,c(b,c(a,nil))))"]]
