"""``rsmt export-onnx``: the sampler's per-frame step and once-per-transition encoding as ONNX graphs
(:mod:`rsmt.export.onnx`)."""

from __future__ import annotations

from rsmt.commands.common import CHECKPOINT, add_command


def register(sub) -> None:
    s = add_command(sub, "export-onnx", "Export the sampler's per-frame step (world pose included) and "
                                        "once-per-transition encoding as ONNX graphs.",
                    "rsmt export-onnx --out rsmt.onnx [--int8] [--character my_character.bvh [--map map.json]]")
    s.add_argument("--checkpoint", default=None, help=CHECKPOINT)
    s.add_argument("--out", required=True, help="step graph path (.onnx); .prepare.onnx and .json are written beside")
    s.add_argument("--int8", action="store_true",
                   help="also write OUT.int8.onnx: the per-frame step in int8 (faster; ~0.1 cm mean joint error)")
    s.add_argument("--character", default=None, metavar="CHAR.bvh",
                   help="also write OUT.character.json: a humanoid character's retargeting onto the model's skeleton "
                        "and back, for rsmt.runtime's transitions in the character's own joints and units")
    s.add_argument("--map", default=None, help="joint roles of the character by hand (JSON, as rsmt retarget --map)")
    s.set_defaults(func=cmd_export_onnx)


def cmd_export_onnx(args) -> int:
    from rsmt.errors import RsmtError
    from rsmt.export.onnx import export_checkpoint
    from rsmt.motion.humanoid import load_map

    if args.map and not args.character:
        raise RsmtError("--map gives the joint roles of --character CHAR.bvh: give the character too")
    given = load_map(args.map)[0] if args.map else None
    print(export_checkpoint(args.checkpoint, args.out, int8=args.int8, character=args.character, given=given))
    return 0
