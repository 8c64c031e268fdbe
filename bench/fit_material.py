"""Fit the built-in detector's material centroids on simulator tuning scenes (never the test scenes).

Usage (from the source tree)::

    python bench/fit_material.py            # writes perception/detect/material_fit.json

Tuning scenes: random scripts with seeds 900, 901 and 904-909 (900 frames, 4 views, every 20th
frame; 902 and 903 are the validation scenes). The evaluation scenes of docs/performance.md are
the dataset scenes of seed 0 (script seeds 0-7) and the fresh scenes 600-607.
"""

from __future__ import annotations

import collections
import json
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
TUNING_SEEDS = (900, 901, 904, 905, 906, 907, 908, 909)


def main() -> None:
    from perception.detect.material import MaterialModel
    from perception.detect.simeval import material_samples
    from perception.sim.api import build_scene
    from perception.sim.randomscript import random_script

    feats, materials, colours = [], [], []
    for seed in TUNING_SEEDS:
        scene = build_scene(random_script(seed, frames=900, name=f"tune_{seed}"), seed=seed)
        f, m, c = material_samples(scene)
        feats.append(f)
        materials += m
        colours += c
    model = MaterialModel.fit(np.concatenate(feats), materials, colours,
                              source=f"simulator renders, random scripts {list(TUNING_SEEDS)}, "
                                     f"{len(materials)} matched cups")
    (ROOT / "perception" / "detect" / "material_fit.json").write_text(model.to_json() + "\n", encoding="utf-8")
    print(json.dumps({"cups": len(materials), "by_material": collections.Counter(materials)}, sort_keys=True))


if __name__ == "__main__":
    main()
