"""world.lp: preconditions, effects, inertia."""

from tests.rules.conftest import WORLD, models

ROOM = """agent(a). agent(b). room(r1). room(r2). place(p). place(q). place(s).
in_room(p,r1). in_room(q,r1). in_room(s,r2). object(o). object(o2).
init(in(a,r1)). init(at(o,p)). init(at(o2,q)).
"""


def test_moves_and_inertia_give_one_model():
    instance = ROOM + "horizon(3). happens(take(a,o),0). happens(put(a,o,q),1). happens(exit(a,r1),2)."
    got = models(WORLD, instance, "#show holds/2.")
    assert len(got) == 1
    final = [x for x in got[0] if x.endswith(",3)")]
    assert final == ["holds(at(o,q),3)", "holds(at(o2,q),3)", "holds(out(a),3)", "holds(out(b),3)"]


def test_failed_precondition_is_reported_and_has_no_effect():
    instance = ROOM + "horizon(2). happens(put(a,o,q),0). happens(take(b,o),1)."
    got = models(WORLD, instance, "#show failed/3. #show holds(F,2) : holds(F,2).")
    assert got == [["failed(put(a,o,q),0,not_holding(o))", "failed(take(b,o),1,out_of_reach(o))",
                    "holds(at(o,p),2)", "holds(at(o2,q),2)", "holds(in(a,r1),2)", "holds(out(b),2)"]]


def test_swap_exchanges_places_and_entering_elsewhere_leaves_the_room():
    instance = ROOM + "horizon(2). happens(swap(a,o,o2),0). happens(enter(a,r2),1)."
    got = models(WORLD, instance, "#show holds(F,2) : holds(F,2).")
    assert got == [["holds(at(o,q),2)", "holds(at(o2,p),2)", "holds(in(a,r2),2)", "holds(out(b),2)"]]


def test_set_changes_a_value_and_keeps_one_value_per_key():
    instance = ROOM + "horizon(1). init(val(o,content,milk)). happens(set(a,o,content,empty),0)."
    got = models(WORLD, instance, "#show holds(val(O,K,V),T) : holds(val(O,K,V),T).")
    assert got == [["holds(val(o,content,empty),1)", "holds(val(o,content,milk),0)"]]
