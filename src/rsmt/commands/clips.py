"""``rsmt info``, ``render``, ``judge`` and ``phase``: what a BVH clip holds, looks like, and how it moves."""

from __future__ import annotations

import json

from rsmt.commands.common import add_command, skeletons_help


def register(sub) -> None:
    s = add_command(sub, "info", "Print a BVH clip's joints, frame rate, length and root height range.",
                    "rsmt info tests/data/bandai/dataset-2_walk_normal_001.bvh --json")
    s.add_argument("clip", help="BVH file")
    s.add_argument("--json", action="store_true", help="print JSON instead of text")
    s.set_defaults(func=cmd_info)

    s = add_command(sub, "judge", "What style the bundled style judges call a BVH clip's motion (any humanoid "
                                  "skeleton), e.g. the generated frames of a transition.",
                    "rsmt judge out.bvh --frames 10: [--json]")
    s.add_argument("clip", help="BVH file")
    s.add_argument("--frames", default=None, metavar="A:B",
                   help="the frames to judge (end exclusive; e.g. 10: for a file of `rsmt transition`, whose first 10 "
                        "frames are the context); default all")
    s.add_argument("--map", default=None, metavar="MAP.json",
                   help="joint roles by hand for a skeleton the automatic mapping gets wrong (docs/retarget.md)")
    s.add_argument("--json", action="store_true", help="print JSON instead of text")
    s.set_defaults(func=cmd_judge)

    s = add_command(sub, "render", "Render a BVH clip as an animated skeleton (GIF or MP4).",
                    "rsmt render clip.bvh --out clip.gif --frames 0:90 [--mirror-beside]")
    s.add_argument("clip", help="BVH file")
    s.add_argument("--out", required=True, help="output .gif or .mp4")
    s.add_argument("--frames", default=None, help="frame range A:B (Python slice, end exclusive)")
    s.add_argument("--dataset", default=None, help=skeletons_help())
    s.add_argument("--mirror-beside", action="store_true", help="render the mirrored clip next to the original")
    s.set_defaults(func=cmd_render)


def register_phase(sub) -> None:
    s = add_command(sub, "phase", "Per-channel phase, amplitude and frequency of a BVH clip over time (the DeepPhase "
                                  "figure).",
                    "rsmt phase tests/data/bandai/dataset-2_walk_normal_001.bvh --plot walk_phase.png "
                    "--json walk_phase.json")
    s.add_argument("clip", help="BVH file")
    s.add_argument("--phase", default=None, help="phase run or model folder (default: the bundled model)")
    s.add_argument("--plot", default=None, help="write the figure (PNG, PDF or SVG)")
    s.add_argument("--json", default=None, help="write per-frame phase, amplitude and frequency (Hz) as JSON")
    s.add_argument("--dataset", default=None, help=skeletons_help())
    s.set_defaults(func=cmd_phase)


def cmd_info(args) -> int:
    from rsmt.data.clips import load_clip
    from rsmt.motion.bvh import read_bvh

    bvh = read_bvh(args.clip)
    # Bandai-Namco files: the height of Hips, not of the static joint_Root above it
    motion, spec = load_clip(bvh, generic=True)
    pos = motion.positions()
    info = {
        "path": args.clip,
        "joints": len(bvh.names),
        "joint_names": bvh.names,
        "fps": round(bvh.fps, 6),
        "frames": bvh.num_frames,
        "duration_s": round(bvh.num_frames / bvh.fps, 6),  # with the snapped rate: 480 frames at 0.016667 s = 8 s
        "channels": int(bvh.motion.shape[1]),
        "end_sites": len(bvh.end_sites),
        "skeleton": spec.spec.name if spec else "generic",
        "root": motion.skeleton.names[0],
        "root_height_range": [round(float(pos[:, 0, 1].min()), 3), round(float(pos[:, 0, 1].max()), 3)],
    }
    if args.json:
        print(json.dumps(info, indent=2))
    else:
        print(f"{info['path']}: {info['joints']} joints, {info['fps']:g} fps, {info['frames']} frames "
              f"({info['duration_s']:.2f} s), {info['channels']} channels")
        lo, hi = info["root_height_range"]
        print(f"{info['skeleton']} skeleton, root ({info['root']}) height {lo:.1f} .. {hi:.1f}")
        print("joints: " + " ".join(bvh.names))
    return 0


def cmd_judge(args) -> int:
    from rsmt.commands.transition import _roles
    from rsmt.evaluation.judge import judge_clip

    out = judge_clip(args.clip, args.frames, given=_roles(args))
    if args.json:
        print(json.dumps(out, indent=2))
        return 0
    a, b = out["frames"]
    print(f"{out['clip']}: frames {a}:{b} ({out['judged_frames']} frames judged)")
    width = max(len(j["judge"]) for j in out["judges"])
    for j in out["judges"]:
        top = list(j["classes"].items())[:3]
        print(f"  {j['judge']:<{width}}  " + "  ".join(f"{c} {100 * p:.0f}%" for c, p in top))
    return 0


def cmd_render(args) -> int:
    from rsmt.viz.render import render_clip

    out = render_clip(args.clip, args.out, frames=args.frames, dataset=args.dataset, mirror_beside=args.mirror_beside)
    print(f"wrote {out}")
    return 0


def cmd_phase(args) -> int:
    from pathlib import Path

    from rsmt.data.clips import load_clip
    from rsmt.io import atomic_write_text
    from rsmt.models.phase import load_phase_model
    from rsmt.phase.label import describe, label_motion, phase_report

    model, _, _ = load_phase_model(args.phase)
    motion, spec = load_clip(args.clip, args.dataset, fps=model.config.fps)
    labels = label_motion(model, motion, spec)
    report = phase_report(labels, model.config.fps, clip=args.clip, model=args.phase or "bundled")
    if args.json:
        atomic_write_text(args.json, json.dumps(report) + "\n")
    if args.plot:
        from rsmt.phase.plot import plot_phase

        plot_phase(labels, model.config.fps, args.plot, title=Path(args.clip).name)
    for line in describe(report):
        print(line)
    return 0
