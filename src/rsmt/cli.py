"""The ``rsmt`` command: thin subcommands over the library. User mistakes exit 2 with a one-line message.

Each subcommand is a ``cmd_*`` function taking the parsed arguments; heavy imports happen inside them so that
``rsmt --help`` and ``rsmt info`` start quickly.
"""

from __future__ import annotations

import argparse
import json
import sys

from rsmt.errors import RsmtError

EXAMPLES = {
    "info": "rsmt info tests/data/bandai/dataset-2_walk_normal_001.bvh --json",
    "render": "rsmt render clip.bvh --out clip.gif --frames 0:90 [--mirror-beside]",
    "prepare": "rsmt prepare --dataset bandai --root ~/.cache/rsmt-data/bandai-namco-ds2-locomotion --out cache/bandai",
    "train": "rsmt train manifold --config small --data cache/bandai --out runs/manifold",
    "train manifold": "torchrun --standalone --nproc_per_node 2 -m rsmt train manifold --config small "
                      "--data cache/bandai --out runs/manifold [--resume] [--max-steps N]",
}


def _parser() -> argparse.ArgumentParser:
    from rsmt import __version__

    p = argparse.ArgumentParser(prog="rsmt", description="Real-time stylized motion transitions (RSMT).")
    p.add_argument("--version", action="version", version=f"rsmt {__version__}")
    sub = p.add_subparsers(dest="command", metavar="COMMAND", required=True)

    def add(name, help_):
        return sub.add_parser(name, help=help_, description=help_, epilog=f"example:\n  {EXAMPLES[name]}",
                              formatter_class=argparse.RawDescriptionHelpFormatter)

    s = add("info", "Print a BVH clip's joints, frame rate, length and root height range.")
    s.add_argument("clip", help="BVH file")
    s.add_argument("--json", action="store_true", help="print JSON instead of text")
    s.set_defaults(func=cmd_info)

    s = add("render", "Render a BVH clip as an animated skeleton (GIF or MP4).")
    s.add_argument("clip", help="BVH file")
    s.add_argument("--out", required=True, help="output .gif or .mp4")
    s.add_argument("--frames", default=None, help="frame range A:B (Python slice, end exclusive)")
    s.add_argument("--dataset", default=None, help="skeleton description (bandai, 100style); default: guessed")
    s.add_argument("--mirror-beside", action="store_true", help="render the mirrored clip next to the original")
    s.set_defaults(func=cmd_render)

    s = add("prepare", "Build a training cache (30 fps, augmentation, features, statistics) from a dataset folder.")
    s.add_argument("--dataset", required=True, choices=["bandai", "100style"])
    s.add_argument("--root", required=True, help="dataset folder (an unpacked archive)")
    s.add_argument("--out", required=True, help="cache folder to write")
    s.add_argument("--content", nargs="*", default=None,
                   help="contents to keep (bandai default: the locomotion contents; 100style: all)")
    s.add_argument("--no-augment", action="store_true", help="skip the mirrored and time-rescaled copies")
    s.add_argument("--force", action="store_true", help="rebuild even if the cache is up to date")
    s.add_argument("--seed", type=int, default=0)
    s.set_defaults(func=cmd_prepare)

    train = add("train", "Train a model (phase, manifold, sampler); runs under torchrun for several processes.")
    train_sub = train.add_subparsers(dest="model", metavar="MODEL", required=True)

    def add_train(name, help_):
        t = train_sub.add_parser(name, help=help_, description=help_, epilog=f"example:\n  {EXAMPLES['train ' + name]}",
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
        t.add_argument("--data", required=True, help="cache folder from `rsmt prepare` (with phase labels)")
        t.add_argument("--out", required=True, help="run folder (checkpoints, config.json, loss.jsonl)")
        t.add_argument("--resume", action="store_true", help="continue the run in --out from its checkpoint")
        t.add_argument("--max-steps", type=int, default=None, help="stop after this many updates in total")
        t.add_argument("--steps", type=int, default=None, help="planned updates (sets the LR schedule)")
        t.add_argument("--seed", type=int, default=0)
        t.add_argument("--device", default=None, help="cpu or cuda (default: cuda when available)")
        return t

    t = add_train("manifold", "Train the phase-gated mixture-of-experts motion manifold (DESIGN §3).")
    t.add_argument("--config", default="small", choices=["small", "paper"], help="network size")
    t.add_argument("--no-phase", action="store_true", help='the "w/o phase" ablation: gating sees no phase')
    t.set_defaults(func=cmd_train_manifold)
    return p


def main(argv: list[str] | None = None) -> int:
    args = _parser().parse_args(argv)
    try:
        return int(args.func(args) or 0)
    except RsmtError as e:
        print(f"rsmt: error: {e}", file=sys.stderr)
        return 2
    except (OSError, ValueError) as e:  # unreadable files, bad paths: user mistakes, not bugs
        msg = f"{e.filename}: {e.strerror}" if isinstance(e, OSError) and e.filename else str(e)
        print(f"rsmt: error: {msg}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("rsmt: interrupted", file=sys.stderr)
        return 130


def cmd_info(args) -> int:
    from rsmt.motion.bvh import read_bvh
    from rsmt.motion.spec import guess_spec

    bvh = read_bvh(args.clip)
    spec = guess_spec(bvh)  # Bandai-Namco files: the height of Hips, not of the static joint_Root above it
    motion = bvh.to_motion(root=spec.root if spec else None)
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
        "skeleton": spec.name if spec else "generic",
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


def cmd_render(args) -> int:
    from rsmt.viz.render import render_clip

    out = render_clip(args.clip, args.out, frames=args.frames, dataset=args.dataset, mirror_beside=args.mirror_beside)
    print(f"wrote {out}")
    return 0


def _positive(name: str, value: int | None) -> None:
    if value is not None and value <= 0:
        raise RsmtError(f"{name} must be a positive number of steps, got {value}")


def cmd_train_manifold(args) -> int:
    from rsmt.training.manifold import train_manifold

    _positive("--max-steps", args.max_steps)
    _positive("--steps", args.steps)
    result = train_manifold(args.data, args.out, size=args.config, use_phase=not args.no_phase, resume=args.resume,
                            max_steps=args.max_steps, steps=args.steps, seed=args.seed, device=args.device)
    if result:
        print(json.dumps(result))
    return 0


def cmd_prepare(args) -> int:
    from rsmt.data.prepare import prepare

    summary = prepare(args.dataset, args.root, args.out, contents=args.content, augment=not args.no_augment,
                      force=args.force, seed=args.seed)
    print(summary)
    return 0
