"""What ``rsmt transition`` does, kept out of the argument parser."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import torch

from rsmt.errors import DataError, RsmtError
from rsmt.io import check_output_path
from rsmt.motion.bvh import motion_into_template, read_bvh, write_bvh
from rsmt.motion.motion import Motion


def parse_clip_frame(text: str, what: str) -> tuple[Path, int]:
    path, sep, frame = text.rpartition(":")
    if not sep or not path:
        raise RsmtError(f"{what} {text!r}: expected CLIP.bvh:FRAME")
    try:
        return Path(path), int(frame)
    except ValueError:
        raise RsmtError(f"{what} {text!r}: FRAME must be an integer") from None


def load_for(engine, path: Path, what: str):
    """(BvhFile, Motion at the model's fps on the checkpoint's skeleton) of a clip."""
    bvh = read_bvh(path)
    root = engine.spec.spec.root
    if root not in bvh.names:
        raise RsmtError(f"{path}: {what} has no joint {root!r}: its skeleton does not match the checkpoint's "
                        f"({engine.config['dataset']}, {engine.skeleton.num_joints} joints)")
    motion = bvh.to_motion(root=root)
    engine.check(motion, f"{path}: {what}")
    return bvh, motion.with_meta(name=path.stem)


def frame_at(motion: Motion, frame: int, fps: float, what: str) -> int:
    """The model-fps index of a frame given in the file's own frames."""
    if not 0 <= frame < motion.num_frames:
        raise DataError(f"{what} frame {frame} is outside the clip's {motion.num_frames} frames")
    return int(round(frame * fps / motion.fps))


def run_transition(args) -> str:
    from rsmt.inference.transition import CONTEXT_FRAMES, MAX_FRAMES, Transition

    if not 1 <= args.frames <= MAX_FRAMES:
        raise RsmtError(f"--frames must be between 1 and {MAX_FRAMES}, got {args.frames}")
    check_output_path(args.out)
    if args.preview:
        check_output_path(args.preview)
    ctx_path, ctx_frame = parse_clip_frame(args.context, "--context")
    tgt_path, tgt_frame = parse_clip_frame(args.target, "--target")
    torch.manual_seed(args.seed)
    engine = Transition(args.checkpoint)
    fps = engine.model.cfg.fps
    ctx_bvh, ctx = load_for(engine, ctx_path, "context clip")
    _, tgt = load_for(engine, tgt_path, "target clip")
    _, style = load_for(engine, Path(args.style), "style clip")
    ci, ti = frame_at(ctx, ctx_frame, fps, "--context"), frame_at(tgt, tgt_frame, fps, "--target")
    ctx, tgt = ctx.resample(fps), tgt.resample(fps)
    if ci + 1 < CONTEXT_FRAMES:
        raise DataError(f"--context frame {ctx_frame}: the context needs {CONTEXT_FRAMES} frames up to it")
    if ti < 1:
        raise DataError(f"--target frame {tgt_frame}: the target needs the frame before it")
    phase = engine.phase_of(ctx)  # labelled on the whole source clip, then cut at the context frame
    out = engine.generate(ctx.slice(0, ci + 1), tgt.slice(0, ti + 1), args.frames, style,
                          offset=args.offset, context_phase=phase[:ci + 1])
    write_bvh(args.out, motion_into_template(ctx_bvh, out))
    target_root = tgt.positions()[ti, 0] + (np.array([args.offset[0], 0, args.offset[1]]) if args.offset else 0)
    err = float(np.linalg.norm(out.positions()[-1, 0] - target_root))
    lines = [f"wrote {args.out}: {CONTEXT_FRAMES} context + {args.frames} generated frames at {fps:g} fps; "
             f"last root {err:.1f} cm from the target's"]
    if args.preview:
        from rsmt.viz.render import render_motions

        render_motions([out], args.preview, titles=[f"{Path(args.style).stem}"], specs=[engine.spec])
        lines.append(f"wrote {args.preview}")
    return "\n".join(lines)
