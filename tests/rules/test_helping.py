"""helping.lp: hand over the reached-for object, or the closest suitable one after a false belief."""

from tests.rules.conftest import ALL, models

MILK = """agent(h1). agent(h2). room(r). place(t1). place(t2). place(t3). in_room(t1,r). in_room(t2,r). in_room(t3,r).
pos(t1,0,0). pos(t2,100,0). pos(t3,300,0).
object(b0). object(b1). object(b2). attr(b0,kind,box). attr(b1,kind,box). attr(b2,kind,box).
init(val(b0,content,milk)). init(val(b1,content,milk)). init(val(b2,content,milk)).
init(at(b0,t3)). init(at(b1,t1)). init(at(b2,t2)). init(in(h1,r)). {H2}
horizon(4). happens(set(h1,b1,content,empty),0). happens(set(h1,b2,content,empty),1).
happens(enter(h2,r),2). happens(reach(h2,b1),3). need(c(h2,nil),4).
"""


def test_recipient_who_missed_the_emptying_gets_the_closest_full_box():
    got = models(ALL, MILK.replace("{H2}", ""), "#show should_give/3.")
    assert got == [["should_give(h2,b0,4)"]]


def test_recipient_who_watched_gets_what_they_reach_for():
    got = models(ALL, MILK.replace("{H2}", "init(in(h2,r))."), "#show should_give/3.")
    assert got == [["should_give(h2,b1,4)"]]
