"""Dataset builders: the paper's multi-view subset (8 scenes x 4 views) and single-view subset.

Each scene directory follows :mod:`perception.sim.export`; the dataset root also holds
``index.json`` (scene names, seeds, frames, views, noise preset). Scenes are built one
at a time, so memory stays at one scene's worth whatever the dataset size.
"""

from __future__ import annotations

import logging
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from pathlib import Path

from perception.sim.api import Scene, build_scene
from perception.sim.export import write_scene
from perception.sim.formats.fileio import atomic_write_text, dumps
from perception.sim.randomscript import random_script
from perception.sim.scene import paper_script

log = logging.getLogger(__name__)

__all__ = ["FULL_FRAMES", "SINGLE_VIEW_SCRIPTS", "DatasetSpec", "build_dataset", "iter_scenes"]

#: Frames per view of a full multi-view scene: 8 x 4 x 2,272 = 72,704, about the paper's 72,720.
FULL_FRAMES = 2272
#: The single-view subset: five false-belief scenarios (then the controls).
SINGLE_VIEW_SCRIPTS: tuple[str, ...] = (
    "fig1_sally_anne", "fig3_twin_cups", "fig4_noodle_same", "fig5_milk_unseen", "fig4_noodle_diff",
    "fig5_milk_seen",
)


@dataclass(frozen=True, slots=True)
class DatasetSpec:
    """What to build: ``single_view`` selects the paper-script subset with one camera."""

    scenes: int = 8
    views: int = 4
    seed: int = 0
    frames: int = FULL_FRAMES
    noise: str = "default"
    single_view: bool = False


def scene_seed(seed: int, index: int) -> int:
    """Seed of scene ``index`` in a dataset of seed ``seed``."""
    return seed * 1000 + index


def iter_scenes(spec: DatasetSpec) -> Iterator[Scene]:
    """Build the dataset's scenes one by one (nothing is written)."""
    for i in range(spec.scenes):
        s = scene_seed(spec.seed, i)
        if spec.single_view:
            script = paper_script(SINGLE_VIEW_SCRIPTS[i % len(SINGLE_VIEW_SCRIPTS)])
            yield build_scene(script, seed=s, noise=spec.noise, views=1, frames=spec.frames)
        else:
            script = random_script(s, frames=spec.frames, name=f"scene_{i:02d}")
            yield build_scene(script, seed=s, noise=spec.noise, views=spec.views, frames=spec.frames)


def build_dataset(spec: DatasetSpec, out: str | Path,
                  on_scene: Callable[[Scene, Path], None] | None = None) -> list[dict[str, object]]:
    """Build and write every scene under ``out``; ``on_scene`` runs after each (e.g. render)."""
    root = Path(out)
    root.mkdir(parents=True, exist_ok=True)
    index = []
    for i, scene in enumerate(iter_scenes(spec)):
        d = write_scene(scene, root / f"scene_{i:02d}")
        if on_scene is not None:
            on_scene(scene, d)
        index.append({"dir": d.name, "name": scene.name, "seed": scene.seed, "frames": scene.n_frames,
                      "views": len(scene.world.cameras),
                      "object_detections": sum(len(t) for t in scene.objects),
                      "person_detections": sum(len(t) for t in scene.poses)})
    meta = {"spec": {"scenes": spec.scenes, "views": spec.views, "seed": spec.seed, "frames": spec.frames,
                     "noise": spec.noise, "single_view": spec.single_view}, "scenes": index}
    atomic_write_text(root / "index.json", dumps(meta))
    return index
