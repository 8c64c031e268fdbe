"""Regenerate the golden export files: ``python -m tests.sim.golden.regenerate`` (review the diff).

The golden scene is the first 40 frames of fig3_twin_cups, one view, seed 1.
"""

from __future__ import annotations

import shutil
import tempfile
from pathlib import Path

from perception.sim import build_scene
from perception.sim.export import write_scene

HERE = Path(__file__).parent
FILES = {"det_objects.json": "view0/det_objects.json", "det_poses.json": "view0/det_poses.json",
         "gt.txt": "view0/gt/gt.txt", "truth.json": "truth.json", "calibration.json": "calibration.json",
         "place_map.json": "place_map.json"}


def golden_scene():
    return build_scene("fig3_twin_cups", seed=1, frames=40, views=1)


def write_golden(scene, out: Path) -> None:
    with tempfile.TemporaryDirectory() as tmp:
        write_scene(scene, tmp)
        for name, rel in FILES.items():
            shutil.copyfile(Path(tmp) / rel, out / name)


if __name__ == "__main__":
    write_golden(golden_scene(), HERE)
