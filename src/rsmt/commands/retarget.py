"""``rsmt retarget``: a clip onto another humanoid skeleton (:mod:`rsmt.motion.retarget`, docs/retarget.md)."""

from __future__ import annotations

from rsmt.commands.common import add_command


def register(sub) -> None:
    s = add_command(sub, "retarget", "Retarget a clip onto another humanoid skeleton (the hierarchy and channel "
                                     "layout of a template BVH); see docs/retarget.md.",
                    "rsmt retarget tests/data/cmu/01_01.bvh --to tests/data/bandai/dataset-2_walk_normal_001.bvh "
                    "--out cmu_on_bandai.bvh [--map map.json] [--fps 30]")
    s.add_argument("clip", help="source BVH file")
    s.add_argument("--to", required=True, metavar="TEMPLATE.bvh", help="a BVH file of the destination skeleton")
    s.add_argument("--out", required=True, help="output BVH")
    s.add_argument("--map", default=None, metavar="MAP.json",
                   help='joint roles by hand: {"source": {"left_knee": "LKnee", ...}, "target": {...}}')
    s.add_argument("--fps", type=float, default=None, help="output frame rate (default: the template's)")
    s.add_argument("--no-feet", action="store_true", help="do not pin the feet on the source's contact frames")
    s.set_defaults(func=cmd_retarget)


def cmd_retarget(args) -> int:
    """``rsmt retarget SRC --to TEMPLATE --out OUT [--map MAP.json] [--fps N] [--no-feet]``."""
    from rsmt.io import check_output_path
    from rsmt.motion.bvh import read_bvh, write_bvh
    from rsmt.motion.humanoid import RetargetError, body_height, guess_units, load_map
    from rsmt.motion.retarget import retarget_files

    check_output_path(args.out)
    if args.fps is not None and not 0 < args.fps <= 1000:
        raise RetargetError(f"--fps must be between 0 and 1000, got {args.fps:g}")
    src_map, dst_map = load_map(args.map) if args.map else ({}, {})
    source, template = read_bvh(args.clip), read_bvh(args.to)
    out, rt = retarget_files(source, template, src_map, dst_map, fps=args.fps, feet=not args.no_feet)
    write_bvh(args.out, out)
    hs, hd = body_height(rt.src), body_height(rt.dst)
    print(f"wrote {args.out}: {out.num_frames} frames at {out.fps:g} fps on {len(template.names)} joints "
          f"(source {len(source.names)} joints at {source.fps:g} fps); body height {hs:.3g} {guess_units(hs)} -> "
          f"{hd:.3g} {guess_units(hd)} (scale {rt.scale:.4g})")
    return 0
