"""Video and image-folder readers, synchronisation policies and corrupt-input errors."""

from __future__ import annotations

import logging

import cv2
import numpy as np
import pytest

from kb.errors import PerceptionInputError
from perception.readers import open_view, synchronise


def _frame(value: int) -> np.ndarray:
    return np.full((48, 64, 3), value, np.uint8)


def _folder(path, count, times=None):
    path.mkdir()
    for i in range(count):
        cv2.imwrite(str(path / f"frame_{i}.png"), _frame(10 * i))
    if times is not None:
        (path / "timestamps.txt").write_text("\n".join(map(str, times)) + "\n")
    return path


def _video(path, count, fps=10.0, noise=False):
    writer = cv2.VideoWriter(str(path), cv2.VideoWriter_fourcc(*"MJPG"), fps, (64, 48))
    rng = np.random.default_rng(0)
    for i in range(count):
        writer.write(rng.integers(0, 256, (48, 64, 3), dtype=np.uint8) if noise else _frame(20 * i))
    writer.release()
    return path


def _values(frames):
    return [round(float(f.image.mean())) for f in frames]


def test_folder_natural_order_and_times(tmp_path):
    source = open_view(_folder(tmp_path / "v", 12), view=3, fps=4.0)
    frames = list(source)
    assert [f.index for f in frames] == list(range(12))
    assert _values(frames) == [10 * i for i in range(12)]      # frame_2 before frame_10
    assert [f.time for f in frames[:3]] == [0.0, 0.25, 0.5]
    assert {f.view for f in frames} == {3}


def test_video_frames_and_header_rate(tmp_path):
    source = open_view(_video(tmp_path / "v.avi", 6, fps=10.0), view=1)
    frames = list(source)
    assert source.length == 6
    assert [f.time for f in frames] == pytest.approx([0.0, 0.1, 0.2, 0.3, 0.4, 0.5])
    assert all(abs(v - 20 * i) <= 2 for i, v in enumerate(_values(frames)))   # MJPG is lossy
    assert frames[0].image.shape == (48, 64, 3)


def test_index_sync_equal_lengths(tmp_path):
    views = [open_view(_folder(tmp_path / "a", 5), 0), open_view(_video(tmp_path / "b.avi", 5), 1)]
    report, steps = synchronise(views)
    steps = list(steps)
    assert (report.steps, report.dropped, report.lengths) == (5, (0, 0), (5, 5))
    assert [[f.index for f in step] for step in steps] == [[i, i] for i in range(5)]


def test_index_sync_truncates_with_warning(tmp_path, caplog):
    views = [open_view(_folder(tmp_path / "a", 7), 0), open_view(_folder(tmp_path / "b", 4), 1)]
    with caplog.at_level(logging.WARNING, logger="perception.readers"):
        report, steps = synchronise(views, policy="truncate")
    assert len(list(steps)) == 4
    assert (report.policy, report.steps, report.dropped) == ("truncate", 4, (3, 0))
    assert "(view 0 (a): 7, view 1 (b): 4); truncating to the shortest, 4 frames" in caplog.text
    assert "4 steps from view 0: 7 frames, view 1: 4 frames" in report.describe()


def test_index_sync_strict_refuses(tmp_path):
    views = [open_view(_folder(tmp_path / "a", 7), 0), open_view(_folder(tmp_path / "b", 4), 1)]
    with pytest.raises(PerceptionInputError, match=r"different frame counts \(view 0 \(a\): 7, view 1 \(b\): 4\)"):
        synchronise(views, policy="strict")


def test_timestamp_sync_subsamples_faster_view(tmp_path):
    slow = open_view(_folder(tmp_path / "slow", 10), 0, fps=10.0)
    fast = open_view(_folder(tmp_path / "fast", 20), 1, fps=20.0)
    report, steps = synchronise([slow, fast], by="timestamp", policy="strict")
    pairs = [[f.index for f in step] for step in steps]
    assert pairs == [[i, 2 * i] for i in range(10)]
    assert report.dropped == (0, 10)


def test_timestamp_sync_common_span(tmp_path, caplog):
    a = open_view(_folder(tmp_path / "a", 10, times=[i / 10 for i in range(10)]), 0)
    b = open_view(_folder(tmp_path / "b", 10, times=[0.5 + i / 10 for i in range(10)]), 1)
    with pytest.raises(PerceptionInputError, match=r"different time spans \(view 0: 0\.000-0\.900 s, view 1: 0\.500-1\.400 s\)"):
        synchronise([a, b], by="timestamp", policy="strict")
    with caplog.at_level(logging.WARNING, logger="perception.readers"):
        report, steps = synchronise([a, b], by="timestamp")
    assert [[f.index for f in step] for step in steps] == [[5 + i, i] for i in range(5)]
    assert report.dropped == (5, 5)
    assert "keeping the common span 0.500-0.900 s" in caplog.text


def test_bad_timestamps_file(tmp_path):
    with pytest.raises(PerceptionInputError, match=r"timestamps\.txt:2: found 'soon'; expected a time in seconds"):
        open_view(_folder(tmp_path / "a", 3, times=["0", "soon", "1"]), 0)
    with pytest.raises(PerceptionInputError, match=r"timestamps\.txt: 2 timestamps for 3 frames"):
        open_view(_folder(tmp_path / "b", 3, times=[0, 1]), 0)
    with pytest.raises(PerceptionInputError, match=r"timestamps\.txt:3: timestamps decrease"):
        open_view(_folder(tmp_path / "c", 3, times=[0, 1, 0.5]), 0)


def test_corrupt_video_names_the_file(tmp_path):
    bad = tmp_path / "broken.avi"
    bad.write_bytes(b"RIFF" + bytes(range(256)) * 8)
    with pytest.raises(PerceptionInputError, match=r"broken\.avi: (cannot open as video|corrupt or empty video)"):
        open_view(bad, 2)


def test_truncated_video_ends_early(tmp_path, caplog):
    """Frame data zeroed from the middle on (the AVI index kept): the header still says 10."""
    path = _video(tmp_path / "cut.avi", 10, noise=True)
    data = bytearray(path.read_bytes())
    index = data.find(b"idx1")
    data[len(data) // 2:index - 100] = bytes(index - 100 - len(data) // 2)
    path.write_bytes(bytes(data))
    source = open_view(path, 0)
    with caplog.at_level(logging.WARNING, logger="perception.readers"):
        frames = list(source)
    assert 0 < len(frames) < 10
    assert f"decoding stopped at frame {len(frames)}; the header announced 10 frames" in caplog.text
    other = open_view(_folder(tmp_path / "ok", 10), 1)
    _, steps = synchronise([source, other], policy="strict")
    with pytest.raises(PerceptionInputError, match=r"cut\.avi: view 0 ended at frame \d+ .*under --strict"):
        list(steps)


def test_corrupt_image_and_missing_inputs(tmp_path):
    folder = _folder(tmp_path / "v", 3)
    (folder / "frame_1.png").write_bytes(b"not a png")
    with pytest.raises(PerceptionInputError, match=r"frame_1\.png: unreadable or corrupt image \(view 0, frame 1\)"):
        list(open_view(folder, 0))
    with pytest.raises(PerceptionInputError, match=r"nowhere: no such video file or image folder \(view 4\)"):
        open_view(tmp_path / "nowhere", 4)
    (tmp_path / "empty").mkdir()
    with pytest.raises(PerceptionInputError, match=r"empty: no image files"):
        open_view(tmp_path / "empty", 0)


def test_sample_spreads_over_the_view(tmp_path):
    folder = open_view(_folder(tmp_path / "f", 10), 0)
    assert [round(float(im.mean())) for im in folder.sample(4)] == [0, 30, 60, 90]   # frames 0, 3, 6, 9
    video = open_view(_video(tmp_path / "v.avi", 10), 1)
    values = [round(float(im.mean())) for im in video.sample(3)]                   # frames 0, 4, 9 (x 20)
    assert all(abs(v - e) <= 2 for v, e in zip(values, [0, 80, 180], strict=True))
    assert len(folder.sample(50)) == 10


def test_video_sample_reads_the_same_frames_as_seeking(tmp_path):
    # one capture, decoding forward between near samples and seeking to far ones (SEEK_GAP)
    from perception.readers import FrameSource, VideoFile

    writer = cv2.VideoWriter(str(tmp_path / "v.mp4"), cv2.VideoWriter_fourcc(*"mp4v"), 10.0, (64, 48))
    for i in range(120):
        writer.write(_frame(2 * i))
    writer.release()
    video = open_view(tmp_path / "v.mp4", 0)
    assert isinstance(video, VideoFile)
    for count in (5, 25, 120):  # gaps of 30 (seeks), 5 (forward decoding) and 1 frame
        sampled = video.sample(count)
        by_seeking = FrameSource.sample(video, count)  # one open + seek per frame
        assert len(sampled) == len(by_seeking) == count
        assert all(np.array_equal(a, b) for a, b in zip(sampled, by_seeking, strict=True))
