"""beliefkb fit: E_ST and the grid, params.json round trip and errors."""

from __future__ import annotations

import json

import numpy as np
import pytest

from kb.errors import BeliefKBError
from kb.fusion.config import FusionConfig
from kb.fusion.fit import fit_params, load_params, save_params


def _held() -> np.ndarray:
    hb = np.full((10, 2), -1)
    hb[3:6, 0] = 1  # object 0 held by agent 1 for three frames
    return hb


def test_fit_picks_the_best_grid_point_and_fits_transitions() -> None:
    grid = ((8, 0.8), (15, 0.6), (25, 1.0))
    fit = fit_params([_held()], lambda c: -abs(c.take_after - 15), ["train:1"], grid=grid)
    assert (fit.config.take_after, fit.config.reach) == (15, 0.6)
    assert [g[:2] for g in fit.grid] == [(8, 0.8), (15, 0.6), (25, 1.0)]
    # 18 transitions: free->free 14 (+1), free->held 1 (+1), held->held 2 (+1), held->free 1 (+1)
    p = fit.config.transition
    assert p[1, 0] == pytest.approx(2 / 17)
    assert p[0, 0] == pytest.approx(3 / 5)


def test_params_round_trip(tmp_path) -> None:  # type: ignore[no-untyped-def]
    fit = fit_params([_held()], lambda c: c.reach, ["train:1"], grid=((10, 0.7), (20, 0.9)))
    path = tmp_path / "params.json"
    save_params(path, fit)
    cfg = load_params(path)
    assert cfg.take_after == 20
    assert cfg.reach == 0.9
    assert np.allclose(cfg.transition, fit.config.transition)
    assert json.loads(path.read_text())["train"] == ["train:1"]
    assert not list(tmp_path.glob(".params.json.*"))  # no temp file left behind


def test_bad_params_raise(tmp_path) -> None:  # type: ignore[no-untyped-def]
    bad = tmp_path / "bad.json"
    bad.write_text('{"transition": [[1, 2, 3]]}')
    with pytest.raises(BeliefKBError, match="transition"):
        load_params(bad)
    with pytest.raises(BeliefKBError, match="cannot read"):
        load_params(tmp_path / "missing.json")
    with pytest.raises(BeliefKBError, match="no training scenes"):
        fit_params([], lambda c: 0.0, [])
    assert load_params(_write(tmp_path)).take_after == 3


def _write(tmp_path):  # type: ignore[no-untyped-def]
    p = tmp_path / "ok.json"
    p.write_text(json.dumps({"take_after": 3}))
    return p


def test_default_config_unchanged_by_empty_params(tmp_path) -> None:  # type: ignore[no-untyped-def]
    p = tmp_path / "empty.json"
    p.write_text("{}")
    assert load_params(p).take_after == FusionConfig().take_after
