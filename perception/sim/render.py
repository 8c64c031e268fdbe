"""The OpenCV renderer: per-view frames of a simulated scene, video files or PNG folders.

Per view, a static background (floor with tiles, walls, furniture, a light falloff)
is drawn once. Each frame then copies it and draws, far to near, the objects and
people of the camera's room; furniture nearer than something drawn over it is stamped
again from a pre-rendered sprite, so tables hide the legs of people behind them and
closed boxes hide their contents. Resting objects are cached as sprites too. Lighting
varies slowly per frame (a global gain), sensor noise comes from a fixed set of seeded
noise frames, and motion blur (optional) averages each frame with the previous one.
Rendering is deterministic: the same scene gives the same pixels.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass
from pathlib import Path

import cv2
import numpy as np

from kb.errors import PerceptionInputError
from perception.sim.drawing import draw_box_solid, draw_object, draw_person
from perception.sim.geometry import bound_points
from perception.sim.timeline import Timeline

log = logging.getLogger(__name__)

__all__ = ["RenderOptions", "ViewRenderer", "render_scene", "render_view", "video_codec", "write_masks"]


@dataclass(frozen=True, slots=True)
class RenderOptions:
    """Rendering switches: light variation amplitude, noise sigma (grey levels), blur."""

    light_amplitude: float = 0.06
    noise_sigma: float = 2.0
    motion_blur: bool = False
    seed: int = 0


def _floor(cam, room, img: np.ndarray) -> None:  # type: ignore[no-untyped-def]
    """Tiled floor and the two far walls of the room."""
    tile = 0.5
    for ix, x in enumerate(np.arange(room.x0, room.x1, tile)):
        for iy, y in enumerate(np.arange(room.y0, room.y1, tile)):
            quad = np.array([[x, y, 0], [x + tile, y, 0], [x + tile, y + tile, 0], [x, y + tile, 0]], float)
            uv, d = cam.project(quad)
            if np.any(d <= 0.05):
                continue
            shade = 150 + 14 * ((ix + iy) % 2)
            cv2.fillConvexPoly(img, np.round(uv * 16).astype(np.int32), (shade - 25, shade - 5, shade + 10),
                               cv2.LINE_AA, 4)
    h = 2.6
    walls = [((room.x0, room.y1), (room.x1, room.y1), (205, 212, 218)), ((room.x0, room.y0), (room.x0, room.y1), (190, 200, 208)),
             ((room.x1, room.y0), (room.x1, room.y1), (190, 200, 208))]
    for (ax, ay), (bx, by), col in walls:
        quad = np.array([[ax, ay, 0], [bx, by, 0], [bx, by, h], [ax, ay, h]], float)
        uv, d = cam.project(quad)
        if np.all(d > 0.05):
            cv2.fillConvexPoly(img, np.round(uv * 16).astype(np.int32), col, cv2.LINE_AA, 4)


class ViewRenderer:
    """Draws the frames of one view of a :class:`Timeline`."""

    def __init__(self, tl: Timeline, view: int, options: RenderOptions | None = None) -> None:
        self.tl, self.view = tl, view
        self.opt = options or RenderOptions()
        w = tl.world
        self.cam = w.cameras[view]
        self.room = w.room_index(w.camera_rooms[view])
        room = w.rooms[self.room]
        self.H, self.W = self.cam.height, self.cam.width
        bg = np.full((self.H, self.W, 3), (120, 130, 140), np.uint8)
        _floor(self.cam, room, bg)
        self.places = [i for i, p in enumerate(w.places) if p.room == room.name and p.body is not None]
        self.sprites: dict[int, tuple[int, int, np.ndarray, np.ndarray]] = {}
        for i in sorted(self.places, key=lambda i: -self._depth(self._body_centre(i))):
            p = w.places[i]
            draw_box_solid(bg, self.cam, p.body, p.colour, glass=p.kind == "container" and p.visible_inside)
            self.sprites[i] = self._sprite(lambda im, p=p: draw_box_solid(im, self.cam, p.body, p.colour,
                                                                          glass=p.kind == "container" and p.visible_inside))
        self.background = self._light_falloff(bg)
        rng = np.random.default_rng([self.opt.seed, view])
        self.noise = [np.clip(rng.normal(0, self.opt.noise_sigma, (self.H, self.W, 3)), -127, 127).astype(np.int16)
                      for _ in range(4)] if self.opt.noise_sigma > 0 else []
        self.noise_u8 = [(np.clip(n, 0, None).astype(np.uint8), np.clip(-n, 0, None).astype(np.uint8)) for n in self.noise]
        self.obj_cache: dict[tuple[int, bytes], tuple[int, int, np.ndarray, np.ndarray]] = {}
        self.prev: np.ndarray | None = None

    def _body_centre(self, i: int) -> np.ndarray:
        b = self.tl.world.places[i].body
        return np.array([(b[0] + b[3]) / 2, (b[1] + b[4]) / 2, (b[2] + b[5]) / 2])

    def _depth(self, p: np.ndarray) -> float:
        return float(self.cam.to_camera(p)[..., 2])

    def _light_falloff(self, img: np.ndarray) -> np.ndarray:
        yy, xx = np.mgrid[0:self.H, 0:self.W]
        r2 = ((xx - self.W * 0.55) / self.W) ** 2 + ((yy - self.H * 0.35) / self.H) ** 2
        gain = (1.08 - 0.35 * r2)[..., None]
        return np.clip(img * gain, 0, 255).astype(np.uint8)

    def _sprite(self, draw, roi: tuple[int, int, int, int] | None = None) -> tuple[int, int, np.ndarray, np.ndarray]:  # type: ignore[no-untyped-def]
        """Draw with ``draw(img)`` on black and white scratch canvases to get a crop and its mask.

        ``roi`` ``(x0, y0, x1, y1)`` bounds what ``draw`` can touch (default: the image).
        """
        if not hasattr(self, "_scratch"):
            self._scratch = (np.zeros((self.H, self.W, 3), np.uint8), np.full((self.H, self.W, 3), 255, np.uint8))
        a, b = self._scratch
        x0, y0, x1, y1 = roi or (0, 0, self.W, self.H)
        draw(a)
        draw(b)
        ra, rb = a[y0:y1, x0:x1], b[y0:y1, x0:x1]
        mask = np.any(ra != 0, axis=2) | np.any(rb != 255, axis=2)
        patch = ra.copy()
        ra[:] = 0
        rb[:] = 255
        ys, xs = np.nonzero(mask)
        if len(ys) == 0:
            return 0, 0, np.zeros((0, 0, 3), np.uint8), np.zeros((0, 0), np.uint8)
        sy0, sy1, sx0, sx1 = ys.min(), ys.max() + 1, xs.min(), xs.max() + 1
        return (int(x0 + sx0), int(y0 + sy0), patch[sy0:sy1, sx0:sx1].copy(),
                mask[sy0:sy1, sx0:sx1].astype(np.uint8))

    @staticmethod
    def _stamp(img: np.ndarray, sprite: tuple[int, int, np.ndarray, np.ndarray]) -> None:
        x0, y0, patch, mask = sprite
        if patch.size:
            roi = img[y0:y0 + patch.shape[0], x0:x0 + patch.shape[1]]
            cv2.copyTo(patch, mask, roi)

    def _items(self, f: int) -> list[tuple[float, str, int]]:
        """(depth, kind, index) of what to draw at frame f, far first."""
        tl = self.tl
        items = [(self._depth(self._body_centre(i)), "place", i) for i in self.places]
        place_depth = {i: d for d, _, i in items}
        for o in np.flatnonzero(tl.obj_room[f] == self.room):
            d = self._depth(tl.obj_pos[f, o].astype(np.float64))
            p = int(tl.place_of[f, o])
            if p in place_depth:  # a resting object is drawn after its support (closed boxes: not at all)
                d = min(d, place_depth[p] - 1e-4)
            items.append((d, "object", int(o)))
        for a in np.flatnonzero(tl.agent_room[f] == self.room):
            items.append((self._depth(tl.body[f, a, 18].astype(np.float64)), "agent", int(a)))
        items.sort(key=lambda x: -x[0])
        return items

    def frame(self, f: int) -> np.ndarray:
        """The BGR uint8 (H, W, 3) image of frame f."""
        tl, w = self.tl, self.tl.world
        img = self.background.copy()
        drawn_dynamic = False
        for _, kind, i in self._items(f):
            if kind == "place":
                if drawn_dynamic:
                    self._stamp(img, self.sprites[i])
            elif kind == "object":
                self._draw_object(img, f, i)
                drawn_dynamic = True
            else:
                draw_person(img, self.cam, w.agents[i], tl.body[f, i])
                drawn_dynamic = True
        return self._finish(img, f)

    def _draw_object(self, img: np.ndarray, f: int, o: int) -> None:
        tl, w = self.tl, self.tl.world
        pos = tl.obj_pos[f, o].astype(np.float64)
        if tl.place_of[f, o] >= 0 and not w.places[int(tl.place_of[f, o])].visible_inside:
            return  # hidden in a closed container
        if tl.held_by[f, o] >= 0:
            draw_object(img, self.cam, w.objects[o], pos)
            return
        key = (o, pos.tobytes())
        if key not in self.obj_cache:
            self.obj_cache[key] = self._sprite(lambda im: draw_object(im, self.cam, w.objects[o], pos),
                                               self._object_roi(o, pos))
        self._stamp(img, self.obj_cache[key])

    def _object_roi(self, o: int, pos: np.ndarray) -> tuple[int, int, int, int] | None:
        """Image rectangle that drawing object o at pos can touch (a 6 px margin), or None."""
        kind = self.tl.world.objects[o].kind
        uv, d = self.cam.project(pos + bound_points(kind) * 1.6)
        if np.any(d <= 0.1):
            return None
        x0, y0 = np.floor(uv.min(0)).astype(int) - 6
        x1, y1 = np.ceil(uv.max(0)).astype(int) + 6
        return max(int(x0), 0), max(int(y0), 0), min(int(x1), self.W), min(int(y1), self.H)

    def _finish(self, img: np.ndarray, f: int) -> np.ndarray:
        fps = self.tl.world.fps
        gain = 1.0 + self.opt.light_amplitude * np.sin(2 * np.pi * f / (fps * 23.0) + 1.3 * self.view)
        img = cv2.convertScaleAbs(img, alpha=float(gain))
        if self.noise_u8:
            pos, neg = self.noise_u8[f % len(self.noise_u8)]
            cv2.add(img, pos, dst=img)
            cv2.subtract(img, neg, dst=img)
        if self.opt.motion_blur:
            out = img if self.prev is None else cv2.addWeighted(img, 0.6, self.prev, 0.4, 0.0)
            self.prev = img
            return out
        return img


def video_codec(path: Path) -> int:
    """FourCC for a video path: ``.avi`` -> MJPG, ``.mp4`` -> mp4v."""
    codes = {".avi": "MJPG", ".mp4": "mp4v"}
    if path.suffix not in codes:
        msg = f"{path}: unsupported video extension; expected .avi (MJPG) or .mp4 (mp4v), or a PNG folder"
        raise PerceptionInputError(msg)
    return cv2.VideoWriter_fourcc(*codes[path.suffix])


def write_masks(r: ViewRenderer, out: Path, frames: range) -> Path:
    """16-bit PNG instance labels ``out/masks/NNNNNN.png`` (see :mod:`perception.sim.masks`)."""
    from perception.sim.masks import label_frame

    d = out / "masks"
    d.mkdir(parents=True, exist_ok=True)
    for f in frames:
        cv2.imwrite(str(d / f"{f:06d}.png"), label_frame(r, f))
    return d


def render_view(tl: Timeline, view: int, out: Path, mode: str = "video", options: RenderOptions | None = None,
                frames: range | None = None, masks: bool = False) -> Path:
    """Render one view to ``out/video.mp4`` (mode ``video``) or ``out/frames/NNNNNN.png``;
    with ``masks`` also the instance label images ``out/masks/NNNNNN.png``."""
    r = ViewRenderer(tl, view, options)
    frames = frames or range(tl.n_frames)
    if masks:
        write_masks(r, out, frames)
    if mode == "png":
        d = out / "frames"
        d.mkdir(parents=True, exist_ok=True)
        for f in frames:
            cv2.imwrite(str(d / f"{f:06d}.png"), r.frame(f))
        return d
    out.mkdir(parents=True, exist_ok=True)
    path = out / "video.mp4"
    tmp = path.with_name(".video.tmp.mp4")
    writer = cv2.VideoWriter(str(tmp), video_codec(path), tl.world.fps, (r.W, r.H))
    if not writer.isOpened():
        msg = f"{path}: this OpenCV build cannot write mp4v video; use --render png"
        raise PerceptionInputError(msg)
    for f in frames:
        writer.write(r.frame(f))
    writer.release()
    tmp.replace(path)
    return path


def render_scene(scene, out: str | Path, mode: str = "video", options: RenderOptions | None = None) -> list[Path]:  # type: ignore[no-untyped-def]
    """Render every view of a :class:`perception.sim.api.Scene` into ``out/view<k>/``."""
    opt = options or RenderOptions(seed=scene.seed)
    return [render_view(scene.timeline, v, Path(out) / f"view{v}", mode, opt) for v in range(len(scene.world.cameras))]

