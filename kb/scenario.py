"""Read scenario YAML files (docs/scenarios.md) into :class:`~kb.model.Scenario`, checking every field.

Errors name the file, the line and the field path, what was found and what was expected.
"""

from __future__ import annotations

import re
from pathlib import Path
from typing import Any

import clingo
import yaml

from kb.errors import ScenarioError, did_you_mean
from kb.facts import symbol_to_term
from kb.model import (
    DEFAULT_APPEARANCE_KEYS,
    EVENT_ARITY,
    FLUENT_ARITY,
    Event,
    ObjectSpec,
    PlaceSpec,
    Scenario,
    ScenarioQuery,
    Term,
)

__all__ = ["fluent_key", "load_scenario", "parse_term", "validate"]

NAME = re.compile(r"[a-z][A-Za-z0-9_]*\Z")
#: Sort of each argument of each event and fluent ('fluent' = a nested fluent term).
ARG_SORTS: dict[str, tuple[str, ...]] = {
    "enter": ("agent", "room"), "exit": ("agent", "room"), "take": ("agent", "object"),
    "put": ("agent", "object", "place"), "move": ("agent", "object", "place"),
    "swap": ("agent", "object", "object"), "set": ("agent", "object", "key", "value"),
    "peek": ("agent", "site"), "reach": ("agent", "object"), "tell": ("agent", "agent", "fluent"),
    "announce": ("agent", "fluent"), "reveal": ("place",),
    "at": ("object", "place"), "held": ("object", "agent"), "in": ("agent", "room"),
    "out": ("agent",), "val": ("object", "key", "value"),
}


class _Ctx:
    """Where we are in the file, for messages."""

    def __init__(self, path: str) -> None:
        self.path = path
        self.initial_line = 0

    def fail(self, node: yaml.Node | None, field: str, what: str) -> ScenarioError:
        line = f":{node.start_mark.line + 1}" if node is not None else ""
        return ScenarioError(f"{self.path}{line}: {field}: {what}")


def _plain(node: yaml.Node) -> Any:
    return yaml.safe_load(yaml.serialize(node)) if node is not None else None


def _mapping(ctx: _Ctx, node: yaml.Node | None, field: str) -> dict[str, yaml.Node]:
    if node is None:
        return {}
    if not isinstance(node, yaml.MappingNode):
        raise ctx.fail(node, field, f"expected a mapping, found {_kind(node)}")
    out: dict[str, yaml.Node] = {}
    for key, value in node.value:
        out[str(key.value)] = value
    return out


def _sequence(ctx: _Ctx, node: yaml.Node | None, field: str) -> list[yaml.Node]:
    if node is None:
        return []
    if not isinstance(node, yaml.SequenceNode):
        raise ctx.fail(node, field, f"expected a list, found {_kind(node)}")
    return list(node.value)


def _kind(node: yaml.Node) -> str:
    if isinstance(node, yaml.MappingNode):
        return "a mapping"
    if isinstance(node, yaml.SequenceNode):
        return "a list"
    return f"'{node.value}'"


def _name(ctx: _Ctx, node: yaml.Node, field: str) -> str:
    value = str(node.value) if isinstance(node, yaml.ScalarNode) else ""
    if not NAME.match(value):
        raise ctx.fail(node, field, f"expected a lower-case name such as 'basket', found {_kind(node)}")
    return value


def parse_term(text: str) -> Term:
    """Parse a ground term such as ``put(sally, marble, basket)`` into a :class:`Term`."""
    term = symbol_to_term(clingo.parse_term(text, logger=_quiet))
    if not isinstance(term, Term):
        raise ScenarioError(f"expected a term such as at(marble, basket), found '{text}'")
    return term


def _quiet(_code: clingo.MessageCode, _msg: str) -> None:
    pass


def _term(ctx: _Ctx, node: yaml.Node, field: str) -> Term:
    text = str(node.value) if isinstance(node, yaml.ScalarNode) else ""
    try:
        term = symbol_to_term(clingo.parse_term(text, logger=_quiet)) if text else None
    except RuntimeError:
        term = None
    if not isinstance(term, Term):
        raise ctx.fail(node, field, f"expected a term such as put(sally, marble, basket), found {_kind(node)}")
    return term


def load_scenario(path: str | Path) -> Scenario:
    """Read and check a scenario file; raise :class:`ScenarioError` naming file and line."""
    path = Path(path)
    ctx = _Ctx(str(path))
    try:
        root = yaml.compose(path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise ScenarioError(f"{path}: no such scenario file") from None
    except (OSError, UnicodeDecodeError) as err:
        raise ScenarioError(f"{path}: cannot read scenario file ({err})") from err
    except yaml.YAMLError as err:
        mark = getattr(err, "problem_mark", None)
        line = f":{mark.line + 1}" if mark is not None else ""
        problem = getattr(err, "problem", None) or str(err)
        raise ScenarioError(f"{path}{line}: malformed YAML: {problem}") from None
    top = _mapping(ctx, root, "scenario")
    known = {"name", "description", "agents", "rooms", "places", "objects", "appearance",
             "initial", "beliefs", "events", "rules", "queries", "expect_failures"}
    for key, node in top.items():
        if key not in known:
            raise ctx.fail(node, key, f"unknown field; expected one of {', '.join(sorted(known))}")
    scenario = _build(ctx, path, top)
    validate(scenario)
    return scenario


def _build(ctx: _Ctx, path: Path, top: dict[str, yaml.Node]) -> Scenario:
    agents = tuple(_name(ctx, n, f"agents[{i}]") for i, n in enumerate(_sequence(ctx, top.get("agents"), "agents")))
    rooms = [_name(ctx, n, f"rooms[{i}]") for i, n in enumerate(_sequence(ctx, top.get("rooms"), "rooms"))]
    places: dict[str, PlaceSpec] = {}
    for name, node in _mapping(ctx, top.get("places"), "places").items():
        places[name] = _place(ctx, name, node)
        if places[name].room not in rooms:
            rooms.append(places[name].room)
    appearance = DEFAULT_APPEARANCE_KEYS
    if "appearance" in top:
        appearance = tuple(_name(ctx, n, "appearance") for n in _sequence(ctx, top["appearance"], "appearance"))
    objects: dict[str, ObjectSpec] = {}
    for name, node in _mapping(ctx, top.get("objects"), "objects").items():
        attrs = {k: _name(ctx, v, f"objects.{name}.{k}") for k, v in _mapping(ctx, node, f"objects.{name}").items()}
        objects[name] = ObjectSpec(appearance={k: v for k, v in attrs.items() if k in appearance},
                                   state={k: v for k, v in attrs.items() if k not in appearance})
    init = _initial(ctx, _mapping(ctx, top.get("initial"), "initial"))
    beliefs = tuple(_belief(ctx, i, n) for i, n in enumerate(_sequence(ctx, top.get("beliefs"), "beliefs")))
    events = _events(ctx, _sequence(ctx, top.get("events"), "events"))
    rules = tuple(str((path.parent / str(n.value)).resolve()) for n in _sequence(ctx, top.get("rules"), "rules"))
    queries = tuple(_query(ctx, i, n) for i, n in enumerate(_sequence(ctx, top.get("queries"), "queries")))
    if "initial" in top:
        ctx.initial_line = top["initial"].start_mark.line + 1
    name_node = top.get("name")
    return Scenario(
        name=str(name_node.value) if name_node is not None else path.stem, agents=agents,
        rooms=tuple(rooms), places=places, objects=objects, init=init, beliefs=beliefs,
        events=events, queries=queries, rule_files=rules, appearance_keys=appearance,
        source=str(path), expect_failures=_failures(ctx, top.get("expect_failures")))


def _place(ctx: _Ctx, name: str, node: yaml.Node) -> PlaceSpec:
    if isinstance(node, yaml.ScalarNode):
        return PlaceSpec(room=_name(ctx, node, f"places.{name}"))
    fields = _mapping(ctx, node, f"places.{name}")
    if "room" not in fields:
        raise ctx.fail(node, f"places.{name}", "missing 'room'; e.g. {room: kitchen, open: true}")
    for key, sub in fields.items():
        if key not in {"room", "open", "pos"}:
            raise ctx.fail(sub, f"places.{name}.{key}", "unknown field; expected room, open or pos")
    is_open = _plain(fields["open"]) if "open" in fields else False
    if not isinstance(is_open, bool):
        raise ctx.fail(fields["open"], f"places.{name}.open", "expected true or false")
    pos = _plain(fields["pos"]) if "pos" in fields else None
    if pos is not None and not (isinstance(pos, list) and len(pos) == 2 and all(isinstance(v, int) for v in pos)):
        raise ctx.fail(fields["pos"], f"places.{name}.pos", "expected two integers, e.g. [120, 40]")
    return PlaceSpec(room=_name(ctx, fields["room"], f"places.{name}.room"), open=is_open,
                     pos=tuple(pos) if pos else None)


def _initial(ctx: _Ctx, fields: dict[str, yaml.Node]) -> tuple[Term, ...]:
    out: list[Term] = []
    for kind, node in fields.items():
        if kind not in {"in", "at", "held"}:
            raise ctx.fail(node, f"initial.{kind}", "unknown field; expected in, at or held")
        for who, where in _mapping(ctx, node, f"initial.{kind}").items():
            out.append(Term(kind, (who, _name(ctx, where, f"initial.{kind}.{who}"))))
    return tuple(out)


def _belief(ctx: _Ctx, i: int, node: yaml.Node) -> tuple[tuple[str, ...], Term]:
    fields = _mapping(ctx, node, f"beliefs[{i}]")
    if "chain" not in fields or "believe" not in fields:
        raise ctx.fail(node, f"beliefs[{i}]", "expected {chain: [sally], believe: 'at(marble, basket)'}")
    chain = tuple(_name(ctx, n, f"beliefs[{i}].chain") for n in _sequence(ctx, fields["chain"], f"beliefs[{i}].chain"))
    return chain, _term(ctx, fields["believe"], f"beliefs[{i}].believe")


def _events(ctx: _Ctx, nodes: list[yaml.Node]) -> tuple[Event, ...]:
    out: list[Event] = []
    step = 0
    for i, node in enumerate(nodes):
        field = f"events[{i}]"
        where = f"{ctx.path}:{node.start_mark.line + 1}"
        if isinstance(node, yaml.MappingNode):
            fields = _mapping(ctx, node, field)
            if "event" not in fields:
                raise ctx.fail(node, field, "expected {t: 3, event: 'exit(sally, room)'}")
            if "t" in fields:
                t = _plain(fields["t"])
                if not isinstance(t, int) or t < 0:
                    raise ctx.fail(fields["t"], f"{field}.t", "expected a non-negative integer step")
                if out and t < out[-1].time:
                    raise ctx.fail(fields["t"], f"{field}.t", f"step {t} is before the previous event's step {out[-1].time}")
                step = t
            term = _term(ctx, fields["event"], field)
        else:
            term = _term(ctx, node, field)
        out.append(Event(time=step, term=term, where=f"{where}: {field}"))
        step += 1
    return tuple(out)


def _query(ctx: _Ctx, i: int, node: yaml.Node) -> ScenarioQuery:
    fields = _mapping(ctx, node, f"queries[{i}]")
    if "query" not in fields:
        raise ctx.fail(node, f"queries[{i}]", "missing 'query'")
    expect_node = fields.get("expect")
    expect: tuple[dict[str, str], ...] | None = None
    if expect_node is not None:
        value = _plain(expect_node)
        if value is True or value == "yes":
            expect = ({},)
        elif value is False or value == "no" or value == []:
            expect = ()
        elif isinstance(value, dict):
            expect = ({str(k): str(v) for k, v in value.items()},)
        elif isinstance(value, list) and all(isinstance(v, dict) for v in value):
            expect = tuple({str(k): str(v) for k, v in d.items()} for d in value)
        else:
            raise ctx.fail(expect_node, f"queries[{i}].expect",
                           "expected yes, no, a binding such as {P: basket}, or a list of bindings")
    return ScenarioQuery(text=str(fields["query"].value), expect=expect,
                         where=f"{ctx.path}:{node.start_mark.line + 1}")


def _failures(ctx: _Ctx, node: yaml.Node | None) -> tuple[str, ...] | None:
    if node is None:
        return None
    return tuple(str(_term(ctx, n, "expect_failures")) for n in _sequence(ctx, node, "expect_failures"))


def validate(scenario: Scenario) -> None:
    """Check names, sorts and arities of everything a scenario mentions.

    Used for every front end (YAML, stories, video); messages start with the event's
    ``where`` (``file:line: events[i]``) when it has one.
    """
    sorts: dict[str, set[str]] = {
        "agent": set(scenario.agents), "room": set(scenario.rooms),
        "place": set(scenario.places), "object": set(scenario.objects),
    }
    _unique_names(scenario, sorts)
    src = scenario.source or scenario.name
    for term in scenario.init:
        _check_term(term, sorts, scenario, f"{src}: initial")
    located = {t.args[0] for t in scenario.init if t.name in ("at", "held")}
    missing = sorted(set(scenario.objects) - located)
    if missing:
        raise ScenarioError(f"{src}: initial: no initial place for object(s) {', '.join(missing)}; "
                            "give each object an initial.at (place) or initial.held (agent)")
    seen_keys: dict[tuple[tuple[str, ...], str], Term] = {}
    for chain, term in scenario.beliefs:
        for agent in chain:
            if agent not in sorts["agent"]:
                raise ScenarioError(f"{src}: beliefs: {did_you_mean(agent, sorts['agent'], 'agent')}")
        _check_term(term, sorts, scenario, f"{src}: beliefs")
        key = (chain, fluent_key(term))
        if key in seen_keys:
            raise ScenarioError(f"{src}: beliefs: chain [{', '.join(chain)}] has two initial beliefs "
                                f"for {key[1]}: {seen_keys[key]} and {term}; give one")
        seen_keys[key] = term
    for event in scenario.events:
        where = event.where or f"{src}: step {event.time}"
        if event.term.name not in EVENT_ARITY:
            raise ScenarioError(f"{where}: unknown event '{event.term.name}'; known events: "
                                f"{', '.join(sorted(EVENT_ARITY))}")
        _check_term(event.term, sorts, scenario, where)


def fluent_key(term: Term) -> str:
    """The key of a fluent (docs/semantics.md): ``loc(O)``, ``room(A)`` or ``val(O,K)``.

    >>> fluent_key(Term("held", ("cup", "anne")))
    'loc(cup)'
    """
    if term.name in ("at", "held"):
        return f"loc({term.args[0]})"
    if term.name in ("in", "out"):
        return f"room({term.args[0]})"
    return f"val({term.args[0]},{term.args[1]})"


def _unique_names(scenario: Scenario, sorts: dict[str, set[str]]) -> None:
    seen: dict[str, str] = {}
    for sort, names in sorts.items():
        for name in sorted(names):
            if name in seen and seen[name] != sort:
                raise ScenarioError(f"{scenario.source or scenario.name}: '{name}' names both "
                                    f"a {seen[name]} and a {sort}; a name is one sort only")
            seen[name] = sort


def _check_term(term: Term, sorts: dict[str, set[str]], scenario: Scenario, where: str) -> None:
    expected = ARG_SORTS.get(term.name)
    if expected is None:
        raise ScenarioError(f"{where}: unknown fluent '{term.name}'; known fluents: {', '.join(sorted(FLUENT_ARITY))}")
    if len(term.args) != len(expected):
        raise ScenarioError(f"{where}: {term.name} takes {len(expected)} arguments "
                            f"({', '.join(expected)}), found {len(term.args)} in '{term}'")
    for arg, sort in zip(term.args, expected, strict=True):
        if sort == "fluent":
            if not isinstance(arg, Term) or arg.name not in FLUENT_ARITY:
                raise ScenarioError(f"{where}: expected a fluent such as at(marble, box) in '{term}', found '{arg}'")
            _check_term(arg, sorts, scenario, where)
        elif sort == "site":
            if arg not in sorts["place"] and arg not in sorts["object"]:
                raise ScenarioError(f"{where}: {did_you_mean(str(arg), sorts['place'] | sorts['object'], 'place or object')}")
        elif sort == "key":
            _check_key(term, arg, scenario, where)
        elif sort != "value" and (not isinstance(arg, str) or arg not in sorts[sort]):
            raise ScenarioError(f"{where}: {term.name}: {did_you_mean(str(arg), sorts[sort], sort)}")


def _check_key(term: Term, key: object, scenario: Scenario, where: str) -> None:
    if key in scenario.appearance_keys:
        mutable = sorted({k for o in scenario.objects.values() for k in o.state})
        raise ScenarioError(f"{where}: {term.name}: key '{key}' is an appearance attribute and cannot "
                            f"change; state keys: {', '.join(mutable) or '(none)'}")
    if not isinstance(key, str) or not NAME.match(key):
        raise ScenarioError(f"{where}: {term.name}: expected a state key such as content, found '{key}'")
