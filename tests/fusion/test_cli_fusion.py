"""``beliefkb bench fusion``: runs on a tiny input, writes the documented JSON keys."""

from __future__ import annotations

import json


def test_bench_fusion_json(script_runner, tmp_path):
    out = tmp_path / "fusion.json"
    args = ["--views", "2", "--objects", "9", "--agents", "1", "--frames", "15", "--json", str(out)]
    result = script_runner.run(["beliefkb", "bench", "fusion", *args])
    assert result.returncode == 0, result.stderr
    assert result.stdout.startswith("2 views x 15 frames, 9 objects, 1 agents: ")
    data = json.loads(out.read_text())
    assert data["view_frames_per_s"] > 0
    assert data["peak_rss_mb"] > 0
    # static cups seen by two views: one joint entity each, where the cup is
    assert data["joint_objects"] == 9
    assert data["final_position_error_m_max"] < 0.05


def test_bench_fusion_rejects_zero_views(script_runner):
    result = script_runner.run(["beliefkb", "bench", "fusion", "--views", "0"])
    assert result.returncode == 2
    assert "Traceback" not in result.stderr
