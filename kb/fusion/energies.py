r"""The energy terms of the joint parse graph, one function per term of the paper.

Each function is vectorised over candidate pairs: it takes the ``N`` entities of the
joint parse graph :math:`pg_t` (rows) and the ``M`` proposals of one robot parse graph
:math:`\tilde{pg}^k_t` (columns) and returns an ``(N, M)`` float64 cost matrix, ready
for :mod:`kb.fusion.assignment`. Per-proposal terms (the likelihood) return ``(M,)``.
:func:`total_energy` adds them exactly as Eqs. (10), (11) and (19) add them, each
multiplied by a weight of :class:`kb.fusion.config.EnergyWeights` (default 1, which is
the paper).

Symbols (as printed in Yuan et al., ICRA 2020, Section III):

=================  ==========================================================
symbol             meaning
=================  ==========================================================
``b``              box or position of an object (pixels or metres)
``kappa``          position of an agent's body key points (same unit as ``b``)
``s``              holder index: 0 = not held, ``j`` = held by agent ``j``
``tau``            speed threshold of the motion term (unit of ``b`` per step)
``phi``            appearance feature vector, (D,)
``lam``            3D world position :math:`\Lambda`, metres
``f``              back-projection from a view's image plane to world coordinates
``a``              attribute class indices, one per attribute key
``p``              probability (detection score, classifier output, transition)
=================  ==========================================================
"""

from __future__ import annotations

import logging
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import scipy as sp

from kb.fusion.config import EnergyWeights

log = logging.getLogger(__name__)

__all__ = [
    "EnergyTerms",
    "agent_motion_energy",
    "appearance_energy",
    "attribute_energy",
    "classification_energy",
    "detection_energy",
    "mean_pool_features",
    "motion_energy",
    "spatial_energy",
    "total_energy",
    "transition_energy",
]

#: Smallest probability fed to a logarithm (keeps energies finite; see Notes of each term).
P_FLOOR = 1e-12


def _pairwise_distance(x: np.ndarray, y: np.ndarray) -> np.ndarray:
    """Euclidean distance between the rows of ``x`` (N, D) and ``y`` (M, D) -> (N, M)."""
    if x.shape[1] == 0:
        return np.zeros((len(x), len(y)))
    return sp.spatial.distance.cdist(x, y)


def motion_energy(
    b_next: np.ndarray,
    b: np.ndarray,
    s: np.ndarray,
    kappa_next: np.ndarray,
    kappa: np.ndarray,
    tau: float,
) -> np.ndarray:
    r"""Object motion consistency E_{L_o}, Eq. (12) of Yuan et al., ICRA 2020.

    .. math::

        E_{L_o}(b^i_{t+1}, b^i_t, s^i_t) =
        \begin{cases}
        \delta(\mathcal{D}(b^i_{t+1}, b^i_t) > \tau) & s^i_t = 0 \\
        \delta(\mathcal{D}(\kappa^j_{t+1}, \kappa^j_t) > \tau) & s^i_t = j
        \end{cases}

    where

    - ``b_next`` : (M, P) candidate positions :math:`b_{t+1}` (proposals);
    - ``b`` : (N, P) positions :math:`b^i_t` of the entities;
    - ``s`` : (N,) int holder index :math:`s^i_t` (0 = free, ``j`` >= 1 = agent ``j``);
    - ``kappa_next``, ``kappa`` : (N_h, P) agent positions at ``t+1`` and ``t``
      (row ``j - 1`` is agent ``j``);
    - ``tau`` : speed threshold, unit of ``b`` per step.

    Returns
    -------
    numpy.ndarray
        (N, M) float64 of 0.0 / 1.0.

    Notes
    -----
    A held object moves with its holder: its expected position at ``t+1`` is
    :math:`b^i_t + \kappa^j_{t+1} - \kappa^j_t`, and the indicator compares the
    candidate with that position. When the candidate sits where the holder carried the
    object this is the paper's second case; it also tells candidates apart, which the
    printed case (independent of the candidate) cannot.

    Examples
    --------
    >>> b = np.array([[0.0, 0.0], [5.0, 0.0]]); s = np.array([0, 1])
    >>> kappa, kappa_next = np.array([[5.0, 1.0]]), np.array([[9.0, 1.0]])
    >>> motion_energy(np.array([[0.5, 0.0], [9.0, 0.0]]), b, s, kappa_next, kappa, tau=1.0)
    array([[0., 1.],
           [1., 0.]])
    """
    s = np.asarray(s, dtype=np.int64)
    expected = np.asarray(b, dtype=np.float64).copy()
    held = s > 0
    if held.any():
        shift = np.asarray(kappa_next, np.float64) - np.asarray(kappa, np.float64)
        expected[held] += shift[s[held] - 1]
    distance = _pairwise_distance(expected, np.asarray(b_next, dtype=np.float64))
    return (distance > tau).astype(np.float64)


def agent_motion_energy(kappa_next: np.ndarray, kappa: np.ndarray, tau: float) -> np.ndarray:
    r"""Agent motion consistency E_{L_h}, Eq. (12) of Yuan et al., ICRA 2020.

    .. math::

        E_{L_h}(\kappa^j_{t+1}, \kappa^j_t) = \delta(\mathcal{D}(\kappa^j_{t+1}, \kappa^j_t) > \tau)

    where

    - ``kappa_next`` : (M, P) candidate key-point positions (flattened poses or centres);
    - ``kappa`` : (N, P) key-point positions of the agents at ``t``;
    - ``tau`` : speed threshold, unit of ``kappa`` per step.

    Returns
    -------
    numpy.ndarray
        (N, M) float64 of 0.0 / 1.0.

    Examples
    --------
    >>> agent_motion_energy(np.array([[0.0, 0.0], [3.0, 4.0]]), np.array([[0.0, 1.0]]), tau=2.0)
    array([[0., 1.]])
    """
    distance = _pairwise_distance(np.asarray(kappa, np.float64), np.asarray(kappa_next, np.float64))
    return (distance > tau).astype(np.float64)


def transition_energy(s_next: np.ndarray, s: np.ndarray, p: np.ndarray) -> np.ndarray:
    r"""State transition consistency E_{ST}, Eq. (13) of Yuan et al., ICRA 2020.

    .. math::

        E_{ST}(s^i_{t+1}, s^i_t) = -\log p(\delta(s^i_{t+1} = 0) \mid \delta(s^i_t = 0))

    where

    - ``s_next`` : (M,) int candidate states :math:`s_{t+1}` (0 = free, ``j`` = held);
    - ``s`` : (N,) int states :math:`s^i_t`;
    - ``p`` : (2, 2) float transition probabilities learned from training scenes,
      ``p[u, v]`` = p(free at t+1 = v | free at t = u), rows summing to 1
      (see :func:`kb.fusion.config.fit_transition_probabilities`).

    Returns
    -------
    numpy.ndarray
        (N, M) float64, non-negative.

    Notes
    -----
    Probabilities are floored at ``P_FLOOR`` so that a transition never seen in training
    costs a large finite energy instead of ``inf``.

    Examples
    --------
    >>> p = np.array([[0.9, 0.1], [0.2, 0.8]])
    >>> np.round(transition_energy(np.array([0, 2]), np.array([0]), p), 4)
    array([[0.2231, 1.6094]])
    """
    free_next = (np.asarray(s_next) == 0).astype(np.int64)
    free = (np.asarray(s) == 0).astype(np.int64)
    prob = np.asarray(p, dtype=np.float64)[free[:, None], free_next[None, :]]
    return -np.log(np.maximum(prob, P_FLOOR))


def mean_pool_features(phi: np.ndarray, entity: np.ndarray, n_entities: int) -> np.ndarray:
    r"""Joint appearance features by mean pooling over views (Section III-A, E_A).

    .. math::

        \phi^e_t = \frac{1}{|V_e|} \sum_{k \in V_e} \phi^{e,k}_t

    where

    - ``phi`` : (M, D) features of all proposals of all views;
    - ``entity`` : (M,) int index of the joint entity each proposal is assigned to;
    - ``n_entities`` : number of joint entities ``N``.

    Returns
    -------
    numpy.ndarray
        (N, D) float64; rows of entities without any proposal are zero.

    Examples
    --------
    >>> mean_pool_features(np.array([[1.0, 0.0], [0.0, 1.0], [1.0, 1.0]]), np.array([0, 0, 2]), 3)
    array([[0.5, 0.5],
           [0. , 0. ],
           [1. , 1. ]])
    """
    phi = np.asarray(phi, dtype=np.float64)
    total = np.zeros((n_entities, phi.shape[1]))
    np.add.at(total, np.asarray(entity, dtype=np.int64), phi)
    count = np.bincount(np.asarray(entity, dtype=np.int64), minlength=n_entities)
    return total / np.maximum(count, 1)[:, None]


def appearance_energy(phi: np.ndarray, phi_tilde: np.ndarray) -> np.ndarray:
    r"""Appearance consistency E_A, Eq. (14) of Yuan et al., ICRA 2020.

    .. math::

        E_A(pg_t, \tilde{pg}_t) = \sum_{e \in O_t \cup H_t} \lVert \phi^e_t - \phi^{\tilde{e}}_t \rVert_2

    where

    - ``phi`` : (N, D) joint features :math:`\phi^e_t` (see :func:`mean_pool_features`);
    - ``phi_tilde`` : (M, D) features :math:`\phi^{\tilde{e}}_t` of one view's proposals.

    Returns
    -------
    numpy.ndarray
        (N, M) float64: the summand for each (entity, proposal) pair.

    Examples
    --------
    >>> appearance_energy(np.array([[0.0, 0.0]]), np.array([[3.0, 4.0], [0.0, 0.0]]))
    array([[5., 0.]])
    """
    return _pairwise_distance(np.asarray(phi, np.float64), np.asarray(phi_tilde, np.float64))


def spatial_energy(
    lam: np.ndarray, lam_tilde: np.ndarray, f: Callable[[np.ndarray], np.ndarray]
) -> np.ndarray:
    r"""Spatial consistency E_S, Eq. (15) of Yuan et al., ICRA 2020.

    .. math::

        E_S(pg_t, \tilde{pg}_t) = \sum_{e \in O_t \cup H_t} \lVert \Lambda^e_t - f(\Lambda^{\tilde{e}}_t) \rVert_2

    where

    - ``lam`` : (N, 3) world positions :math:`\Lambda^e_t` of the joint entities, metres;
    - ``lam_tilde`` : (M, 2) image points :math:`\Lambda^{\tilde{e}}_t` of one view, pixels;
    - ``f`` : back-projection of that view, (M, 2) pixels -> (M, 3) metres (the
      calibration's image-to-world map).

    Returns
    -------
    numpy.ndarray
        (N, M) float64, metres.

    Examples
    --------
    >>> to_floor = lambda uv: np.column_stack([uv / 100.0, np.zeros(len(uv))])
    >>> spatial_energy(np.array([[1.0, 1.0, 0.0]]), np.array([[100.0, 100.0], [400.0, 500.0]]), to_floor)
    array([[0., 5.]])
    """
    world = np.asarray(f(np.asarray(lam_tilde, dtype=np.float64)), dtype=np.float64)
    return _pairwise_distance(np.asarray(lam, np.float64), world)


def attribute_energy(a: np.ndarray, a_tilde: np.ndarray) -> np.ndarray:
    r"""Attribute consistency E_{Attr}, Eq. (16) of Yuan et al., ICRA 2020.

    .. math::

        E_{Attr}(pg_t, \tilde{pg}_t) = \sum_{i=1}^{N_o} \delta(a^i_t \neq \tilde{a}^i_t)

    where

    - ``a`` : (N, K) int attribute classes of the joint entities (one column per key,
      e.g. colour and material; -1 = unknown);
    - ``a_tilde`` : (M, K) int attribute classes of one view's proposals (-1 = unknown).

    Returns
    -------
    numpy.ndarray
        (N, M) float64 of 0.0 / 1.0: 1 when some known attribute differs.

    Notes
    -----
    An attribute that is unknown on either side (-1) is not evidence of a difference.

    Examples
    --------
    >>> attribute_energy(np.array([[0, 2], [1, -1]]), np.array([[0, 2], [1, 0]]))
    array([[0., 1.],
           [1., 0.]])
    """
    a = np.asarray(a, dtype=np.int64)
    a_tilde = np.asarray(a_tilde, dtype=np.int64)
    differs = np.zeros((len(a), len(a_tilde)), dtype=bool)
    for k in range(a.shape[1]):  # one (N, M) comparison per key: keys are few, pairs many
        ak, bk = a[:, k], a_tilde[:, k]
        d = ak[:, None] != bk[None, :]
        if np.count_nonzero(ak < 0):  # unknown: no evidence of a difference
            d[ak < 0] = False
        if np.count_nonzero(bk < 0):
            d[:, bk < 0] = False
        differs |= d
    return differs.astype(np.float64)


def detection_energy(p: np.ndarray) -> np.ndarray:
    r"""Detection likelihood E_D, Eq. (19) of Yuan et al., ICRA 2020.

    .. math::

        E_D(b^i_t, \phi^i_t) = -\log p(b^i_t, \phi^i_t \mid I^k_t)

    where ``p`` : (M,) detector or pose-estimator score of each proposal, in [0, 1].

    Returns
    -------
    numpy.ndarray
        (M,) float64, non-negative.

    Notes
    -----
    The paper says only that E_D "can be calculated by the score"; we read the score as a
    probability. Scores are floored at ``P_FLOOR`` so the energy stays finite.

    Examples
    --------
    >>> np.round(detection_energy(np.array([1.0, 0.5])), 4)
    array([-0.    ,  0.6931])
    """
    return -np.log(np.maximum(np.asarray(p, dtype=np.float64), P_FLOOR))


def classification_energy(p: np.ndarray, a: np.ndarray) -> np.ndarray:
    r"""Attribute classification likelihood E_C, Eq. (19) of Yuan et al., ICRA 2020.

    .. math::

        E_C(b^i_t, \phi^i_t, a^i_t) = -\log p(a^i_t \mid b^i_t, \phi^i_t)

    where

    - ``p`` : (M, C) classifier probabilities of one attribute key for each proposal;
    - ``a`` : (N,) int class of that attribute for each joint entity (-1 = unknown).

    Returns
    -------
    numpy.ndarray
        (N, M) float64: energy of proposal ``m`` showing entity ``n``'s attribute class.

    Notes
    -----
    Unknown classes (-1) cost 0. Probabilities are floored at ``P_FLOOR``.

    Examples
    --------
    >>> np.round(classification_energy(np.array([[0.5, 0.5], [1.0, 0.0]]), np.array([1, -1])), 4)
    array([[ 0.6931, 27.631 ],
           [ 0.    ,  0.    ]])
    """
    p = np.asarray(p, dtype=np.float64)
    a = np.asarray(a, dtype=np.int64)
    energy = -np.log(np.maximum(p[:, np.maximum(a, 0)].T, P_FLOOR))
    energy[a < 0] = 0.0
    return energy


@dataclass(frozen=True, slots=True)
class EnergyTerms:
    """The evaluated terms for one view and frame; ``None`` = term not available.

    Pairwise terms are (N, M); ``detection`` is (M,) and is broadcast over entities.
    """

    motion: np.ndarray | None = None
    agent_motion: np.ndarray | None = None
    transition: np.ndarray | None = None
    appearance: np.ndarray | None = None
    spatial: np.ndarray | None = None
    attribute: np.ndarray | None = None
    detection: np.ndarray | None = None
    classification: np.ndarray | None = None


def total_energy(terms: EnergyTerms, weights: EnergyWeights, shape: tuple[int, int]) -> np.ndarray:
    r"""Pairwise energy: Eq. (10) + Eq. (11) + Eq. (19) of Yuan et al., ICRA 2020.

    .. math::

        E = w_L (E_{L_o} + E_{L_h}) + w_{ST} E_{ST} + w_A E_A + w_S E_S
            + w_{Attr} E_{Attr} + w_D E_D + w_C E_C

    where ``terms`` holds the evaluated terms (absent ones add 0), ``weights`` the
    weights (all 1 by default, which is the paper's unweighted sum) and ``shape`` is
    ``(N, M)``.

    Returns
    -------
    numpy.ndarray
        (N, M) float64.

    Examples
    --------
    >>> t = EnergyTerms(motion=np.array([[0.0, 1.0]]), detection=np.array([0.5, 0.0]))
    >>> total_energy(t, EnergyWeights(), (1, 2))
    array([[0.5, 1. ]])
    """
    w = weights
    energy = np.zeros(shape, dtype=np.float64)
    for weight, term in (
        (w.motion, terms.motion),
        (w.motion, terms.agent_motion),
        (w.transition, terms.transition),
        (w.appearance, terms.appearance),
        (w.spatial, terms.spatial),
        (w.attribute, terms.attribute),
        (w.detection, terms.detection),
        (w.classification, terms.classification),
    ):
        if term is not None and weight != 0.0:
            energy += weight * term
    return energy
