"""End-to-end: ``beliefkb demo`` on a short Figure 3 scene, then ``beliefkb run`` on its output.

The scene is cut to 240 frames (every 4th processed: 60 steps x 4 views) to keep the suite
fast; the answers are checked for form, not for being right (the report marks them).
"""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest

from queries.report import SECTIONS

pytest.importorskip("cv2")


@pytest.fixture(scope="module")
def demo_out(tmp_path_factory):
    from queries.cli import main

    out = tmp_path_factory.mktemp("demo")
    code = main(["demo", "--out", str(out), "--frames", "240", "--stride", "4", "--hide-progress"])
    assert code == 0
    return out


def _sections(page: str) -> list[str]:
    return re.findall(r'<section id="([a-z-]+)">', page)


def test_demo_writes_videos_kb_and_a_report_with_every_section(demo_out: Path):
    assert sorted(p.name for p in (demo_out / "videos").iterdir()) == [
        f"view{v}.mp4" for v in range(4)
    ]
    page = (demo_out / "report.html").read_text()
    assert _sections(page) == list(SECTIONS)
    assert page.count("data:image/jpeg;base64,") >= 4 * 5 + 1  # 5 frames per view, the track map
    assert "<svg" in page
    assert "<iframe" in page
    assert "Where is c00 now?" in page
    assert "Where does h00 think c00 is?" in page
    kb = json.loads((demo_out / "kb.json").read_text())
    assert kb  # saved by KB.save; loaded back below


def test_saved_kb_loads_and_answers(demo_out: Path):
    from queries.engine import KB

    kb = KB.load(demo_out / "kb.json")
    assert kb.scenario.source == "video"
    objects = list(kb.scenario.objects)
    assert objects
    answers = kb.ask(f"at({objects[0]}, P)") + kb.ask(f"held({objects[0]}, A)")
    assert len(answers) == 1  # an object is at exactly one place or held, at the end


def test_run_on_the_demo_videos(demo_out: Path, tmp_path: Path, script_runner):
    videos = [str(demo_out / "videos" / f"view{v}.mp4") for v in range(4)]
    result = script_runner.run(
        [
            "beliefkb",
            "run",
            *videos,
            "--calibration",
            str(demo_out / "calibration.json"),
            "--places",
            str(demo_out / "place_map.json"),
            "--out",
            str(tmp_path),
            "--hide-progress",
        ]
    )
    assert result.returncode == 0, result.stderr
    assert result.stdout.count("? at(") >= 1
    assert _sections((tmp_path / "report.html").read_text()) == list(SECTIONS)


def test_run_on_a_detections_file(demo_out: Path, tmp_path: Path, script_runner):
    videos = [str(demo_out / "videos" / f"view{v}.mp4") for v in range(4)]
    records = tmp_path / "records.jsonl"
    detect = script_runner.run(
        ["beliefkb", "perception", "detect", *videos, "-o", str(records), "--hide-progress"]
    )
    assert detect.returncode == 0, detect.stderr
    result = script_runner.run(
        [
            "beliefkb",
            "run",
            "--detections",
            str(records),
            "--calibration",
            str(demo_out / "calibration.json"),
            "--places",
            str(demo_out / "place_map.json"),
            "--out",
            str(tmp_path / "out"),
            "--ask",
            "in(A, R)",
            "--hide-progress",
        ]
    )
    assert result.returncode == 0, result.stderr
    page = (tmp_path / "out" / "report.html").read_text()
    assert "No videos were given" in page
    assert "? in(A, R)" in result.stdout


def test_run_refuses_a_view_count_that_does_not_match_the_calibration(
    demo_out: Path, tmp_path: Path, script_runner
):
    result = script_runner.run(
        [
            "beliefkb",
            "run",
            str(demo_out / "videos" / "view0.mp4"),
            "--calibration",
            str(demo_out / "calibration.json"),
            "--places",
            str(demo_out / "place_map.json"),
            "--out",
            str(tmp_path),
        ]
    )
    assert result.returncode == 2
    assert "4 calibrated views, but 1 videos given" in result.stderr
    assert "Traceback" not in result.stderr


def test_demo_with_an_unknown_scene_exits_2_with_one_line(tmp_path: Path, script_runner):
    result = script_runner.run(
        [
            "beliefkb",
            "demo",
            "--scene",
            str(tmp_path / "nope.yaml"),
            "--out",
            str(tmp_path),
            "--hide-progress",
        ]
    )
    assert result.returncode == 2
    assert result.stderr.startswith("beliefkb: error:")
    assert "Traceback" not in result.stderr


def test_true_events_questions_agree_with_the_simulators_belief_model(demo_out: Path):
    # The [true events] KB is the rule base on the simulator's own event list (frames <= the
    # last processed one); the simulator's belief model is independent code (perception/sim).
    page = (demo_out / "report.html").read_text()
    answers = page.split('<section id="answers">')[1].split("</section>")[0]
    blocks = answers.split("<h3>")[1:]
    truth_blocks = [b for b in blocks if b.startswith("[true events]")]
    assert len(truth_blocks) == 2
    for block in truth_blocks:
        assert "class='ok'>correct" in block, block


def test_run_with_timestamp_sync_on_image_folders_of_different_lengths(
    demo_out: Path, tmp_path: Path, script_runner
):
    import cv2

    folders = []
    for v in range(4):
        cap = cv2.VideoCapture(str(demo_out / "videos" / f"view{v}.mp4"))
        folder = tmp_path / f"view{v}"
        folder.mkdir()
        for i in range(20 + 4 * v):  # 20, 24, 28, 32 frames
            ok, image = cap.read()
            assert ok
            cv2.imwrite(str(folder / f"frame_{i}.png"), image)
        cap.release()
        folders.append(str(folder))
    common = [
        "--calibration",
        str(demo_out / "calibration.json"),
        "--places",
        str(demo_out / "place_map.json"),
        "--hide-progress",
        "--ask",
        "in(A, R)",
    ]
    result = script_runner.run(
        [
            "beliefkb",
            "run",
            *folders,
            *common,
            "--sync",
            "timestamp",
            "--fps",
            "7.5",
            "--out",
            str(tmp_path / "out"),
        ]
    )
    assert result.returncode == 0, result.stderr
    page = (tmp_path / "out" / "report.html").read_text()
    assert "synchronised by timestamp (truncate): 20 steps" in page
    strict = script_runner.run(
        ["beliefkb", "run", *folders, *common, "--strict", "--out", str(tmp_path / "s")]
    )
    assert strict.returncode == 2
    assert "different frame counts" in strict.stderr
