"""``rsmt prepare`` (a training cache from a dataset folder) and ``rsmt label-phase`` (its phase labels)."""

from __future__ import annotations

from rsmt.commands.common import add_command


def register(sub) -> None:
    from rsmt.data import registry

    contents = "; ".join(f"{s.name}{' default' if i == 0 else ''}: {s.default_contents}"
                         for i, s in enumerate(registry.sources()))
    s = add_command(sub, "prepare", "Build a training cache (30 fps, augmentation, features, statistics) from a "
                                    "dataset folder.",
                    "rsmt prepare --dataset bandai --root ~/.cache/rsmt-data/bandai-namco-ds2-locomotion "
                    "--out cache/bandai")
    s.add_argument("--dataset", required=True, choices=registry.names())
    s.add_argument("--root", required=True, help="dataset folder (an unpacked archive)")
    s.add_argument("--out", required=True, help="cache folder to write")
    s.add_argument("--content", nargs="*", default=None, help=f"contents to keep ({contents})")
    s.add_argument("--no-augment", action="store_true", help="skip the mirrored and time-rescaled copies")
    s.add_argument("--force", action="store_true", help="rebuild even if the cache is up to date")
    s.add_argument("--seed", type=int, default=0)
    s.set_defaults(func=cmd_prepare)


def register_label_phase(sub) -> None:
    s = add_command(sub, "label-phase", "Label every frame of a cache with phase vectors, amplitudes and frequencies "
                                        "(phase.npz).", "rsmt label-phase --data cache/bandai [--phase runs/phase]")
    s.add_argument("--data", required=True, help="cache folder (from `rsmt prepare`)")
    s.add_argument("--phase", default=None, help="phase run or model folder (default: the bundled model)")
    s.add_argument("--device", default="cpu", help="cpu or cuda")
    s.set_defaults(func=cmd_label_phase)


def cmd_prepare(args) -> int:
    from rsmt.data.prepare import prepare

    print(prepare(args.dataset, args.root, args.out, contents=args.content, augment=not args.no_augment,
                  force=args.force, seed=args.seed))
    return 0


def cmd_label_phase(args) -> int:
    from pathlib import Path

    from rsmt.data.cache import load_cache
    from rsmt.models.phase import load_phase_model
    from rsmt.phase.label import label_cache

    cache = load_cache(args.data)
    model, config, digest = load_phase_model(args.phase, device=args.device)
    source = str(Path(args.phase).resolve()) if args.phase else "bundled"  # a sampler trained on it uses it too
    rec = label_cache(cache, model, config, digest, source)
    print(f"{args.data}: labelled {rec['labelled_frames']} of {rec['frames']} frames with {rec['channels']} "
          f"phase channels (phase.npz)")
    return 0
