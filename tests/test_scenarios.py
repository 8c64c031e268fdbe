"""Every scenario of the Sally-Anne suite (scenarios/) as a test case, id = file stem."""

from __future__ import annotations

from pathlib import Path

import pytest

from queries.suite import run_case, scenario_files

SUITE = Path(__file__).parent.parent / "scenarios"
FILES = scenario_files(SUITE)


def test_the_suite_is_large_enough_and_paired():
    assert len(FILES) >= 25
    stems = {p.stem for p in FILES}
    controls = {s for s in stems if s.endswith("_control")}
    assert controls, "no true-belief controls"
    assert all(s.removesuffix("_control") in stems for s in controls)


@pytest.mark.parametrize("path", FILES, ids=[p.stem for p in FILES])
def test_scenario(path: Path):
    result = run_case(path)
    assert result.passed, "\n".join(result.diffs)
    assert result.queries > 0
