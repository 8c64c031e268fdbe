"""Benchmark of ``beliefkb track`` against SORT: MOTA, IDF1 and frames per second.

Run from the repository root (needs TrackEval: ``pip install --no-deps trackeval``)::

    python bench/bench_track.py [--repeats 30] [--json FILE]

Sequences:

- TUD-Campus (``tests/data/mot15``): real public detections; DEVELOPMENT data (the
  tracker was inspected on it, so its figures are not held-out results);
- synthetic seeds 0-19 (``bench/synth_mot.py``): never used while choosing options
  (the options were compared on seeds 100-111 only);
- TUD-Stadtmitte (``tests/data/mot15``, ground truth only, as shipped with py-motmetrics):
  real trajectories, never looked at while developing, with detections from the same
  synthetic detector model (seeds 0-9), since its real detections are not available.

Both trackers run in this process on the same detections; frames/s is the median over
``--repeats`` runs of the whole sequence (file reading not timed), in wall time and per
CPU-second of this process (less sensitive to other load on the machine).
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).parent))

from mot_eval import evaluate
from sort_baseline import run_sort
from synth_mot import detections_from_gt, synthetic_sequence

from kb.fusion.motfile import MotBoxes, read_mot
from kb.tracking import TrackerConfig, track

ROOT = Path(__file__).parent.parent
TUD = ROOT / "tests" / "data" / "mot15" / "TUD-Campus"
STADTMITTE = ROOT / "tests" / "data" / "mot15" / "TUD-Stadtmitte" / "gt.txt"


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
    ours = track(dets)
    no_gap = track(dets, TrackerConfig(max_gap=0))
    sort = run_sort(dets.frame, dets.box, dets.score, n)
    return {
        "frames": n,
        "ours": evaluate(_rows(gt), _rows(ours)),
        "ours_no_interpolation": evaluate(_rows(gt), _rows(no_gap)),
        "sort": evaluate(_rows(gt), sort),
        **dict(
            zip(("ours_fps", "ours_fps_cpu"), _fps(lambda: track(dets), n, repeats), strict=True)
        ),
        **dict(
            zip(
                ("sort_fps", "sort_fps_cpu"),
                _fps(lambda: run_sort(dets.frame, dets.box, dets.score, n), n, repeats),
                strict=True,
            )
        ),
    }


def _line(name: str, r: dict) -> str:
    o, g, s = r["ours"], r["ours_no_interpolation"], r["sort"]
    return (
        f"{name:<16} ours MOTA {o['MOTA']:.3f} IDF1 {o['IDF1']:.3f} | no-interp MOTA {g['MOTA']:.3f} "
        f"IDF1 {g['IDF1']:.3f} | SORT MOTA {s['MOTA']:.3f} IDF1 {s['IDF1']:.3f} | "
        f"fps ours {r['ours_fps']:.0f} SORT {r['sort_fps']:.0f} "
        f"(per CPU-s {r['ours_fps_cpu']:.0f} / {r['sort_fps_cpu']:.0f})"
    )


def _summary(name: str, runs: list[dict]) -> dict:
    """Mean metrics over sequences, how often ours beats SORT; printed as one line."""
    mean: dict = {
        key: {m: float(np.mean([r[key][m] for r in runs])) for m in ("MOTA", "IDF1", "IDSW")}
        for key in ("ours", "ours_no_interpolation", "sort")
    }
    mean["ours_fps"] = float(np.mean([r["ours_fps"] for r in runs]))
    mean["sort_fps"] = float(np.mean([r["sort_fps"] for r in runs]))
    mean["ours_fps_cpu"] = float(np.mean([r["ours_fps_cpu"] for r in runs]))
    mean["sort_fps_cpu"] = float(np.mean([r["sort_fps_cpu"] for r in runs]))
    mean["frames"] = int(sum(r["frames"] for r in runs))
    mean["ours_wins_mota"] = int(sum(r["ours"]["MOTA"] > r["sort"]["MOTA"] for r in runs))
    mean["ours_wins_idf1"] = int(sum(r["ours"]["IDF1"] > r["sort"]["IDF1"] for r in runs))
    print(_line(f"{name} x{len(runs)}", mean), flush=True)
    print(f"{name}: ours beats SORT on MOTA in {mean['ours_wins_mota']}/{len(runs)}, "
          f"IDF1 in {mean['ours_wins_idf1']}/{len(runs)}", flush=True)  # fmt: skip
    return mean


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=30)
    parser.add_argument("--seeds", type=int, default=20)
    parser.add_argument("--json", type=Path)
    args = parser.parse_args()
    results = {
        "TUD-Campus (dev)": measure(
            read_mot(TUD / "det.txt"), read_mot(TUD / "gt.txt"), args.repeats
        )
    }
    print(_line("TUD-Campus (dev)", results["TUD-Campus (dev)"]), flush=True)
    synth = [
        measure(*synthetic_sequence(seed), max(3, args.repeats // 10)) for seed in range(args.seeds)
    ]
    results[f"synthetic 0-{args.seeds - 1} (mean)"] = _summary("synthetic", synth)
    gt = read_mot(STADTMITTE)
    semi = [measure(detections_from_gt(gt, seed), gt, 3) for seed in range(10)]
    results["TUD-Stadtmitte gt + synthetic detector 0-9 (mean)"] = _summary("Stadtmitte", semi)
    if args.json:
        args.json.write_text(json.dumps(results, indent=1, sort_keys=True))


if __name__ == "__main__":
    main()
