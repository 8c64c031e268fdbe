"""Benchmark of ``beliefkb track`` against SORT: MOTA, IDF1, IDSW and frames per second.

Run from the repository root (needs TrackEval: ``pip install --no-deps trackeval``)::

    python bench/bench_track.py [--repeats 30] [--seeds 20] [--json FILE]

Sequences:

- TUD-Campus (``tests/data/mot15``): real public detections; DEVELOPMENT data (the
  tracker was inspected on it, so its figures are not held-out results);
- synthetic seeds ``0 .. --seeds - 1`` of each regime of ``bench/synth_mot.py`` (basic,
  clutter, moving): never used while choosing options (options were compared on seeds
  100-111 only);
- TUD-Stadtmitte (``tests/data/mot15``, ground truth and a tracker output, as shipped
  with py-motmetrics): the tracker output's boxes as stand-in detections (real boxes,
  identities and scores dropped; looked at once during development, see
  ``docs/fusion.md``), and the real trajectories with detections from the synthetic
  detector (basic and clutter, seeds 0-9), since its real detections are not available.

Both trackers run in this process on the same detections; frames/s is the median over
``--repeats`` runs of the whole sequence (file reading not timed; a tenth of the repeats
per synthetic sequence), in wall time and per CPU-second of this process (less
sensitive to other load on the machine). Summaries are medians over sequences, with the
number of sequences on which ours beats SORT.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).parent))

from mot_eval import evaluate
from sort_baseline import run_sort
from synth_mot import REGIMES, detections_from_gt, synthetic_sequence

from kb.fusion.motfile import MotBoxes, read_mot
from kb.tracking import TrackerConfig, track

ROOT = Path(__file__).parent.parent
TUD = ROOT / "tests" / "data" / "mot15" / "TUD-Campus"
STADTMITTE = ROOT / "tests" / "data" / "mot15" / "TUD-Stadtmitte" / "gt.txt"
STADTMITTE_BOXES = STADTMITTE.parent / "test.txt"
TRACKERS = ("ours", "ours_no_interpolation", "sort")


def _rows(b: MotBoxes) -> np.ndarray:
    return np.column_stack([b.frame, b.ident, b.box])


def _fps(run, n_frames: int, repeats: int) -> tuple[float, float]:
    """Frames per second of wall time and per CPU-second (median over ``repeats``)."""
    run()  # warm-up
    wall, cpu = [], []
    for _ in range(repeats):
        start, cpu_start = time.perf_counter(), time.process_time()
        run()
        wall.append(time.perf_counter() - start)
        cpu.append(time.process_time() - cpu_start)
    return n_frames / statistics.median(wall), n_frames / max(statistics.median(cpu), 1e-9)


def measure(dets: MotBoxes, gt: MotBoxes, repeats: int) -> dict:
    """Accuracy and speed of ours (default and without interpolation) and SORT."""
    n = dets.n_frames
    ours_fps = _fps(lambda: track(dets), n, repeats)
    sort_fps = _fps(lambda: run_sort(dets.frame, dets.box, dets.score, n), n, repeats)
    return {
        "frames": n,
        "ours": evaluate(_rows(gt), _rows(track(dets))),
        "ours_no_interpolation": evaluate(_rows(gt), _rows(track(dets, TrackerConfig(max_gap=0)))),
        "sort": evaluate(_rows(gt), run_sort(dets.frame, dets.box, dets.score, n)),
        "ours_fps": ours_fps[0], "ours_fps_cpu": ours_fps[1],
        "sort_fps": sort_fps[0], "sort_fps_cpu": sort_fps[1],
    }  # fmt: skip


def _line(name: str, r: dict) -> str:
    o, g, s = r["ours"], r["ours_no_interpolation"], r["sort"]
    return (
        f"{name:<22} ours MOTA {o['MOTA']:.3f} IDF1 {o['IDF1']:.3f} IDSW {o['IDSW']:g} "
        f"FP {o['FP']:g} FN {o['FN']:g} | no-interp {g['MOTA']:.3f}/{g['IDF1']:.3f} | "
        f"SORT MOTA {s['MOTA']:.3f} IDF1 {s['IDF1']:.3f} IDSW {s['IDSW']:g} FP {s['FP']:g} "
        f"FN {s['FN']:g} | fps ours {r['ours_fps']:.0f} SORT {r['sort_fps']:.0f} "
        f"(per CPU-s {r['ours_fps_cpu']:.0f} / {r['sort_fps_cpu']:.0f})"
    )


def _summary(name: str, runs: list[dict]) -> dict:
    """Median metrics over sequences and how often ours beats SORT; printed."""
    keys = ("MOTA", "IDF1", "IDSW", "FP", "FN")
    med: dict = {k: {m: float(np.median([r[k][m] for r in runs])) for m in keys} for k in TRACKERS}
    for k in ("ours_fps", "sort_fps", "ours_fps_cpu", "sort_fps_cpu"):
        med[k] = float(np.median([r[k] for r in runs]))
    med["frames"] = int(sum(r["frames"] for r in runs))
    med["sequences"] = len(runs)
    for m in ("MOTA", "IDF1"):
        med[f"ours_wins_{m.lower()}"] = int(sum(r["ours"][m] > r["sort"][m] for r in runs))
    med["ours_wins_both"] = int(
        sum(r["ours"]["MOTA"] > r["sort"]["MOTA"] and r["ours"]["IDF1"] > r["sort"]["IDF1"]
            for r in runs)
    )  # fmt: skip
    med["ours_faster"] = int(sum(r["ours_fps_cpu"] > r["sort_fps_cpu"] for r in runs))
    print(_line(f"{name} median", med), flush=True)
    print(
        f"{name}: ours beats SORT on MOTA in {med['ours_wins_mota']}/{len(runs)}, IDF1 in "
        f"{med['ours_wins_idf1']}/{len(runs)}, both in {med['ours_wins_both']}/{len(runs)}; "
        f"faster per CPU-s in {med['ours_faster']}/{len(runs)}",
        flush=True,
    )
    return med


def _per_seed(name: str, runs: list[dict]) -> None:
    """One line per seed: MOTA / IDF1 / IDSW of ours and SORT."""
    for seed, r in enumerate(runs):
        o, s = r["ours"], r["sort"]
        print(f"  {name} seed {seed:2d}: ours {o['MOTA']:.3f}/{o['IDF1']:.3f}/{o['IDSW']} "
              f"SORT {s['MOTA']:.3f}/{s['IDF1']:.3f}/{s['IDSW']}", flush=True)  # fmt: skip


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=30)
    parser.add_argument("--seeds", type=int, default=20)
    parser.add_argument("--json", type=Path)
    args = parser.parse_args()
    print(f"load average at start: {os.getloadavg()}", flush=True)
    tud = measure(read_mot(TUD / "det.txt"), read_mot(TUD / "gt.txt"), args.repeats)
    print(_line("TUD-Campus (dev)", tud), flush=True)
    results: dict = {"TUD-Campus (dev)": tud}
    few = max(3, args.repeats // 10)
    for regime in REGIMES:
        runs = [measure(*synthetic_sequence(s, regime=regime), few) for s in range(args.seeds)]
        _per_seed(regime, runs)
        results[f"synthetic {regime}"] = {"summary": _summary(f"synthetic {regime}", runs),
                                          "per_seed": runs}  # fmt: skip
    gt, boxes = read_mot(STADTMITTE), read_mot(STADTMITTE_BOXES)
    dets = MotBoxes(
        boxes.frame, np.full(len(boxes.frame), -1), boxes.box, np.ones(len(boxes.frame))
    )
    name = "TUD-Stadtmitte tracker boxes"
    results[name] = measure(dets, gt, args.repeats)
    print(_line(name, results[name]), flush=True)
    for regime in ("basic", "clutter"):
        runs = [measure(detections_from_gt(gt, s, regime), gt, few) for s in range(10)]
        results[f"TUD-Stadtmitte gt + {regime} detector"] = {
            "summary": _summary(f"Stadtmitte {regime}", runs), "per_seed": runs}  # fmt: skip
    results["load_average_end"] = list(os.getloadavg())
    print(f"load average at end: {results['load_average_end']}", flush=True)
    if args.json:
        tmp = args.json.with_suffix(".tmp")
        tmp.write_text(json.dumps(results, indent=1, sort_keys=True))
        os.replace(tmp, args.json)


if __name__ == "__main__":
    main()
