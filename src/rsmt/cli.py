"""The ``rsmt`` command: thin subcommands over the library. User mistakes exit 2 with a one-line message.

Each subcommand is a ``cmd_*`` function taking the parsed arguments; heavy imports happen inside them so that
``rsmt --help`` and ``rsmt info`` start quickly.
"""

from __future__ import annotations

import argparse
import json
import math
import sys

from rsmt.errors import RsmtError

STRENGTH = ("how much of the style clip's style: 1 as trained, 0 none, above 1 more (default: the checkpoint's "
            "recorded default, else 1; needs a sampler trained with --style-dropout)")

EXAMPLES = {
    "info": "rsmt info tests/data/bandai/dataset-2_walk_normal_001.bvh --json",
    "render": "rsmt render clip.bvh --out clip.gif --frames 0:90 [--mirror-beside]",
    "judge": "rsmt judge out.bvh --frames 10: [--json]",
    "prepare": "rsmt prepare --dataset bandai --root ~/.cache/rsmt-data/bandai-namco-ds2-locomotion --out cache/bandai",
    "train": "rsmt train manifold --config small --data cache/bandai --out runs/manifold",
    "train manifold": "torchrun --standalone --nproc_per_node 2 -m rsmt train manifold --config small "
                      "--data cache/bandai --out runs/manifold [--resume] [--max-steps N]",
    "train phase": "torchrun --standalone --nproc_per_node 2 -m rsmt train phase --data cache/bandai --out runs/phase "
                   "[--resume] [--max-steps N]",
    "train sampler": "torchrun --standalone --nproc_per_node 2 -m rsmt train sampler --config small "
                     "--manifold runs/manifold --data cache/bandai --out runs/sampler [--resume] [--max-steps N]",
    "train classifier": "rsmt train classifier --data cache/bandai --out runs/style-classifier --steps 1000 "
                        "[--resume] [--max-steps N]",
    "train judge": "rsmt train judge --data cache/bandai --out runs/style-judge --steps 2000 --seed 1 "
                   "--sessions active,elderly,exhausted feminine,youthful masculine,normal [--resume]",
    "transition": "rsmt transition --context walk.bvh:60 --target walk.bvh:90 --frames 30 --style elderly.bvh "
                  "--out out.bvh --preview out.gif",
    "demo": "rsmt demo --out demo-output",
    "benchmark": "rsmt benchmark --data cache/bandai --json bench.json --report bench.md",
    "sequence": "rsmt sequence --plan plan.json --out long.bvh --preview long.gif",
    "export-onnx": "rsmt export-onnx --out rsmt.onnx [--int8]",
    "studio": "rsmt studio [--port 8000] [--clips my-clips/] [--checkpoint runs/sampler] [--no-browser] [--no-token]",
    "label-phase": "rsmt label-phase --data cache/bandai [--phase runs/phase]",
    "phase": "rsmt phase tests/data/bandai/dataset-2_walk_normal_001.bvh --plot walk_phase.png --json walk_phase.json",
    "retarget": "rsmt retarget tests/data/cmu/01_01.bvh --to tests/data/bandai/dataset-2_walk_normal_001.bvh "
                "--out cmu_on_bandai.bvh [--map map.json] [--fps 30]",
}


class _Parser(argparse.ArgumentParser):
    """argparse with one-line errors (``rsmt: error: ...``, exit 2) instead of the usage block."""

    def error(self, message: str):
        self.exit(2, f"{self.prog}: error: {message} (see {self.prog} --help)\n")


def _parser() -> argparse.ArgumentParser:
    from rsmt import __version__
    from rsmt.data import registry
    from rsmt.data.constants import CONTEXT_FRAMES

    datasets = registry.names()  # the registered dataset sources
    skeletons = f"skeleton description ({', '.join(registry.skeleton_names())}); default: guessed"
    contents = "; ".join(f"{s.name}{' default' if i == 0 else ''}: {s.default_contents}"
                         for i, s in enumerate(registry.sources()))

    p = _Parser(prog="rsmt", description="Real-time stylized motion transitions (RSMT).")
    p.add_argument("--version", action="version", version=f"rsmt {__version__}")
    sub = p.add_subparsers(dest="command", metavar="COMMAND", required=True, parser_class=_Parser)

    def add(name, help_):
        return sub.add_parser(name, help=help_, description=help_, epilog=f"example:\n  {EXAMPLES[name]}",
                              formatter_class=argparse.RawDescriptionHelpFormatter)

    s = add("demo", "Stylized transitions between one context and target in several styles, from bundled samples.")
    s.add_argument("--out", default="demo-output", help="folder for the BVH files and previews")
    s.add_argument("--checkpoint", default=None, help="sampler run folder (default: the bundled model)")
    s.add_argument("--no-preview", action="store_true", help="write the BVH files only")
    s.add_argument("--context", default=None, metavar="CLIP.bvh:FRAME",
                   help="your own clip (any humanoid skeleton) as context, its frame FRAME+40 as target")
    s.set_defaults(func=cmd_demo)

    s = add("info", "Print a BVH clip's joints, frame rate, length and root height range.")
    s.add_argument("clip", help="BVH file")
    s.add_argument("--json", action="store_true", help="print JSON instead of text")
    s.set_defaults(func=cmd_info)

    s = add("judge", "What style the bundled style judges call a BVH clip's motion (any humanoid skeleton), e.g. the "
                     "generated frames of a transition.")
    s.add_argument("clip", help="BVH file")
    s.add_argument("--frames", default=None, metavar="A:B",
                   help="the frames to judge (end exclusive; e.g. 10: for a file of `rsmt transition`, whose first 10 "
                        "frames are the context); default all")
    s.add_argument("--map", default=None, metavar="MAP.json",
                   help="joint roles by hand for a skeleton the automatic mapping gets wrong (docs/retarget.md)")
    s.add_argument("--json", action="store_true", help="print JSON instead of text")
    s.set_defaults(func=cmd_judge)

    s = add("render", "Render a BVH clip as an animated skeleton (GIF or MP4).")
    s.add_argument("clip", help="BVH file")
    s.add_argument("--out", required=True, help="output .gif or .mp4")
    s.add_argument("--frames", default=None, help="frame range A:B (Python slice, end exclusive)")
    s.add_argument("--dataset", default=None, help=skeletons)
    s.add_argument("--mirror-beside", action="store_true", help="render the mirrored clip next to the original")
    s.set_defaults(func=cmd_render)

    s = add("prepare", "Build a training cache (30 fps, augmentation, features, statistics) from a dataset folder.")
    s.add_argument("--dataset", required=True, choices=datasets)
    s.add_argument("--root", required=True, help="dataset folder (an unpacked archive)")
    s.add_argument("--out", required=True, help="cache folder to write")
    s.add_argument("--content", nargs="*", default=None,
                   help=f"contents to keep ({contents})")
    s.add_argument("--no-augment", action="store_true", help="skip the mirrored and time-rescaled copies")
    s.add_argument("--force", action="store_true", help="rebuild even if the cache is up to date")
    s.add_argument("--seed", type=int, default=0)
    s.set_defaults(func=cmd_prepare)

    train = add("train", "Train a model (phase, manifold, sampler, classifier, judge); runs under torchrun for several "
                "processes.")
    train_sub = train.add_subparsers(dest="model", metavar="MODEL", required=True, parser_class=_Parser)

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
        if name != "phase":
            t.add_argument("--checkpoint-every", type=int, default=None, help="updates between checkpoints")
        if name in ("manifold", "sampler"):
            t.add_argument("--batch-size", type=int, default=None, help="windows per process and update (default 32)")
            t.add_argument("--lr", type=float, default=None, help="peak learning rate (default 1e-3)")
            t.add_argument("--decay-start", type=float, default=None, metavar="FRACTION",
                           help="share of the planned steps at the peak rate before the linear decay (default 0.5)")
            t.add_argument("--bf16", action="store_true", default=None,
                           help="bf16 autocast where the device has bf16 matrix units (AMX, AVX-512 BF16, CUDA)")
            t.add_argument("--ema", type=float, default=None, metavar="DECAY",
                           help="average the weights: an exponential moving average with this decay per update (e.g. "
                                "0.995); validation and the model file use it (default 0: off)")
        return t

    t = add_train("manifold", "Train the phase-gated mixture-of-experts motion manifold (docs/design.md §3).")
    t.add_argument("--config", default="small", choices=["small", "paper"], help="network size")
    t.add_argument("--no-phase", action="store_true", help='the "w/o phase" ablation: gating sees no phase')
    t.add_argument("--init", default=None, metavar="RUN",
                   help="start from this trained manifold's weights (same network; fresh optimizer and schedule), "
                        "to continue its training; samplers trained on it can follow with their own --init")
    t.set_defaults(func=cmd_train_manifold)

    t = add_train("sampler", "Train the style motion sampler on a frozen manifold (docs/design.md §4).")
    t.add_argument("--config", default="small", choices=["small", "paper"], help="network size")
    t.add_argument("--manifold", required=True, help="trained manifold run folder")
    t.add_argument("--no-attention", action="store_true", help='the "w/o ATN" ablation: FiLM only')
    t.add_argument("--style-clips", type=int, default=None,
                   help="distinct style clips per batch, each shared by batch-size / N windows of the batch's style "
                        "(default 0: one per window; fewer is faster, see benchmarks/train_speed.py)")
    c = t.add_argument_group("controls", "training signals that make the style clip and a moved target act "
                             "(docs/design.md §4.6); all off by default")
    c.add_argument("--style-swap", type=float, default=None, metavar="SHARE",
                   help="share of each batch's style clips replaced by a clip of another style (scored by target, "
                        "contact and the style term)")
    c.add_argument("--switch-fraction", type=float, default=None, metavar="SHARE",
                   help="share of the swapped windows that switch into the clip's style: frames after the context "
                        "from a phase-matched window of that style, cross-faded in")
    c.add_argument("--move-fraction", type=float, default=None, metavar="SHARE",
                   help="share of the other windows whose target's offset from the context is scaled by d in [-1, 2] "
                        "(d = 1: unmoved)")
    c.add_argument("--turn-fraction", type=float, default=None, metavar="SHARE",
                   help="share of the moved windows also turned: the frames after the context turned about the "
                        "last context root by up to --turn-max degrees (the target lies and faces further round)")
    c.add_argument("--turn-max", type=float, default=None, metavar="DEG",
                   help="the largest turn of a turned window, degrees (default 180)")
    c.add_argument("--warp-fraction", type=float, default=None, metavar="SHARE",
                   help="share of the other windows replayed faster or slower (speed 0.5 to 2), for durations")
    c.add_argument("--move-range", type=float, nargs=2, default=None, metavar=("LO", "HI"),
                   help="the range of d of the moved targets (default -1 2)")
    c.add_argument("--warp-top", type=float, default=None, metavar="SHARE",
                   help="share of the sped-up rows at the top speed: all the crop's captured frames (40 after the "
                        "context) in the L generated ones, as the benchmark's dt = L/40 asks")
    c.add_argument("--warp-ease", action="store_true", default=None,
                   help="eased time warps: from the context's speed up and back down to the target's captured "
                        "speed (the target keeps its velocity, as at inference), instead of one speed throughout")
    c.add_argument("--pace-switch", type=float, default=None, metavar="SHARE",
                   help="share of the other windows switched, after the context, into a window of their style that "
                        "walks about twice as fast (cross-faded truth): a faster gait for shorter durations")
    c.add_argument("--short-fraction", type=float, default=None, metavar="SHARE",
                   help="share of the updates at the shortest length (20 frames), the only one where the top speed "
                        "is 2, as the benchmark's dt = 0.5 asks")
    c.add_argument("--move-target-weight", type=float, default=None,
                   help="the target-frame loss of a moved window, times this (default 1)")
    c.add_argument("--style-weight", type=float, default=None, help="weight of the style term")
    c.add_argument("--skate-weight", type=float, default=None,
                   help="weight of the foot-skate term (generated feet's speed where their own height says contact)")
    c.add_argument("--skate-lift", type=float, default=None, metavar="W",
                   help="the skate term also lifts a foot that moves near the floor (a gradient to its height, times "
                        "W), so that it steps rather than slides")
    c.add_argument("--ground-weight", type=float, default=None,
                   help="weight of the ground term (the lowest generated foot's distance from its contact height)")
    c.add_argument("--skate-lift-band", action="store_true", default=None,
                   help="lift only a foot in the band above its contact height, not one at or under it")
    c.add_argument("--style-dropout", type=float, default=0.0, metavar="SHARE",
                   help="share of style clips replaced by a learned null style, so that --style-strength can "
                        "strengthen a style at inference")
    c.add_argument("--unseen-takes", type=float, default=None, metavar="SHARE",
                   help="also train on every other take of the unseen split's styles (recorded as fitted_takes; the "
                        "benchmark leaves their windows out), drawing this share of the batches from them")
    c.add_argument("--style-model", default=None, metavar="RUN",
                   help="the frozen style classifier of the style term (default: the bundled one; never the judge)")
    t.add_argument("--init", default=None, metavar="RUN",
                   help="start from this trained sampler's weights (same network and manifold; fresh optimizer and "
                        "schedule), e.g. to continue a run with another batch size or learning rate")
    t.set_defaults(func=cmd_train_sampler)

    t = add_train("classifier", "Train the style classifier on real clips that scores generated motion "
                                "(docs/design.md §5.5).")
    t.add_argument("--unseen-takes", action="store_true",
                   help="also know the styles of the unseen split, fitted on every other one of their takes (for a "
                        "sampler's style term, --style-model, whose sampler learns those styles)")
    t.set_defaults(func=cmd_train_classifier)

    t = add_train("judge", "Train the style judge: a classifier of motion, not posture, with a class for held poses "
                           "and interpolations, that scores the benchmark's style controls (docs/design.md §5.6).")
    t.add_argument("--sessions", nargs="*", default=None, metavar="STYLE,STYLE",
                   help="capture sessions, each a comma-separated group of styles (recorded for the confusion report)")
    t.add_argument("--unseen-takes", action="store_true",
                   help="also know the styles of the unseen split, fitted on every other one of their takes (the "
                        "benchmark scores its accuracy on the others)")
    t.add_argument("--architecture", choices=("conv", "recurrent"), default="conv",
                   help="the network: dilated convolutions (the style judge) or a GRU (the benchmark's second judge, "
                        "another architecture on the same inputs)")
    t.set_defaults(func=cmd_train_judge)

    s = add("transition", "Generate a stylized transition from a context frame to a target frame; writes a BVH.")
    s.add_argument("--checkpoint", default=None, help="sampler run folder (default: the bundled model)")
    s.add_argument("--context", required=True, metavar="CLIP.bvh:FRAME",
                   help=f"the {CONTEXT_FRAMES} frames ending at FRAME")
    s.add_argument("--target", required=True, metavar="CLIP.bvh:FRAME", help="the pose to reach")
    s.add_argument("--frames", required=True, type=int, help="frames to generate (the last one is the target)")
    s.add_argument("--style", required=True, help="style clip (BVH, at least 4 s)")
    s.add_argument("--out", required=True, help="output BVH: the context frames, then the generated frames")
    s.add_argument("--preview", default=None, help="also write an animated preview (.gif or .mp4)")
    s.add_argument("--offset", nargs=2, type=float, default=None, metavar=("X", "Z"),
                   help="move the target's root by X, Z cm")
    s.add_argument("--attention", default=None, help="also plot the attention map (.png)")
    s.add_argument("--style-strength", type=float, default=None, metavar="W", help=STRENGTH)
    s.add_argument("--seed", type=int, default=0)
    s.add_argument("--map", default=None, metavar="MAP.json",
                   help="joint roles of clips of another skeleton, by hand (see rsmt retarget --help)")
    s.set_defaults(func=cmd_transition)

    s = add("sequence", "Chain transitions through key targets with per-segment durations and styles.")
    s.add_argument("--style-strength", type=float, default=None, metavar="W", help=STRENGTH)
    s.add_argument("--plan", required=True, help='JSON: {"context": "CLIP.bvh:FRAME", "segments": [{"target": '
                   '"CLIP.bvh:FRAME", "frames": N, "style": "STYLE.bvh", "offset": [X, Z]}, ...]}')
    s.add_argument("--checkpoint", default=None, help="sampler run folder (default: the bundled model)")
    s.add_argument("--out", required=True, help="output BVH")
    s.add_argument("--preview", default=None, help="also write an animated preview (.gif or .mp4)")
    s.add_argument("--map", default=None, metavar="MAP.json",
                   help="joint roles of clips of another skeleton, by hand (see rsmt retarget --help)")
    s.set_defaults(func=cmd_sequence)

    s = add("export-onnx", "Export the sampler's per-frame step (world pose included) and once-per-transition "
                           "encoding as ONNX graphs.")
    s.add_argument("--checkpoint", default=None, help="sampler run folder (default: the bundled model)")
    s.add_argument("--out", required=True, help="step graph path (.onnx); .prepare.onnx and .json are written beside")
    s.add_argument("--int8", action="store_true",
                   help="also write OUT.int8.onnx: the per-frame step in int8 (faster; ~0.1 cm mean joint error)")
    s.set_defaults(func=cmd_export_onnx)

    s = add("studio", "The transition editor in the browser: a local web page running the exported per-frame step.")
    s.add_argument("--port", type=int, default=0, help="port on 127.0.0.1 (default 0: a free one; the URL is printed)")
    s.add_argument("--clips", default=None, help="a folder of BVH clips to list beside the bundled samples")
    s.add_argument("--checkpoint", default=None, help="sampler run folder (default: the bundled model)")
    s.add_argument("--no-browser", action="store_true", help="print the URL only, open no browser")
    s.add_argument("--no-token", action="store_true",
                   help="serve the API without the per-launch token of the printed URL (for scripts; any local "
                        "program may then call it)")
    s.set_defaults(func=cmd_studio)

    s = add("benchmark", "Evaluate the model, its ablations and the baselines on the same held-out windows.")
    s.add_argument("--data", required=True, help="a cache from `rsmt prepare`, or a folder of BVH files of a known layout")
    s.add_argument("--dataset", default=None, choices=datasets, help="layout of a BVH folder (guessed)")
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

    t = add_train("phase", "Train the DeepPhase periodic autoencoder that labels every frame with phases "
                           "(docs/design.md §2).")
    t.add_argument("--batch-size", type=int, default=None, help="windows per process and update (default 32)")
    t.add_argument("--lr", type=float, default=None, help="peak learning rate (default 1e-3)")
    t.add_argument("--checkpoint-every", type=int, default=None, help="updates between checkpoints (default 500)")
    t.set_defaults(func=cmd_train_phase, seed=None)  # None: a resumed run keeps its own seed

    s = add("label-phase", "Label every frame of a cache with phase vectors, amplitudes and frequencies (phase.npz).")
    s.add_argument("--data", required=True, help="cache folder (from `rsmt prepare`)")
    s.add_argument("--phase", default=None, help="phase run or model folder (default: the bundled model)")
    s.add_argument("--device", default="cpu", help="cpu or cuda")
    s.set_defaults(func=cmd_label_phase)

    s = add("phase", "Per-channel phase, amplitude and frequency of a BVH clip over time (the DeepPhase figure).")
    s.add_argument("clip", help="BVH file")
    s.add_argument("--phase", default=None, help="phase run or model folder (default: the bundled model)")
    s.add_argument("--plot", default=None, help="write the figure (PNG, PDF or SVG)")
    s.add_argument("--json", default=None, help="write per-frame phase, amplitude and frequency (Hz) as JSON")
    s.add_argument("--dataset", default=None, help=skeletons)
    s.set_defaults(func=cmd_phase)

    s = add("retarget", "Retarget a clip onto another humanoid skeleton (the hierarchy and channel layout of a template "
                        "BVH); see docs/retarget.md.")
    s.add_argument("clip", help="source BVH file")
    s.add_argument("--to", required=True, metavar="TEMPLATE.bvh", help="a BVH file of the destination skeleton")
    s.add_argument("--out", required=True, help="output BVH")
    s.add_argument("--map", default=None, metavar="MAP.json",
                   help='joint roles by hand: {"source": {"left_knee": "LKnee", ...}, "target": {...}}')
    s.add_argument("--fps", type=float, default=None, help="output frame rate (default: the template's)")
    s.add_argument("--no-feet", action="store_true", help="do not pin the feet on the source's contact frames")
    s.set_defaults(func=cmd_retarget)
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


def cmd_demo(args) -> int:
    from rsmt.commands.demo import run_demo

    print(run_demo(args.out, args.checkpoint, preview=not args.no_preview, context=args.context))
    return 0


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


def _positive(name: str, value: int | None) -> None:
    if value is not None and value <= 0:
        raise RsmtError(f"{name} must be a positive number of steps, got {value}")


def _share(flag: str, v: float) -> float:
    if not 0 <= v < 1:
        raise RsmtError(f"{flag} is a share of the style clips, at least 0 and below 1, got {v}")
    return v


def _train_overrides(args) -> dict:
    """The training-config fields given on the command line (the rest keep their defaults)."""
    keys = ("steps", "batch_size", "lr", "seed", "checkpoint_every", "style_clips", "bf16", "style_swap",
            "switch_fraction", "move_fraction", "warp_fraction", "style_weight",
            "style_model", "move_target_weight", "decay_start", "skate_weight", "warp_top", "ema",
            "short_fraction", "warp_ease", "pace_switch", "unseen_takes", "turn_fraction", "turn_max", "skate_lift",
            "skate_lift_band", "ground_weight")
    for k, least in (("batch_size", 1), ("style_clips", 0), ("lr", 1e-12), ("style_swap", 0), ("move_fraction", 0),
                     ("warp_fraction", 0), ("switch_fraction", 0), ("style_weight", 0),
                     ("move_target_weight", 0), ("decay_start", 0), ("skate_weight", 0), ("warp_top", 0), ("ema", 0),
                     ("short_fraction", 0), ("pace_switch", 0), ("unseen_takes", 0), ("turn_fraction", 0),
                     ("turn_max", 0), ("skate_lift", 0), ("ground_weight", 0)):
        v = getattr(args, k, None)
        if v is not None and not v >= least:
            raise RsmtError(f"--{k.replace('_', '-')} must be {'positive' if least else 'non-negative'}, got {v}")
    for k in ("style_swap", "move_fraction", "warp_fraction", "switch_fraction", "decay_start", "warp_top",
              "short_fraction", "unseen_takes", "turn_fraction"):
        v = getattr(args, k, None)
        if v is not None and v > 1:
            raise RsmtError(f"--{k.replace('_', '-')} is a share, between 0 and 1, got {v}")
    if getattr(args, "turn_max", None) is not None and args.turn_max > 180:
        raise RsmtError(f"--turn-max is at most 180 degrees, got {args.turn_max}")
    if getattr(args, "ema", None) is not None and args.ema >= 1:
        raise RsmtError(f"--ema is a decay per update, at least 0 and below 1, got {args.ema}")
    out = {k: getattr(args, k) for k in keys if getattr(args, k, None) is not None}
    if getattr(args, "move_range", None) is not None:
        lo, hi = args.move_range
        if not (math.isfinite(lo) and math.isfinite(hi) and lo < hi):
            raise RsmtError(f"--move-range needs LO < HI, got {lo} {hi}")
        out |= {"move_min": lo, "move_max": hi}
    return out


def _train(args, train, *positional, **kw) -> int:
    """Run a trainer with the common step arguments checked; rank 0 prints its result as one JSON line."""
    for flag in ("max_steps", "steps", "checkpoint_every"):
        _positive("--" + flag.replace("_", "-"), getattr(args, flag, None))
    result = train(*positional, resume=args.resume, max_steps=args.max_steps, device=args.device, **kw)
    if result:
        print(json.dumps(result))
    return 0


def cmd_train_manifold(args) -> int:
    from rsmt.training.manifold import train_manifold

    return _train(args, train_manifold, args.data, args.out, size=args.config, use_phase=not args.no_phase,
                  overrides=_train_overrides(args), init=args.init)


def cmd_train_sampler(args) -> int:
    from rsmt.training.sampler import train_sampler

    return _train(args, train_sampler, args.data, args.manifold, args.out, size=args.config,
                  use_attention=not args.no_attention, overrides=_train_overrides(args), init=args.init,
                  style_dropout=_share("--style-dropout", args.style_dropout))


def cmd_train_classifier(args) -> int:
    from rsmt.training.classifier import train_classifier

    return _train(args, train_classifier, args.data, args.out, steps=args.steps, seed=args.seed,
                  checkpoint_every=args.checkpoint_every, unseen_takes=args.unseen_takes)


def cmd_train_judge(args) -> int:
    from rsmt.training.classifier import train_classifier

    sessions = [[x for x in g.split(",") if x] for g in args.sessions or []]
    return _train(args, train_classifier, args.data, args.out, steps=args.steps, seed=args.seed,
                  checkpoint_every=args.checkpoint_every, judge=True, sessions=sessions,
                  unseen_takes=args.unseen_takes, architecture=args.architecture)


def cmd_transition(args) -> int:
    from rsmt.commands.transition import run_transition

    print(run_transition(args))
    return 0


def cmd_sequence(args) -> int:
    from rsmt.commands.transition import run_sequence

    print(run_sequence(args))
    return 0


def cmd_export_onnx(args) -> int:
    from rsmt.export.onnx import export_checkpoint

    print(export_checkpoint(args.checkpoint, args.out, int8=args.int8))
    return 0


def cmd_studio(args) -> int:
    from rsmt.studio.server import run

    return run(args)


def cmd_benchmark(args) -> int:
    from pathlib import Path

    from rsmt.assets import bundled
    from rsmt.evaluation.benchmark import run_benchmark

    if any(L < 1 or L > 45 for L in args.lengths):
        raise RsmtError(f"--lengths must be between 1 and 45 frames (65-frame windows), got {args.lengths}")
    if args.seeds < 1:
        raise RsmtError(f"--seeds must be at least 1, got {args.seeds}")
    checkpoints = {"rsmt": args.checkpoint}

    def skeleton(folder) -> list | None:  # a run's joint names (config.json), to skip ablations of another skeleton
        try:
            return json.loads((Path(folder) / "config.json").read_text())["skeleton"]["names"]
        except (OSError, ValueError, KeyError, TypeError):
            return None

    own = skeleton(args.checkpoint or bundled("sampler"))
    for name, given, ablation in [("rsmt_no_phase", args.no_phase_checkpoint, "no-phase"),
                                  ("rsmt_no_atn", args.no_atn_checkpoint, "no-atn")]:
        folder = bundled(f"sampler-{ablation}")
        if given or ((folder / "model.safetensors").exists() and skeleton(folder) == own):
            checkpoints[name] = given or str(folder)
    print(run_benchmark(args.data, checkpoints, args.json, args.report, tuple(args.lengths), args.seeds,
                        args.dataset, classifier=args.classifier, judge=args.judge, conditions=not args.no_conditions,
                        attention_style=args.attention_style, second_judge=args.second_judge))
    return 0


def cmd_prepare(args) -> int:
    from rsmt.data.prepare import prepare

    summary = prepare(args.dataset, args.root, args.out, contents=args.content, augment=not args.no_augment,
                      force=args.force, seed=args.seed)
    print(summary)
    return 0


def cmd_train_phase(args) -> int:
    from rsmt.training.phase import train_phase

    _positive("--max-steps", args.max_steps)
    _positive("--steps", args.steps)
    keys = ("steps", "batch_size", "lr", "seed", "checkpoint_every")
    overrides = {k: getattr(args, k) for k in keys if getattr(args, k) is not None}
    summary = train_phase(args.data, args.out, resume=args.resume, max_steps=args.max_steps, overrides=overrides,
                          device=args.device, command="rsmt " + " ".join(sys.argv[1:]))
    if summary:  # rank 0
        val = summary["final_val_loss"]
        print(f"{args.out}: {summary['steps']} steps, loss {summary['final_loss']:.4f}"
              + (f", validation loss {val:.4f}" if val is not None else "")
              + f", {summary['wall_time_s']:.0f} s on {summary['world_size']} process(es)")
    return 0


def cmd_label_phase(args) -> int:
    from rsmt.data.cache import load_cache
    from rsmt.models.phase import load_phase_model
    from rsmt.phase.label import label_cache

    cache = load_cache(args.data)
    model, config, digest = load_phase_model(args.phase, device=args.device)
    from pathlib import Path

    source = str(Path(args.phase).resolve()) if args.phase else "bundled"  # a sampler trained on it uses it too
    rec = label_cache(cache, model, config, digest, source)
    print(f"{args.data}: labelled {rec['labelled_frames']} of {rec['frames']} frames with {rec['channels']} "
          f"phase channels (phase.npz)")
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


def cmd_retarget(args) -> int:
    from rsmt.motion.retarget import run_retarget

    print(run_retarget(args))
    return 0
