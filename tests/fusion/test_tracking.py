"""Single-view tracker, MOTChallenge files, and the SORT reference figure."""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pytest

from kb.errors import PerceptionInputError
from kb.fusion.motfile import MotBoxes, read_mot, write_mot
from kb.tracking import TrackerConfig, iou_matrix, track

DATA = Path(__file__).parent.parent / "data" / "mot15" / "TUD-Campus"
BENCH = Path(__file__).parent.parent.parent / "bench"


def walkers(n_frames=40):
    """Three well-separated boxes at constant velocity, detected in every frame."""
    frame, ident, box = [], [], []
    for t in range(n_frames):
        for k in range(3):
            frame.append(t)
            ident.append(k + 1)
            box.append([20 + 150 * k + 2 * t, 100 + t, 40, 100])
    b = np.array(box, dtype=np.float64)
    return MotBoxes(np.array(frame), np.array(ident), b, np.full(len(frame), 0.9))


def test_perfect_detections_give_one_track_per_walker():
    gt = walkers()
    dets = MotBoxes(gt.frame, np.full(len(gt.frame), -1), gt.box, gt.score)
    out = track(dets)
    assert sorted(set(out.ident.tolist())) == [1, 2, 3]
    for f in range(gt.n_frames):
        g, o = gt.box[gt.frame == f], out.box[out.frame == f]
        assert len(o) == 3
        assert iou_matrix(g, o).max(axis=1).min() > 0.9
    # identities never change: each output id always overlaps the same walker
    for k in (1, 2, 3):
        sel = out.ident == k
        first = np.argmax(iou_matrix(out.box[sel][:1], gt.box[gt.frame == out.frame[sel][0]]))
        walker_boxes = gt.box[gt.ident == first + 1]
        assert np.all(np.diag(iou_matrix(out.box[sel], walker_boxes[out.frame[sel]])) > 0.9)


def test_late_track_reported_from_its_min_hits_th_match():
    """Online trackers' rule: from the 3rd match, except in the first 3 frames."""
    gt = walkers()
    late = (gt.ident != 3) | (gt.frame >= 10)  # walker 3 appears at frame 10
    dets = MotBoxes(gt.frame[late], np.full(int(late.sum()), -1), gt.box[late], gt.score[late])
    out = track(dets)
    starts = sorted(int(out.frame[out.ident == k].min()) for k in set(out.ident.tolist()))
    assert starts == [0, 0, 12]
    full = track(dets, TrackerConfig(backfill=True))
    assert sorted(int(full.frame[full.ident == k].min()) for k in (1, 2, 3)) == [0, 0, 10]


def test_gap_is_interpolated_and_can_be_disabled():
    gt = walkers()
    drop = (gt.ident == 2) & (gt.frame >= 10) & (gt.frame < 14)
    dets = MotBoxes(gt.frame[~drop], gt.ident[~drop], gt.box[~drop], gt.score[~drop])
    filled = track(dets)
    assert len(filled.frame) == len(gt.frame)
    gaps = track(dets, TrackerConfig(max_gap=0))
    assert len(gaps.frame) == len(gt.frame) - 4


def test_short_run_after_a_gap_is_replaced_by_interpolation():
    """A run shorter than min_hits is dropped; the gaps around it are filled as one."""
    gt = walkers()
    # walker 2: frames 10-13 missing, 14-15 seen, 16-19 missing, then seen again
    f = gt.frame
    drop = (gt.ident == 2) & (f >= 10) & (f < 20) & (f != 14) & (f != 15)
    dets = MotBoxes(gt.frame[~drop], gt.ident[~drop], gt.box[~drop], gt.score[~drop])
    walker2 = gt.box[(gt.ident == 2) & (gt.frame == 30)]
    for cfg, interpolated in ((TrackerConfig(), True), (TrackerConfig(min_run=1), False)):
        out = track(dets, cfg)
        assert len(out.frame) == len(gt.frame)
        at30 = out.frame == 30
        ident = out.ident[at30][np.argmax(iou_matrix(walker2, out.box[at30])[0])]
        rows = (out.ident == ident) & np.isin(out.frame, [14, 15])
        assert rows.sum() == 2
        assert np.all((out.score[rows] == 0) == interpolated)
    no_gap = track(dets, TrackerConfig(max_gap=0))
    assert len(no_gap.frame) == len(gt.frame) - 10


def test_match_is_the_padded_optimum():
    """Same optimum as a brute force over all partial matchings priced max_cost/2 + max_cost/2."""
    import itertools

    from kb.tracking import _match

    def padded_total(cost, pairs, max_cost):
        n_pairs = len(pairs)
        return sum(cost[i, j] for i, j in pairs) + (sum(cost.shape) - 2 * n_pairs) * max_cost / 2

    rng = np.random.default_rng(0)
    for _ in range(40):
        cost = rng.uniform(0, 1.2, size=(int(rng.integers(1, 4)), int(rng.integers(1, 4))))
        pairs = _match(cost, 0.8)
        assert np.all(cost[pairs[:, 0], pairs[:, 1]] <= 0.8)
        best = min(
            padded_total(cost, list(zip(rows, cols, strict=True)), 0.8)
            for k in range(min(cost.shape) + 1)
            for rows in itertools.combinations(range(cost.shape[0]), k)
            for cols in itertools.permutations(range(cost.shape[1]), k)
            if all(cost[i, j] <= 0.8 for i, j in zip(rows, cols, strict=True))
        )
        assert padded_total(cost, pairs.tolist(), 0.8) == pytest.approx(best)
    assert _match(np.zeros((0, 3)), 0.8).shape == (0, 2)


def test_single_spurious_detection_is_not_reported():
    gt = walkers()
    box = np.vstack([gt.box, [[600, 10, 30, 60]]])
    dets = MotBoxes(np.append(gt.frame, 5), np.append(gt.ident, -1), box, np.append(gt.score, 0.99))
    out = track(dets)
    assert sorted(set(out.ident.tolist())) == [1, 2, 3]


def test_scores_outside_unit_interval_are_ignored(caplog):
    """Raw detector margins (not probabilities) count as confident detections."""
    gt = walkers()
    dets = MotBoxes(gt.frame, np.full(len(gt.frame), -1), gt.box, np.full(len(gt.frame), 0.2))
    assert len(track(dets).frame) == 0  # below the birth score: nothing starts
    raw = MotBoxes(dets.frame, dets.ident, dets.box, np.full(len(gt.frame), 12.0))
    ones = MotBoxes(dets.frame, dets.ident, dets.box, np.ones(len(gt.frame)))
    out = track(raw)
    assert np.array_equal(out.box, track(ones).box)
    assert "not [0, 1]" in caplog.text


def test_empty_input():
    empty = MotBoxes(np.zeros(0, np.int64), np.zeros(0, np.int64), np.zeros((0, 4)), np.zeros(0))
    assert len(track(empty).frame) == 0


def test_mot_files_round_trip_with_one_based_frames(tmp_path):
    path = tmp_path / "t.txt"
    write_mot(path, walkers(3))
    assert path.read_text().splitlines()[0].startswith("1,1,")
    back = read_mot(path)
    assert back.frame.min() == 0
    assert np.allclose(back.box, walkers(3).box[np.lexsort((walkers(3).ident, walkers(3).frame))])


@pytest.mark.parametrize(
    ("text", "match"),
    [
        ("1,-1,1,2,3\n", r"t.txt:1: row: found '1,-1,1,2,3'; expected 6 to 10 comma-separated columns"),
        ("1,-1,1,2,3,4,0.9\n0,-1,1,2,3,4,0.9\n", r"t.txt:2: frame: found '0'; expected an integer >= 1"),
        ("1,-1,a,2,3,4\n", r"t.txt:1: x: found 'a'; expected a number"),
    ],
)
def test_malformed_lines_name_file_and_line(tmp_path, text, match):
    path = tmp_path / "t.txt"
    path.write_text(text)
    with pytest.raises(PerceptionInputError, match=match):
        read_mot(path)


def test_deterministic_output(tmp_path):
    a, b = tmp_path / "a.txt", tmp_path / "b.txt"
    dets = read_mot(DATA / "det.txt")
    write_mot(a, track(dets))
    write_mot(b, track(dets))
    assert a.read_bytes() == b.read_bytes()


def test_cli_track(script_runner, tmp_path):
    out = tmp_path / "tracks.txt"
    result = script_runner.run(["beliefkb", "track", str(DATA / "det.txt"), "--out", str(out)])
    assert result.returncode == 0, result.stderr
    assert result.stdout == "71 frames, 321 detections -> 10 tracks, 320 boxes\n"
    assert read_mot(out).frame.max() == 70


def test_cli_track_bad_input_exits_2(script_runner, tmp_path):
    result = script_runner.run(["beliefkb", "track", str(tmp_path / "nope.txt"), "--out", "x"])
    assert result.returncode == 2
    assert result.stderr == (f"beliefkb: error: {tmp_path / 'nope.txt'}: cannot read: No such file or directory; "
                             "expected a MOTChallenge text file (frame,id,x,y,w,h[,score,...])\n")


@pytest.fixture
def bench_modules(monkeypatch):
    pytest.importorskip("trackeval")
    monkeypatch.syspath_prepend(str(BENCH))
    import mot_eval
    import sort_baseline

    yield mot_eval, sort_baseline
    for name in ("mot_eval", "sort_baseline"):
        sys.modules.pop(name, None)


def rows(b):
    return np.column_stack([b.frame, b.ident, b.box])


def test_sort_baseline_reproduces_published_figure(bench_modules):
    """SORT on TUD-Campus: MOTA 0.627, IDF1 0.606, 6 switches (data/mot15/README.md)."""
    mot_eval, sort_baseline = bench_modules
    dets, gt = read_mot(DATA / "det.txt"), read_mot(DATA / "gt.txt")
    out = sort_baseline.run_sort(dets.frame, dets.box, dets.score, dets.n_frames)
    m = mot_eval.evaluate(rows(gt), out)
    assert (round(m["MOTA"], 3), round(m["IDF1"], 3), m["IDSW"]) == (0.627, 0.606, 6)


def test_tracker_on_dev_sequence_regression(bench_modules):
    """Regression guard on development data (figures in docs/fusion.md)."""
    mot_eval, _ = bench_modules
    dets, gt = read_mot(DATA / "det.txt"), read_mot(DATA / "gt.txt")
    m = mot_eval.evaluate(rows(gt), rows(track(dets)))
    assert (round(m["MOTA"], 3), round(m["IDF1"], 3), m["IDSW"]) == (0.688, 0.713, 3)
