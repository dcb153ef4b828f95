"""``rsmt train MODEL``: the phase model, the manifold, the sampler, the style classifier and the style judge; under
``torchrun`` for several processes. The options that set a config field are derived from the trainers' config
dataclasses (:func:`rsmt.training.config.option`: each declared once, with its help and its check); the rest (data,
run folder, resume, the network) are declared here."""

from __future__ import annotations

import json
import math
import sys

from rsmt.commands.common import add_command
from rsmt.errors import RsmtError
from rsmt.training.config import RolloutTrainConfig, TrainConfig, check_option, flag, options

EXAMPLES = {
    "manifold": "torchrun --standalone --nproc_per_node 2 -m rsmt train manifold --config small "
                "--data cache/bandai --out runs/manifold [--resume] [--max-steps N]",
    "phase": "torchrun --standalone --nproc_per_node 2 -m rsmt train phase --data cache/bandai --out runs/phase "
             "[--resume] [--max-steps N]",
    "sampler": "torchrun --standalone --nproc_per_node 2 -m rsmt train sampler --config small "
               "--manifold runs/manifold --data cache/bandai --out runs/sampler [--resume] [--max-steps N]",
    "classifier": "rsmt train classifier --data cache/bandai --out runs/style-classifier --steps 1000 "
                  "[--resume] [--max-steps N]",
    "judge": "rsmt train judge --data cache/bandai --out runs/style-judge --steps 2000 --seed 1 "
             "--sessions active,elderly,exhausted feminine,youthful masculine,normal [--resume]",
}
TYPES = {"int": int, "float": float, "str": str}


def add_options(parser, fields) -> None:
    """``--field-name`` for each config field (:func:`rsmt.training.config.options`); unset: None (the config's
    default, or a resumed run's own value)."""
    for f in fields:
        meta, kind = f.metadata, str(f.type)
        shown = "" if isinstance(f.default, bool) or f.default == "" or "default" in meta["help"] else \
            f" (default {f.default:g})" if isinstance(f.default, float) else f" (default {f.default})"
        if kind == "bool":
            parser.add_argument(flag(f.name), action="store_true", default=None, help=meta["help"] + shown)
        else:
            parser.add_argument(flag(f.name), type=TYPES[kind], default=None, metavar=meta["metavar"],
                                help=meta["help"] + shown)


def given(args, fields) -> dict:
    """The config fields given on the command line, each checked (a one-line error naming the option)."""
    out = {}
    for f in fields:
        v = getattr(args, f.name, None)
        if v is not None:
            check_option(f.name, f.metadata["check"], v)
            out[f.name] = v
    return out


def register(sub) -> None:
    from rsmt.training.classifier import ClassifierTrainConfig, JudgeTrainConfig
    from rsmt.training.manifold import ManifoldTrainConfig
    from rsmt.training.sampler import SamplerTrainConfig

    train = add_command(sub, "train", "Train a model (phase, manifold, sampler, classifier, judge); runs under "
                                      "torchrun for several processes.", "rsmt train manifold --config small --data cache/bandai --out runs/manifold")
    train_sub = train.add_subparsers(dest="model", metavar="MODEL", required=True, parser_class=type(train))

    def add_train(name, help_, fields, func, rollout: bool = True):
        t = add_command(train_sub, name, help_, EXAMPLES[name])
        t.add_argument("--data", required=True, help="cache folder from `rsmt prepare` (with phase labels)")
        t.add_argument("--out", required=True, help="run folder (checkpoints, config.json, loss.jsonl)")
        t.add_argument("--resume", action="store_true", help="continue the run in --out from its checkpoint")
        t.add_argument("--max-steps", type=int, default=None, help="stop after this many updates in total")
        t.add_argument("--device", default=None, help="cpu or cuda (default: cuda when available)")
        add_options(t, fields)
        t.set_defaults(func=func, fields=fields)
        return t

    t = add_train("manifold", "Train the phase-gated mixture-of-experts motion manifold (docs/design.md §3).",
                  options(ManifoldTrainConfig), cmd_train_manifold)
    t.add_argument("--config", default="small", choices=["small", "paper"], help="network size")
    t.add_argument("--no-phase", action="store_true", help='the "w/o phase" ablation: gating sees no phase')
    t.add_argument("--init", default=None, metavar="RUN",
                   help="start from this trained manifold's weights (same network; fresh optimizer and schedule), "
                        "to continue its training; samplers trained on it can follow with their own --init")

    base = {f.name for f in options(RolloutTrainConfig)} | {"style_clips"}
    sampler = options(SamplerTrainConfig)
    t = add_train("sampler", "Train the style motion sampler on a frozen manifold (docs/design.md §4).",
                  [f for f in sampler if f.name in base], cmd_train_sampler)
    t.add_argument("--config", default="small", choices=["small", "paper"], help="network size")
    t.add_argument("--manifold", required=True, help="trained manifold run folder")
    t.add_argument("--no-attention", action="store_true", help='the "w/o ATN" ablation: FiLM only')
    t.add_argument("--core", default="lstm", help='the recurrent core: "lstm" (the paper\'s) or "gru"')
    c = t.add_argument_group("controls", "training signals that make the style clip and a moved target act "
                             "(docs/design.md §4.6); all off by default")
    controls = [f for f in sampler if f.name not in base]
    add_options(c, controls)
    t.set_defaults(fields=sampler)
    c.add_argument("--move-range", type=float, nargs=2, default=None, metavar=("LO", "HI"),
                   help="the range of d of the moved targets (default -1 2)")
    c.add_argument("--style-dropout", type=float, default=0.0, metavar="SHARE",
                   help="share of style clips replaced by a learned null style, so that --style-strength can "
                        "strengthen a style at inference")
    t.add_argument("--init", default=None, metavar="RUN",
                   help="start from this trained sampler's weights (same network and manifold; fresh optimizer and "
                        "schedule), e.g. to continue a run with another batch size or learning rate")

    def few(cls):  # train_classifier's own arguments
        return [f for f in options(cls) if f.name in ("steps", "seed", "checkpoint_every")]

    t = add_train("classifier", "Train the style classifier on real clips that scores generated motion "
                                "(docs/design.md §5.5).", few(ClassifierTrainConfig), cmd_train_classifier)
    t.add_argument("--unseen-takes", action="store_true",
                   help="also know the styles of the unseen split, fitted on every other one of their takes (for a "
                        "sampler's style term, --style-model, whose sampler learns those styles)")

    t = add_train("judge", "Train the style judge: a classifier of motion, not posture, with a class for held poses "
                           "and interpolations, that scores the benchmark's style controls (docs/design.md §5.6).",
                  few(JudgeTrainConfig), cmd_train_judge)
    t.add_argument("--sessions", nargs="*", default=None, metavar="STYLE,STYLE",
                   help="capture sessions, each a comma-separated group of styles (recorded for the confusion report)")
    t.add_argument("--unseen-takes", action="store_true",
                   help="also know the styles of the unseen split, fitted on every other one of their takes (the "
                        "benchmark scores its accuracy on the others)")
    t.add_argument("--architecture", choices=("conv", "recurrent"), default="conv",
                   help="the network: dilated convolutions (the style judge) or a GRU (the benchmark's second judge, "
                        "another architecture on the same inputs)")

    add_train("phase", "Train the DeepPhase periodic autoencoder that labels every frame with phases "
                       "(docs/design.md §2).", options(TrainConfig), cmd_train_phase)


def _run(args, train, *positional, **kw) -> int:
    """Run a trainer with --max-steps checked; rank 0 prints its result as one JSON line."""
    if args.max_steps is not None:
        check_option("max_steps", "steps", args.max_steps)
    result = train(*positional, resume=args.resume, max_steps=args.max_steps, device=args.device, **kw)
    if result:
        print(json.dumps(result))
    return 0


def cmd_train_manifold(args) -> int:
    from rsmt.training.manifold import train_manifold

    return _run(args, train_manifold, args.data, args.out, size=args.config, use_phase=not args.no_phase,
                overrides=given(args, args.fields), init=args.init)


def cmd_train_sampler(args) -> int:
    from rsmt.training.sampler import train_sampler

    overrides = given(args, args.fields)
    if args.move_range is not None:
        lo, hi = args.move_range
        if not (math.isfinite(lo) and math.isfinite(hi) and lo < hi):
            raise RsmtError(f"--move-range needs LO < HI, got {lo} {hi}")
        overrides |= {"move_min": lo, "move_max": hi}
    if not 0 <= args.style_dropout < 1:
        raise RsmtError(f"--style-dropout is a share of the style clips, at least 0 and below 1, got "
                        f"{args.style_dropout}")
    return _run(args, train_sampler, args.data, args.manifold, args.out, size=args.config,
                use_attention=not args.no_attention, overrides=overrides, init=args.init,
                style_dropout=args.style_dropout, core=args.core)


def _classifier_args(args) -> dict:
    g = given(args, args.fields)
    return {"steps": g.get("steps"), "seed": g.get("seed", 0), "checkpoint_every": g.get("checkpoint_every"),
            "unseen_takes": args.unseen_takes}


def cmd_train_classifier(args) -> int:
    from rsmt.training.classifier import train_classifier

    return _run(args, train_classifier, args.data, args.out, **_classifier_args(args))


def cmd_train_judge(args) -> int:
    from rsmt.training.classifier import train_classifier

    sessions = [[x for x in g.split(",") if x] for g in args.sessions or []]
    return _run(args, train_classifier, args.data, args.out, judge=True, sessions=sessions,
                architecture=args.architecture, **_classifier_args(args))


def cmd_train_phase(args) -> int:
    from rsmt.training.phase import train_phase

    if args.max_steps is not None:
        check_option("max_steps", "steps", args.max_steps)
    summary = train_phase(args.data, args.out, resume=args.resume, max_steps=args.max_steps,
                          overrides=given(args, args.fields), device=args.device,
                          command="rsmt " + " ".join(sys.argv[1:]))
    if summary:  # rank 0
        val = summary["final_val_loss"]
        print(f"{args.out}: {summary['steps']} steps, loss {summary['final_loss']:.4f}"
              + (f", validation loss {val:.4f}" if val is not None else "")
              + f", {summary['wall_time_s']:.0f} s on {summary['world_size']} process(es)")
    return 0
