"""``rsmt benchmark``: every method on the same held-out windows, the same metrics (docs/design.md §5), written as
the results JSON, a Markdown report and its figures.

The parts, one module each: the windows (:mod:`rsmt.evaluation.windows`), the methods (:mod:`~rsmt.evaluation.baselines`:
the RSMT model and its ablations ``rsmt``, ``rsmt_no_phase``, ``rsmt_no_atn``; the baselines ``interpolation`` and
``zero_velocity``), the scoring (:mod:`~rsmt.evaluation.scoring`), the style controls
(:mod:`~rsmt.evaluation.style_controls`) and the report (:mod:`~rsmt.evaluation.report`); this module runs them.
"""

from __future__ import annotations

import tempfile
from pathlib import Path

import torch

from rsmt.data import registry
from rsmt.data.cache import load_cache
from rsmt.errors import DataError, SkeletonError
from rsmt.evaluation.baselines import ModelMethod, interpolation, zero_velocity
from rsmt.evaluation.judge import SECOND_JUDGE
from rsmt.evaluation.report import attention_figure, plot, report
from rsmt.evaluation.scoring import CONDITIONS, evaluate
from rsmt.evaluation.windows import build_windows, trained_takes
from rsmt.io import atomic_write_json, atomic_write_text


def run_benchmark(data: str, checkpoints: dict[str, str | None], json_out: str, report_out: str | None,
                  lengths=(10, 20, 40), seeds: int = 3, dataset: str | None = None, title: str | None = None,
                  classifier: str | None = None, conditions: bool = True, attention_style: str | None = None,
                  judge: str | None = None, second_judge: str | None = None) -> str:
    """Evaluate the sampler checkpoints (name → folder, None = bundled) and the baselines on ``data`` (a cache's
    held-out windows, or every clip of a BVH folder); write the JSON, and with ``report_out`` the Markdown, a plot
    (.png beside it) and the attention figure (-attention.png). ``classifier``: a style-classifier folder, None for
    the bundled one, "none" for no style scores; ``judge``: a style-judge folder for the style-control study, None for
    the bundled one, "none" for none; ``second_judge``: the same for the second judge, which reads the study's motion
    again (default: the bundled recurrent judge, :data:`SECOND_JUDGE`)."""
    from rsmt.inference.transition import Transition
    from rsmt.io import check_output_path

    check_output_path(json_out)
    if report_out:
        check_output_path(report_out)
    engines = {name: Transition(ck) for name, ck in checkpoints.items()}
    first = next(iter(engines.values()), None)
    scorer = None if classifier == "none" else _classifier(classifier, first)
    judge_ = None if judge == "none" else _classifier(judge, first, judge=True)
    second = None if second_judge == "none" or judge_ is None else \
        _classifier(second_judge, first, judge=True, default=SECOND_JUDGE)
    path = Path(data)
    with tempfile.TemporaryDirectory(prefix="rsmt-bench-") as tmp:
        if (path / "meta.json").exists():
            cache, all_clips = load_cache(path), False
        else:  # a folder of BVH files of a known layout: evaluate on all of it
            from rsmt.data.prepare import prepare

            prepare(dataset or _guess_layout(path), path, Path(tmp) / "cache", augment=False)
            cache, all_clips = load_cache(Path(tmp) / "cache"), True
        if first is not None and cache.skeleton.names != first.skeleton.names:
            raise SkeletonError(f"{data}: its skeleton ({cache.skeleton.num_joints} joints) does not match the "
                                f"checkpoint's ({first.config['dataset']}, {first.skeleton.num_joints} joints)")
        torch.manual_seed(0)
        left_out = trained_takes(engines.values())
        w = build_windows(cache, first, all_clips, left_out)
        skeleton, spec = cache.skeleton, cache.spec
    methods = {name: ModelMethod(e) for name, e in engines.items()}
    methods["interpolation"] = interpolation
    methods["zero_velocity"] = zero_velocity
    result = evaluate(methods, w, skeleton, spec, lengths, seeds, classifier=scorer,
                      conditions=CONDITIONS if conditions else None, judge=judge_, second_judge=second)
    result["data"] = str(data)
    result["checkpoints"] = {k: str(v) if v else "bundled" for k, v in checkpoints.items()}
    if left_out:
        result["left_out_takes"] = sorted(left_out)
    if scorer is not None:
        result["style_classifier"] = {"folder": str(classifier or "bundled"), "styles": scorer.styles}
    if judge_ is not None:
        result["style_judge"] = {"folder": str(judge or "bundled"), "styles": judge_.styles,
                                 "sessions": judge_.sessions, "architecture": judge_.architecture}
    if second is not None:
        result["second_judge"] = {"folder": str(second_judge or f"bundled {SECOND_JUDGE}"), "styles": second.styles,
                                  "architecture": second.architecture}
    atomic_write_json(json_out, result)
    text = report(result, title or f"Benchmark on {data}")
    if report_out:
        atomic_write_text(report_out, text)
        plot(result, Path(report_out).with_suffix(".png"))
        if first is not None and first.model.cfg.use_attention:
            style = attention_style or sorted(set(w.style))[0]
            attention_figure(first, w, style, Path(report_out).with_name(Path(report_out).stem + "-attention.png"),
                             max(lengths))
    return text


def _classifier(folder: str | None, engine, judge: bool = False, default: str | None = None):
    """The style classifier (``judge``: the style judge; ``default``: the bundled model of that name where ``folder``
    is None), or None where there is none (not bundled) or it was trained on another skeleton."""
    from rsmt.assets import bundled
    from rsmt.evaluation import judge as J
    from rsmt.evaluation import style as S

    kind, load, what = (J.KIND, J.load_style_judge, "style judge") if judge else \
        (S.KIND, S.load_style_classifier, "style classifier")
    if folder is None and not (bundled(default or kind) / "model.safetensors").exists():
        return None
    c = load(folder if folder is not None or default is None else bundled(default))
    if engine is not None and c.skeleton_names != engine.skeleton.names:
        if folder:
            raise DataError(f"{what} {folder} was trained on another skeleton than the checkpoint's")
        return None
    return c


def _guess_layout(path: Path) -> str:
    """The registered dataset source whose layout the folder has."""
    source = registry.detect(path)
    if source is None:
        kinds = ["a cache"] + [s.described for s in registry.sources()]
        raise DataError(f"{path}: unknown dataset layout (neither {', '.join(kinds[:-1])} nor {kinds[-1]})")
    return source.name
