"""The (cx, cy, w, h) Kalman filter of the tracker against the textbook 8x8 equations."""

from __future__ import annotations

import numpy as np

from kb import tracking_kalman as kf

SP, SV = kf.STD_POSITION, kf.STD_VELOCITY


def full(mean, cov):
    """(8,) mean and (8, 8) covariance from the filter's (4, 2, 2) blocks."""
    p = np.zeros((8, 8))
    for c in range(4):
        p[np.ix_([c, c + 4], [c, c + 4])] = cov[c]
    return mean, p


def reference_step(mean, p, z):
    """BoT-SORT's predict + update written with dense matrices (noise from w and h)."""
    f = np.eye(8)
    f[:4, 4:] = np.eye(4)
    w, h = mean[2], mean[3]
    q = np.diag(np.square([SP * w, SP * h, SP * w, SP * h, SV * w, SV * h, SV * w, SV * h]))
    mean, p = f @ mean, f @ p @ f.T + q
    w, h = mean[2], mean[3]
    r = np.diag(np.square([SP * w, SP * h, SP * w, SP * h]))
    hm = np.eye(4, 8)
    s = hm @ p @ hm.T + r
    gain = p @ hm.T @ np.linalg.inv(s)
    return mean + gain @ (z - hm @ mean), (np.eye(8) - gain @ hm) @ p


def test_matches_dense_equations_over_a_random_walk():
    rng = np.random.default_rng(0)
    z0 = np.array([[100.0, 200.0, 40.0, 100.0], [300.0, 150.0, 20.0, 60.0]])
    mean, cov = kf.initiate(z0)
    ref = [full(mean[k], cov[k]) for k in range(2)]
    for _ in range(15):
        z = z0 + rng.normal(0, 3, size=z0.shape)
        mean, cov = kf.predict(mean, cov)
        mean, cov = kf.update(mean, cov, z)
        for k in range(2):
            ref[k] = reference_step(*ref[k], z[k])
            got_mean, got_cov = full(mean[k], cov[k])
            assert np.allclose(got_mean, ref[k][0])
            assert np.allclose(got_cov, ref[k][1])


def test_width_follows_detections_at_the_rate_of_height():
    """A track born wide narrows as fast (relatively) as a tall one shrinks."""
    mean, cov = kf.initiate(np.array([[0.0, 0.0, 160.0, 240.0]]))
    for _ in range(10):
        mean, cov = kf.predict(mean, cov)
        mean, cov = kf.update(mean, cov, np.array([[0.0, 0.0, 80.0, 240.0]]))
    assert abs(mean[0, 2] - 80.0) < 8.0
    assert abs(mean[0, 3] - 240.0) < 1.0


def test_box_state_round_trip():
    box = np.array([[10.0, 20.0, 30.0, 60.0]])
    assert np.allclose(kf.to_state(box), [[25.0, 50.0, 30.0, 60.0]])
    assert np.allclose(kf.to_box(kf.to_state(box)), box)
