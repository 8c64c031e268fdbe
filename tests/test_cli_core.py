"""The core commands as a user runs them: answers, explanations, and one clear error for bad input."""

from __future__ import annotations

from pathlib import Path

import pytest

DATA = Path(__file__).parent / "data"
SALLY = str(DATA / "sally_anne.yaml")


def test_query_prints_bindings(script_runner):
    result = script_runner.run(["beliefkb", "query", SALLY, "believes(sally, at(marble, P))"])
    assert result.returncode == 0
    assert result.stdout == "P = basket\n"


def test_explain_names_the_observation_and_what_was_missed(script_runner):
    result = script_runner.run(["beliefkb", "explain", SALLY, "believes(sally, at(marble, P))"])
    assert result.returncode == 0
    assert "sally saw put(sally,marble,basket) at step 0" in result.stdout
    assert "missed: take(anne,marble) at step 2" in result.stdout


def test_demo_runs_the_builtin_scenario(script_runner):
    result = script_runner.run(["beliefkb", "demo", "--text"])
    assert result.returncode == 0
    assert "believes(anne, believes(sally, at(marble, P)))" in result.stdout
    assert result.stdout.count("because:") == 4


def test_suite_reports_pass_and_fail_counts(script_runner, tmp_path):
    good = tmp_path / "good.yaml"
    good.write_text(Path(SALLY).read_text())
    bad = tmp_path / "bad.yaml"
    bad.write_text(Path(SALLY).read_text().replace("expect: [{P: box}]", "expect: [{P: basket}]"))
    result = script_runner.run(["beliefkb", "suite", str(tmp_path)])
    assert result.returncode == 1
    assert result.stdout.splitlines()[-1] == "1 passed, 1 failed"
    assert "expected: {P: basket}" in result.stdout
    assert "got:      {P: box}" in result.stdout


@pytest.mark.parametrize(("args", "message"), [
    (["query", "missing.yaml", "at(m,P)"], "missing.yaml: no such scenario file"),
    (["query", SALLY, "believes(sally, at(marble, P)"], "query column 30: expected ')' after"),
    (["query", SALLY, "believes(sallly, at(marble, P))"], "unknown agent 'sallly'; known agents: anne, sally (did you mean 'sally'?)"),
    (["query", SALLY, "at(marble, P) @ 99"], "time 99 is past the end of the scenario"),
])
def test_bad_input_exits_2_with_one_line(script_runner, args, message):
    result = script_runner.run(["beliefkb", *args])
    assert result.returncode == 2
    assert message in result.stderr
    assert "Traceback" not in result.stderr
    assert len(result.stderr.strip().splitlines()) == 1


def test_malformed_yaml_names_the_line(script_runner, tmp_path):
    path = tmp_path / "broken.yaml"
    path.write_text("agents: [sally\nplaces: {}\n")
    result = script_runner.run(["beliefkb", "query", str(path), "at(m,P)"])
    assert result.returncode == 2
    assert f"{path}:" in result.stderr
    assert "malformed YAML" in result.stderr


def test_unknown_place_in_an_event_names_file_line_and_field(script_runner, tmp_path):
    path = tmp_path / "shelf.yaml"
    path.write_text(Path(SALLY).read_text().replace("put(anne, marble, box)", "put(anne, marble, shelf)"))
    result = script_runner.run(["beliefkb", "query", str(path), "at(marble,P)"])
    assert result.returncode == 2
    assert "events[3]: put: unknown place 'shelf'; known places: basket, box" in result.stderr
    assert f"{path}:16" in result.stderr  # the line of events[3]


def test_rule_syntax_error_is_file_and_line(script_runner, tmp_path):
    rules = tmp_path / "extra.lp"
    rules.write_text("% fine\nfoo(X) :- bar(X)\n")
    result = script_runner.run(["beliefkb", "query", SALLY, "at(marble,P)", "--rules", str(rules)])
    assert result.returncode == 2
    assert f"{rules}:3: clingo: syntax error" in result.stderr


def test_script_block_is_refused_and_does_not_run(script_runner, tmp_path):
    marker = tmp_path / "ran"
    rules = tmp_path / "evil.lp"
    rules.write_text(f'#script (python)\nopen("{marker}", "w").write("x")\n#end.\n')
    result = script_runner.run(["beliefkb", "query", SALLY, "at(marble,P)", "--rules", str(rules)])
    assert result.returncode == 2
    assert f"{rules}:1: contains a #script block; refused (pass --allow-scripts to run it)" in result.stderr
    assert not marker.exists()


def test_inconsistent_rules_are_reported(script_runner, tmp_path):
    rules = tmp_path / "contra.lp"
    rules.write_text(":- holds(at(marble,box),5).\n")
    result = script_runner.run(["beliefkb", "query", SALLY, "at(marble,P)", "--rules", str(rules)])
    assert result.returncode == 2
    assert "no answer set: the rules are inconsistent for this scenario (see constraints in" in result.stderr


def test_solving_time_limit_gives_a_clear_message(script_runner, tmp_path):
    rules = tmp_path / "pigeons.lp"
    rules.write_text("pig(1..13). hole(1..12).\n{ h(P,H) : hole(H) } = 1 :- pig(P).\n"
                     ":- h(P1,H), h(P2,H), P1 < P2.\n")
    result = script_runner.run(["beliefkb", "query", SALLY, "at(marble,P)", "--rules", str(rules),
                                "--timeout", "0.5"])
    assert result.returncode == 2
    assert "solving did not finish within 0.5 s; raise the limit with --timeout" in result.stderr


def test_suite_warns_about_failed_preconditions(script_runner, tmp_path):
    case = tmp_path / "fails.yaml"
    case.write_text(Path(SALLY).read_text().replace("take(anne, marble)", "take(sally, marble)"))
    result = script_runner.run(["beliefkb", "suite", str(tmp_path)])
    assert "warning: step 2: take(sally,marble) failed (out_of_reach(marble))" in result.stdout


def test_two_initial_beliefs_for_one_key_are_refused(script_runner, tmp_path):
    path = tmp_path / "two.yaml"
    text = Path(SALLY).read_text().replace("events:", "beliefs:\n  - {chain: [sally], believe: 'at(marble,box)'}\n"
                                         "  - {chain: [sally], believe: 'held(marble,anne)'}\nevents:")
    path.write_text(text)
    result = script_runner.run(["beliefkb", "query", str(path), "at(marble,P)"])
    assert result.returncode == 2
    assert "beliefs: chain [sally] has two initial beliefs for loc(marble)" in result.stderr
