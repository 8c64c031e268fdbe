"""Every exporter/importer pair round-trips exactly; same seed, same bytes; golden files."""

from __future__ import annotations

import filecmp
from pathlib import Path

import numpy as np
import pytest

from kb.errors import PerceptionInputError
from perception.sim import build_scene
from perception.sim.export import mot_gt_rows, read_scene_dir, write_scene
from perception.sim.formats.alphapose import read_alphapose, write_alphapose
from perception.sim.formats.coco import read_coco_results, write_coco_results
from perception.sim.formats.mot import read_mot, write_mot_det, write_mot_gt
from perception.sim.formats.truth import read_truth, truth_dict, write_truth
from perception.sim.formats.worldmap import (
    read_calibration,
    read_place_map,
    write_calibration,
    write_place_map,
)

GOLDEN = Path(__file__).parent / "golden"


@pytest.fixture(scope="module")
def small_scene():
    return build_scene("fig3_twin_cups", seed=3, frames=240, views=2)


def _same_table(a, b, cols) -> None:
    for k in cols:
        assert np.array_equal(getattr(a, k), getattr(b, k)), k


def test_coco_round_trip(tmp_path: Path, small_scene) -> None:
    t = small_scene.objects[1]
    write_coco_results(tmp_path / "d.json", t)
    back = read_coco_results(tmp_path / "d.json", view=1)
    _same_table(t, back, ("frame", "box", "score", "label", "colour", "material", "feature"))
    write_coco_results(tmp_path / "e.json", back)
    assert filecmp.cmp(tmp_path / "d.json", tmp_path / "e.json", shallow=False)
    r0, r1 = t.records()[7], back.records()[7]
    assert (r0.box, r0.score, r0.label, r0.attributes) == (r1.box, r1.score, r1.label, r1.attributes)


def test_alphapose_round_trip(tmp_path: Path, small_scene) -> None:
    t = small_scene.poses[0]
    write_alphapose(tmp_path / "p.json", t)
    back = read_alphapose(tmp_path / "p.json")
    _same_table(t, back, ("frame", "box", "score", "keypoints", "feature"))
    write_alphapose(tmp_path / "q.json", back)
    assert filecmp.cmp(tmp_path / "p.json", tmp_path / "q.json", shallow=False)


def test_mot_round_trip(tmp_path: Path, small_scene) -> None:
    rows = mot_gt_rows(small_scene, 0)
    write_mot_gt(tmp_path / "gt.txt", rows)
    back = read_mot(tmp_path / "gt.txt")
    assert np.array_equal(back.frame, rows.frame)
    assert np.array_equal(back.ids, rows.ids)
    assert np.array_equal(back.box.astype(np.float32), rows.box.astype(np.float32))
    write_mot_gt(tmp_path / "gt2.txt", back)
    assert filecmp.cmp(tmp_path / "gt.txt", tmp_path / "gt2.txt", shallow=False)
    write_mot_det(tmp_path / "det.txt", back)
    again = read_mot(tmp_path / "det.txt")
    write_mot_det(tmp_path / "det2.txt", again)
    assert filecmp.cmp(tmp_path / "det.txt", tmp_path / "det2.txt", shallow=False)


def test_world_files_round_trip(tmp_path: Path, small_scene) -> None:
    w = small_scene.world
    write_calibration(tmp_path / "c.json", w)
    cams, rooms = read_calibration(tmp_path / "c.json")
    assert rooms == w.camera_rooms
    for a, b in zip(cams, w.cameras, strict=True):
        assert np.array_equal(a.K, b.K)
        assert np.array_equal(a.R, b.R)
        assert np.array_equal(a.t, b.t)
    write_place_map(tmp_path / "m.json", w)
    assert read_place_map(tmp_path / "m.json") == (w.rooms, w.doors, w.places)


def test_truth_round_trip(tmp_path: Path, small_scene) -> None:
    write_truth(tmp_path / "t.json", small_scene)
    assert read_truth(tmp_path / "t.json") == truth_dict(small_scene)


def test_same_seed_gives_identical_bytes(tmp_path: Path) -> None:
    for d in ("a", "b"):
        write_scene(build_scene("fig5_milk_unseen", seed=11, frames=200, views=2), tmp_path / d)
    cmp = filecmp.dircmp(tmp_path / "a", tmp_path / "b")
    files = [p.relative_to(tmp_path / "a") for p in (tmp_path / "a").rglob("*") if p.is_file()]
    assert len(files) >= 15
    for rel in files:
        assert filecmp.cmp(tmp_path / "a" / rel, tmp_path / "b" / rel, shallow=False), rel
    assert not cmp.diff_files


def test_scene_dir_reads_back(tmp_path: Path, small_scene) -> None:
    write_scene(small_scene, tmp_path / "s")
    files = read_scene_dir(tmp_path / "s")
    assert len(files.objects) == 2
    assert files.truth["scene"] == "fig3_twin_cups"
    _same_table(small_scene.objects[0], files.objects[0], ("frame", "box", "score", "feature"))


@pytest.mark.parametrize("name", ["det_objects.json", "det_poses.json", "gt.txt", "truth.json",
                                  "calibration.json", "place_map.json"])
def test_golden_files(tmp_path: Path, name: str) -> None:
    """Exports of a 40-frame scene equal the golden copies (regenerate: tests/sim/golden/regenerate.py)."""
    from tests.sim.golden.regenerate import golden_scene, write_golden

    write_golden(golden_scene(), tmp_path)
    assert (tmp_path / name).read_text() == (GOLDEN / name).read_text()


def test_bad_files_name_the_problem(tmp_path: Path) -> None:
    (tmp_path / "x.json").write_text('[{"image_id": 1, "bbox": [1, 2, 3]}]')
    with pytest.raises(PerceptionInputError, match=r"x.json: \[0\]: expected keys"):
        read_coco_results(tmp_path / "x.json")
    (tmp_path / "gt.txt").write_text("1,1,2,3,4,5,1,1,1\n0,1,2,3,4,5,1,1,1\n")
    with pytest.raises(PerceptionInputError, match=r"gt.txt:2: frame: found '0'; expected an integer >= 1"):
        read_mot(tmp_path / "gt.txt")
    (tmp_path / "p.json").write_text('[{"image_id": "000001.png", "keypoints": [1, 2], "score": 1}]')
    with pytest.raises(PerceptionInputError, match="expected 51"):
        read_alphapose(tmp_path / "p.json")


@pytest.mark.parametrize("name", ["fig1_sally_anne", "fig5_milk_unseen", "random"])
def test_script_yaml_round_trip(tmp_path: Path, name: str) -> None:
    import yaml

    from perception.sim import paper_script
    from perception.sim.randomscript import random_script
    from perception.sim.script import load_script, script_to_dict

    script = random_script(4, frames=900) if name == "random" else paper_script(name)
    (tmp_path / "s.yaml").write_text(yaml.safe_dump(script_to_dict(script), sort_keys=False))
    assert load_script(tmp_path / "s.yaml") == script


def test_world_positions_round_trip(tmp_path: Path, small_scene) -> None:
    from perception.sim.formats.worldpos import (
        read_world_positions,
        world_rows,
        write_world_positions,
    )

    rows = world_rows(small_scene)
    assert len(rows.frame) == small_scene.n_frames * (len(small_scene.world.agents) + len(small_scene.world.objects))
    write_world_positions(tmp_path / "w.txt", rows)
    back = read_world_positions(tmp_path / "w.txt")
    assert np.array_equal(back.frame, rows.frame)
    assert np.array_equal(back.ids, rows.ids)
    assert np.array_equal(back.xyz, rows.xyz)
    write_world_positions(tmp_path / "w2.txt", back)
    assert filecmp.cmp(tmp_path / "w.txt", tmp_path / "w2.txt", shallow=False)


def test_coco_carries_content_and_reads_old_files(tmp_path: Path) -> None:
    """Content readings round-trip through the COCO results file; a file without them (as
    written before the column existed) reads as no reading."""
    import json

    t = build_scene("fig5_milk_unseen", seed=3, frames=120, views=1).objects[0]
    write_coco_results(tmp_path / "d.json", t)
    back = read_coco_results(tmp_path / "d.json")
    _same_table(t, back, ("frame", "box", "colour", "material", "content"))
    assert back.content.any()
    items = json.loads((tmp_path / "d.json").read_text())
    for e in items:
        e["attributes"].pop("content", None)
    (tmp_path / "old.json").write_text(json.dumps(items))
    old = read_coco_results(tmp_path / "old.json")
    _same_table(t, old, ("frame", "box", "colour", "material"))
    assert old.content.shape == (len(t), 2)
    assert not old.content.any()
    rec = old.records()[0]
    assert "content" not in rec.attributes
    assert set(t.records()[0].attributes) <= {"colour", "material", "content"}
