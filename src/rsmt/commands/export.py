"""``rsmt export-onnx``: the sampler's per-frame step and once-per-transition encoding as ONNX graphs
(:mod:`rsmt.export.onnx`)."""

from __future__ import annotations

from rsmt.commands.common import CHECKPOINT, add_command


def register(sub) -> None:
    s = add_command(sub, "export-onnx", "Export the sampler's per-frame step (world pose included) and "
                                        "once-per-transition encoding as ONNX graphs.",
                    "rsmt export-onnx --out rsmt.onnx [--int8]")
    s.add_argument("--checkpoint", default=None, help=CHECKPOINT)
    s.add_argument("--out", required=True, help="step graph path (.onnx); .prepare.onnx and .json are written beside")
    s.add_argument("--int8", action="store_true",
                   help="also write OUT.int8.onnx: the per-frame step in int8 (faster; ~0.1 cm mean joint error)")
    s.set_defaults(func=cmd_export_onnx)


def cmd_export_onnx(args) -> int:
    from rsmt.export.onnx import export_checkpoint

    print(export_checkpoint(args.checkpoint, args.out, int8=args.int8))
    return 0
