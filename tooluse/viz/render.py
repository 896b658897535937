"""The animation of a run: ``run.gif`` (or ``.mp4`` with ffmpeg) of the arm, the objects, the TCP path.

Headless everywhere matplotlib installs (Agg backend: no display, no GPU, no OpenGL).
Each frame is the trajectory row at its time, posed in a display-only DART world
(:class:`tooluse.sim.viewer.display_world.ReplayWorld`, which gives every shape's world transform),
projected by a fixed orthographic camera and drawn as flat-shaded polygons in depth
order (painter's algorithm): boxes as their visible faces, cylinders as the convex hull
of their end circles plus the visible cap, spheres as discs. The artists are made once
and updated per frame. The current action's name, the simulated time and a timeline
strip of the plan's actions are on every frame.
"""

from __future__ import annotations

import logging
import shutil
import time
from collections.abc import Callable, Iterable
from dataclasses import dataclass
from pathlib import Path
from typing import Any, NamedTuple

import numpy as np

from tooluse.errors import InputError, format_choices
from tooluse.files import atomic_path
from tooluse.scene.supports import region_support
from tooluse.sim.viewer.run_data import RunData, frame_indices

__all__ = ["RenderOptions", "RenderResult", "render_run", "check_video_path", "VIDEO_SUFFIXES", "auto_speed"]

log = logging.getLogger(__name__)

VIDEO_SUFFIXES = (".gif", ".mp4")
MAX_SECONDS = 8.0  # the default speed fits a run into this many seconds of video
MAX_FRAMES = 6000  # 10 minutes at 10 fps; every frame's polygons are held in memory
_CIRCLE = np.linspace(0.0, 2 * np.pi, 16, endpoint=False)
_BOX_FACES = [  # corner indices (x,y,z bits), outward normal in the box frame
    ((0, 1, 3, 2), (-1, 0, 0)), ((4, 6, 7, 5), (1, 0, 0)), ((0, 4, 5, 1), (0, -1, 0)),
    ((2, 3, 7, 6), (0, 1, 0)), ((0, 2, 6, 4), (0, 0, -1)), ((1, 5, 7, 3), (0, 0, 1)),
]
_CORNERS = np.array([[(i >> 2) & 1, (i >> 1) & 1, i & 1] for i in range(8)], dtype=float) - 0.5
_ACTION_COLORS = ["#4e79a7", "#f28e2b", "#59a14f", "#e15759", "#76b7b2", "#edc948", "#b07aa1", "#9c755f"]


@dataclass(frozen=True)
class RenderOptions:
    fps: float = 10.0
    size: tuple[int, int] = (640, 480)
    speed: float | None = None  # simulated seconds per video second; None: fit MAX_SECONDS
    azimuth_deg: float = -35.0
    elevation_deg: float = 30.0


class RenderResult(NamedTuple):
    path: Path
    frames: int
    size: tuple[int, int]
    fps: float
    speed: float
    wall_time_s: float


def auto_speed(duration_s: float, max_seconds: float = MAX_SECONDS) -> float:
    """Real time for short runs, faster so a long one lasts ``max_seconds`` of video."""
    return max(1.0, duration_s / max_seconds)


class _Camera:
    """Orthographic: screen x = right, screen y = up; depth grows toward the camera."""

    def __init__(self, azimuth_deg: float, elevation_deg: float) -> None:
        az, el = np.radians(azimuth_deg), np.radians(elevation_deg)
        self.eye = np.array([np.cos(el) * np.cos(az), np.cos(el) * np.sin(az), np.sin(el)])
        self.right = np.array([-np.sin(az), np.cos(az), 0.0])
        self.up = np.cross(self.eye, self.right)
        self.P = np.stack([self.right, self.up])
        self.light = (self.eye + np.array([0.3, -0.2, 1.0])) / np.linalg.norm(self.eye + [0.3, -0.2, 1.0])

    def project(self, pts: np.ndarray) -> np.ndarray:
        return pts @ self.P.T


def _hull(p: np.ndarray) -> np.ndarray:
    """Convex hull of 2-D points (monotone chain), counter-clockwise."""
    pts: list[tuple[float, float]] = sorted((float(x), float(y)) for x, y in p)

    def half(seq: Iterable[tuple[float, float]]) -> list[tuple[float, float]]:
        out: list[tuple[float, float]] = []
        for q in seq:
            while len(out) >= 2 and (out[-1][0] - out[-2][0]) * (q[1] - out[-2][1]) - (
                out[-1][1] - out[-2][1]) * (q[0] - out[-2][0]) <= 0:
                out.pop()
            out.append(q)
        return out[:-1]

    return np.array(half(pts) + half(reversed(pts)))


def _shade(color: tuple[float, float, float], k: float) -> tuple[float, float, float]:
    r, g, b = (min(1.0, c * k) for c in color)
    return (r, g, b)


def _polygons(shape: Any, cam: _Camera) -> list[tuple[float, np.ndarray, tuple[float, float, float]]]:
    """(depth, 2-D vertices, face colour) of one shape, in drawing order."""
    T, c = shape.T_world_shape, shape.color
    R, p = T[:3, :3], T[:3, 3]
    depth = float(p @ cam.eye)
    if shape.kind == "box":
        corners = (_CORNERS * np.array(shape.size)) @ R.T + p
        xy = cam.project(corners)
        out = []
        for idx, n in _BOX_FACES:
            nw = R @ np.array(n, dtype=float)
            if nw @ cam.eye > 1e-9:
                out.append((depth, xy[list(idx)], _shade(c, 0.55 + 0.5 * max(0.0, float(nw @ cam.light)))))
        return out
    if shape.kind == "cylinder":
        r, h = shape.size
        a = R[:, 2]
        ring = (np.outer(np.cos(_CIRCLE), R[:, 0]) + np.outer(np.sin(_CIRCLE), R[:, 1])) * r
        ends = [p - a * h / 2 + ring, p + a * h / 2 + ring]
        side = _hull(cam.project(np.concatenate(ends)))
        out = [(depth, side, _shade(c, 0.75))]
        facing = float(a @ cam.eye)
        if abs(facing) > 0.05:
            cap = ends[1] if facing > 0 else ends[0]
            out.append((depth, cam.project(cap), _shade(c, 0.6 + 0.5 * abs(float(a @ cam.light)))))
        return out
    if shape.kind == "sphere":
        centre = cam.project(p[None])[0]
        disc = centre + shape.size[0] * np.column_stack([np.cos(_CIRCLE), np.sin(_CIRCLE)])
        return [(depth, disc, _shade(c, 0.9))]
    return []


def _frame_polys(shapes: Iterable[Any], cam: _Camera) -> tuple[list[np.ndarray], list[tuple[float, float, float]]]:
    items = []
    for order, s in enumerate(shapes):
        for sub, (d, verts, col) in enumerate(_polygons(s, cam)):
            items.append((d, order, sub, verts, col))
    items.sort(key=lambda it: (it[0], it[1], it[2]))
    return [it[3] for it in items], [it[4] for it in items]


def check_video_path(path: str | Path) -> Path:
    """``path`` if its format can be written here: .gif always, .mp4 with ffmpeg on PATH."""
    p = Path(path)
    suffix = p.suffix.lower()
    if suffix not in VIDEO_SUFFIXES:
        raise InputError(f"{p}: unknown video format '{p.suffix}'; valid choices: {format_choices(VIDEO_SUFFIXES)}")
    if suffix == ".mp4" and shutil.which("ffmpeg") is None:
        raise InputError(f"{p}: writing .mp4 needs ffmpeg on PATH (not found); valid choices here: .gif")
    return p


def _writer(path: Path, fps: float) -> Any:
    from matplotlib import animation

    if check_video_path(path).suffix.lower() == ".gif":
        return _make_gif_writer(animation.PillowWriter)(fps=fps)
    # ffmpeg takes fractional frame rates (--fps 0.5); matplotlib's stub says int
    return animation.FFMpegWriter(fps=fps, codec="libx264", extra_args=["-pix_fmt", "yuv420p"])  # type: ignore[arg-type]


def _make_gif_writer(base: Any) -> Any:
    """matplotlib's PillowWriter with one shared palette: quantizing every RGBA frame on its
    own (Pillow's default, median cut) takes 30 ms a frame; mapping to a palette made once
    from a few frames takes 1 ms, and the colours stay the same from frame to frame."""
    from PIL import Image

    class SharedPaletteGifWriter(base):  # type: ignore[misc, valid-type]
        dynamic: list[Any] = []
        _background = None

        def blit(self, artists: Iterable[Any]) -> None:
            """Draw the figure once without ``artists``, then only them on every frame."""
            self.dynamic = list(artists)
            for a in self.dynamic:
                a.set_animated(True)

        def grab_frame(self, **savefig_kwargs: Any) -> None:
            if not self.dynamic:
                return super().grab_frame(**savefig_kwargs)
            canvas = self.fig.canvas
            if self._background is None:
                canvas.draw()
                self._background = canvas.copy_from_bbox(self.fig.bbox)
            canvas.restore_region(self._background)
            for a in self.dynamic:
                self.fig.draw_artist(a)
            buf = canvas.buffer_rgba()
            self._frames.append(Image.frombuffer("RGBA", (buf.shape[1], buf.shape[0]), bytes(buf), "raw", "RGBA", 0, 1))

        def finish(self) -> None:
            frames = [f.convert("RGB") for f in self._frames]
            picks = sorted({0, len(frames) // 3, 2 * len(frames) // 3, len(frames) - 1})
            w, h = frames[0].size
            sample = Image.new("RGB", (w, h * len(picks)))
            for j, i in enumerate(picks):
                sample.paste(frames[i], (0, h * j))
            palette = sample.quantize(colors=255, method=Image.Quantize.FASTOCTREE)
            indexed = [f.quantize(palette=palette, dither=Image.Dither.NONE) for f in frames]
            indexed[0].save(self.outfile, save_all=True, append_images=indexed[1:],
                            duration=int(1000 / self.fps), loop=0)

    return SharedPaletteGifWriter


def _check_frame_count(duration: float, fps: float, speed: float) -> None:
    """Refuse a video of more than :data:`MAX_FRAMES` frames (naming the --speed that fits)."""
    n_frames = duration * fps / speed + 2
    if n_frames > MAX_FRAMES:
        raise InputError(f"--speed {speed:g}: the video of {duration:.3g} s at {fps:g} fps "
                         f"would have {n_frames:.3g} frames, more than {MAX_FRAMES}; use a larger --speed "
                         f"(at least {duration * fps / (MAX_FRAMES - 2):.3g}) or a lower --fps")


def _view_box(frames: list[Any], tcp: np.ndarray, aspect: float) -> tuple[np.ndarray, np.ndarray]:
    """The centre and span of the image plane that holds every frame's polygons and the TCP
    path, with a margin, widened to the frame's aspect ratio."""
    pts = np.concatenate([np.concatenate(v) for v, _ in frames] + [tcp])
    lo, hi = pts.min(0), pts.max(0)
    centre, span = (lo + hi) / 2, (hi - lo) * 1.12 + 0.02
    span = np.array([max(span[0], span[1] * aspect), max(span[1], span[0] / aspect)])
    return centre, span


def _figure(plt: Any, size: tuple[int, int], centre: np.ndarray, span: np.ndarray) -> tuple[Any, Any]:
    """The figure of ``size`` pixels and its scene axes (above the timeline strip) over the view box."""
    w_px, h_px = size
    fig = plt.figure(figsize=(w_px / 100, h_px / 100), dpi=100)
    ax = fig.add_axes((0.0, 0.06, 1.0, 0.94))
    ax.set_xlim(centre[0] - span[0] / 2, centre[0] + span[0] / 2)
    ax.set_ylim(centre[1] - span[1] / 2, centre[1] + span[1] / 2)
    ax.set_aspect("equal")
    ax.axis("off")
    fig.patch.set_facecolor("#f4f4f0")
    return fig, ax


def _draw_places(ax: Any, scene: Any, cam: Any) -> None:
    """Each place region as a dashed outline on its support, with its name."""
    for place in scene.places:
        c, s = np.array(place.center), np.array(place.size) / 2
        foot = np.array([[-1, -1], [1, -1], [1, 1], [-1, 1], [-1, -1]]) * s[:2] + c[:2]
        support = region_support(scene, place)
        z = (scene.table.top_z if support is None else support.z) + 0.001
        xy = cam.project(np.column_stack([foot, np.full(5, z)]))
        ax.plot(xy[:, 0], xy[:, 1], ls="--", lw=0.8, color="#6b5a45", zorder=1.5)
        ax.text(xy[0, 0], xy[0, 1], place.name, fontsize=7, color="#4a3f30", zorder=1.5, va="top")


def _draw_timeline(fig: Any, run: RunData, t: np.ndarray) -> Any:
    """The strip of the plan's actions along the run's time; returns its moving marker."""
    strip = fig.add_axes((0.02, 0.012, 0.96, 0.035))
    strip.set_xlim(t[0], t[-1])
    strip.set_ylim(0, 1)
    strip.axis("off")
    ai = run.traj["action_index"]
    for a in range(len(run.actions)):
        rows = np.flatnonzero(ai == a)
        if rows.size:
            strip.axvspan(t[rows[0]], t[rows[-1]], color=_ACTION_COLORS[a % len(_ACTION_COLORS)], lw=0)
    return strip.axvline(t[0], color="black", lw=2.0)


def render_run(
    run: RunData,
    out: str | Path,
    scene: Any = None,
    options: RenderOptions = RenderOptions(),
    progress: Callable[[int, int], None] | None = None,
) -> RenderResult:
    """Write the animation of ``run`` to ``out`` (.gif, or .mp4 with ffmpeg); ``progress(i, n)``
    is called after each frame. ``scene`` defaults to the run's scene file."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.collections import PolyCollection

    from tooluse.sim.viewer.display_world import ReplayWorld

    wall0 = time.perf_counter()
    out = Path(out)
    writer = _writer(out, options.fps)
    w_px, h_px = options.size
    if out.suffix.lower() == ".mp4" and (w_px % 2 or h_px % 2):
        raise InputError(f"--size: .mp4 needs an even width and height; got {w_px}x{h_px}")
    scene = scene if scene is not None else run.load_scene()
    replay = ReplayWorld(scene)
    run.check_matches(replay.arm.n_dofs, replay.object_names, scene.file)
    t = run.traj["time"]
    speed = options.speed if options.speed is not None else auto_speed(float(t[-1] - t[0]))
    _check_frame_count(float(t[-1] - t[0]), options.fps, speed)
    idx = frame_indices(t, options.fps, speed)
    cam = _Camera(options.azimuth_deg, options.elevation_deg)

    table = [s for s in replay.static_shapes() if s.body == "table"]
    blocks = [s for s in replay.static_shapes() if s.body != "table"]
    table_verts, table_cols = _frame_polys(table, cam)
    frames = []
    for k in idx:
        replay.set_state(run.traj["q"][k], run.object_poses(int(k)))
        frames.append(_frame_polys(blocks + replay.moving_shapes(), cam))
    tcp = cam.project(run.traj["tcp_xyz"])

    fig, ax = _figure(plt, (w_px, h_px), *_view_box(frames, tcp, w_px / h_px))
    ax.add_collection(PolyCollection(table_verts, facecolors=table_cols, edgecolors="none", zorder=1))
    _draw_places(ax, scene, cam)
    ax.plot(tcp[:, 0], tcp[:, 1], lw=0.6, color="#1f77b4", alpha=0.25, zorder=1.6)
    bodies = PolyCollection([], edgecolors="#00000040", linewidths=0.4, zorder=2)
    ax.add_collection(bodies)
    (trail,) = ax.plot([], [], lw=1.4, color="#1f77b4", zorder=3)
    title = ax.text(0.015, 0.985, "", transform=ax.transAxes, fontsize=12, va="top", family="monospace",
                    bbox=dict(boxstyle="round,pad=0.3", fc="white", ec="#999999"), zorder=5)
    clock = ax.text(0.985, 0.985, "", transform=ax.transAxes, fontsize=9, va="top", ha="right", zorder=5)
    ax.text(0.985, 0.935, f"{scene.name}, {speed:.3g}x real time", transform=ax.transAxes, fontsize=7,
            va="top", ha="right", color="#555555", zorder=5)

    marker = _draw_timeline(fig, run, t)

    n_actions = len(run.actions)
    n = len(idx)
    if hasattr(writer, "blit"):
        writer.blit([bodies, trail, title, clock, marker])
    try:
        with atomic_path(out) as tmp, writer.saving(fig, str(tmp), dpi=100):  # never half a video
            for i, k in enumerate(idx):
                verts, cols = frames[i]
                bodies.set_verts(verts)
                bodies.set_facecolor(cols)
                trail.set_data(tcp[: k + 1, 0], tcp[: k + 1, 1])
                a, name = run.action_at(int(k))
                title.set_text(f"[{a + 1}/{n_actions}] {name}" if a >= 0 else name)
                clock.set_text(f"t = {t[k]:5.1f} s / {t[-1]:.1f} s")
                marker.set_xdata([t[k], t[k]])
                writer.grab_frame()
                if progress is not None:
                    progress(i + 1, n)
    finally:
        plt.close(fig)
    wall = time.perf_counter() - wall0
    log.info("%s: %d frames %dx%d in %.2f s", out, n, w_px, h_px, wall)
    return RenderResult(out, n, (w_px, h_px), options.fps, speed, wall)
