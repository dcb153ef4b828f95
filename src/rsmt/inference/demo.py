"""``rsmt demo``: stylized transitions between the same context and target in several styles, from the bundled
sample clips and checkpoints (no data download). Writes a BVH and an animated preview per style and one side-by-side
comparison."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from rsmt.data.clips import load_clip
from rsmt.motion.bvh import motion_into_template, read_bvh, write_bvh

CONTEXT_CLIP = "dataset-2_walk_normal_023"
CONTEXT_FRAME, TARGET_FRAME, FRAMES = 60, 100, 40
STYLES = ["active", "elderly", "exhausted", "feminine", "masculine", "youthful"]


def samples_dir() -> Path:
    from rsmt.checkpoint import bundled  # imports torch: only when asked

    return bundled("samples")


def run_demo(out: str | Path, checkpoint: str | Path | None = None, preview: bool = True) -> str:
    from rsmt.checkpoint import bundled
    from rsmt.inference.transition import Transition
    from rsmt.viz.render import render_motions

    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    if checkpoint is None and not (bundled("sampler") / "model.safetensors").exists():
        return _render_samples(out)
    engine = Transition(checkpoint)
    fps = engine.model.cfg.fps
    src = read_bvh(samples_dir() / f"{CONTEXT_CLIP}.bvh")
    clip, _ = load_clip(src, spec=engine.spec.spec, fps=fps)
    phase = engine.phase_of(clip)
    context, target = clip.slice(0, CONTEXT_FRAME + 1), clip.slice(0, TARGET_FRAME + 1)
    target_root = clip.positions()[TARGET_FRAME, 0]
    lines, motions, titles = [], [], []
    for style in STYLES:
        path = next(samples_dir().glob(f"dataset-2_walk_{style}_*.bvh"))
        style_clip, _ = load_clip(path, spec=engine.spec.spec)
        motion = engine.generate(context, target, FRAMES, style_clip, context_phase=phase[:CONTEXT_FRAME + 1])
        bvh_path = out / f"transition_{style}.bvh"
        write_bvh(bvh_path, motion_into_template(src, motion))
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
    head = (f"rsmt demo: {CONTEXT_CLIP} frames {CONTEXT_FRAME - 9}..{CONTEXT_FRAME} as context, frame {TARGET_FRAME} "
            f"as target, {FRAMES} frames in {len(STYLES)} styles")
    tail = [f"previews: {out}/transition_<style>.gif, comparison: {out}/styles_side_by_side.gif"] if preview else []
    return "\n".join([head, *lines, *tail])


def _render_samples(out: Path) -> str:
    """Before a sampler is bundled: the sample clips themselves, side by side."""
    from rsmt.viz.render import render_motions

    clips = [load_clip(p, generic=True) for p in sorted(samples_dir().glob("*.bvh"))[:4]]
    path = render_motions([m for m, _ in clips], out / "samples.gif", titles=[m.meta.get("name", "") for m, _ in clips],
                          specs=[s for _, s in clips], progress=False)
    return f"no trained sampler is bundled yet: rendered the sample clips to {path}"
