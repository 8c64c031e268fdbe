"""Multi-view world simulator: scripted scenes, ground truth, detector noise, exports, renderer.

The entry point is :func:`build_scene`; see ``docs/simulator.md``.
"""

from perception.sim.api import GTEvent, Scene, build_scene, track_id
from perception.sim.noise import PRESETS, NoiseModel, preset
from perception.sim.scene import PAPER_SCRIPTS, paper_script, simulate

__all__ = [
    "PAPER_SCRIPTS",
    "PRESETS",
    "GTEvent",
    "NoiseModel",
    "Scene",
    "build_scene",
    "paper_script",
    "preset",
    "simulate",
    "track_id",
]


def __dir__() -> list[str]:
    return list(__all__)
