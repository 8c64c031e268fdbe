"""false_belief.lp: a believed fluent about the object that does not hold; ignorance is not one."""

from tests.rules.conftest import ALL, models
from tests.rules.test_belief import SALLY


def test_sally_has_a_false_belief_and_anne_does_not():
    got = models(ALL, SALLY, "#show false_belief/3. #show false_about/4.")
    assert got == [["false_about(sally,m,at(m,basket),5)", "false_belief(sally,m,5)"]]


def test_no_belief_is_not_a_false_belief():
    instance = """agent(a). room(r). place(p). in_room(p,r). object(o). init(at(o,p)). horizon(0).
    need(c(a,nil),0)."""
    assert models(ALL, instance, "#show false_belief/3.") == [[]]
