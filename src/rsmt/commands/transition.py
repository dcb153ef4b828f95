"""What ``rsmt transition`` does, kept out of the argument parser."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import torch

from rsmt.errors import DataError, RsmtError
from rsmt.io import check_output_path
from rsmt.motion.bvh import motion_into_template, write_bvh
from rsmt.motion.motion import Motion


def parse_clip_frame(text: str, what: str) -> tuple[Path, int]:
    path, sep, frame = text.rpartition(":")
    if not sep or not path:
        raise RsmtError(f"{what} {text!r}: expected CLIP.bvh:FRAME")
    try:
        return Path(path), int(frame)
    except ValueError:
        raise RsmtError(f"{what} {text!r}: FRAME must be an integer") from None


def _roles(args) -> dict | None:
    from rsmt.motion.humanoid import load_map

    return load_map(args.map)[0] if getattr(args, "map", None) else None


def _save(path, bvh) -> str:
    """Write ``bvh``: BVH, or glTF 2.0 for a .glb / .gltf path (:mod:`rsmt.export.gltf`); a note for the message."""
    from rsmt.export.gltf import is_gltf, write_gltf

    if is_gltf(path):
        return f"; glTF {write_gltf(path, bvh)}"
    write_bvh(path, bvh)
    return ""


def _write(path, ctx_bvh, back, out) -> str:
    """Write ``out`` (the model's skeleton) in the context clip's hierarchy; a note for the message."""
    if back is None:
        return _save(path, motion_into_template(ctx_bvh, out))
    units = _save(path, back.to_file(out))
    return (f" (retargeted from and back onto the context clip's {len(ctx_bvh.names)}-joint skeleton; written at "
            f"{ctx_bvh.fps:g} fps){units}")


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
    for extra in (args.preview, args.attention):
        if extra:
            check_output_path(extra)
    ctx_path, ctx_frame = parse_clip_frame(args.context, "--context")
    tgt_path, tgt_frame = parse_clip_frame(args.target, "--target")
    torch.manual_seed(args.seed)
    engine = Transition(args.checkpoint, style_strength=args.style_strength)
    if args.attention and not engine.model.cfg.use_attention:
        raise RsmtError("--attention: this checkpoint has no attention (a w/o-ATN model)")
    fps = engine.model.cfg.fps
    given = _roles(args)
    ctx_bvh, ctx, back = engine.load_clip(ctx_path, "context clip", given)
    _, tgt, _ = engine.load_clip(tgt_path, "target clip", given)
    _, style, _ = engine.load_clip(Path(args.style), "style clip", given)
    ci, ti = frame_at(ctx, ctx_frame, fps, "--context"), frame_at(tgt, tgt_frame, fps, "--target")
    ctx, tgt = ctx.resample(fps), tgt.resample(fps)
    if ci + 1 < CONTEXT_FRAMES:
        raise DataError(f"--context frame {ctx_frame}: the context needs {CONTEXT_FRAMES} frames up to it")
    if ti < 1:
        raise DataError(f"--target frame {tgt_frame}: the target needs the frame before it")
    phase = engine.phase_of(ctx)  # labelled on the whole source clip, then cut at the context frame
    out = engine.generate(ctx.slice(0, ci + 1), tgt.slice(0, ti + 1), args.frames, style,
                          offset=args.offset, context_phase=phase[:ci + 1])
    note = _write(args.out, ctx_bvh, back, out)
    target_root = tgt.positions()[ti, 0] + (np.array([args.offset[0], 0, args.offset[1]]) if args.offset else 0)
    err = float(np.linalg.norm(out.positions()[-1, 0] - target_root))
    landed = (f" on the model's skeleton, where its own {engine.landing[0]:.1f} cm ground miss was corrected over the "
              f"transition" if engine.landing else "")
    lines = [f"wrote {args.out}: {CONTEXT_FRAMES} context + {args.frames} generated frames at {fps:g} fps; "
             f"last root {err:.1f} cm from the target's{landed}{note}"]
    if args.preview:
        from rsmt.viz.render import render_motions

        render_motions([out], args.preview, titles=[f"{Path(args.style).stem}"], specs=[engine.spec])
        lines.append(f"wrote {args.preview}")
    if args.attention:
        from rsmt.viz.render import plot_attention

        plot_attention(engine.attention_maps[0], args.attention, f"attention, style {Path(args.style).stem}")
        lines.append(f"wrote {args.attention}")
    return "\n".join(lines)


def run_sequence(args) -> str:
    """``rsmt sequence --plan PLAN.json``: chained key targets with per-segment durations and styles.

    PLAN.json: {"context": "CLIP.bvh:FRAME", "segments": [{"target": "CLIP.bvh:FRAME", "frames": N,
    "style": "STYLE.bvh", "offset": [X, Z] (optional)}, ...]}; paths relative to the plan's folder.
    """
    import json

    from rsmt.inference.transition import CONTEXT_FRAMES, MAX_FRAMES, Segment, Transition

    plan_path = Path(args.plan)
    try:
        plan = json.loads(plan_path.read_text())
        context, segs = plan["context"], plan["segments"]
        if not isinstance(segs, list) or not segs:
            raise KeyError("segments")
    except FileNotFoundError:
        raise RsmtError(f"{plan_path}: no such plan file") from None
    except (json.JSONDecodeError, UnicodeDecodeError) as e:
        raise RsmtError(f"{plan_path}: not valid JSON ({e})") from None
    except (KeyError, TypeError) as e:
        raise RsmtError(f"{plan_path}: a plan needs \"context\" and a non-empty \"segments\" list (missing {e})") from None
    check_output_path(args.out)
    if args.preview:
        check_output_path(args.preview)
    here = plan_path.parent
    engine = Transition(args.checkpoint, style_strength=args.style_strength)
    fps = engine.model.cfg.fps
    cpath, cframe = parse_clip_frame(context, "plan context")
    given = _roles(args)
    ctx_bvh, ctx, back = engine.load_clip(here / cpath, "context clip", given)
    ci = frame_at(ctx, cframe, fps, "plan context")
    ctx = ctx.resample(fps)
    if ci + 1 < CONTEXT_FRAMES:
        raise DataError(f"plan context frame {cframe}: the context needs {CONTEXT_FRAMES} frames up to it")
    segments, cache = [], {}
    for k, s in enumerate(segs):
        try:
            tpath, tframe = parse_clip_frame(s["target"], f"segment {k + 1} target")
            frames, style_path = int(s["frames"]), here / s["style"]
            offset = tuple(float(v) for v in s["offset"]) if s.get("offset") is not None else None
        except (KeyError, TypeError, ValueError) as e:
            raise RsmtError(f"{plan_path}: segment {k + 1} needs \"target\", \"frames\" and \"style\" ({e})") from None
        if not 1 <= frames <= MAX_FRAMES:
            raise RsmtError(f"{plan_path}: segment {k + 1}: frames must be between 1 and {MAX_FRAMES}, got {frames}")
        if offset is not None and len(offset) != 2:
            raise RsmtError(f"{plan_path}: segment {k + 1}: offset must be [X, Z]")
        for p in (here / tpath, style_path):
            if p not in cache:
                cache[p] = engine.load_clip(p, "clip", given)[1]
        tgt = cache[here / tpath]
        ti = frame_at(tgt, tframe, fps, f"segment {k + 1} target")
        tgt = tgt.resample(fps)
        if ti < 1:
            raise DataError(f"segment {k + 1} target frame {tframe}: the target needs the frame before it")
        segments.append(Segment(tgt.slice(0, ti + 1), frames, cache[style_path], offset))
    phase = engine.phase_of(ctx)
    out = engine.sequence(ctx.slice(0, ci + 1), segments, context_phase=phase[:ci + 1])
    note = _write(args.out, ctx_bvh, back, out)
    lines = [f"wrote {args.out}: {CONTEXT_FRAMES} context + {out.num_frames - CONTEXT_FRAMES} generated frames in "
             f"{len(segments)} segments at {fps:g} fps{note}"]
    if args.preview:
        from rsmt.viz.render import render_motions

        render_motions([out], args.preview, titles=[plan_path.stem], specs=[engine.spec])
        lines.append(f"wrote {args.preview}")
    return "\n".join(lines)


def register(sub) -> None:
    from rsmt.commands.common import CHECKPOINT, MAP, STRENGTH, add_command
    from rsmt.data.constants import CONTEXT_FRAMES

    s = add_command(sub, "transition", "Generate a stylized transition from a context frame to a target frame; "
                                       "writes a BVH.",
                    "rsmt transition --context walk.bvh:60 --target walk.bvh:90 --frames 30 --style elderly.bvh "
                    "--out out.bvh --preview out.gif")
    s.add_argument("--checkpoint", default=None, help=CHECKPOINT)
    s.add_argument("--context", required=True, metavar="CLIP.bvh:FRAME",
                   help=f"the {CONTEXT_FRAMES} frames ending at FRAME")
    s.add_argument("--target", required=True, metavar="CLIP.bvh:FRAME", help="the pose to reach")
    s.add_argument("--frames", required=True, type=int, help="frames to generate (the last one is the target)")
    s.add_argument("--style", required=True, help="style clip (BVH, at least 4 s)")
    s.add_argument("--out", required=True, help="output BVH (or .glb / .gltf: glTF 2.0, metres): the "
                   "context frames, then the generated frames")
    s.add_argument("--preview", default=None, help="also write an animated preview (.gif or .mp4)")
    s.add_argument("--offset", nargs=2, type=float, default=None, metavar=("X", "Z"),
                   help="move the target's root by X, Z cm")
    s.add_argument("--attention", default=None, help="also plot the attention map (.png)")
    s.add_argument("--style-strength", type=float, default=None, metavar="W", help=STRENGTH)
    s.add_argument("--seed", type=int, default=0)
    s.add_argument("--map", default=None, metavar="MAP.json", help=MAP)
    s.set_defaults(func=lambda args: print(run_transition(args)) or 0)

    s = add_command(sub, "sequence", "Chain transitions through key targets with per-segment durations and styles.",
                    "rsmt sequence --plan plan.json --out long.bvh --preview long.gif")
    s.add_argument("--style-strength", type=float, default=None, metavar="W", help=STRENGTH)
    s.add_argument("--plan", required=True, help='JSON: {"context": "CLIP.bvh:FRAME", "segments": [{"target": '
                   '"CLIP.bvh:FRAME", "frames": N, "style": "STYLE.bvh", "offset": [X, Z]}, ...]}')
    s.add_argument("--checkpoint", default=None, help=CHECKPOINT)
    s.add_argument("--out", required=True, help="output BVH")
    s.add_argument("--preview", default=None, help="also write an animated preview (.gif or .mp4)")
    s.add_argument("--map", default=None, metavar="MAP.json", help=MAP)
    s.set_defaults(func=lambda args: print(run_sequence(args)) or 0)
