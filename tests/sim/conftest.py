"""Shared small scenes for the simulator tests (built once per session, short)."""

from __future__ import annotations

import pytest

from perception.sim import build_scene
from perception.sim.randomscript import random_script


@pytest.fixture(scope="session")
def fig3_scene():
    return build_scene("fig3_twin_cups", seed=0)


@pytest.fixture(scope="session")
def random_scene():
    return build_scene(random_script(5, frames=1000), seed=5, views=2)
