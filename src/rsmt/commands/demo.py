"""``rsmt demo``: stylized transitions between the same context and target in several styles, from the bundled
sample clips and checkpoints (no data download), each with the style judge's verdict (:mod:`rsmt.evaluation.judge`);
then a style switch (the target pose from a clip of another style, with that style's clip) and a moved target (the
target's root moved as in the benchmark's Table 3, d = 2 and d = −1, and the target turned 90° about the last context
root, as its `turn=90`). Writes a BVH per transition, an animated
preview of each and side-by-side comparisons whose panel titles carry the verdicts and the distances."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np

from rsmt.assets import sample_clip, samples_dir
from rsmt.data import features
from rsmt.data.clips import load_clip
from rsmt.data.constants import CONTEXT_FRAMES, STYLE_FRAMES
from rsmt.errors import DataError
from rsmt.motion import quat
from rsmt.motion.bvh import motion_into_template, read_bvh, write_bvh
from rsmt.motion.motion import Motion
from rsmt.motion.turn import turned

CONTEXT_CLIP = "dataset-2_walk_normal_023"
CONTEXT_FRAME, TARGET_FRAME, FRAMES = 60, 100, 40
STYLES = ["active", "elderly", "exhausted", "feminine", "masculine", "youthful"]
SWITCH_STYLE = "elderly"  # the style switch: the target pose from this style's sample clip, with its style clip
DISTANCES = (1.0, 2.0, -1.0)  # the moved target: d as in the benchmark's Table 3 (rsmt.evaluation.scoring.CONDITIONS)
TURN = 90.0  # and the target turned (offset and facing) by this many degrees about the last context root (turn=90)


def placed(motion: Motion, frame: int, pose: np.ndarray, spec) -> Motion:
    """``motion`` turned about +Y and moved on the ground so that its frame ``frame`` has the root position (XZ) and
    the facing of ``pose`` (J, 3 global positions); heights are kept. As the benchmark's switch study puts a donor's
    frames after a context (both in their own window frame): the target sits where the donor's motion went."""
    heading = lambda p: float(features.heading_angle(spec.facing(p)))  # noqa: E731
    own = motion.positions()[frame]
    q = features.yaw_quat(np.array(heading(pose) - heading(own)))
    ground = np.array([1.0, 0.0, 1.0])
    root = quat.mul_vec(np.broadcast_to(q, motion.root_positions.shape[:-1] + (4,)),
                        motion.root_positions - own[0] * ground) + pose[0] * ground
    rot = motion.rotations.copy()
    rot[:, 0] = quat.mul(np.broadcast_to(q, rot[:, 0].shape), rot[:, 0])
    return replace(motion, rotations=rot, root_positions=root, meta=dict(motion.meta))


def verdict(judge, positions, rotations, asked: str | None = None) -> str:
    """The judge's class of one sequence (T, J, 3) / (T, J, 4) with its probability, e.g. ``judged elderly 83%``;
    when that is not ``asked``, the asked-for style's probability after it."""
    prob = judge.ranked(positions, rotations)
    best = next(iter(prob))
    text = f"judged {best} {100 * prob[best]:.0f}%"
    if asked is not None and best != asked:
        text += f" ({asked} {100 * prob[asked]:.0f}%)" if asked in prob else f" ({asked} is not a judge class)"
    return text


def run_demo(out: str | Path, checkpoint: str | Path | None = None, preview: bool = True,
             context: str | None = None) -> str:
    """``context``: ``CLIP.bvh:FRAME`` of the user's own clip (any humanoid skeleton; written back in its own
    hierarchy) instead of the bundled sample, with its frame FRAME + 40 (at 30 fps) as the target."""
    from rsmt.assets import bundled
    from rsmt.evaluation.judge import load_style_judge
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
        from rsmt.commands.transition import frame_at, parse_clip_frame

        path, frame = parse_clip_frame(context, "--context")
        src, clip, back = engine.load_clip(path, "context clip")
        context_frame, name = frame_at(clip, frame, fps, "--context"), path.stem
        clip = clip.resample(fps)
        if context_frame + 1 < CONTEXT_FRAMES or context_frame + FRAMES >= clip.num_frames:
            raise DataError(f"--context {context}: the clip needs {CONTEXT_FRAMES - 1} frames before FRAME and "
                            f"{FRAMES} after it at {fps:g} fps (it has {clip.num_frames})")
    judge = load_style_judge()
    if judge.skeleton_names != engine.skeleton.names:  # a sampler of another dataset: no verdicts
        judge = None
    target_frame = context_frame + FRAMES
    phase = engine.phase_of(clip)
    context, target = clip.slice(0, context_frame + 1), clip.slice(0, target_frame + 1)
    pos = clip.positions()
    target_root, context_root = pos[target_frame, 0], pos[context_frame, 0]
    own_style = clip if clip.num_frames >= STYLE_FRAMES else load_clip(sample_clip("normal"), spec=engine.spec.spec)[0]
    specs = lambda n: [engine.spec] * n  # noqa: E731

    def transition(file: str, target_clip: Motion, style_clip: Motion, offset=None, asked: str | None = None):
        """Generate, write ``file``; (motion, last root's distance from the (moved) target in cm, verdict or "")."""
        motion = engine.generate(context, target_clip, FRAMES, style_clip, offset=offset,
                                 context_phase=phase[:context_frame + 1])
        g = engine.generated()  # the generated frames on the model's skeleton, as the benchmark judges them
        g_pos, g_rot = g.positions[0].cpu().numpy(), g.rotations[0].cpu().numpy()
        said = "" if judge is None else verdict(judge, g_pos, g_rot, asked)
        write_bvh(out / file, motion_into_template(src, motion) if back is None else back.to_file(motion))
        goal = target_clip.positions()[-1, 0] + (np.array([offset[0], 0.0, offset[1]]) if offset is not None else 0)
        return motion, float(np.linalg.norm(motion.positions()[-1, 0] - goal)), said

    lines, motions, titles = [], [], []
    if judge is not None:
        g_rot, g_pos = clip.slice(context_frame + 1, target_frame + 1).fk()
        lines.append(f"  {'real':<10} frames {context_frame + 1}..{target_frame} of {name}  "
                     f"{verdict(judge, g_pos, g_rot)}")
    for style in STYLES:
        style_clip, _ = load_clip(sample_clip(style), spec=engine.spec.spec)
        known = judge is not None and style in judge.classes
        motion, err, said = transition(f"transition_{style}.bvh", target, style_clip, asked=style if known else None)
        note = (" (style never seen in training" + (", nor by the judge)" if judge is not None else ")")
                if style == "youthful" else "")
        lines.append(f"  {style:<10} {out / f'transition_{style}.bvh'}  last root {err:5.1f} cm from target"
                     f"{'  ' + said if said else ''}{note}")
        title = f"{style}: {said}" if said else style
        if preview:
            render_motions([motion], out / f"transition_{style}.gif", titles=[title], specs=specs(1),
                           progress=False, marks=[target_root])
        motions.append(motion)
        titles.append(title)
    if preview:
        render_motions(motions, out / "styles_side_by_side.gif", titles=titles, specs=specs(len(motions)),
                       progress=False, marks=[target_root] * len(motions))

    # a style switch: the target pose from the sample clip of another style, placed after the context as that clip's
    # own motion went on from its frame CONTEXT_FRAME, with that style's clip (and, to compare, the context's own clip)
    y = SWITCH_STYLE
    y_clip, _ = load_clip(sample_clip(y), spec=engine.spec.spec, fps=fps)
    switch_target = placed(y_clip, CONTEXT_FRAME, pos[context_frame], engine.spec).slice(0, TARGET_FRAME + 1)
    switch_root = switch_target.positions()[-1, 0]
    sw, sw_err, sw_said = transition(f"switch_{y}.bvh", switch_target, y_clip, asked=y)
    sw_own, own_err, own_said = transition(f"switch_{y}_own_clip.bvh", switch_target, own_style, asked=y)
    lines += [f"style switch: the target pose from {sample_clip(y).stem} frame {TARGET_FRAME}, placed after the "
              f"context as that clip went on from its frame {CONTEXT_FRAME}",
              f"  {'clip ' + y:<15} {out / f'switch_{y}.bvh'}  last root {sw_err:5.1f} cm from target"
              f"{'  ' + sw_said if sw_said else ''}",
              f"  {'own clip':<15} {out / f'switch_{y}_own_clip.bvh'}  last root {own_err:5.1f} cm from target"
              f"{'  ' + own_said if own_said else ''}"]
    if preview:
        render_motions([sw, sw_own], out / f"switch_{y}.gif", specs=specs(2), progress=False,
                       titles=[f"clip {y}: {sw_said}" if sw_said else f"clip {y}",
                               f"own clip: {own_said}" if own_said else "own clip"], marks=[switch_root] * 2)

    # a moved target: the target's root moved by (d - 1)·(target root - last context root) on the ground (Table 3)
    reach = (target_root - context_root) * [1.0, 0.0, 1.0]
    lines.append(f"moved target: the target's root at d times its {np.linalg.norm(reach):.0f} cm from the last "
                 f"context root (d = 1: unmoved), then the target turned {TURN:g}° about it, style clip "
                 f"{own_style.meta.get('name', name)}")
    moved, moved_titles, moved_marks = [], [], []
    for d in DISTANCES:
        shift = (d - 1.0) * reach
        file = f"moved_d{d:g}.bvh"
        motion, err, _ = transition(file, target, own_style, offset=None if d == 1.0 else (shift[0], shift[2]))
        lines.append(f"  d = {d:<4g}  {out / file}  last root {err:5.1f} cm from the "
                     f"{'target' if d == 1.0 else 'moved target'}")
        moved.append(motion)
        moved_titles.append(f"d = {d:g}: last root {err:.0f} cm off")
        moved_marks.append(target_root + shift)
    # a turned target: the target pose turned by TURN degrees about the vertical through the last context root

    ground = context_root * [1.0, 0.0, 1.0]
    turned_pose = turned(pos[target_frame] - ground, TURN) + ground
    turned_target = placed(target, target_frame, turned_pose, engine.spec)
    file = f"turned_{TURN:g}.bvh"
    motion, err, _ = transition(file, turned_target, own_style)
    lines.append(f"  turn {TURN:g}°  {out / file}  last root {err:5.1f} cm from the turned target")
    moved.append(motion)
    moved_titles.append(f"turned {TURN:g}°: last root {err:.0f} cm off")
    moved_marks.append(turned_target.positions()[-1, 0])
    if preview:
        render_motions(moved, out / "moved_target.gif", titles=moved_titles, specs=specs(len(moved)),
                       progress=False, marks=moved_marks)

    head = (f"rsmt demo: {name} frames {context_frame - CONTEXT_FRAMES + 1}..{context_frame} as context, frame "
            f"{target_frame} as target, {FRAMES} frames in {len(STYLES)} styles"
            + (f" (frames at {fps:g} fps; written in {name}'s own {len(src.names)}-joint skeleton)"
               if back is not None else "")
            + ("; verdicts by the bundled style judge" if judge is not None else ""))
    tail = [f"previews: {out}/transition_<style>.gif, comparison: {out}/styles_side_by_side.gif, switch: "
            f"{out}/switch_{y}.gif, moved target: {out}/moved_target.gif"] if preview else []
    return "\n".join([head, *lines, *tail])


def _render_samples(out: Path) -> str:
    """Before a sampler is bundled: the sample clips themselves, side by side."""
    from rsmt.viz.render import render_motions

    clips = [load_clip(p, generic=True) for p in sorted(samples_dir().glob("*.bvh"))[:4]]
    path = render_motions([m for m, _ in clips], out / "samples.gif", titles=[m.meta.get("name", "") for m, _ in clips],
                          specs=[s for _, s in clips], progress=False)
    return f"no trained sampler is bundled yet: rendered the sample clips to {path}"


def compact_gif(src: str | Path, dst: str | Path, step: int = 2) -> Path:
    """A smaller copy of an animated preview (for the README): every ``step``-th frame (same playing speed), in one
    palette of the renderer's colours (:mod:`rsmt.viz.render`) and their blends with white, without dithering."""
    from PIL import Image, ImageSequence

    from rsmt.io import atomic_path
    from rsmt.viz import render

    bases = [render.LEFT, render.RIGHT, render.CENTRE, render.GRID, render.TRAIL, render.MARK, "#222222", "#666666",
             "#000000"]
    colours = [(255, 255, 255)]
    for c in bases:
        rgb = np.array([int(c[i:i + 2], 16) for i in (1, 3, 5)], dtype=np.float64)
        colours += [tuple(int(round(v)) for v in t * rgb + (1 - t) * 255) for t in (1.0, 0.75, 0.5, 0.25)]
    palette = Image.new("P", (1, 1))
    palette.putpalette([v for c in colours for v in c] + [255] * 3 * (256 - len(colours)))
    with Image.open(src) as im:
        duration = im.info.get("duration", 33)
        frames = [f.convert("RGB").quantize(palette=palette, dither=Image.Dither.NONE)
                  for k, f in enumerate(ImageSequence.Iterator(im)) if k % step == 0]
    dst = Path(dst)
    with atomic_path(dst) as tmp:
        frames[0].save(tmp, format="GIF", save_all=True, append_images=frames[1:], duration=duration * step, loop=0)
    return dst


def register(sub) -> None:
    from rsmt.commands.common import CHECKPOINT, add_command

    s = add_command(sub, "demo", "Stylized transitions between one context and target in several styles, from "
                                 "bundled samples.", "rsmt demo --out demo-output")
    s.add_argument("--out", default="demo-output", help="folder for the BVH files and previews")
    s.add_argument("--checkpoint", default=None, help=CHECKPOINT)
    s.add_argument("--no-preview", action="store_true", help="write the BVH files only")
    s.add_argument("--context", default=None, metavar="CLIP.bvh:FRAME",
                   help="your own clip (any humanoid skeleton) as context, its frame FRAME+40 as target")
    s.set_defaults(func=lambda args: print(run_demo(args.out, args.checkpoint, preview=not args.no_preview,
                                                    context=args.context)) or 0)
