"""The `beliefkb sim ...` commands as a user runs them."""

from __future__ import annotations

import json
from pathlib import Path


def test_sim_list(script_runner):
    result = script_runner.run(["beliefkb", "sim", "list"])
    assert result.returncode == 0
    assert result.stdout.splitlines()[0] == "fig1_sally_anne: Sally-Anne with a marble, a closed box and an open basket"


def test_sim_scene_prints_events_with_witnesses(script_runner, tmp_path: Path):
    result = script_runner.run(["beliefkb", "sim", "scene", "fig5_milk_unseen", "--views", "1", "--out", str(tmp_path)])
    assert result.returncode == 0
    lines = result.stdout.splitlines()
    assert "324 set(h01,b01,content,empty) h00,h01" in lines
    assert (tmp_path / "view0" / "det_objects.json").exists()


def test_sim_dataset_writes_scenes_and_index(script_runner, tmp_path: Path):
    result = script_runner.run(["beliefkb", "sim", "dataset", "--scenes", "2", "--views", "2", "--frames", "40",
                                "--out", str(tmp_path), "--hide-progress"])
    assert result.returncode == 0
    assert [line.split()[0] for line in result.stdout.splitlines()] == ["scene_00", "scene_01"]
    index = json.loads((tmp_path / "index.json").read_text())
    assert index["spec"]["views"] == 2
    assert (tmp_path / "scene_01" / "view1" / "gt" / "gt.txt").exists()


def test_sim_single_view_dataset(script_runner, tmp_path: Path):
    result = script_runner.run(["beliefkb", "sim", "dataset", "--single-view", "--scenarios", "2", "--frames", "30",
                                "--out", str(tmp_path), "--hide-progress"])
    assert result.returncode == 0
    assert result.stdout.startswith("scene_00 frames=30 views=1 ")


def test_unknown_script_is_one_clear_error(script_runner, tmp_path: Path):
    result = script_runner.run(["beliefkb", "sim", "scene", "fig9", "--out", str(tmp_path)])
    assert result.returncode == 2
    assert result.stderr.startswith("beliefkb: error: unknown scene script 'fig9'")
    assert "Traceback" not in result.stderr


def test_bad_script_names_the_step(script_runner, tmp_path: Path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("name: bad\nsteps:\n  - {agent: h00, do: fly}\n")
    result = script_runner.run(["beliefkb", "sim", "scene", str(bad), "--out", str(tmp_path / "o")])
    assert result.returncode == 2
    assert "steps[0].do: found 'fly', expected one of" in result.stderr


def test_sim_render_re_simulates_the_scene(script_runner, tmp_path: Path):
    assert script_runner.run(["beliefkb", "sim", "scene", "fig1_sally_anne", "--views", "1", "--frames", "12",
                              "--out", str(tmp_path)]).returncode == 0
    result = script_runner.run(["beliefkb", "sim", "render", str(tmp_path), "--mode", "png", "--hide-progress"])
    assert result.returncode == 0
    assert result.stdout == f"{tmp_path / 'view0' / 'frames'}\n"
    assert len(list((tmp_path / "view0" / "frames").glob("*.png"))) == 12
