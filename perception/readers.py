"""Frame readers for user input: video files and image folders, one per view, synchronised.

A *view* is one camera: a video file (anything ``cv2.VideoCapture`` opens) or a
folder of images (``.png``, ``.jpg``, ``.jpeg``, ``.bmp``, ``.tif``, ``.tiff``, in
natural filename order). Frame times in seconds come from a sidecar file when
present (``<folder>/timestamps.txt`` or ``<video>.timestamps.txt``, one number per
frame), else from ``index / fps`` (the video header's rate, or ``fps`` for folders).

:func:`synchronise` aligns several views, by frame index or by timestamp, and
applies one length policy: ``"truncate"`` (stop at the shortest, with a warning
listing every view's length) or ``"strict"`` (refuse unequal views). What was
applied is returned as a :class:`SyncReport`. Detection files (COCO results,
AlphaPose JSON, MOTChallenge) are read by their importers in ``perception/sim``,
not here.
"""

from __future__ import annotations

import logging
import re
from collections.abc import Iterator, Sequence
from dataclasses import dataclass
from pathlib import Path

import cv2
import numpy as np

from kb.errors import PerceptionInputError

log = logging.getLogger(__name__)

__all__ = ["IMAGE_SUFFIXES", "Frame", "FrameSource", "SyncReport", "open_view", "synchronise"]

IMAGE_SUFFIXES = (".png", ".jpg", ".jpeg", ".bmp", ".tif", ".tiff")
POLICIES = ("truncate", "strict")


@dataclass(frozen=True, slots=True)
class Frame:
    """One decoded frame: view, 0-based index in that view, time (s), (H, W, 3) uint8 BGR image."""

    view: int
    index: int
    time: float
    image: np.ndarray


@dataclass(frozen=True, slots=True)
class SyncReport:
    """What :func:`synchronise` applied.

    ``lengths`` are the frame counts per view as announced (header or file count);
    ``steps`` is the number of synchronised steps produced; ``dropped`` the frames
    per view that no step uses; ``policy`` and ``by`` the rules applied.
    """

    by: str
    policy: str
    lengths: tuple[int, ...]
    steps: int
    dropped: tuple[int, ...]

    def describe(self) -> str:
        """One line for logs and reports."""
        views = ", ".join(f"view {v}: {n} frames" for v, n in enumerate(self.lengths))
        return (f"synchronised by {self.by} ({self.policy}): {self.steps} steps from {views}; "
                f"frames dropped per view: {list(self.dropped)}")


def _natural_key(path: Path) -> list[object]:
    return [int(part) if part.isdigit() else part for part in re.split(r"(\d+)", path.name)]


def _read_timestamps(path: Path, count: int) -> np.ndarray | None:
    """(count,) float64 seconds from a sidecar file, or None when there is none."""
    if not path.is_file():
        return None
    values: list[float] = []
    for line_no, line in enumerate(path.read_text(encoding="utf-8").splitlines(), start=1):
        if not line.strip():
            continue
        try:
            values.append(float(line))
        except ValueError as err:
            raise PerceptionInputError(f"{path}:{line_no}: found {line.strip()!r}; expected a time in seconds") from err
    times = np.asarray(values, np.float64)
    if len(times) != count:
        raise PerceptionInputError(f"{path}: {len(times)} timestamps for {count} frames; expected one per frame")
    if np.any(np.diff(times) < 0):
        line_no = int(np.flatnonzero(np.diff(times) < 0)[0]) + 2
        raise PerceptionInputError(f"{path}:{line_no}: timestamps decrease; expected non-decreasing times")
    return times


class FrameSource:
    """Frames of one view; iterate for :class:`Frame` objects in index order.

    Attributes
    ----------
    view : int
    path : Path
    length : int
        Announced frame count (folder: file count; video: header count).
    times : numpy.ndarray
        (length,) float64 seconds per frame.
    """

    def __init__(self, view: int, path: Path, length: int, times: np.ndarray) -> None:
        self.view, self.path, self.length, self.times = view, path, length, times

    def __iter__(self) -> Iterator[Frame]:
        raise NotImplementedError  # pragma: no cover - implemented by subclasses

    def read(self, index: int) -> np.ndarray:
        """The (H, W, 3) uint8 BGR image of frame ``index`` (random access)."""
        raise NotImplementedError  # pragma: no cover - implemented by subclasses

    def sample(self, count: int) -> list[np.ndarray]:
        """Up to ``count`` frames evenly spaced over the view (e.g. for a background median)."""
        indices = np.unique(np.linspace(0, self.length - 1, min(count, self.length)).round().astype(int))
        return [self.read(int(i)) for i in indices]


class ImageFolder(FrameSource):
    """A folder of still images, one per frame."""

    def __init__(self, view: int, path: Path, fps: float) -> None:
        files = sorted((p for p in path.iterdir() if p.suffix.lower() in IMAGE_SUFFIXES), key=_natural_key)
        if not files:
            raise PerceptionInputError(f"{path}: no image files; expected {', '.join(IMAGE_SUFFIXES)} frames")
        times = _read_timestamps(path / "timestamps.txt", len(files))
        super().__init__(view, path, len(files), np.arange(len(files)) / fps if times is None else times)
        self.files = files

    def read(self, index: int) -> np.ndarray:
        image = cv2.imread(str(self.files[index]), cv2.IMREAD_COLOR)
        if image is None:
            raise PerceptionInputError(f"{self.files[index]}: unreadable or corrupt image "
                                       f"(view {self.view}, frame {index})")
        return image

    def __iter__(self) -> Iterator[Frame]:
        shape = None
        for index in range(len(self.files)):
            file, image = self.files[index], self.read(index)
            if shape is not None and image.shape != shape:
                raise PerceptionInputError(f"{file}: image is {image.shape[1]}x{image.shape[0]}; expected "
                                           f"{shape[1]}x{shape[0]} like the earlier frames of view {self.view}")
            shape = image.shape
            yield Frame(self.view, index, float(self.times[index]), image)


class VideoFile(FrameSource):
    """A video file decoded by OpenCV."""

    def __init__(self, view: int, path: Path) -> None:
        capture = self._open(path)
        count = int(capture.get(cv2.CAP_PROP_FRAME_COUNT))
        fps = capture.get(cv2.CAP_PROP_FPS)
        ok, _ = capture.read()
        capture.release()
        if not ok or count <= 0:
            raise PerceptionInputError(f"{path}: corrupt or empty video (no frame could be decoded; view {view})")
        if not fps or not np.isfinite(fps) or fps <= 0:
            log.warning("%s: video has no frame rate in its header; assuming 30 fps", path)
            fps = 30.0
        times = _read_timestamps(path.with_name(path.name + ".timestamps.txt"), count)
        super().__init__(view, path, count, np.arange(count) / fps if times is None else times)

    @staticmethod
    def _open(path: Path) -> cv2.VideoCapture:
        capture = cv2.VideoCapture(str(path))
        if not capture.isOpened():
            raise PerceptionInputError(f"{path}: cannot open as video (corrupt file or unsupported codec)")
        return capture

    def read(self, index: int) -> np.ndarray:
        capture = self._open(self.path)
        try:
            capture.set(cv2.CAP_PROP_POS_FRAMES, index)
            ok, image = capture.read()
        finally:
            capture.release()
        if not ok:
            raise PerceptionInputError(f"{self.path}: frame {index} cannot be decoded (view {self.view}, "
                                       f"{self.length} frames announced)")
        return image

    #: A sample further than this many frames after the previous one is reached by seeking,
    #: a nearer one by decoding the frames between (cheaper than a seek, which decodes from
    #: the previous key frame, and than opening the file again).
    SEEK_GAP = 24

    def sample(self, count: int) -> list[np.ndarray]:
        """Up to ``count`` frames evenly spaced over the video, read through one capture."""
        indices = np.unique(np.linspace(0, self.length - 1, min(count, self.length)).round().astype(int))
        capture = self._open(self.path)
        out, pos = [], 0
        try:
            for index in indices.tolist():
                if index - pos > self.SEEK_GAP:
                    capture.set(cv2.CAP_PROP_POS_FRAMES, index)
                    pos = index
                while pos < index and capture.grab():
                    pos += 1
                ok, image = capture.read()
                pos += 1
                if not ok or pos != index + 1:
                    raise PerceptionInputError(f"{self.path}: frame {index} cannot be decoded (view {self.view}, "
                                               f"{self.length} frames announced)")
                out.append(image)
        finally:
            capture.release()
        return out

    def __iter__(self) -> Iterator[Frame]:
        capture = self._open(self.path)
        try:
            for index in range(self.length):
                ok, image = capture.read()
                if not ok:
                    log.warning("%s: decoding stopped at frame %d; the header announced %d frames",
                                self.path, index, self.length)
                    return
                yield Frame(self.view, index, float(self.times[index]), image)
        finally:
            capture.release()


def open_view(path: str | Path, view: int = 0, fps: float = 30.0) -> FrameSource:
    """Open a video file or an image folder as view ``view``; ``fps`` times folder frames."""
    path = Path(path)
    if path.is_dir():
        return ImageFolder(view, path, fps)
    if path.is_file():
        return VideoFile(view, path)
    raise PerceptionInputError(f"{path}: no such video file or image folder (view {view})")


def _check_policy(by: str, policy: str) -> None:
    if by not in ("index", "timestamp"):
        raise PerceptionInputError(f"synchronise: by={by!r}; expected 'index' or 'timestamp'")
    if policy not in POLICIES:
        raise PerceptionInputError(f"synchronise: policy={policy!r}; expected 'truncate' or 'strict'")


def _lengths_message(sources: Sequence[FrameSource]) -> str:
    return ", ".join(f"view {s.view} ({s.path.name}): {s.length}" for s in sources)


def _index_table(sources: Sequence[FrameSource], policy: str) -> np.ndarray:
    """(steps, V) int frame indices: step s uses frame s of every view."""
    lengths = [s.length for s in sources]
    if len(set(lengths)) > 1:
        if policy == "strict":
            raise PerceptionInputError(f"views have different frame counts ({_lengths_message(sources)}); "
                                       "expected equal lengths under --strict (or drop --strict to truncate)")
        log.warning("views have different frame counts (%s); truncating to the shortest, %d frames",
                    _lengths_message(sources), min(lengths))
    steps = min(lengths)
    return np.repeat(np.arange(steps)[:, None], len(sources), axis=1)


def _timestamp_table(sources: Sequence[FrameSource], policy: str, tolerance: float | None) -> np.ndarray:
    """(steps, V) int frame indices matched to the slowest view's times within ``tolerance`` s."""
    periods = [float(np.median(np.diff(s.times))) if s.length > 1 else 0.0 for s in sources]
    tol = 0.5 * max(periods) if tolerance is None else tolerance
    start, end = max(s.times[0] for s in sources), min(s.times[-1] for s in sources)
    spans = ", ".join(f"view {s.view}: {s.times[0]:.3f}-{s.times[-1]:.3f} s" for s in sources)
    if any(s.times[0] < start - tol or s.times[-1] > end + tol for s in sources):
        if policy == "strict":
            raise PerceptionInputError(f"views cover different time spans ({spans}); expected equal spans "
                                       "under --strict (or drop --strict to keep the common span)")
        log.warning("views cover different time spans (%s); keeping the common span %.3f-%.3f s", spans, start, end)
    inside = [int(np.sum((s.times >= start - tol) & (s.times <= end + tol))) for s in sources]
    ref = sources[int(np.argmin(inside))]
    ref_times = ref.times[(ref.times >= start - tol) & (ref.times <= end + tol)]
    columns, ok = [], np.ones(len(ref_times), bool)
    for s in sources:
        right = np.clip(np.searchsorted(s.times, ref_times), 0, s.length - 1)
        left = np.clip(right - 1, 0, s.length - 1)
        nearest = np.where(np.abs(s.times[left] - ref_times) <= np.abs(s.times[right] - ref_times), left, right)
        ok &= np.abs(s.times[nearest] - ref_times) <= tol
        columns.append(nearest)
    if not ok.all():
        if policy == "strict":
            raise PerceptionInputError(f"{int((~ok).sum())} steps of view {ref.view} have no frame within "
                                       f"{tol:.3f} s in every view; expected matching times under --strict")
        log.warning("dropping %d steps with no frame within %.3f s in every view", int((~ok).sum()), tol)
    return np.stack(columns, axis=1)[ok] if columns else np.zeros((0, 0), int)


def synchronise(sources: Sequence[FrameSource], by: str = "index", policy: str = "truncate",
                tolerance: float | None = None) -> tuple[SyncReport, Iterator[list[Frame]]]:
    """Align views; return the :class:`SyncReport` and an iterator of per-step frame lists.

    ``by="index"`` pairs frame ``i`` of every view; ``by="timestamp"`` steps
    through the times of the view with the fewest frames in the common span and
    takes each view's nearest frame within ``tolerance`` seconds (default half
    the slowest frame period; a faster view's extra frames are skipped). Under
    ``policy="strict"`` unequal lengths or spans raise
    :class:`~kb.errors.PerceptionInputError`; under ``"truncate"`` they are
    logged as a warning and cut. A video that decodes fewer frames than its
    header announced ends the iteration early (warning) or raises (strict).
    """
    _check_policy(by, policy)
    if not sources:
        raise PerceptionInputError("synchronise: no views given; expected at least one video or image folder")
    table = _index_table(sources, policy) if by == "index" else _timestamp_table(sources, policy, tolerance)
    used = [len(np.unique(table[:, v])) if len(table) else 0 for v in range(len(sources))]
    report = SyncReport(by, policy, tuple(s.length for s in sources), len(table),
                        tuple(s.length - u for s, u in zip(sources, used, strict=True)))
    log.info("%s", report.describe())
    return report, _iterate(sources, table, policy)


def _iterate(sources: Sequence[FrameSource], table: np.ndarray, policy: str) -> Iterator[list[Frame]]:
    streams = [iter(s) for s in sources]
    current: list[Frame | None] = [None] * len(sources)
    for step, row in enumerate(table):
        for v, wanted in enumerate(row):
            while current[v] is None or current[v].index < wanted:  # type: ignore[union-attr]
                current[v] = next(streams[v], None)
                if current[v] is None:
                    message = (f"{sources[v].path}: view {sources[v].view} ended at frame {wanted} (step {step}) "
                               f"of {sources[v].length} announced")
                    if policy == "strict":
                        raise PerceptionInputError(message + "; expected every announced frame under --strict")
                    log.warning("%s; truncating all views at step %d", message, step)
                    return
        yield list(current)  # type: ignore[arg-type]
