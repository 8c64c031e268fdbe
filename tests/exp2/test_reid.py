"""Person re-identification by appearance (queries.exp2_reid) on synthetic features."""

from __future__ import annotations

import numpy as np

from queries.exp2_reid import MIN_SIZE, _cluster


def test_leader_clustering_recovers_three_people_and_drops_rare_noise() -> None:
    rng = np.random.default_rng(0)
    base = np.linalg.qr(rng.standard_normal((32, 3)))[0].T  # three orthonormal embeddings
    who = rng.integers(0, 3, size=600)
    noise = rng.standard_normal((600, 32))
    feats = base[who] + 0.15 * noise / np.linalg.norm(noise, axis=1, keepdims=True)
    outliers = rng.standard_normal((5, 32))
    labels = _cluster(np.concatenate([feats, outliers / np.linalg.norm(outliers, axis=1, keepdims=True)]))
    assert set(labels[:600].tolist()) == {0, 1, 2}
    # one label per person, the same for all of that person's detections
    for p in range(3):
        assert len(set(labels[:600][who == p].tolist())) == 1
    assert (labels[600:] == -1).all() and MIN_SIZE > 5
