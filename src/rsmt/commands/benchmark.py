"""``rsmt benchmark``: the model, its ablations and the baselines on the same held-out windows
(:mod:`rsmt.evaluation.benchmark`)."""

from __future__ import annotations

import json
from pathlib import Path

from rsmt.commands.common import add_command
from rsmt.errors import RsmtError


def register(sub) -> None:
    from rsmt.data import registry

    s = add_command(sub, "benchmark", "Evaluate the model, its ablations and the baselines on the same held-out "
                                      "windows.", "rsmt benchmark --data cache/bandai --json bench.json --report "
                                                  "bench.md")
    s.add_argument("--data", required=True, help="a cache from `rsmt prepare`, or a folder of BVH files of a known layout")
    s.add_argument("--dataset", default=None, choices=registry.names(), help="layout of a BVH folder (guessed)")
    s.add_argument("--checkpoint", default=None, help="RSMT sampler (default: the bundled one)")
    s.add_argument("--no-phase-checkpoint", default=None, help='the "w/o phase" sampler (default: bundled, if any)')
    s.add_argument("--no-atn-checkpoint", default=None, help='the "w/o ATN" sampler (default: bundled, if any)')
    s.add_argument("--lengths", nargs="+", type=int, default=[10, 20, 40], help="transition lengths")
    s.add_argument("--seeds", type=int, default=3, help="samples with target noise for diversity")
    s.add_argument("--json", required=True, help="results as JSON")
    s.add_argument("--report", default=None, help="Markdown tables (and a .png plot and attention figure beside it)")
    s.add_argument("--classifier", default=None,
                   help='style classifier for style accuracy (default: the bundled one; "none" for no style scores)')
    s.add_argument("--judge", default=None,
                   help='style judge for the style-control study, transfer/switch/effect size (default: the bundled '
                        'one; "none" for no study)')
    s.add_argument("--second-judge", default=None,
                   help='a style judge of another architecture that reads the same study\'s motion again (default: '
                        'the bundled recurrent one; "none" for no second reading)')
    s.add_argument("--no-conditions", action="store_true", help="skip the duration/location study (Table 3)")
    s.add_argument("--attention-style", default=None, help="style of the attention figure (default: the first)")
    s.set_defaults(func=cmd_benchmark)


def _skeleton(folder) -> list | None:
    """A run's joint names (config.json), to skip ablations of another skeleton."""
    try:
        return json.loads((Path(folder) / "config.json").read_text())["skeleton"]["names"]
    except (OSError, ValueError, KeyError, TypeError):
        return None


def cmd_benchmark(args) -> int:
    from rsmt.assets import bundled
    from rsmt.evaluation.benchmark import run_benchmark

    if any(L < 1 or L > 45 for L in args.lengths):
        raise RsmtError(f"--lengths must be between 1 and 45 frames (65-frame windows), got {args.lengths}")
    if args.seeds < 1:
        raise RsmtError(f"--seeds must be at least 1, got {args.seeds}")
    checkpoints = {"rsmt": args.checkpoint}
    own = _skeleton(args.checkpoint or bundled("sampler"))
    for name, given, ablation in [("rsmt_no_phase", args.no_phase_checkpoint, "no-phase"),
                                  ("rsmt_no_atn", args.no_atn_checkpoint, "no-atn")]:
        folder = bundled(f"sampler-{ablation}")
        if given or ((folder / "model.safetensors").exists() and _skeleton(folder) == own):
            checkpoints[name] = given or str(folder)
    print(run_benchmark(args.data, checkpoints, args.json, args.report, tuple(args.lengths), args.seeds,
                        args.dataset, classifier=args.classifier, judge=args.judge, conditions=not args.no_conditions,
                        attention_style=args.attention_style, second_judge=args.second_judge))
    return 0
