"""``rsmt studio``: the transition editor in the browser (:mod:`rsmt.studio.server`)."""

from __future__ import annotations

from rsmt.commands.common import CHECKPOINT, add_command


def register(sub) -> None:
    s = add_command(sub, "studio", "The transition editor in the browser: a local web page running the exported "
                                   "per-frame step.",
                    "rsmt studio [--port 8000] [--clips my-clips/] [--checkpoint runs/sampler] [--no-browser] "
                    "[--no-token]")
    s.add_argument("--port", type=int, default=0, help="port on 127.0.0.1 (default 0: a free one; the URL is printed)")
    s.add_argument("--clips", default=None, help="a folder of BVH clips to list beside the bundled samples")
    s.add_argument("--checkpoint", default=None, help=CHECKPOINT)
    s.add_argument("--no-browser", action="store_true", help="print the URL only, open no browser")
    s.add_argument("--no-token", action="store_true",
                   help="serve the API without the per-launch token of the printed URL (for scripts; any local "
                        "program may then call it)")
    s.set_defaults(func=cmd_studio)


def cmd_studio(args) -> int:
    from rsmt.studio.server import run

    return run(args)
