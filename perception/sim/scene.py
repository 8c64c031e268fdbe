"""From a script to a simulated scene: cast the world, plan, build the timeline.

:func:`simulate` is the entry point of the world simulation (no cameras involved);
:mod:`perception.sim.api` adds ground truth per view and detections.
"""

from __future__ import annotations

import logging
from importlib import resources
from pathlib import Path

from kb.errors import ScenarioError
from perception.sim.layout import default_world
from perception.sim.planner import plan_script
from perception.sim.script import Script, load_script, parse_script
from perception.sim.timeline import Timeline, build_timeline
from perception.sim.world import World

log = logging.getLogger(__name__)

__all__ = ["PAPER_SCRIPTS", "cast_world", "paper_script", "resolve_script", "simulate"]

#: Scripted set-ups of the paper, shipped as package data (``perception/sim/scripts``).
PAPER_SCRIPTS: tuple[str, ...] = (
    "fig1_sally_anne",
    "fig3_twin_cups",
    "fig4_noodle_same",
    "fig4_noodle_diff",
    "fig5_milk_unseen",
    "fig5_milk_seen",
)


def paper_script(name: str) -> Script:
    """One of :data:`PAPER_SCRIPTS`, loaded from the package's ``scripts/`` folder."""
    if name not in PAPER_SCRIPTS:
        from kb.errors import did_you_mean

        raise ScenarioError(did_you_mean(name, list(PAPER_SCRIPTS), "paper script"))
    text = resources.files("perception.sim").joinpath("scripts", f"{name}.yaml").read_text(encoding="utf-8")
    import yaml

    return parse_script(yaml.safe_load(text), where=f"perception/sim/scripts/{name}.yaml")


def cast_world(world: World, script: Script) -> World:
    """The world with the script's objects and agents (defaults: the world's own)."""
    objects = script.objects if script.objects is not None else world.objects
    agents = world.agents
    if script.agents is not None:
        by_name = {a.name: a for a in world.agents}
        missing = [n for n in script.agents if n not in by_name]
        if missing:
            msg = f"script {script.name}: agents {missing} are not in the world; known: {sorted(by_name)}"
            raise ScenarioError(msg)
        agents = tuple(by_name[n] for n in script.agents)
    names = [o.name for o in objects]
    if len(set(names)) != len(names):
        msg = f"script {script.name}: duplicate object names in {names}"
        raise ScenarioError(msg)
    return world.with_cast(tuple(objects), agents)


def resolve_script(script: Script | str | Path) -> Script:
    """A :class:`Script` from itself, a paper script name or a YAML path."""
    if isinstance(script, str) and script in PAPER_SCRIPTS:
        return paper_script(script)
    if isinstance(script, str | Path):
        if not Path(script).exists():
            msg = (f"unknown scene script '{script}': no such file, and not a paper script "
                   f"({', '.join(PAPER_SCRIPTS)})")
            raise ScenarioError(msg)
        return load_script(script)
    return script


def simulate(script: Script | str | Path, world: World | None = None, frames: int = 0) -> Timeline:
    """Simulate a script (a :class:`Script`, a YAML path, or a paper script name).

    ``frames`` overrides the script's own length (0: the script's ``frames``, else its
    natural length plus one second).
    """
    script = resolve_script(script)
    w = cast_world(world or default_world(), script)
    plan = plan_script(w, script)
    tl = build_timeline(plan, frames or script.frames)
    log.debug("simulated %s: %d frames, %d events", script.name, tl.n_frames, len(tl.events))
    return tl
