"""The merge candidates of DuplicateRules._near_pairs equal the all-pairs computation, exactly."""

from __future__ import annotations

from types import SimpleNamespace

import numpy as np
import pytest

from kb.fusion.duplicates import DuplicateRules


def _all_pairs(pos: np.ndarray, h: np.ndarray, md: float, held: bool) -> tuple[np.ndarray, np.ndarray]:
    """The computation _near_pairs replaced: every pair's norm."""
    d = np.linalg.norm(pos[:, None, :] - pos[None, :, :], axis=2)
    near = (d < md) & (h[:, None] == 0) & (h[None, :] == 0)
    if held:
        near |= (h[:, None] > 0) & (h[:, None] == h[None, :])
    return np.nonzero(np.triu(near, k=1))


@pytest.mark.parametrize("held", [True, False])
def test_near_pairs_equal_all_pairs(held: bool) -> None:
    rng = np.random.default_rng(0)
    md = 0.1
    for trial in range(200):
        n = int(rng.integers(0, 40))
        pos = rng.uniform(0, 0.6, (n, 3))
        if n and trial % 3 == 0:  # pairs at exactly merge_dist and one ulp either side
            k = int(rng.integers(0, n))
            pos[k // 2 :: 3] = pos[k] + np.array([md, 0.0, 0.0]) * rng.choice([1, 1 + 1e-16, 1 - 1e-16])
        if n and trial % 5 == 0:
            pos[int(rng.integers(0, n))] = np.nan
        h = np.where(rng.random(n) < 0.3, rng.integers(1, 4, n), 0)
        live = np.flatnonzero(rng.random(n) < 0.9)
        fake = SimpleNamespace(objects=SimpleNamespace(pos=pos, holder=h),
                               cfg=SimpleNamespace(merge_dist=md, merge_held=held))  # fmt: skip
        got = DuplicateRules._near_pairs(fake, live)  # type: ignore[arg-type]
        want = _all_pairs(pos[live], h[live], md, held)
        assert np.array_equal(got[0], want[0])
        assert np.array_equal(got[1], want[1])
