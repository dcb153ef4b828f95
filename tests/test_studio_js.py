"""The studio page's pose arithmetic (studio/src/pose.js) against the Python it previews: the turned and moved
target of a request (rsmt.motion.turn.turned about the target's root), run under Node."""

from __future__ import annotations

import json
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

from rsmt.motion.bvh import read_bvh
from rsmt.motion.turn import turned

ROOT = Path(__file__).resolve().parents[1]
NODE = shutil.which("node")


@pytest.mark.skipif(NODE is None, reason="Node.js is not installed")
@pytest.mark.parametrize("turn, dx, dz", [(0.0, 0.0, 0.0), (30.0, 40.0, -25.0), (-135.0, 0.0, 10.0), (180.0, 5.0, 5.0)])
def test_the_pages_turned_target_is_the_servers(turn, dx, dz):
    pose = read_bvh(ROOT / "tests/data/bandai/dataset-2_walk_normal_001.bvh").to_motion().positions()[90]
    J = len(pose)
    script = (f"import {{ turnedPose }} from {json.dumps((ROOT / 'studio/src/pose.js').as_uri())};\n"
              f"const p = Float32Array.from({json.dumps(pose.ravel().tolist())});\n"
              f"console.log(JSON.stringify(Array.from(turnedPose(p, {J}, {turn}, {dx}, {dz}))));")
    out = subprocess.run([NODE, "--input-type=module", "-e", script], capture_output=True, text=True, check=True)
    page = np.array(json.loads(out.stdout)).reshape(J, 3)
    want = turned(pose, turn, pivot=pose[0]) + np.array([dx, 0.0, dz])
    assert np.abs(page - want).max() < 1e-3  # cm: float32 on the page
