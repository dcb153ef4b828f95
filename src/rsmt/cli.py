"""The ``rsmt`` command: thin subcommands over the library, one module each under :mod:`rsmt.commands` (its parser
and its run). User mistakes exit 2 with a one-line message."""

from __future__ import annotations

import sys

from rsmt.errors import RsmtError


def _parser():
    from rsmt import __version__
    from rsmt.commands import benchmark, clips, data, demo, export, retarget, studio, train, transition
    from rsmt.commands.common import Parser

    p = Parser(prog="rsmt", description="Real-time stylized motion transitions (RSMT).")
    p.add_argument("--version", action="version", version=f"rsmt {__version__}")
    sub = p.add_subparsers(dest="command", metavar="COMMAND", required=True, parser_class=Parser)
    for register in (demo.register, clips.register, data.register, train.register, transition.register,
                     export.register, studio.register, benchmark.register, data.register_label_phase,
                     clips.register_phase, retarget.register):
        register(sub)
    return p


def main(argv: list[str] | None = None) -> int:
    try:
        args = _parser().parse_args(argv)
    except SystemExit as e:  # --help, --version, or a usage error already printed as one line
        return int(e.code or 0)
    try:
        return int(args.func(args) or 0)
    except BrokenPipeError:  # `rsmt info clip.bvh | head`: the reader left, not an error
        sys.stderr.close()
        return 0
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
