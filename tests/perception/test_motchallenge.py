"""The one MOTChallenge text parser (perception/motchallenge.py) and its three users.

Every malformed case is checked for its exact message (FILE:LINE: FIELD: found ...; expected
...), and the three readers (tracker input, detection files, simulator exports) are checked to
report the same message for the same file.
"""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest

from kb.errors import PerceptionInputError
from perception.motchallenge import read_mot_table

GOOD = "1,-1,10.5,20,5,8,0.9,-1,-1,-1"


def _file(tmp_path: Path, *lines: str, name: str = "det.txt") -> Path:
    path = tmp_path / name
    path.write_text("".join(line + "\n" for line in lines))
    return path


def test_rows_read_in_file_order_with_line_numbers_and_defaults(tmp_path: Path):
    path = _file(tmp_path, GOOD, "", " 3 , 7 , 1 , 2 , 3 , 4 ", "2,5,1,2,3,4,1,2,0.5,7")
    t = read_mot_table(path)
    assert len(t) == 3
    assert t.line.tolist() == [1, 3, 4]
    assert t.frame.tolist() == [0, 2, 1]  # 0-based, file order kept
    assert t.ident.tolist() == [-1, 7, 5]
    assert t.box.tolist() == [[10.5, 20, 5, 8], [1, 2, 3, 4], [1, 2, 3, 4]]
    assert t.score.tolist() == [0.9, 1.0, 1.0]  # absent score column reads as 1
    assert t.extra.tolist() == [[-1, -1, -1], [-1, -1, -1], [2, 0.5, 7]]


def test_a_byte_order_mark_is_not_part_of_the_first_frame(tmp_path: Path):
    path = tmp_path / "det.txt"
    path.write_bytes(b"\xef\xbb\xbf" + GOOD.encode() + b"\r\n")
    assert read_mot_table(path).frame.tolist() == [0]


def test_empty_file_gives_an_empty_table(tmp_path: Path):
    t = read_mot_table(_file(tmp_path, ""))
    assert len(t) == 0
    assert t.box.shape == (0, 4)
    assert t.extra.shape == (0, 3)


MALFORMED = [
    ("1,-1,1,2,3", "row: found '1,-1,1,2,3'; expected 6 to 10 comma-separated columns "
                   "frame,id,x,y,w,h[,score,...] (found 5)"),
    ("1,-1,1,2,3,4,0.5,-1,-1,-1,9", "row: found '1,-1,1,2,3,4,0.5,-1,-1,-1,9'; expected 6 to 10 "
                                    "comma-separated columns frame,id,x,y,w,h[,score,...] (found 11)"),
    ("1,-1,10,20,abc,20,0.9,-1,-1,-1", "w: found 'abc'; expected a number"),
    ("1,-1,10,20,5,5,0.9,-1,x,-1", "column 9: found 'x'; expected a number"),
    ("1,-1,10,,5,5,0.9", "y: found ''; expected a number"),
    ("1,-1,nan,20,5,5,0.9", "x: found 'nan'; expected a finite number"),
    ("1,-1,10,20,5,5,inf", "score: found 'inf'; expected a finite number"),
    ("0,-1,1,2,3,4,0.5", "frame: found '0'; expected an integer >= 1 (MOTChallenge frames start at 1)"),
    ("1.5,-1,1,2,3,4,0.5", "frame: found '1.5'; expected an integer >= 1 (MOTChallenge frames start at 1)"),
    ("1,2.5,1,2,3,4,0.5", "id: found '2.5'; expected an integer (-1 for detections)"),
    ("1,-1,1,2,-3,4,0.5", "w: found '-3'; expected a width/height >= 0"),
    ("1,-1,1,2,3,-4,0.5", "h: found '-4'; expected a width/height >= 0"),
]


@pytest.mark.parametrize(("text", "expected"), MALFORMED)
def test_each_malformed_row_is_named_by_file_line_and_field(tmp_path: Path, text: str, expected: str):
    path = _file(tmp_path, GOOD, GOOD, text, GOOD)
    with pytest.raises(PerceptionInputError, match=re.escape(f"{path}:3: {expected}")):
        read_mot_table(path)


def test_the_first_bad_row_in_file_order_is_reported(tmp_path: Path):
    path = _file(tmp_path, GOOD, "1,-1,1,2,3,4,1.5", "0,-1,1,2,3,4,0.5")
    with pytest.raises(PerceptionInputError, match=re.escape(f"{path}:2: score: found '1.5'; expected a detection")):
        read_mot_table(path, scores=(0.0, 1.0))


def test_score_range_is_the_callers_rule(tmp_path: Path):
    path = _file(tmp_path, "1,-1,1,2,3,4,12.5")
    assert read_mot_table(path).score.tolist() == [12.5]
    with pytest.raises(PerceptionInputError,
                       match=re.escape(f"{path}:1: score: found '12.5'; expected a detection score in [0, 1]")):
        read_mot_table(path, scores=(0.0, 1.0))


def test_unreadable_files(tmp_path: Path):
    missing = tmp_path / "nope.txt"
    with pytest.raises(PerceptionInputError, match=re.escape(
            f"{missing}: cannot read: No such file or directory; expected a MOTChallenge text file")):
        read_mot_table(missing)
    binary = tmp_path / "det.txt"
    binary.write_bytes(b"1,-1,\xff\xfe,2,3,4\n")
    with pytest.raises(PerceptionInputError, match=re.escape(f"{binary}: not UTF-8 text")):
        read_mot_table(binary)


def _readers():
    from kb.fusion.motfile import read_mot as read_tracker_input
    from perception.detection_files import read_mot_file
    from perception.sim.formats.mot import read_mot as read_sim_export

    return {
        "tracker": read_tracker_input,
        "detection file": lambda p: read_mot_file(p, 0, people=False),
        "people file": lambda p: read_mot_file(p, 0, people=True),
        "simulator export": read_sim_export,
    }


@pytest.mark.parametrize(("text", "expected"), MALFORMED)
def test_every_reader_reports_the_parsers_message(tmp_path: Path, text: str, expected: str):
    path = _file(tmp_path, GOOD, GOOD, text)
    for name, read in _readers().items():
        with pytest.raises(PerceptionInputError) as err:
            read(path)
        assert str(err.value) == f"{path}:3: {expected}", name


def test_readers_agree_on_a_good_file(tmp_path: Path):
    path = _file(tmp_path, "2,-1,1,2,3,4,0.5,-1,-1,-1", "1,-1,5,6,7,8,0.25,-1,-1,-1")
    r = _readers()
    boxes = r["tracker"](path)  # sorted by frame
    assert boxes.frame.tolist() == [0, 1]
    assert boxes.box.tolist() == [[5, 6, 7, 8], [1, 2, 3, 4]]
    dets = r["detection file"](path)  # file order
    assert [(d.frame, d.box, d.score, d.label) for d in dets] == [(1, (1, 2, 3, 4), 0.5, "object"),
                                                                  (0, (5, 6, 7, 8), 0.25, "object")]
    rows = r["simulator export"](path)
    assert rows.frame.tolist() == [1, 0]
    assert np.array_equal(rows.conf, [0.5, 0.25])
    assert rows.cls.tolist() == [-1, -1]


def test_cli_track_refuses_a_malformed_file_in_one_line(script_runner, tmp_path: Path):
    bad = _file(tmp_path, GOOD, "1,-1,10,20,abc,20,0.9,-1,-1,-1")
    result = script_runner.run(["beliefkb", "track", str(bad), "--out", str(tmp_path / "t.txt")])
    assert result.returncode == 2
    assert result.stdout == ""
    assert result.stderr == f"beliefkb: error: {bad}:2: w: found 'abc'; expected a number\n"
    assert not (tmp_path / "t.txt").exists()
