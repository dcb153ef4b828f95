"""Can the style judges read a style in every kind of locomotion? Captured clips of another Bandai-Namco dataset, by
content (walk, walk-back, …), cut into crops of the benchmark's length and judged by each judge.

    .venv/bin/python benchmarks/judges_by_content.py --root ~/.cache/rsmt-data/bandai-namco-ds1 \
        --judge "style judge=bundled" --judge "second judge=bundled-second" \
        --judge "style judge (7)=runs/style-judge-seven" --judge "second judge (7)=runs/style-judge-recurrent-seven" \
        --json benchmarks/results/judges-by-content.json --report benchmarks/results/judges-by-content.md

Table 3's moved target d = −1 asks for a target behind the character; no take of the training data walks backwards,
and neither the sampler nor the judges have seen such motion. Dataset 1 has backward walks (`walk-back`) next to
forward walks and sidesteps, in styles of its own names: ``--map`` says which of them is which judge style (default:
old = elderly, tired = exhausted, masculinity = masculine, childish = youthful, and feminine, active, normal as
named), by name only (other performers, another session). For each content and judge: the share of crops judged the
clip's mapped style, the share judged ``static``, and the classes most judged. If the judges read the style of
captured forward walks and not of captured backward ones, a low share at d = −1 says little about the sampler.
"""

from __future__ import annotations

import argparse
import time
from collections import Counter

import numpy as np
from tqdm import tqdm

from rsmt.assets import bundled
from rsmt.data.foreign import load_clip_for
from rsmt.data.sources import scan_bandai
from rsmt.errors import RsmtError
from rsmt.evaluation.judge import KIND, SECOND_JUDGE, load_style_judge
from rsmt.io import atomic_write_json, atomic_write_text

DS1_TO_DS2 = "old=elderly,tired=exhausted,masculinity=masculine,childish=youthful,feminine=feminine,active=active," \
             "normal=normal"
CONTENTS = ("walk", "walk-back", "walk-left", "walk-right")
FOLDERS = {"bundled": KIND, "bundled-second": SECOND_JUDGE}


def crops(path, judge, length: int, stride: int):
    """(N, length, J, 3) positions and (N, length, J, 4) rotations of a clip's crops at the judge's frame rate (None
    for a clip shorter than ``length``)."""
    _, motion, _ = load_clip_for(judge.skeleton, judge.spec.spec, path, "clip", None)
    rot, pos = motion.resample(float(judge.config.get("fps", 30.0))).fk()
    starts = range(0, len(pos) - length + 1, stride)
    if not starts:
        return None
    return np.stack([pos[s:s + length] for s in starts]), np.stack([rot[s:s + length] for s in starts])


def study(root: str, mapping: dict[str, str], judges: dict, contents, length: int, stride: int) -> dict:
    clips = [c for c in scan_bandai(root, list(contents)) if c.style in mapping]
    first = next(iter(judges.values()))
    tally = {c: {n: Counter() for n in judges} for c in contents}
    mapped = {c: {n: [0, 0] for n in judges} for c in contents}  # crops judged the mapped style, crops of a known style
    speed = {c: [] for c in contents}  # each crop's mean root ground speed (cm/frame): moving, not standing
    for clip in tqdm(clips, desc="judging", unit="clip"):
        cut = crops(clip.path, first, length, stride)
        if cut is None:
            continue
        p, q = cut
        root = p[:, :, 0] * np.array([1.0, 0.0, 1.0])
        speed[clip.content] += np.linalg.norm(np.diff(root, axis=1), axis=-1).mean(1).tolist()
        want = mapping[clip.style]
        for name, j in judges.items():
            got = [j.classes[k] for k in j.predict(p, q)]
            tally[clip.content][name].update(got)
            if want in j.classes:
                mapped[clip.content][name][0] += sum(g == want for g in got)
                mapped[clip.content][name][1] += len(got)
    out = {}
    for c in contents:
        v = np.array(speed[c])
        out[c] = {"clips": sum(1 for x in clips if x.content == c), "judges": {},
                  "root_speed": {"median": round(float(np.median(v)), 3), "min": round(float(v.min()), 3)} if len(v)
                  else None}
        for name in judges:
            t, (hit, known) = tally[c][name], mapped[c][name]
            n = sum(t.values())
            out[c]["judges"][name] = {"crops": n, "mapped_style": round(hit / known, 6) if known else None,
                                      "static": round(t["static"] / n, 6) if n else None,
                                      "judged": dict(t.most_common())}
    return out


def report(result: dict, meta: dict) -> str:
    pct = lambda x: "—" if x is None else f"{100 * x:.1f}%"  # noqa: E731
    mapping = ", ".join(f"{a} = {b}" for a, b in meta["map"].items())
    out = [f"## The judges on captured locomotion of another dataset, by content ({meta['root']})", "",
           f"Crops of {meta['length']} frames every {meta['stride']} frames of each clip whose style maps onto a judge "
           f"style ({mapping}), judged by each judge. Cells: share judged the mapped style / share judged `static` "
           "(crops). Root: the crops' mean ground speed of the root, median (least), cm/frame.", "",
           "| content | clips | root | " + " | ".join(meta["judges"]) + " |", "|---|---|---|" + "---|" * len(meta["judges"])]
    for c, row in result.items():
        cells = [f"{pct(r['mapped_style'])} / {pct(r['static'])} ({r['crops']})" for r in row["judges"].values()]
        v = row["root_speed"]
        root = f"{v['median']:.2f} ({v['min']:.2f})" if v else "—"
        out.append(f"| {c} | {row['clips']} | {root} | " + " | ".join(cells) + " |")
    out += ["", "Most judged classes (crops):", ""]
    for c, row in result.items():
        for name, r in row["judges"].items():
            if not r["crops"]:
                continue
            top = ", ".join(f"{k} {v}" for k, v in list(r["judged"].items())[:4])
            out.append(f"- {c}, {name}: {top}")
    out += ["", "Judges: " + ", ".join(f"`{n}` = {f}" for n, f in meta["judges"].items()) + f". {meta['wall_s']:.0f} s."]
    return "\n".join(out) + "\n"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0], formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--root", required=True, help="a Bandai-Namco dataset folder (e.g. dataset 1, unpacked)")
    ap.add_argument("--judge", action="append", metavar="NAME=FOLDER",
                    help="a style judge (repeatable; FOLDER `bundled` or `bundled-second` for the bundled ones); "
                         "default both bundled judges")
    ap.add_argument("--map", default=DS1_TO_DS2, help="the dataset's style = a judge style, comma separated")
    ap.add_argument("--contents", nargs="+", default=list(CONTENTS))
    ap.add_argument("--length", type=int, default=40, help="frames per crop (the benchmark's L)")
    ap.add_argument("--stride", type=int, default=10)
    ap.add_argument("--json", required=True)
    ap.add_argument("--report")
    a = ap.parse_args()
    given = a.judge or ["style judge=bundled", "second judge=bundled-second"]
    pairs = [x.split("=", 1) for x in given] + [x.split("=", 1) for x in a.map.split(",")]
    if any(len(x) != 2 or not all(x) for x in pairs):
        ap.error("--judge takes NAME=FOLDER, --map STYLE=JUDGE_STYLE[,...]")
    folders = dict(x.split("=", 1) for x in given)
    mapping = dict(x.split("=", 1) for x in a.map.split(","))
    try:
        judges = {n: load_style_judge(bundled(FOLDERS[f]) if f in FOLDERS else f) for n, f in folders.items()}
    except RsmtError as e:
        ap.error(str(e))
    first = next(iter(judges.values()))
    if any(j.skeleton_names != first.skeleton_names for j in judges.values()):
        ap.error("the judges read different skeletons")
    t0 = time.time()
    try:
        result = study(a.root, mapping, judges, a.contents, a.length, a.stride)
    except RsmtError as e:
        ap.error(str(e))
    meta = {"root": a.root, "judges": folders, "map": mapping, "length": a.length, "stride": a.stride,
            "wall_s": round(time.time() - t0, 1)}
    atomic_write_json(a.json, {"meta": meta, "contents": result})
    text = report(result, meta)
    if a.report:
        atomic_write_text(a.report, text)
    print(text)


if __name__ == "__main__":
    main()
