"""Rebuild the committed test clips and the demo's sample clips from the shared mocap archives (not run by tests).

    python tests/data/make_fixtures.py ~/.cache/rsmt-data

expects the project's shared mocap archives (see tests/data/README.md) unpacked into that folder. Clips are trimmed copies written with rsmt's own
BVH writer (hierarchy and channel layout unchanged). Attribution and licences: tests/data/README.md.
"""

import shutil
import sys
from dataclasses import replace
from pathlib import Path

from rsmt.motion.bvh import format_bvh, read_bvh

SRC = Path(sys.argv[1]).expanduser()
OUT = Path(__file__).parent

CLIPS = [  # (source, destination, first frame, frame count or None for the whole clip)
    ("bandai-namco-ds2-locomotion/data/dataset-2_walk_normal_001.bvh", "bandai/dataset-2_walk_normal_001.bvh", 0, None),
    ("bandai-namco-ds2-locomotion/data/dataset-2_walk_elderly_001.bvh", "bandai/dataset-2_walk_elderly_001.bvh", 0, 240),
    ("bandai-namco-ds2-locomotion/data/dataset-2_walk_active_001.bvh", "bandai/dataset-2_walk_active_001.bvh", 0, None),
    ("bandai-namco-ds2-locomotion/data/dataset-2_run_normal_001.bvh", "bandai/dataset-2_run_normal_001.bvh", 0, None),
    ("bandai-namco-ds2-locomotion/data/dataset-2_walk-turn-left_normal_001.bvh",
     "bandai/dataset-2_walk-turn-left_normal_001.bvh", 0, None),
    ("bandai-namco-ds1/data/dataset-1_walk_old_001.bvh", "bandai-ds1/dataset-1_walk_old_001.bvh", 0, 150),
    ("bandai-namco-ds1/data/dataset-1_walk-back_old_001.bvh", "bandai-ds1/dataset-1_walk-back_old_001.bvh", 0, 120),
    ("100style-samples/Angry_FW.bvh", "100style/Angry_FW.bvh", 600, 480),
    ("100style-samples/Elated_FW.bvh", "100style/Elated_FW.bvh", 600, 480),
    # loose files of the shared data folder (copy them into the same folder): other skeletons, for retargeting
    ("cmu-01_01.bvh", "cmu/01_01.bvh", 840, 480),
    ("mixamo-idle.bvh", "mixamo/idle.bvh", 0, None),
]
# The demo's clips (package data): held-out takes of the Bandai dataset 2 walk, one per style (youthful is the
# style no model saw in training), 150 frames each.
SAMPLES = OUT.parent.parent / "src" / "rsmt" / "assets" / "samples"
for take in ["normal_023", "active_031", "elderly_017", "exhausted_023", "feminine_027", "masculine_025", "youthful_001"]:
    CLIPS.append((f"bandai-namco-ds2-locomotion/data/dataset-2_walk_{take}.bvh",
                  SAMPLES / f"dataset-2_walk_{take}.bvh", 0, 150))

for src, dst, start, count in CLIPS:
    bvh = read_bvh(SRC / src)
    stop = None if count is None else start + count
    out = OUT / dst
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(format_bvh(replace(bvh, motion=bvh.motion[start:stop])))
    label = (SRC / src).with_suffix(".json")
    if label.exists():
        shutil.copy(label, out.with_suffix(".json"))
    print(out, bvh.motion[start:stop].shape[0], "frames")
for cfg in ["bandai-namco-ds2-locomotion/cfg/content_label.txt", "bandai-namco-ds2-locomotion/cfg/style_label.txt"]:
    shutil.copy(SRC / cfg, OUT / "bandai" / Path(cfg).name)
for cfg in ["bandai-namco-ds1/content_label.txt", "bandai-namco-ds1/style_label.txt"]:
    shutil.copy(SRC / cfg, OUT / "bandai-ds1" / Path(cfg).name)
