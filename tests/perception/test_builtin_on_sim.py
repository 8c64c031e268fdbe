"""Quality floors of the built-in detector on the simulator's rendered frames.

Scene: the paper's Figure 3 script (not one of the tuning scenes, random scripts
900-909), 450 frames, every 30th frame of all four views, empty-room plate
as background. Measured when first written: cups precision 0.86, recall 0.72, colour
accuracy 1.00, material accuracy 0.57; people precision 0.83, recall 0.85. Measured
after the held-cup bridging and the LDA material model (docs/perception.md): cups
precision 0.946, recall 0.797, colour 1.00, material 0.961 (held cups: 6 of 7 found, too
few for a floor); people 0.83 / 0.85. The floors keep a margin of about 0.1 under those.
"""

from __future__ import annotations

import pytest

pytest.importorskip("perception.sim.render")


@pytest.fixture(scope="module")
def figures():
    from perception.detect.simeval import evaluate_scene
    from perception.sim.api import build_scene

    scene = build_scene("fig3_twin_cups", seed=0, frames=450)
    return evaluate_scene(scene, step=30, plate=True).as_dict()


def test_cup_floors(figures):
    cup = figures["cup"]
    assert cup["tp"] + cup["fn"] > 200          # enough cups to measure
    assert cup["precision"] >= 0.85
    assert cup["recall"] >= 0.70
    assert cup["colour_accuracy"] >= 0.95
    assert cup["material_accuracy"] >= 0.85     # always "plastic" (the commonest here) would score 0.39


def test_person_floors(figures):
    person = figures["person"]
    assert person["tp"] + person["fn"] > 30
    assert person["precision"] >= 0.70
    assert person["recall"] >= 0.70
