"""``rsmt demo``: stylized transitions between the same context and target in several styles, from the bundled
sample clips and checkpoints (no data download). Writes a BVH and an animated preview per style and one side-by-side
comparison."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from rsmt.data.clips import load_clip
from rsmt.errors import DataError
from rsmt.models.constants import CONTEXT_FRAMES
from rsmt.motion.bvh import motion_into_template, read_bvh, write_bvh

CONTEXT_CLIP = "dataset-2_walk_normal_023"
CONTEXT_FRAME, TARGET_FRAME, FRAMES = 60, 100, 40
STYLES = ["active", "elderly", "exhausted", "feminine", "masculine", "youthful"]


def samples_dir() -> Path:
    from rsmt.checkpoint import bundled  # imports torch: only when asked

    return bundled("samples")


def run_demo(out: str | Path, checkpoint: str | Path | None = None, preview: bool = True,
             context: str | None = None) -> str:
    """``context``: ``CLIP.bvh:FRAME`` of the user's own clip (any humanoid skeleton; written back in its own
    hierarchy) instead of the bundled sample, with its frame FRAME + 40 (at 30 fps) as the target."""
    from rsmt.checkpoint import bundled
    from rsmt.inference.transition import Transition
    from rsmt.viz.render import render_motions

    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    if checkpoint is None and not (bundled("sampler") / "model.safetensors").exists():
        return _render_samples(out)
    engine = Transition(checkpoint)
    fps = engine.model.cfg.fps
    name, context_frame, back = CONTEXT_CLIP, CONTEXT_FRAME, None
    if context is None:
        src = read_bvh(samples_dir() / f"{CONTEXT_CLIP}.bvh")
        clip, _ = load_clip(src, spec=engine.spec.spec, fps=fps)
    else:
        from rsmt.inference.cli import frame_at, load_for, parse_clip_frame

        path, frame = parse_clip_frame(context, "--context")
        src, clip, back = load_for(engine, path, "context clip")
        context_frame, name = frame_at(clip, frame, fps, "--context"), path.stem
        clip = clip.resample(fps)
        if context_frame + 1 < CONTEXT_FRAMES or context_frame + FRAMES >= clip.num_frames:
            raise DataError(f"--context {context}: the clip needs {CONTEXT_FRAMES - 1} frames before FRAME and "
                            f"{FRAMES} after it at {fps:g} fps (it has {clip.num_frames})")
    target_frame = context_frame + FRAMES
    phase = engine.phase_of(clip)
    context, target = clip.slice(0, context_frame + 1), clip.slice(0, target_frame + 1)
    target_root = clip.positions()[target_frame, 0]
    lines, motions, titles = [], [], []
    for style in STYLES:
        path = next(samples_dir().glob(f"dataset-2_walk_{style}_*.bvh"))
        style_clip, _ = load_clip(path, spec=engine.spec.spec)
        motion = engine.generate(context, target, FRAMES, style_clip, context_phase=phase[:context_frame + 1])
        bvh_path = out / f"transition_{style}.bvh"
        write_bvh(bvh_path, motion_into_template(src, motion) if back is None else back.to_file(motion))
        err = float(np.linalg.norm(motion.positions()[-1, 0] - target_root))
        note = " (style never seen in training)" if style == "youthful" else ""
        lines.append(f"  {style:<10} {bvh_path}  last root {err:5.1f} cm from target{note}")
        if preview:
            render_motions([motion], out / f"transition_{style}.gif", titles=[style], specs=[engine.spec],
                           progress=False)
        motions.append(motion)
        titles.append(style)
    if preview:
        render_motions(motions, out / "styles_side_by_side.gif", titles=titles, specs=[engine.spec] * len(motions),
                       progress=False)
    head = (f"rsmt demo: {name} frames {context_frame - CONTEXT_FRAMES + 1}..{context_frame} as context, frame "
            f"{target_frame} as target, {FRAMES} frames in {len(STYLES)} styles"
            + (f" (frames at {fps:g} fps; written in {name}'s own {len(src.names)}-joint skeleton)"
               if back is not None else ""))
    tail = [f"previews: {out}/transition_<style>.gif, comparison: {out}/styles_side_by_side.gif"] if preview else []
    return "\n".join([head, *lines, *tail])


def _render_samples(out: Path) -> str:
    """Before a sampler is bundled: the sample clips themselves, side by side."""
    from rsmt.viz.render import render_motions

    clips = [load_clip(p, generic=True) for p in sorted(samples_dir().glob("*.bvh"))[:4]]
    path = render_motions([m for m, _ in clips], out / "samples.gif", titles=[m.meta.get("name", "") for m, _ in clips],
                          specs=[s for _, s in clips], progress=False)
    return f"no trained sampler is bundled yet: rendered the sample clips to {path}"
