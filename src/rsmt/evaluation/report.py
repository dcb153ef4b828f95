"""The benchmark's report: its tables as Markdown, its plot and the attention figure, from the results JSON.
"""

from __future__ import annotations

from rsmt.data.constants import CONTEXT_FRAMES as CONTEXT
from rsmt.errors import DataError
from rsmt.evaluation.baselines import ModelMethod
from rsmt.evaluation.scoring import SPREAD_KEYS
from rsmt.evaluation.windows import WINDOW, Windows


def by_style_table(st: dict) -> list[str]:
    """Report lines: S2 and S3 (clip Y), share judged Y, per asked-for style Y, for every method that has them."""
    rows = {n: st["methods"][n] for n in _names(st["methods"]) if "transfer_by_style" in st["methods"][n]}
    if not rows:
        return []
    styles = list(next(iter(rows.values()))["transfer_by_style"])
    out = ["", "Per asked-for style Y: S2 / S3 (clip Y), share judged Y.", "",
           "| method | " + " | ".join(styles) + " |", "|---|" + "---|" * len(styles)]
    for n, r in rows.items():
        t, sw = r["transfer_by_style"], r["switch_by_style"]
        out.append(f"| {n} | " + " | ".join(f"{100 * t[s]:.0f} / {100 * sw[s]:.0f}%" for s in styles) + " |")
    return out


def _controls_report(st: dict, jr: dict | None, judge_info: dict | None) -> list[str]:
    pct = lambda x: "—" if x != x else f"{100 * x:.1f}%"  # noqa: E731
    num = lambda x: "—" if x != x else f"{x:.2f}"  # noqa: E731
    out = ["", f"### Style controls, by the style judge (L = {st['length']}; {st['windows']} windows)", "",
           "The style judge reads motion, not posture (docs/design.md §5): a held pose or an interpolation is judged "
           "`static`. Each window of style X is asked for style Y (the next style in sorted order; "
           f"{st['asked_known']} windows ask for a style the judge knows, {st['own_known']} are of one). "
           "**Transfer (S2)**: context and target of X, style clip of Y. **Switch (S3)**: the frames after the "
           "context, the target among them, from a window of Y, with the style clip of Y, and against it the same "
           "with the window's own clip (X). Cells: share judged Y / share judged X. **Effect size**: mean joint "
           "distance (pose only: root and facing removed) between outputs under the style clips of X and Y, over "
           "that between two noise seeds. *Forced*: S2 with `static` left out of the judge's choice.", "",
           "| method | S2: Y / X | S2 static | S2 forced: Y / X | S3 clip Y: Y / X | S3 clip X: Y / X | S3 gain (Y) | style cm | "
           "noise cm | effect size |", "|---|---|---|---|---|---|---|---|---|---|"]
    for n in _names(st["methods"]):
        r = st["methods"][n]
        t, s3, s3x, e, f = r["transfer"], r["switch"], r["switch_own_clip"], r["effect"], r["transfer_forced"]
        out.append(f"| {n} | {pct(t['asked'])} / {pct(t['own'])} | {pct(t['static'])} | {pct(f['asked'])} / "
                   f"{pct(f['own'])} | {pct(s3['asked'])} / "
                   f"{pct(s3['own'])} | {pct(s3x['asked'])} / {pct(s3x['own'])} | "
                   f"{100 * (s3['asked'] - s3x['asked']):+.1f} | {e['style_cm']:.2f} | {e['noise_cm']:.2f} | "
                   f"{num(e['ratio'])} |")
    out += by_style_table(st)
    real = st["real"]
    out += ["", f"Real motion of the same windows: judged X {pct(real['own']['own'])}; the donor windows' own motion "
            f"judged Y {pct(real['donor']['asked'])}; pose distance between a window's and its donor's real motion "
            f"{real['pose_distance_cm']:.2f} cm."]
    if jr:
        styles = (judge_info or {}).get("styles", [])
        classes = styles + ["static"]
        out += ["", "#### The judge on real held-out windows (ground truth frames of each length)", "",
                "Errors: share of windows judged a style of the same capture session, of another session, or static. "
                "Probability: the judge's mean probability on the other styles of the window's session, and on "
                "the styles of other sessions.", "",
                "| L | windows | accuracy | errors: same session | other session | static | probability: same "
                "session | other sessions |", "|---|---|---|---|---|---|---|---|"]
        for L, r in jr.items():
            out.append(f"| {L} | {r['windows']} | {pct(r['accuracy'])} | {pct(r['errors_within_session'])} | "
                       f"{pct(r['errors_across_sessions'])} | {pct(r['errors_static'])} | "
                       f"{100 * r['mass_within_session']:.2f}% | {100 * r['mass_across_sessions']:.2f}% |")
        if styles:
            L = max(jr, key=int)
            out += ["", f"Confusion at L = {L} (rows: true style, columns: judged; counts):", "",
                    "| true \\ judged | " + " | ".join(classes) + " |", "|---|" + "---|" * len(classes)]
            for s_, row in zip(styles, jr[L]["confusion"]):
                out.append(f"| {s_} | " + " | ".join(str(x) for x in row) + " |")
        sessions = (judge_info or {}).get("sessions")
        if sessions:
            out += ["", "Capture sessions: " + "; ".join("{" + ", ".join(g) + "}" for g in sessions) + "."]
    return out


def _second_report(st: dict, jr: dict | None, info: dict | None) -> list[str]:
    """Report lines: the second judge's reading of the same motions beside the judge's, and its real-window accuracy."""
    pct = lambda x: "—" if x != x else f"{100 * x:.1f}%"  # noqa: E731
    pts = lambda a, b: "—" if a != a or b != b else f"{100 * (a - b):+.1f}"  # noqa: E731
    sec, what = st["second"], (info or {}).get("architecture", "another")
    out = ["", f"#### The same motion by a second judge ({what} network; {sec['asked_known']} windows ask for a style "
           "it knows)", "",
           "Another style judge, of another architecture on the same motion features (`rsmt train judge "
           "--architecture`), reads the very transitions the study above generated. Cells: share judged Y / share "
           "judged X, and the difference from the judge's share judged Y, in points. Where the two agree "
           "within a few points, the verdict does not hang on one network.", "",
           "| method | S2: Y / X | S2 static | Δ S2 Y | S3 clip Y: Y / X | Δ S3 Y | S3 clip X: Y / X |",
           "|---|---|---|---|---|---|---|"]
    for n in _names(sec["methods"]):
        r, f = sec["methods"][n], st["methods"][n]
        t, s3, s3x = r["transfer"], r["switch"], r["switch_own_clip"]
        out.append(f"| {n} | {pct(t['asked'])} / {pct(t['own'])} | {pct(t['static'])} | "
                   f"{pts(t['asked'], f['transfer']['asked'])} | {pct(s3['asked'])} / {pct(s3['own'])} | "
                   f"{pts(s3['asked'], f['switch']['asked'])} | {pct(s3x['asked'])} / {pct(s3x['own'])} |")
    out += by_style_table(sec)
    real = sec["real"]
    out += ["", f"Real motion: the windows judged X {pct(real['own']['own'])}, their donors judged Y "
            f"{pct(real['donor']['asked'])} by the second judge."]
    if jr:
        out += ["", "| L | windows | second judge's accuracy on real held-out windows |", "|---|---|---|"]
        out += [f"| {L} | {r['windows']} | {pct(r['accuracy'])} |" for L, r in jr.items()]
    return out


ORDER = ["rsmt", "rsmt_no_phase", "rsmt_no_atn", "interpolation", "zero_velocity"]


BLOCKS = [("L2P", "l2p"), ("L2Q", "l2q"), ("NPSS (power-weighted)", "npss"),
          ("NPSS (authors' mean of batch values, 32 windows)", "npss_batch_mean"),
          ("Foot skate (cm/frame)", "foot_skate"), ("Foot skate, floor matched (cm/frame)", "foot_skate_matched"),
          ("Lowest foot (cm above its contact height)", "lowest_foot"),
          ("Diversity (RSMT: mean pairwise MSE, cm²)", "diversity"),
          ("APD (mean pairwise distance, cm)", "apd"), ("Last-frame L2P", "last_l2p"),
          ("Style accuracy (classifier; windows of a style it knows)", "style_accuracy"),
          ("Style agreement with ground truth (classifier)", "style_agreement"),
          ("Style accuracy (judge; windows of a style it knows)", "judge_accuracy"),
          ("Judged static (judge)", "judge_static")]


def _names(methods: dict) -> list[str]:
    return [n for n in ORDER if n in methods] + [n for n in methods if n not in ORDER]


def _table(part: dict, lengths: list[str]) -> list[str]:
    """Table 2's layout: one block per metric, a row per method, L in columns."""
    names = _names(part["methods"])
    out = ["| metric | method | " + " | ".join(f"L = {L}" for L in lengths) + " |", "|---|---|" + "---|" * len(lengths)]
    for title, key in BLOCKS:
        if key not in part["methods"][names[0]][lengths[0]]:
            continue
        for n in names:
            out.append(f"| {title} | {n} | " + " | ".join(_fmt(part["methods"][n][L][key], key) for L in lengths) + " |")
        gt = part["ground_truth"]
        if key in gt[lengths[0]]:
            out.append(f"| {title} | ground truth | " + " | ".join(_fmt(gt[L][key], key) for L in lengths) + " |")
    return out


def _ratios(part: dict, lengths: list[str]) -> list[str]:
    m = part["methods"]
    if "interpolation" not in m:
        return []
    out = ["", "Ratio to interpolation (NPSS power-weighted; L2P):", ""]
    for n in _names(m):
        if n != "interpolation":
            r = [m[n][L]["npss"] / max(m["interpolation"][L]["npss"], 1e-12) for L in lengths]
            q = [m[n][L]["l2p"] / max(m["interpolation"][L]["l2p"], 1e-12) for L in lengths]
            out.append(f"- {n}: NPSS " + " / ".join(f"{x:.2f}" for x in r) + "; L2P " + " / ".join(f"{x:.2f}" for x in q))
    return out


def report(result: dict, title: str) -> str:
    """Markdown: Table 2 over all windows (and per split), the spread over noise seeds and Table 3."""
    lengths = [str(L) for L in result["lengths"]]
    out = [f"## {title}", "",
           f"{result['windows']} windows of {WINDOW} frames; {CONTEXT} context frames; L = transition length.", ""]
    if result.get("left_out_takes"):
        n = len(result["left_out_takes"])
        out += [f"Left out, as windows and as style clips: {n} held-out take{'s' * (n != 1)} that a sampler trained "
                "on (`--unseen-takes`).", ""]
    out += _table(result, lengths) + _ratios(result, lengths)
    labels = {"test": "held-out takes of the training styles", "unseen": "styles never seen in training"}
    for k, part in result.get("subsets", {}).items():
        out += ["", f"### {k} windows ({labels.get(k, k)}): {part['windows']}", ""]
        out += _table(part, lengths) + _ratios(part, lengths)
    spread = result.get("seed_spread")
    if spread:
        out += ["", f"### Mean ± std over {spread['seeds']} samples with target noise N(0, 0.5²)", "",
                "| method | L | " + " | ".join(SPREAD_KEYS) + " |", "|---|---|" + "---|" * len(SPREAD_KEYS)]
        for n in _names({k: v for k, v in spread.items() if k != "seeds"}):
            for L in lengths:
                cells = [f"{_fmt(spread[n][L][k]['mean'], k)} ± {_fmt(spread[n][L][k]['std'], k)}" for k in SPREAD_KEYS]
                out.append(f"| {n} | {L} | " + " | ".join(cells) + " |")
    cond = result.get("conditions")
    if cond:
        names = _names(cond)
        keys = list(cond[names[0]])
        out += ["", f"### Duration and location (supplemental Table 3; L = {max(result['lengths'])}, duration ×dt, "
                "target offset ×d; turn: the target's offset and facing turned by that many degrees about the last "
                "context root)", "", "| metric | method | " + " | ".join(keys) + " |", "|---|---|" + "---|" * len(keys)]
        for title_, key in [("Last-frame L2P", "last_l2p"), ("Foot skate (cm/frame)", "foot_skate"),
                            ("Foot skate, floor matched (cm/frame)", "foot_skate_matched"),
                            ("Lowest foot (cm above its contact height)", "lowest_foot"),
                            ("Judged its own style (judge)", "judge_accuracy"),
                            ("Judged static (judge)", "judge_static"),
                            ("Judged its own style (second judge)", "second_judge_accuracy"),
                            ("Judged static (second judge)", "second_judge_static")]:
            for n in names:
                if key in cond[n][keys[0]]:
                    out.append(f"| {title_} | {n} | " + " | ".join(_fmt(cond[n][c][key], key) for c in keys) + " |")
            ref = result.get("conditions_captured", {})
            if any(key in r for r in ref.values()):
                out.append(f"| {title_} | captured, replayed at that pace | " + " | ".join(
                    _fmt(ref[c][key], key) if key in ref.get(c, {}) else "—" for c in keys) + " |")
    st = result.get("style_transfer")
    if st:
        out += ["", f"### Style transfer, by the old style classifier (L = {st['length']}; style clip of another style, "
                f"{st['windows']} windows)", "",
                "Share of transitions the style classifier (which reads posture) calls the asked-for style, and the window's own style:", "",
                "| method | asked-for style | own style |", "|---|---|---|"]
        for n in _names({k: v for k, v in st.items() if isinstance(v, dict)}):
            out.append(f"| {n} | {100 * st[n]['asked_style']:.1f}% | {100 * st[n]['own_style']:.1f}% |")
    if result.get("style_controls"):
        out += _controls_report(result["style_controls"], result.get("judge_real"), result.get("style_judge"))
    if result.get("style_controls", {}).get("second"):
        out += _second_report(result["style_controls"], result.get("second_judge_real"), result.get("second_judge"))
    return "\n".join(out) + "\n"


def _fmt(v: float, key: str) -> str:
    if key.startswith(("style", "judge", "second_judge")):
        return f"{100 * v:.1f}%"
    return f"{v:.5f}" if key.startswith("npss") else f"{v:.3f}"


def plot(result: dict, path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from rsmt.io import atomic_path

    lengths = result["lengths"]
    keys = [("l2p", "L2P"), ("npss", "NPSS"), ("foot_skate", "foot skate (cm/frame)")]
    fig, axes = plt.subplots(1, 3, figsize=(12, 3.6))
    for ax, (k, label) in zip(axes, keys):
        for n, rows in result["methods"].items():
            ax.plot(lengths, [rows[str(L)][k] for L in lengths], marker="o", label=n)
        if k == "foot_skate":
            ax.plot(lengths, [result["ground_truth"][str(L)]["foot_skate"] for L in lengths], "k--", label="ground truth")
        ax.set_xlabel("transition length (frames)")
        ax.set_title(label)
        ax.set_xticks(lengths)
    axes[0].legend(fontsize=7)
    fig.tight_layout()
    with atomic_path(path) as tmp:
        fig.savefig(tmp, format="png", dpi=110)
    plt.close(fig)


def attention_figure(engine, w: Windows, style: str, path, L: int = 40) -> None:
    """Supplemental Figure 1: the state embedding's attention over the style tokens (rows) for every predicted frame
    (columns), for the first benchmark window of ``style``."""
    from rsmt.viz.render import plot_attention

    if style not in w.style:
        raise DataError(f"no benchmark window of style {style!r} (styles: {', '.join(sorted(set(w.style)))})")
    i = w.style.index(style)
    one = Windows(*(x[i:i + 1] for x in (w.positions, w.rotations, w.local, w.root, w.phase, w.contacts)),
                  w.style[i:i + 1], w.style_clip[i:i + 1], w.names[i:i + 1], w.split[i:i + 1])
    ModelMethod(engine)(one, L, None)
    plot_attention(engine.attention[0].cpu().numpy(), path, f"attention, style {style} ({w.names[i]}), L = {L}")
