"""Frozen configuration of the fusion step: energy weights, thresholds, assignment prices.

The weights are our extension of the paper (which sums the terms unweighted); every
weight defaults to 1 so that the default configuration is the paper's objective. The
state-transition probabilities of E_ST are learned from training scenes by
:func:`fit_transition_probabilities`, never from evaluation scenes.
"""

from __future__ import annotations

import logging
from collections.abc import Iterable
from dataclasses import dataclass, field

import numpy as np

from kb.errors import BeliefKBError

log = logging.getLogger(__name__)

__all__ = ["EnergyWeights", "FusionConfig", "fit_transition_probabilities"]


@dataclass(frozen=True, slots=True)
class EnergyWeights:
    """One weight per energy term (default 1 = the paper's unweighted sum)."""

    motion: float = 1.0
    transition: float = 1.0
    appearance: float = 1.0
    spatial: float = 1.0
    attribute: float = 1.0
    detection: float = 1.0
    classification: float = 1.0


def _default_transition() -> np.ndarray:
    # p[u, v] = p(free at t+1 = v | free at t = u); a neutral prior until fitted.
    return np.array([[0.5, 0.5], [0.5, 0.5]])


@dataclass(frozen=True, slots=True)
class FusionConfig:
    """Parameters of the per-frame MAP assignment.

    Attributes
    ----------
    weights : EnergyWeights
        Weights of the energy terms.
    tau : float
        Speed threshold of E_{L_h} (agents), metres per frame.
    tau_object : float
        Speed threshold of E_{L_o} (objects), metres per frame: a free object should
        not move; a held one should move with its holder.
    new_entity_cost : float
        Energy of explaining a proposal by a new entity (birth), added to its E_D.
    missed_cost : float
        Energy of an entity having no proposal in a view where it should be visible.
    gate : float
        Object pairs farther apart than this (E_S, metres) are forbidden (``inf``);
        for a held object the limit is ``gate + reach`` around its holder.
    agent_gate : float
        The same for agents, metres.
    gate_box : float
        The gates widen to this fraction of the box height, in pixels, back-projected,
        where that is larger (box noise grows with box size, and far from the camera
        one pixel spans more of the plane).
    object_z : float
        Height (metres) of the plane on which objects are back-projected when their ray
        meets none of ``surfaces``.
    surfaces : numpy.ndarray
        (S, 5) support surfaces ``x0, y0, x1, y1, z`` (the place map: tables, shelves,
        containers, metres); empty = one plane at ``object_z``.
    hand_z : float
        Height (metres) given to a carried object.
    reach : float
        Horizontal distance (metres) within which an agent can take or hold an object.
    max_speed : float
        Fastest an agent walks, metres per frame: an agent (or a carried object) unseen
        for k frames may be up to ``max_speed * k`` from its last position.
    birth_score : float
        Minimum detection score of a proposal that starts a new entity.
    confirm_hits : int
        Frames an entity must be seen in before a miss no longer deletes it.
    take_after : int
        Frames an object must be missing where it should be visible, with an agent
        within reach, before it becomes held by that agent.
    transition : numpy.ndarray
        (2, 2) state-transition probabilities of E_ST (see :func:`fit_transition_probabilities`).
    occlusion : bool
        Occlusion reasoning for "vanishes at a hand": an object is gone only if it is
        missing in a view where no person's box covers it (for ``clear_after`` frames).
    occluder_width : float
        Width of a person's box as a fraction of its height.
    clear_after : int
        Missing frames in a clear view before a vanished object can be held.
    off_surface_held : bool
        A free object seen off every support surface with a person within ``reach`` is
        held by that person (needs ``surfaces``).
    merge_dist : float
        Two confirmed free objects closer than this (metres) are merged into the
        older one (0: never); 3D distance, so a carried cup passing over a resting one is not merged.
    merge_after : int
        Consecutive frames two seen objects must stay that close before they are merged.
    reclaim : bool
        Re-identify a held, unseen object in an unmatched proposal where it was taken from
        or within ``reach`` of its holder, before starting a new entity.
    appearance_gate, agent_appearance_gate : float
        Object (agent) pairs whose appearance energy E_A exceeds this are forbidden, in the
        assignment, in births joining an earlier view's birth, in re-identification and in
        merges (0: no gate; ignored without features). Fitted by ``beliefkb fit``.
    reid : bool
        Re-identification by appearance before any birth: an unmatched proposal is an
        unseen entity of the same look (agents: any agent unseen this frame; objects: a held
        one, or a free one missing ``reid_after`` frames, at ``reid_penalty`` more energy).
    reid_metres : float
        Metres of distance that cost as much as one unit of E_A in re-identification.
    reid_after : int
        Frames a free object must have been missing before a proposal elsewhere may re-identify it.
    reid_penalty : float
        Extra energy of re-identifying a free missing object (held ones are preferred).
    view_spread : float
        When an object's matched positions from several views spread more than this (metres)
        around their mean, it keeps the one nearest its previous position (0: always the mean).
    merge_apart : bool
        Two objects each given a detection of the same view in a frame are two objects: their
        count of close frames restarts (look-alikes standing side by side are not merged).
    merge_held : bool
        Two young look-alike entities held by the same agent for ``merge_after`` frames are one.
    sticky_holder : bool
        A seen held object keeps its holder while the holder is within ``reach`` (no
        frame-to-frame flips between two people standing close).
    held_z_low, held_z_high, held_z_speed, held_z_step : float
        A held object's detection is compared with its expected position along the ray, at
        heights within ``held_z_speed`` metres per frame (since last seen; at most
        ``held_z_step``) of its expected height and between ``held_z_low`` and ``held_z_high``
        (lifting, putting down, into a basket on the floor), not where the ray meets
        ``hand_z`` (``held_z_speed`` 0: there).
    takeover_metres, takeover_gap : float, int
        A young entity confirmed within ``takeover_gap`` frames of the last sighting of an
        older look-alike, within ``takeover_metres`` of where that one was last and while it
        is unseen, is that older entity (``takeover_metres`` 0: never).
    attr_memory : float
        An object's attribute classes are the argmax of its detections' class probabilities
        summed over the frames it was seen, the past fading by this factor per frame seen
        (0: the classes of the detection that started it, for good).
    rest_metres, rest_after : float, int
        A held object seen for ``rest_after`` frames in a row with its position along the ray
        within ``rest_metres`` of a support surface is put down (0: only by the state energies).
    hiding : numpy.ndarray
        (S,) bool over ``surfaces``: places whose contents may be unseen (closed boxes, baskets
        with walls); empty: none known.
    stow_after, stow_metres : int, float
        A held object unseen for ``stow_after`` frames while its holder is seen, last seen within
        ``stow_metres`` of a ``hiding`` place, is free in that place (0: never).
    reid_walk : float
        An object is re-identified no farther from where it was last seen than ``reach`` +
        ``gate`` + ``reid_walk`` x ``max_speed`` per frame since (a held cup missed for one frame
        is not a look-alike's detection across the room; 0: anywhere).
    ray_join : float
        An unmatched object detection whose ray passes within this many metres of an entity
        matched in another view this frame (and of the same look) is that entity's (its world
        point met the wrong surface; 0: never).
    pick_after : int
        Frames in a row a seen free object's cheapest pairs must be held ones before it is
        held (1: at once); a person passing a table no longer "takes" a cup for a few frames.
    held_rows_held : bool
        When some views' pairs of an object are held ones and others free, the free rows are
        placed along their ray like the held ones (not on the surface the ray meets), so the
        averaged position is a hand position; only for an object already held before the frame
        (an object at rest keeps its own surface rows when a look-alike's pair votes held).
    agent_step : float
        Farthest an agent's fused position moves per frame (metres; times one plus the
        frames it was unseen): a jittering box far from a camera moves its floor point by
        half a metre, nobody walks that fast (0: no limit).
    """

    weights: EnergyWeights = field(default_factory=EnergyWeights)
    tau: float = 0.25
    tau_object: float = 0.25
    new_entity_cost: float = 12.0
    missed_cost: float = 1.0
    gate: float = 0.3
    agent_gate: float = 1.5
    gate_box: float = 0.25
    object_z: float = 0.75
    surfaces: np.ndarray = field(default_factory=lambda: np.zeros((0, 5)))
    hand_z: float = 1.0
    reach: float = 0.8
    take_after: int = 15
    max_speed: float = 0.06
    birth_score: float = 0.5
    confirm_hits: int = 3
    transition: np.ndarray = field(default_factory=_default_transition)
    occlusion: bool = True
    occluder_width: float = 0.5
    clear_after: int = 5
    off_surface_held: bool = True
    merge_dist: float = 0.1
    merge_after: int = 5
    reclaim: bool = True
    appearance_gate: float = 0.7
    agent_appearance_gate: float = 0.7
    reid: bool = True
    reid_metres: float = 2.0
    reid_after: int = 5
    reid_penalty: float = 1.0
    sticky_holder: bool = True
    merge_held: bool = True
    merge_apart: bool = True
    view_spread: float = 0.15
    agent_step: float = 0.12
    held_rows_held: bool = True
    pick_after: int = 3
    ray_join: float = 0.1
    reid_walk: float = 2.0
    rest_metres: float = 0.05
    rest_after: int = 3
    hiding: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype=bool))
    stow_after: int = 30
    stow_metres: float = 0.6
    attr_memory: float = 0.98
    takeover_metres: float = 1.5
    takeover_gap: int = 30
    held_z_low: float = 0.0
    held_z_high: float = 1.3
    held_z_speed: float = 0.05
    held_z_step: float = 0.15


def fit_transition_probabilities(sequences: Iterable[np.ndarray], alpha: float = 1.0) -> np.ndarray:
    """Learn p(free at t+1 | free at t) of E_ST from training state sequences.

    Parameters
    ----------
    sequences : iterable of numpy.ndarray
        Each a (T,) int holder-index sequence of one object (0 = free, j = held by j).
    alpha : float
        Additive (Laplace) smoothing count per cell.

    Returns
    -------
    numpy.ndarray
        (2, 2) float64, ``p[u, v]`` with u, v = 1 for free, 0 for held; rows sum to 1.

    Examples
    --------
    >>> fit_transition_probabilities([np.array([0, 0, 0, 1, 1, 0])], alpha=0.0)
    array([[0.5       , 0.5       ],
           [0.33333333, 0.66666667]])
    """
    counts = np.full((2, 2), float(alpha))
    for seq in sequences:
        free = (np.asarray(seq) == 0).astype(np.int64)
        np.add.at(counts, (free[:-1], free[1:]), 1.0)
    rows = counts.sum(axis=1, keepdims=True)
    if np.any(rows == 0):
        msg = "fit_transition_probabilities: no transitions from one of the states; pass alpha > 0"
        raise BeliefKBError(msg)
    return counts / rows
