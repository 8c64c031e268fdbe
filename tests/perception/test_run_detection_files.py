"""``beliefkb run`` on detection files: a simulated Figure 3 scene exported as COCO results,
AlphaPose JSON and MOTChallenge det files (``perception.sim.export.write_scene``), and
malformed files refused with one line naming the file, the line and the field (exit 2).

The scene is cut to 300 frames (h00 puts c00 on table1 at frame 18; h01 puts c01 beside it at
frame 222), so the run's answers must place objects on table1 by a ``put`` event.
"""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest

from queries.report import SECTIONS

pytest.importorskip("perception.sim.export")

VIEWS = range(4)


@pytest.fixture(scope="module")
def scene_dir(tmp_path_factory) -> Path:
    from perception.sim.api import build_scene
    from perception.sim.export import write_scene

    out = tmp_path_factory.mktemp("scene")
    write_scene(build_scene("fig3_twin_cups", seed=0, frames=300), out)
    return out


def _common(scene: Path, out: Path) -> list[str]:
    return ["--calibration", str(scene / "calibration.json"), "--places", str(scene / "place_map.json"),
            "--out", str(out), "--hide-progress"]


def _per_view(option: str, scene: Path, name: str) -> list[str]:
    return [a for v in VIEWS for a in (option, str(scene / f"view{v}" / name))]


def _check_run(result, out: Path) -> None:  # type: ignore[no-untyped-def]
    assert result.returncode == 0, result.stderr
    assert re.findall(r'<section id="([a-z-]+)">', (out / "report.html").read_text()) == list(SECTIONS)
    assert json.loads((out / "kb.json").read_text())
    assert "P = table1" in result.stdout
    assert re.search(r"because: .*put\(a\d+,o\d+,table1\)", result.stdout), result.stdout


def test_run_on_coco_and_alphapose_files(scene_dir: Path, tmp_path: Path, script_runner):
    args = [*_per_view("--coco", scene_dir, "det_objects.json"), *_per_view("--alphapose", scene_dir, "det_poses.json")]
    result = script_runner.run(["beliefkb", "run", *args, *_common(scene_dir, tmp_path)])
    _check_run(result, tmp_path)


def test_run_on_mot_det_files(scene_dir: Path, tmp_path: Path, script_runner):
    args = [*_per_view("--mot", scene_dir, "det.txt"), *_per_view("--mot-people", scene_dir, "det_person.txt")]
    result = script_runner.run(["beliefkb", "run", *args, *_common(scene_dir, tmp_path)])
    _check_run(result, tmp_path)
    assert "no keypoints" in (tmp_path / "report.html").read_text()


def test_mixed_formats_per_kind_and_count_mismatch(scene_dir: Path, tmp_path: Path, script_runner):
    args = [*_per_view("--coco", scene_dir, "det_objects.json"), *_per_view("--mot-people", scene_dir, "det_person.txt")]
    ok = script_runner.run(["beliefkb", "run", *args, *_common(scene_dir, tmp_path / "ok")])
    assert ok.returncode == 0, ok.stderr
    bad = script_runner.run(["beliefkb", "run", *args[:6], *args[8:], *_common(scene_dir, tmp_path / "bad")])
    assert bad.returncode == 2
    assert "--coco x3, --mot-people x4" in bad.stderr
    assert "Traceback" not in bad.stderr
    short = script_runner.run(["beliefkb", "run", *args[:6], *_common(scene_dir, tmp_path / "short")])
    assert short.returncode == 2
    assert "4 calibrated views, but detection files for 3 views" in short.stderr


def _malformed(tmp_path: Path, scene_dir: Path, name: str, line: int, text: str) -> Path:
    """A copy of view 0's file ``name`` with its line ``line`` (1-based) replaced by ``text``."""
    lines = (scene_dir / "view0" / name).read_text().splitlines()
    lines[line - 1] = text
    path = tmp_path / name
    path.write_text("\n".join(lines) + "\n")
    return path


def test_malformed_mot_row_names_file_line_and_field(scene_dir: Path, tmp_path: Path, script_runner):
    bad = _malformed(tmp_path, scene_dir, "det.txt", 3, "1,-1,10.0,20.0,abc,20.0,0.9,-1,-1,-1")
    args = ["--mot", str(bad), *_per_view("--mot", scene_dir, "det.txt")[2:]]
    result = script_runner.run(["beliefkb", "run", *args, *_common(scene_dir, tmp_path / "out")])
    assert result.returncode == 2
    assert f"{bad}:3: w: found 'abc'; expected a number" in result.stderr
    assert result.stderr.count("\n") == 1
    assert "Traceback" not in result.stderr


def test_malformed_mot_people_row_exits_2_in_one_line(scene_dir: Path, tmp_path: Path, script_runner):
    bad = _malformed(tmp_path, scene_dir, "det_person.txt", 3, "1,-1,10.0,20.0,30.0,60.0,1.5,-1,-1,-1")
    people = ["--mot-people", str(bad), *_per_view("--mot-people", scene_dir, "det_person.txt")[2:]]
    args = [*_per_view("--mot", scene_dir, "det.txt"), *people]
    result = script_runner.run(["beliefkb", "run", *args, *_common(scene_dir, tmp_path / "out")])
    assert result.returncode == 2
    assert result.stderr == f"beliefkb: error: {bad}:3: score: found '1.5'; expected a detection score in [0, 1]\n"
    assert result.stdout == ""


@pytest.mark.parametrize(("name", "line", "text", "expected"), [
    ("det.txt", 2, "0,-1,1,2,3,4,0.5,-1,-1,-1", ":2: frame: found '0'; expected an integer >= 1"),
    ("det.txt", 4, "1,-1,1,2,3", ":4: row: found '1,-1,1,2,3'; expected 6 to 10"),
    ("det.txt", 5, "1,-1,1,2,3,-4,0.5", ":5: h: found '-4'; expected a width/height >= 0"),
    ("det.txt", 6, "1,-1,1,2,3,4,1.5", ":6: score: found '1.5'; expected a detection score in [0, 1]"),
])
def test_malformed_mot_rows(scene_dir: Path, tmp_path: Path, name: str, line: int, text: str, expected: str):
    from kb.errors import PerceptionInputError
    from perception.detection_files import read_mot_file

    path = _malformed(tmp_path, scene_dir, name, line, text)
    with pytest.raises(PerceptionInputError, match=re.escape(str(path) + expected)):
        read_mot_file(path, 0, people=False)


COCO_ROW = '{"bbox":[1,2,3,4],"category_id":47,"image_id":0,"score":0.5},'


@pytest.mark.parametrize(("text", "expected"), [
    (COCO_ROW.replace("[1,2,3,4]", "[1,2,3]"), ":3: bbox: found [1, 2, 3]; expected [x, y, w, h]"),
    (COCO_ROW.replace("[1,2,3,4]", '[1,2,"w",4]'), ":3: bbox[2]: found 'w'; expected a finite number"),
    (COCO_ROW.replace("0.5", "7"), ":3: score: found 7; expected a number in [0, 1]"),
    (COCO_ROW.replace('"image_id":0', '"image_id":"img"'), ":3: image_id: found 'img'; expected a frame index"),
    (COCO_ROW.replace('"score":0.5', '"scor":0.5'), ":3: score: found 'nothing'; expected keys"),
    (COCO_ROW.replace("47", "47.5"), ":3: category_id: found 47.5; expected an integer"),
    ('{"bbox":[1,2,3,4],"category_id":47,"image_id":0,"score":0.5,"attributes":{"colour":{"red":2}}},',
     ":3: attributes.colour.red: found 2; expected a number in [0, 1]"),
    ('{"bbox":[1,2,3,4],"category_id":47,"image_id":0,"score":0.5,"feature_row":99999},',
     ":3: feature_row: found 99999; expected a row index in [0, "),
    ('{"bbox":[1,2,3,4], "category_id":47 "image_id":0},', ":3: invalid JSON: Expecting ',' delimiter"),
])
def test_malformed_coco_elements(scene_dir: Path, tmp_path: Path, text: str, expected: str):
    import shutil

    from kb.errors import PerceptionInputError
    from perception.detection_files import read_coco_file

    path = _malformed(tmp_path, scene_dir, "det_objects.json", 3, text)
    shutil.copy(scene_dir / "view0" / "det_objects.features.npy", tmp_path)
    with pytest.raises(PerceptionInputError, match=re.escape(str(path) + expected)):
        read_coco_file(path, 0)


def test_malformed_alphapose_and_top_level(scene_dir: Path, tmp_path: Path):
    from kb.errors import PerceptionInputError
    from perception.detection_files import read_alphapose_file, read_coco_file

    path = _malformed(tmp_path, scene_dir, "det_poses.json", 2, '{"image_id":"000001.png","keypoints":[1,2,3],"score":0.9},')
    with pytest.raises(PerceptionInputError, match=re.escape(f"{path}:2: keypoints: found [1, 2, 3]; expected 51")):
        read_alphapose_file(path, 0)
    top = tmp_path / "top.json"
    top.write_text('\n{"image_id": 0}\n')
    with pytest.raises(PerceptionInputError, match=re.escape(f"{top}:2: top level: found")):
        read_coco_file(top, 0)


def test_files_read_as_the_simulators_tables(scene_dir: Path):
    # the checked readers give the same boxes, frames and features as the exporters' own importers
    import numpy as np

    from perception.detection_files import read_alphapose_file, read_coco_file
    from perception.sim.formats import read_alphapose, read_coco_results

    objects, _ = read_coco_file(scene_dir / "view1" / "det_objects.json", 1)
    table = read_coco_results(scene_dir / "view1" / "det_objects.json", 1)
    assert [d.frame for d in objects] == table.frame.tolist()
    assert np.allclose([d.box for d in objects], table.box, atol=1e-3)
    assert np.allclose(np.stack([d.feature for d in objects]), table.feature)
    poses = read_alphapose_file(scene_dir / "view1" / "det_poses.json", 1)
    ptable = read_alphapose(scene_dir / "view1" / "det_poses.json", 1)
    assert np.allclose(np.stack([p.keypoints for p in poses]), ptable.keypoints, atol=1e-3)
