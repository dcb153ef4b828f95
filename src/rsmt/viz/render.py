"""Animated skeleton views (GIF / MP4 / PNG) with matplotlib 3D, one panel per motion.

Data is Y up; the plot shows data ``(X, Y, Z)`` at plot ``(X, -Z, Y)`` — a proper rotation, so handedness is kept and a
left turn still looks like a left turn (mapping to ``(X, Z, Y)`` would mirror the picture). Bones on the left side are
blue, on the right side red, the spine grey; the floor grid lies on y = 0 and each panel's camera follows its root.
"""

from __future__ import annotations

import math
import shutil
import sys
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from rsmt.data.clips import load_clip
from rsmt.errors import RsmtError
from rsmt.io import atomic_path, check_output_path
from rsmt.motion.motion import Motion, frame_range
from rsmt.motion.names import side_pairs
from rsmt.motion.spec import BoundSpec, SkeletonSpec, generic_spec, mirror  # noqa: F401 (generic_spec)

LEFT, RIGHT, CENTRE = "#1f77b4", "#d62728", "#555555"
GRID, TRAIL, MARK = "#b8b8b8", "#e0a030", "#2ca02c"  # floor grid, root trail, target mark
MAX_DISPLAY_FPS = 30.0
FORMATS = (".gif", ".mp4")
TALL = 0.9  # view box height / width (the box is 1.2 × the clip's tallest pose wide)
VIEW = (12.0, -60.0)  # camera (elevation, azimuth) in degrees


def mirrored_view(view: tuple[float, float] = VIEW) -> tuple[float, float]:
    """The camera that sees a world-mirrored (x -> -x) scene as the exact left-right flip of ``view``'s picture."""
    return view[0], 180.0 - view[1]


def joint_sides(names: list[str], spec: BoundSpec | SkeletonSpec | None = None) -> np.ndarray:
    """(J,) -1 for left joints, +1 for right joints, 0 for the centre, from the spec's pairs or the names."""
    if isinstance(spec, BoundSpec):
        spec = spec.spec
    pairs = (spec.pairs if spec is not None else None) or side_pairs(names)
    side = np.zeros(len(names), dtype=int)
    for a, b in pairs:
        if a in names and b in names:
            side[names.index(a)], side[names.index(b)] = -1, 1
    return side


# --- the scene ---------------------------------------------------------------------------------------------------------

def _to_plot(p: np.ndarray) -> np.ndarray:
    """Data (X, Y up, Z) -> plot (X, -Z, Y), vertical last."""
    return np.stack([p[..., 0], -p[..., 2], p[..., 1]], axis=-1)


def _nice_step(x: float) -> float:
    e = 10 ** math.floor(math.log10(x))
    return min((m * e for m in (1, 2, 5, 10)), key=lambda s: abs(math.log(s / x)))


@dataclass
class _Panel:
    ax: object
    pos: np.ndarray  # (F, J, 3) plot coordinates
    parents: np.ndarray
    bones: object
    joints: object
    grid: object
    trail: object
    half: float  # half width of the view box
    z0: float  # floor level of the view box
    step: float  # grid spacing
    mark: object = None  # a floor mark (the target's root), or None
    mark_at: np.ndarray | None = None  # its plot coordinates (3,)


class _Scene:
    """One figure with a panel per motion; ``show(k)`` poses every panel at output frame ``k``."""

    def __init__(self, motions: list[Motion], titles, specs, views, dpi: int, panel_inches: float, marks=None):
        from matplotlib.backends.backend_agg import FigureCanvasAgg
        from matplotlib.figure import Figure
        from mpl_toolkits.mplot3d.art3d import Line3DCollection

        if not motions:
            raise RsmtError("nothing to render: no motions given")
        n = len(motions)
        titles = list(titles) if titles is not None else [m.meta.get("name", "") for m in motions]
        specs = list(specs) if specs is not None else [None] * n
        views = list(views) if views is not None else [VIEW] * n
        marks = list(marks) if marks is not None else [None] * n
        if len(marks) != n:
            raise RsmtError(f"{n} motions need {n} marks (or None), got {len(marks)}")
        if not len(titles) == len(specs) == len(views) == n:
            raise RsmtError(f"{n} motions need {n} titles, specs and views, got {len(titles)}, {len(specs)}, {len(views)}")
        self.fps = min(MAX_DISPLAY_FPS, max(m.fps for m in motions))
        self.num_frames = max(int(math.floor((m.num_frames - 1) * self.fps / m.fps + 1e-6)) + 1 for m in motions)
        self.index = [np.minimum(np.round(np.arange(self.num_frames) * m.fps / self.fps).astype(int), m.num_frames - 1)
                      for m in motions]
        # an Agg figure of our own: no pyplot state, no global backend switch for whoever imported us
        self.fig = Figure(figsize=(panel_inches * n, panel_inches + 0.3), dpi=dpi)
        FigureCanvasAgg(self.fig)
        self.fig.subplots_adjust(left=0, right=1, bottom=0, top=0.93, wspace=0)
        self.panels: list[_Panel] = []
        for i, (m, title, spec, view) in enumerate(zip(motions, titles, specs, views)):
            pos = _to_plot(m.positions())
            height = max(float(np.ptp(pos[..., 2], axis=-1).max()), 1e-6)  # tallest pose of the clip
            half = 0.6 * height
            ax = self.fig.add_subplot(1, n, i + 1, projection="3d")
            ax.set_axis_off()
            ax.set_box_aspect((1, 1, TALL), zoom=1.25)
            ax.view_init(elev=view[0], azim=view[1])
            ax.set_title(title, fontsize=10, pad=0)
            sides = joint_sides(m.skeleton.names, spec)
            kids = np.arange(1, m.skeleton.num_joints)
            colours = [LEFT if sides[c] < 0 else RIGHT if sides[c] > 0 else CENTRE for c in kids]
            grid = Line3DCollection([], colors=GRID, linewidths=0.6)
            ax.add_collection3d(grid, autolim=False)
            (trail,) = ax.plot([], [], [], color=TRAIL, lw=1.0, alpha=0.8)
            bones = Line3DCollection([], colors=colours, linewidths=2.4, capstyle="round")
            ax.add_collection3d(bones, autolim=False)
            (joints,) = ax.plot([], [], [], "o", color="#222222", ms=2.0)
            z0 = min(0.0, float(pos[..., 2].min()))
            panel = _Panel(ax, pos, m.skeleton.parents, bones, joints, grid, trail, half, z0, _nice_step(height / 3))
            if marks[i] is not None:  # a world point, drawn on the floor below it
                panel.mark_at = _to_plot(np.asarray(marks[i], dtype=np.float64)) * [1.0, 1.0, 0.0]
                (panel.mark,) = ax.plot([], [], [], "x", color=MARK, ms=9, mew=2.2)
            self.panels.append(panel)
        self.fig.text(0.01, 0.01, "left", color=LEFT, fontsize=8)
        self.fig.text(0.01 + 0.25 / n, 0.01, "right", color=RIGHT, fontsize=8)
        self.counter = self.fig.text(0.99, 0.01, "", fontsize=8, ha="right", color="#666666")

    def show(self, k: int) -> None:
        for p, idx in zip(self.panels, self.index):
            f = int(idx[k])
            pos = p.pos[f]
            cx, cy = float(pos[0, 0]), float(pos[0, 1])
            x0, x1, y0, y1 = cx - p.half, cx + p.half, cy - p.half, cy + p.half
            p.ax.set_xlim(x0, x1)
            p.ax.set_ylim(y0, y1)
            p.ax.set_zlim(p.z0, p.z0 + 2 * p.half * TALL)
            segs = []  # floor grid: world-fixed lines at multiples of the step, cut to the view box
            for g in np.arange(math.ceil(x0 / p.step), math.floor(x1 / p.step) + 1) * p.step:
                segs.append([(g, y0, 0.0), (g, y1, 0.0)])
            for g in np.arange(math.ceil(y0 / p.step), math.floor(y1 / p.step) + 1) * p.step:
                segs.append([(x0, g, 0.0), (x1, g, 0.0)])
            p.grid.set_segments(segs)
            trail = p.pos[:, 0].copy()  # the root's path on the floor, cut to the view box
            trail[:, 2] = 0.0
            out = (trail[:, 0] < x0) | (trail[:, 0] > x1) | (trail[:, 1] < y0) | (trail[:, 1] > y1)
            trail[out] = np.nan
            p.trail.set_data_3d(trail[:, 0], trail[:, 1], trail[:, 2])
            if p.mark is not None:  # shown while inside the view box (3D axes do not clip)
                mx, my, _ = p.mark_at
                inside = x0 <= mx <= x1 and y0 <= my <= y1
                p.mark.set_data_3d([mx] if inside else [], [my] if inside else [], [0.0] if inside else [])
            p.bones.set_segments(np.stack([pos[p.parents[1:]], pos[1:]], axis=1))
            p.joints.set_data_3d(pos[:, 0], pos[:, 1], pos[:, 2])
        self.counter.set_text(f"{k + 1}/{self.num_frames}")

    def close(self) -> None:
        self.fig.clear()


def _writer(suffix: str, fps: float):
    from matplotlib import animation, rcParams

    if suffix == ".gif":
        return animation.PillowWriter(fps=fps)
    exe = shutil.which("ffmpeg")
    if exe is None:
        try:
            import imageio_ffmpeg

            exe = imageio_ffmpeg.get_ffmpeg_exe()
        except Exception:  # not installed, or installed without its binary
            exe = None
    if exe is None:
        raise RsmtError("writing .mp4 needs ffmpeg (not found on PATH); install it or render a .gif instead")
    rcParams["animation.ffmpeg_path"] = exe
    return animation.FFMpegWriter(fps=fps, codec="libx264", extra_args=["-pix_fmt", "yuv420p"])


def _check_suffix(out) -> Path:
    out = Path(out)
    if out.suffix.lower() not in FORMATS:
        raise RsmtError(f"{out}: unsupported output format {out.suffix or '(none)'!r}; use .gif or .mp4")
    return out


# --- public API --------------------------------------------------------------------------------------------------------

def render_motions(motions: list[Motion], out, titles: list[str] | None = None,
                   specs: list[BoundSpec | SkeletonSpec | None] | None = None,
                   views: list[tuple[float, float]] | None = None, dpi: int = 72, panel_inches: float = 3.6,
                   progress: bool | None = None, marks: list | None = None) -> Path:
    """Render ``motions`` side by side (one panel each, with ``titles``) as an animated .gif or .mp4 at ``out``.

    ``specs`` give each panel's left/right pairs (None: found from the joint names); ``views`` each panel's camera
    (elevation, azimuth), default :data:`VIEW`; ``marks`` each panel's world point (a target's root, or None) drawn as
    a green cross on the floor. Clips play in real time,
    sub-sampled to at most 30 fps; shorter clips hold their last pose. The file is written atomically. A progress bar
    goes to stderr when ``progress`` is true (default: for renders of 60 frames or more).
    """
    from tqdm import tqdm

    out = _check_suffix(out)
    check_output_path(out)
    writer = _writer(out.suffix.lower(), 1.0)  # fail on a missing ffmpeg before the work
    scene = _Scene(motions, titles, specs, views, dpi, panel_inches, marks)
    writer.fps = scene.fps
    if progress is None:
        progress = scene.num_frames >= 60
    try:
        with atomic_path(out) as tmp:
            writer.setup(scene.fig, str(tmp), dpi)  # not writer.saving(): its finish() would hide our error
            try:
                for k in tqdm(range(scene.num_frames), desc=f"render {out.name}", unit="frame", file=sys.stderr,
                              disable=not progress, leave=False):
                    scene.show(k)
                    writer.grab_frame()
            except BaseException:
                proc = getattr(writer, "_proc", None)  # ffmpeg's pipe: stop it, atomic_path removes its file
                if proc is not None:
                    proc.kill()
                    proc.wait()
                raise
            writer.finish()
    finally:
        scene.close()
    return out


def render_frame_png(motions: list[Motion], out, frame: int = 0, titles: list[str] | None = None,
                     specs: list[BoundSpec | SkeletonSpec | None] | None = None,
                     views: list[tuple[float, float]] | None = None, dpi: int = 100, panel_inches: float = 3.6) -> Path:
    """One still (.png) of the side-by-side view at output frame ``frame`` (the same frames render_motions writes)."""
    out = Path(out)
    if out.suffix.lower() != ".png":
        raise RsmtError(f"{out}: a still needs a .png name")
    scene = _Scene(motions, titles, specs, views, dpi, panel_inches)
    try:
        scene.show(int(np.clip(frame, 0, scene.num_frames - 1)))
        with atomic_path(out) as tmp:
            scene.fig.savefig(tmp, dpi=dpi, format="png")
    finally:
        scene.close()
    return out


def clip_panels(clip_path, frames: str | None = None, dataset: str | None = None, mirror_beside: bool = False):
    """The motions, titles, specs and views that ``rsmt render`` shows for a clip: the clip, and if asked its mirror
    beside it, seen by the mirrored camera so that the second panel is the picture of the first flipped left-right."""
    motion, spec = load_clip(clip_path, dataset, generic=True)  # an unknown skeleton: its own root and left/right names
    sel = frame_range(frames, motion.num_frames)
    name = Path(clip_path).stem
    motions, titles, specs, views = [motion], [name], [spec], [VIEW]
    if mirror_beside:
        if spec is None:
            raise RsmtError(f"{clip_path}: cannot mirror: no left/right joint pairs found; pass --dataset")
        motions.append(mirror(motion, spec))  # mirror the whole clip (its frames are estimated from all of it)
        titles, specs, views = [name, "mirrored"], [spec, spec], [VIEW, mirrored_view(VIEW)]
    motions = [m.slice(sel.start, sel.stop) for m in motions]
    return motions, titles, specs, views


def render_clip(clip_path, out_path, frames: str | None = None, dataset: str | None = None,
                mirror_beside: bool = False) -> Path:
    """``rsmt render``: a BVH clip (optionally a frame range, optionally with its mirror beside it) to .gif/.mp4."""
    out = _check_suffix(out_path)
    check_output_path(out)  # before the (slower) reading and mirroring
    motions, titles, specs, views = clip_panels(clip_path, frames, dataset, mirror_beside)
    return render_motions(motions, out, titles, specs, views)


def plot_attention(weights, path, title: str = "") -> None:
    """The attention map of a transition (supplemental Figure 1): one column per predicted frame, one row per style
    token (the style clip's time axis), brighter = more attention."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np

    from rsmt.io import atomic_path

    w = np.asarray(weights)
    fig, ax = plt.subplots(figsize=(6, 4))
    im = ax.imshow(w.T, aspect="auto", origin="lower", cmap="gray", interpolation="nearest")
    ax.set_xlabel("predicted frame")
    ax.set_ylabel("style token (style-clip time)")
    ax.set_title(title or "attention map")
    fig.colorbar(im, ax=ax, fraction=0.046)
    fig.tight_layout()
    with atomic_path(path) as tmp:
        fig.savefig(tmp, format="png", dpi=110)
    plt.close(fig)
