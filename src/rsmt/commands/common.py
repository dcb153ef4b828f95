"""What every subcommand's parser shares: one-line usage errors, the help layout with an example, the shared help
texts. Each command module under :mod:`rsmt.commands` declares its parser (``register(sub)``) and its run."""

from __future__ import annotations

import argparse

STRENGTH = ("how much of the style clip's style: 1 as trained, 0 none, above 1 more (default: the checkpoint's "
            "recorded default, else 1; needs a sampler trained with --style-dropout)")
MAP = "joint roles of clips of another skeleton, by hand (see rsmt retarget --help)"
CHECKPOINT = "sampler run folder (default: the bundled model)"


class Parser(argparse.ArgumentParser):
    """argparse with one-line errors (``rsmt: error: ...``, exit 2) instead of the usage block."""

    def error(self, message: str):
        self.exit(2, f"{self.prog}: error: {message} (see {self.prog} --help)\n")


def add_command(sub, name: str, help_: str, example: str):
    """A subcommand's parser, its help and example shown by ``--help``."""
    return sub.add_parser(name, help=help_, description=help_, epilog=f"example:\n  {example}",
                          formatter_class=argparse.RawDescriptionHelpFormatter)


def skeletons_help() -> str:
    from rsmt.data import registry

    return f"skeleton description ({', '.join(registry.skeleton_names())}); default: guessed"
