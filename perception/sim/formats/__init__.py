"""Exporters and importers of the simulator's files (COCO, AlphaPose, MOTChallenge, calibration, maps, truth)."""

from perception.sim.formats.alphapose import read_alphapose, write_alphapose
from perception.sim.formats.coco import read_coco_results, write_coco_results
from perception.sim.formats.mot import MotRows, read_mot, write_mot_det, write_mot_gt
from perception.sim.formats.truth import read_truth, truth_dict, write_truth
from perception.sim.formats.worldmap import (
    read_calibration,
    read_place_map,
    write_calibration,
    write_place_map,
)

__all__ = [
    "MotRows",
    "read_alphapose",
    "read_calibration",
    "read_coco_results",
    "read_mot",
    "read_place_map",
    "read_truth",
    "truth_dict",
    "write_alphapose",
    "write_calibration",
    "write_coco_results",
    "write_mot_det",
    "write_mot_gt",
    "write_place_map",
    "write_truth",
]


def __dir__() -> list[str]:
    return list(__all__)
