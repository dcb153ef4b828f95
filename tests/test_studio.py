"""``rsmt studio``: the server's endpoints and errors (no browser), then the page in headless Chromium: a transition
generated in the page by onnxruntime-web matches the Python loop over the same graphs, the view shows the skeleton,
and a malformed BVH dropped on the page shows the server's message."""

import base64
import io
import json
import os
import shutil
import subprocess
import sys
import threading
import time
import urllib.error
import urllib.request

import numpy as np
import pytest

from rsmt.assets import bundled

from conftest import DATA, PLAIN_SAMPLER

SAMPLE = "dataset-2_walk_active_031"
OTHER_SAMPLE = "dataset-2_walk_normal_023"
STYLE = "dataset-2_walk_elderly_017"
MALFORMED = "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 abc\n"
# a two-joint chain, 100 frames: a valid BVH of no humanoid, which no retargeting can take
SNAKE = ("HIERARCHY\nROOT a\n{\n OFFSET 0 0 0\n"
         " CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
         " JOINT b\n {\n  OFFSET 0 10 0\n  CHANNELS 3 Zrotation Xrotation Yrotation\n"
         "  End Site\n  {\n   OFFSET 0 10 0\n"
         "  }\n }\n}\nMOTION\nFrames: 100\nFrame Time: 0.033333\n" + "0 0 0 0 0 0 0 0 0\n" * 100)
# the page's transition: another clip as target, the target moved and turned with the handle
REQUEST = {"context": {"clip": SAMPLE, "frame": 60},
           "target": {"clip": OTHER_SAMPLE, "frame": 90, "offset": [40.0, -25.0], "turn": 30.0},
           "style": STYLE, "frames": 30}


@pytest.fixture(scope="module")
def studio(tmp_path_factory):
    from rsmt.studio.server import Studio

    return Studio(cache_dir=str(tmp_path_factory.mktemp("studio-cache")))


TOKEN = "test-token-for-the-studio"
TOKENS = {}  # each served URL's token, as the page reads it from its URL


@pytest.fixture(scope="module")
def url(studio):
    yield from serve(studio)


def serve(studio):
    """A served studio with its token: yields its URL (the token in TOKENS, sent by call())."""
    from rsmt.studio.server import make_server

    server = make_server(studio, 0, token=TOKEN)
    threading.Thread(target=server.serve_forever, daemon=True).start()
    base = f"http://127.0.0.1:{server.server_address[1]}/"
    TOKENS[base] = TOKEN
    try:
        yield base
    finally:
        server.shutdown()
        server.server_close()


def call(url, path, body=None, headers=None):
    """(status, headers, body as JSON or bytes) of a GET (body None) or POST, with the server's token."""
    data = body if body is None or isinstance(body, bytes) else json.dumps(body).encode()
    headers = {**({"X-Rsmt-Token": TOKENS[url]} if url in TOKENS else {}), **(headers or {})}
    req = urllib.request.Request(url + path.lstrip("/"), data=data, headers=headers)
    try:
        with urllib.request.urlopen(req, timeout=60) as r:
            status, h, raw = r.status, r.headers, r.read()
    except urllib.error.HTTPError as e:
        status, h, raw = e.code, e.headers, e.read()
    return status, h, json.loads(raw) if h.get("Content-Type", "").startswith("application/json") else raw


def decode(a):
    return np.frombuffer(base64.b64decode(a["b64"]), "<f4").reshape(a["dims"])


def python_loop(studio, request):
    """The Python game loop (rsmt.export.onnx.OnnxRunner) over the studio's exported float32 graphs, on the inputs the
    server builds for ``request``: world positions and rotations (frames, B, J, ·)."""
    from rsmt.export.onnx import OnnxRunner

    runner = OnnxRunner(studio.model_dir / "rsmt.onnx", threads=1)
    runner.start(*studio.arrays(request))
    while not runner.done:
        runner.step()
    return runner.positions.copy(), runner.rotations.copy()


# --- the server, without a browser -----------------------------------------------------------------------------------

def test_page_model_and_clips_are_served(url, studio):
    status, h, body = call(url, "/")
    assert status == 200 and b"rsmt studio" in body and b"/static/app.js" in body
    assert h["Cross-Origin-Opener-Policy"] == "same-origin" and h["Cross-Origin-Embedder-Policy"] == "require-corp"
    for path in ("/static/app.js", "/static/ort/ort-wasm-simd-threaded.wasm", "/static/ort/ort-wasm-simd-threaded.mjs"):
        status, h, body = call(url, path)
        assert status == 200 and len(body) > 1000, path
    assert call(url, "/static/../server.py")[0] == 404
    status, _, step = call(url, "/model/step.onnx")
    assert status == 200 and step == (studio.model_dir / "rsmt.onnx").read_bytes()
    _, _, sidecar = call(url, "/model/sidecar.json")
    assert "pose" in sidecar["step_inputs"] and sidecar["feedback"]["next_h"] == "h"
    status, _, int8 = call(url, "/model/step.int8.onnx")  # quantized on first request, then named in the sidecar
    assert status == 200 and 1e6 < len(int8) < len(step) / 2
    assert call(url, "/model/sidecar.json")[2]["step_int8"] == "rsmt.int8.onnx"
    _, _, info = call(url, "/api/info")
    J = len(info["names"])
    assert info["fps"] == 30 and len(info["parents"]) == J and info["context_frames"] == 10
    _, _, clips = call(url, "/api/clips")
    samples = [c["id"] for c in clips["clips"] if c["source"] == "sample"]
    assert SAMPLE in samples and STYLE in samples and len(samples) == 7
    _, _, clip = call(url, f"/api/clip/{SAMPLE}")
    pos = np.array(clip["positions"]).reshape(clip["frames"], J, 3)
    assert np.allclose(pos, studio.clips[SAMPLE].motion.positions(), atol=1e-3)


def test_transition_inputs_are_the_python_loops(url, studio):
    """The page's once-per-transition inputs are folded_inputs of the same world arrays (float32, exact), and the
    interpolation baseline ends on the moved, turned target."""
    from rsmt.studio.server import step_inputs

    status, _, x = call(url, "/api/transition", {**REQUEST, "baseline": True})
    assert status == 200, x
    assert x["batch"] == 1 and x["frames"] == 30 and x["styles"] == [STYLE] and x["style_index"] == [0]
    sc = json.loads((studio.model_dir / "rsmt.json").read_text())
    cp, cr, ph, tp, tr, _, style = studio.arrays(REQUEST)
    ref = step_inputs(studio.engine.spec, sc["phase_scale"], cp, cr, ph, tp, tr, style)
    assert np.array_equal(decode(x["inputs"]["pose"]), ref.pose)
    assert np.array_equal(decode(x["inputs"]["phase"]), ref.phase)
    assert np.array_equal(decode(x["inputs"]["styles"]), ref.prepare[0])
    for name, a in zip(sc["prepare_inputs"][1:], ref.prepare[1:]):
        assert np.array_equal(decode(x["inputs"][name]), a), name
    for name, a in zip(["window_to_world", "window_quat", "window_origin"], ref.window):
        assert np.array_equal(decode(x["inputs"][name]), a), name
    base = decode(x["baseline_positions"])
    target = decode(x["target_positions"])[0]
    assert base.shape == (30, target.shape[0], 3) and np.abs(base[-1] - target).max() < 1e-2
    # the handle: the target root moved by the offset, the pose turned 30° about its root
    t = studio.clips[OTHER_SAMPLE].motion.positions()[90]
    assert np.allclose(target[0] - t[0], [40.0, 0.0, -25.0], atol=1e-3)
    a, b = t[1:] - t[0], target[1:] - target[0]
    ang = np.degrees(np.arctan2(b[:, 0], b[:, 2]) - np.arctan2(a[:, 0], a[:, 2]))
    far = np.hypot(a[:, 0], a[:, 2]) > 5
    assert np.allclose((ang[far] + 180) % 360 - 180, 30.0, atol=0.1)


def test_crowd_has_its_own_styles_and_targets(url):
    status, _, x = call(url, "/api/transition", {**REQUEST, "style": [STYLE, SAMPLE], "crowd": 5})
    assert status == 200, x
    assert x["batch"] == 5 and x["styles"] == [STYLE, SAMPLE] and x["style_index"] == [0, 1, 0, 1, 0]
    assert decode(x["inputs"]["pose"]).shape[0] == 5 and decode(x["inputs"]["styles"]).shape[0] == 2
    roots = decode(x["target_positions"])[:, 0]
    assert len({tuple(np.round(r, 1)) for r in roots}) == 5


@pytest.mark.parametrize("change, words", [
    ({"context": {"clip": SAMPLE, "frame": 3}}, "context frame 3"),
    ({"context": {"clip": SAMPLE, "frame": 150}}, "context frame 150"),
    ({"target": {"clip": SAMPLE, "frame": 0}}, "target frame 0"),
    ({"frames": 0}, "transition length must be 1..1000"),
    ({"frames": 5000}, "transition length must be 1..1000"),
    ({"style": "nope"}, "no clip 'nope'"),
    ({"crowd": 0}, "crowd must be"),
    ({"target": {"clip": SAMPLE, "frame": 90, "offset": ["x", 0]}}, "a transition request needs"),
    ({"style": []}, "no style clip"),
    ({"target": {"clip": SAMPLE, "frame": 90, "turn": float("nan")}}, "must be finite"),
])
def test_impossible_requests_get_a_json_error(url, change, words):
    status, _, body = call(url, "/api/transition", {**REQUEST, **change})
    assert status == 400 and words in body["error"], body


def test_style_strength_is_checked_and_fed_only_where_the_model_has_a_null_style(url, studio, tmp_path):
    """The bundled model has a null style: the strength is checked (the runners' check, a one-line JSON error) and
    sent back as the prepare graph's input. A model without one (the cross-dataset research sampler BA, trained before
    style dropout) takes 1 only, and has no such input."""
    from rsmt.studio.server import Studio, make_server

    _, _, info = call(url, "/api/info")
    assert info["null_style"] is True and info["style_strength"] == bundled_strength()
    status, _, x = call(url, "/api/transition", {**REQUEST, "style_strength": 2.0})
    assert status == 200 and "style_strength" in x["inputs"], x
    for bad in (-1.0, float("nan")):
        status, _, err = call(url, "/api/transition", {**REQUEST, "style_strength": bad})
        assert status == 400 and "finite number >= 0" in err["error"] and "\n" not in err["error"], err
    plain = Studio(str(PLAIN_SAMPLER), cache_dir=str(tmp_path / "cache"))
    server = make_server(plain, 0, token=None)  # no token (as --no-token): every call answered
    threading.Thread(target=server.serve_forever, daemon=True).start()
    try:
        purl = f"http://127.0.0.1:{server.server_address[1]}/"
        _, _, info = call(purl, "/api/info")
        assert info["null_style"] is False
        status, _, x = call(purl, "/api/transition", {**REQUEST, "style_strength": 1.0})
        assert status == 200 and "style_strength" not in x["inputs"], x
        status, _, err = call(purl, "/api/transition", {**REQUEST, "style_strength": 2.0})
        assert status == 400 and "trained without style dropout" in err["error"], err
    finally:
        server.shutdown()
        server.server_close()


def test_bad_uploads_get_a_message_and_the_server_keeps_serving(url, studio):
    text = (DATA / "bandai" / "dataset-2_walk_normal_001.bvh").read_text()
    cases = {
        "broken.bvh": (MALFORMED.encode(), "broken.bvh"),
        "cut.bvh": (text[: len(text) // 2].encode(), "cut.bvh"),
        "blob.bvh": (bytes(range(256)) * 8, "binary data"),
        "snake.bvh": (SNAKE.encode(), "snake.bvh: clip is not a humanoid"),
    }
    for name, (body, words) in cases.items():
        status, _, err = call(url, "/api/upload", body, {"X-Name": name})
        assert status == 400 and words in err["error"], (name, err)
        assert "\n" not in err["error"]
        status, _, clips = call(url, "/api/clips")  # still serving
        assert status == 200 and all(c["name"] != name for c in clips["clips"])
    status, _, err = call(url, "/api/transition", b"{not json")
    assert status == 400 and "not valid JSON" in err["error"]
    # a valid clip too short for phase labels (62 frames) and for a style clip (120)
    head, _, motion = text.partition("MOTION")
    lines = motion.strip().splitlines()
    short = head + "MOTION\nFrames: 50\n" + lines[1] + "\n" + "\n".join(lines[2:52]) + "\n"
    status, _, clip = call(url, "/api/upload", short.encode(), {"X-Name": "short.bvh"})
    assert status == 200, clip
    status, _, err = call(url, "/api/transition", {**REQUEST, "style": clip["id"]})
    assert status == 400 and "needs at least 120" in err["error"], err
    status, _, err = call(url, "/api/transition", {**REQUEST, "context": {"clip": clip["id"], "frame": 20}})
    assert status == 400 and "at least 62" in err["error"], err
    status, _, clip = call(url, "/api/upload", text.encode(), {"X-Name": "walk.bvh"})
    assert status == 200 and clip["source"] == "upload" and clip["frames"] > 100
    status, _, x = call(url, "/api/transition", {**REQUEST, "context": {"clip": clip["id"], "frame": 50}})
    assert status == 200 and x["batch"] == 1


def test_download_bvh(url, studio):
    import torch

    from rsmt.motion.bvh import parse_bvh

    pos, rot = python_loop(studio, REQUEST)
    status, h, body = call(url, "/api/bvh", {**REQUEST, "positions": pos[:, 0].tolist(), "rotations": rot[:, 0].tolist()})
    assert status == 200 and "attachment" in h["Content-Disposition"]
    bvh = parse_bvh(body.decode(), "out.bvh")
    template = studio.clips[SAMPLE].bvh
    assert bvh.names == template.names and bvh.num_frames == 10 + 30
    motion = bvh.to_motion(root=studio.engine.spec.spec.root)
    out = motion.positions()
    assert np.abs(out[:10] - studio.arrays(REQUEST)[0][0]).max() < 1e-3  # the context as it was
    # the page's poses with the bones set to the skeleton's lengths (as the engine does before its IK), then IK: the
    # step graph solved the legs, so parents first, which keeps them (the feet exactly where the page has them)
    projected = studio.engine.ops.project_bones(torch.from_numpy(pos[:, 0]).to(studio.engine.ops.lengths),
                                                keep_ankles=False).numpy()
    assert np.abs(out[10:] - projected).max() < 1e-3
    feet = studio.engine.spec.feet
    assert np.abs(out[10:, feet] - pos[:, 0, feet]).max() < 1e-3
    # so each ankle stays where the page has it where the leg reaches (elsewhere it is as near as the leg allows), and
    # each other joint but the knees moved from the page's pose by at most its chain's bone-length errors, a
    # centimetre on average
    ops, page = studio.engine.ops, pos[:, 0]
    knees = {k for _, k, _ in ops.legs}
    from rsmt.motion.ik import SOFT_ZONE

    kept = {a: np.linalg.norm(page[:, a] - out[10:, h], axis=-1)
            < (1 - SOFT_ZONE) * float(ops.lengths[k] + ops.lengths[a]) - 0.01 for h, k, a in ops.legs}
    assert kept and all(r.mean() > 0.5 for r in kept.values())
    chain = np.zeros(page.shape[:2])
    for j, p in enumerate(ops.parents[1:], start=1):
        bone = np.linalg.norm(page[:, j] - page[:, p], axis=-1)
        chain[:, j] = np.where(kept[j], 0.0, np.inf) if j in kept else chain[:, p] + np.abs(bone - float(ops.lengths[j]))
    moved = np.linalg.norm(out[10:] - page, axis=-1)
    rest = [j for j in range(page.shape[1]) if j not in knees]
    assert np.all(moved[:, rest] <= chain[:, rest] + 2e-3) and moved.mean() < 1.5
    status, _, err = call(url, "/api/bvh", {**REQUEST, "positions": [1.0, 2.0], "rotations": []})
    assert status == 400 and "generated positions" in err["error"]


def test_judge_verdicts(url, studio):
    """/api/judge: both bundled judges on the page's generated frames: a most likely class with its probability
    among all the classes'; the context clip's own captured continuation is judged its style (active) by both, the
    generated frames held still static; a bad body is a JSON error."""
    pos, rot = python_loop(studio, REQUEST)
    body = {**REQUEST, "positions": pos[:, 0].tolist(), "rotations": rot[:, 0].tolist()}
    status, _, out = call(url, "/api/judge", body)
    assert status == 200 and [v["judge"] for v in out["verdicts"]] == ["style judge", "second judge"], out
    assert [v["architecture"] for v in out["verdicts"]] == ["conv", "recurrent"]
    for v in out["verdicts"]:
        p = v["probabilities"]
        assert v["style"] == max(p, key=p.get) and v["probability"] == p[v["style"]] and abs(sum(p.values()) - 1) < 1e-3
    g_rot, g_pos = studio.clip(SAMPLE).motion.fk()  # frames 61..90 of the context clip, as captured
    real = {**body, "positions": g_pos[61:91].tolist(), "rotations": g_rot[61:91].tolist()}
    status, _, out = call(url, "/api/judge", real)
    assert status == 200 and [v["style"] for v in out["verdicts"]] == ["active", "active"], out
    held = {**body, "positions": np.repeat(pos[:1, 0], 30, 0).tolist(), "rotations": np.repeat(rot[:1, 0], 30, 0).tolist()}
    status, _, out = call(url, "/api/judge", held)
    assert status == 200 and {v["style"] for v in out["verdicts"]} == {"static"}, out
    status, _, err = call(url, "/api/judge", {**REQUEST, "positions": [1.0], "rotations": []})
    assert status == 400 and "judge request needs the generated positions" in err["error"]
    status, _, err = call(url, "/api/judge", {**body, "frames": 5, "positions": pos[:5, 0].tolist(),
                                              "rotations": rot[:5, 0].tolist()})
    assert status == 400 and "at least 10 generated frames" in err["error"], err


def test_clips_of_other_skeletons(url, studio):
    """A 100STYLE and a CMU clip uploaded: retargeted onto the checkpoint's skeleton as the commands do, a transition
    between them, and its download written back in the context clip's own hierarchy, channels and rate."""
    from rsmt.motion.bvh import parse_bvh, read_bvh
    from rsmt.motion.humanoid import humanoid_of

    ids = {}
    files = {"Angry_FW.bvh": DATA / "100style" / "Angry_FW.bvh", "01_01.bvh": DATA / "cmu" / "01_01.bvh"}
    for name, path in files.items():
        status, _, clip = call(url, "/api/upload", path.read_bytes(), {"X-Name": name})
        assert status == 200 and clip["retargeted"] and clip["joints"] == len(read_bvh(path).names), clip
        assert clip["frames"] == round(read_bvh(path).num_frames * 30 / read_bvh(path).fps)
        ids[name] = clip["id"]
        status, _, drawn = call(url, f"/api/clip/{clip['id']}")  # drawn on the checkpoint's skeleton
        assert status == 200 and len(drawn["positions"]) == clip["frames"] * studio.engine.skeleton.num_joints * 3
    assert not studio.clips[SAMPLE].foreign and call(url, f"/api/clip/{SAMPLE}")[2]["retargeted"] is False
    req = {"context": {"clip": ids["Angry_FW.bvh"], "frame": 80}, "target": {"clip": ids["01_01.bvh"], "frame": 40},
           "style": ids["01_01.bvh"], "frames": 30}
    status, _, x = call(url, "/api/transition", req)
    assert status == 200 and x["batch"] == 1, x
    pos, rot = python_loop(studio, req)
    status, _, body = call(url, "/api/bvh", {**req, "positions": pos[:, 0].tolist(), "rotations": rot[:, 0].tolist()})
    assert status == 200
    src = read_bvh(DATA / "100style" / "Angry_FW.bvh")
    out = parse_bvh(body.decode(), "out.bvh")
    assert out.names == src.names and out.channels == src.channels and out.fps == src.fps == 60
    assert out.num_frames == 2 * (10 + 30) - 1  # 40 frames at 30 fps, written at 60
    roles, clip = humanoid_of(src)
    p = out.to_motion(root=roles.name("hips")).positions()
    # the context comes back where it was in the clip (frame 80 at 30 fps is the file's 160), upright after it
    assert np.linalg.norm(p[2 * 9, 0] - clip.positions()[160, 0]) < 3.0
    assert (p[:, roles.joints["head"], 1] - p[:, 0, 1]).min() > 30.0


def test_cli_serves_and_reports_bad_arguments(studio, tmp_path):
    from rsmt.cli import main

    assert main(["studio", "--clips", str(tmp_path / "missing"), "--no-browser"]) == 2
    assert main(["studio", "--port", "70000", "--no-browser"]) == 2
    env = {**os.environ, "RSMT_STUDIO_CACHE": str(studio.model_dir.parent), "OMP_NUM_THREADS": "1"}
    clips = tmp_path / "clips"
    clips.mkdir()
    shutil.copy(DATA / "bandai" / "dataset-2_walk_normal_001.bvh", clips)
    shutil.copy(DATA / "100style" / "Angry_FW.bvh", clips)  # another humanoid skeleton: retargeted
    (clips / "snake.bvh").write_text(SNAKE)  # no humanoid: skipped
    p = subprocess.Popen([sys.executable, "-m", "rsmt", "studio", "--port", "0", "--no-browser", "--clips", str(clips)],
                         stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, env=env)
    try:
        lines = []
        deadline = time.time() + 60
        while time.time() < deadline:
            line = p.stdout.readline()
            lines.append(line)
            if "http://" in line or not line:
                break
        out = "".join(lines)
        assert "skipped" in out and "snake.bvh" in out and "Angry_FW.bvh" not in out, out
        served = out.split("http://", 1)[1].split("/", 1)[0]
        assert served.startswith("127.0.0.1:")
        token = out.split("?token=", 1)[1].split()[0]  # the printed URL's per-launch token
        assert len(token) >= 32
        assert call(f"http://{served}/", "/api/clips")[0] == 403  # not without it
        TOKENS[f"http://{served}/"] = token
        status, _, clips_ = call(f"http://{served}/", "/api/clips")
        assert status == 200 and any(c["source"] == "folder" for c in clips_["clips"])
        assert any(c["name"] == "Angry_FW.bvh" and c["retargeted"] for c in clips_["clips"])
        assert call(f"http://{served}/", "/")[0] == 200
    finally:
        p.terminate()
        p.wait(10)


# --- the page in headless Chromium -----------------------------------------------------------------------------------

def _chromium():
    """(chromium, chromedriver) paths, or skip naming what is missing."""
    try:
        import selenium  # noqa: F401
    except ImportError:
        pytest.skip("selenium is not installed (pip install -e '.[test]')")
    browser = shutil.which("chromium") or shutil.which("chromium-browser")
    driver = shutil.which("chromedriver")
    if not browser or not driver:
        pytest.skip("headless Chromium is not installed (apt-get install chromium chromium-driver; .ci/run does it)")
    return browser, driver


@pytest.fixture(scope="module")
def page(url):
    browser, driver_path = _chromium()
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service

    opts = webdriver.ChromeOptions()
    for a in ("--headless=new", "--no-sandbox", "--disable-dev-shm-usage", "--window-size=1200,800",
              "--use-angle=swiftshader", "--enable-unsafe-swiftshader"):
        opts.add_argument(a)
    opts.binary_location = browser
    driver = webdriver.Chrome(options=opts, service=Service(driver_path))
    driver.set_script_timeout(120)
    try:
        driver.get(url + f"?threads=1&token={TOKENS[url]}")
        assert driver.execute_async_script("window.studio.ready.then(arguments[0])"), \
            driver.find_element("id", "message").text
        yield driver
    finally:
        driver.quit()


def set_controls(driver, request):
    driver.execute_script("""
        const r = arguments[0], $ = (id) => document.getElementById(id);
        $('context-clip').value = r.context.clip; $('target-clip').value = r.target.clip;
        $('style-clip').value = r.style; $('context-frame').value = r.context.frame;
        $('target-frame').value = r.target.frame; $('frames').value = r.frames;
        $('offset-x').value = r.target.offset[0]; $('offset-z').value = r.target.offset[1];
        $('turn').value = r.target.turn; $('crowd').value = r.crowd || 1;""", request)


def engine_poses(studio, request):
    """The Python engine's (rsmt.Transition, the sampler in PyTorch) per-frame world poses for the same inputs."""
    engine = studio.engine
    engine.start(*studio.arrays(request))
    poses = []
    while not engine.done:
        poses.append(engine.step())
    return (np.stack([p.positions.numpy() for p in poses]), np.stack([p.rotations.numpy() for p in poses]))


def test_page_transition_matches_the_python_loop(page, studio):
    """The page runs prepare, the warm-up and 30 steps in onnxruntime-web (WASM), feeding its own state back; its
    world poses match OnnxRunner (native onnxruntime, the same float32 graphs, the same inputs) and the Python engine's
    per-frame poses (rsmt.Transition in PyTorch) within 1e-3 cm and 1e-5 per quaternion component. Both are float32
    computations that differ only in rounding (WASM SIMD kernels, MLAS, PyTorch: other summation orders, fused
    multiply-adds, the engine's unfolded normalisations); measured: 2e-5 cm / 4e-7 against OnnxRunner (one float32 ulp
    at 250 cm is 1.5e-5 cm), 3e-5 cm against the engine, 8e-5 cm after 120 frames. 1e-3 cm leaves room for other
    CPUs' kernels while any real difference (a wrong input, a state not fed back) is centimetres."""
    set_controls(page, REQUEST)
    r = page.execute_async_script("window.studio.generate().then(arguments[0])")
    assert r["ok"], r
    res = page.execute_script("return window.studio.result")
    J = len(studio.engine.skeleton.names)
    pos = np.array(res["positions"], np.float32).reshape(30, 1, J, 3)
    rot = np.array(res["rotations"], np.float32).reshape(30, 1, J, 4)
    assert np.isfinite(pos).all()
    for ref_pos, ref_rot in (python_loop(studio, REQUEST), engine_poses(studio, REQUEST)):
        assert np.abs(pos - ref_pos).max() < 1e-3, np.abs(pos - ref_pos).max()
        assert np.abs(rot - ref_rot).max() < 1e-5, np.abs(rot - ref_rot).max()
    # and it is a transition: it ends near the moved target
    target = studio.arrays(REQUEST)[3][0, -1, 0]
    assert np.linalg.norm(pos[-1, 0, 0] - target) < 10.0
    # the bundled judges' verdicts on these frames, as the server gives them, shown under the status line
    want = studio.judge({**REQUEST, "positions": pos[:, 0].tolist(), "rotations": rot[:, 0].tolist()})["verdicts"]
    assert [(v["judge"], v["style"]) for v in r["verdicts"]] == [(v["judge"], v["style"]) for v in want]
    shown = page.execute_script("return document.getElementById('verdict').textContent")
    assert shown == "judged " + " · ".join(f"{v['style']} {round(100 * v['probability'])}% ({v['judge']})"
                                           for v in want), shown


def test_page_int8_step(page, studio):
    """The int8 step graph (quantized on first request) in the page against OnnxRunner(int8=True): within 0.5 cm
    (measured 0.08 cm over 30 frames; its activations are quantized per frame, so a value whose rounding differs
    between WASM and native moves by a quantization step), and about 0.1 cm from float32, as the export's own test."""
    from rsmt.export.onnx import OnnxRunner

    set_controls(page, REQUEST)
    page.execute_script("document.getElementById('int8').checked = true")
    try:
        r = page.execute_async_script("window.studio.generate().then(arguments[0])")
    finally:
        page.execute_script("document.getElementById('int8').checked = false")
    assert r["ok"], r
    res = page.execute_script("return window.studio.result")
    pos = np.array(res["positions"], np.float32).reshape(30, 1, -1, 3)
    runner = OnnxRunner(studio.model_dir / "rsmt.onnx", threads=1, int8=True)
    runner.start(*studio.arrays(REQUEST))
    while not runner.done:
        runner.step()
    assert np.abs(pos - runner.positions).max() < 0.5, np.abs(pos - runner.positions).max()
    assert np.linalg.norm(pos - python_loop(studio, REQUEST)[0], axis=-1).mean() < 0.3


def test_page_shows_the_skeleton(page):
    from PIL import Image

    img = np.asarray(Image.open(io.BytesIO(page.get_screenshot_as_png())).convert("RGB")).astype(int)
    canvas = img[:, : img.shape[1] - 330]  # the view, left of the panel
    blue = (canvas[..., 2] - canvas[..., 0] > 60) & (canvas[..., 2] > 120)  # the character's bones (0x2a6fdb, lit)
    assert blue.sum() > 300, blue.sum()
    assert canvas.std() > 5  # not blank


def test_page_crowd(page, studio):
    set_controls(page, {**REQUEST, "crowd": 3})
    r = page.execute_async_script("window.studio.generate().then(arguments[0])")
    assert r["ok"] and r["batch"] == 3, r
    res = page.execute_script("return window.studio.result")
    pos = np.array(res["positions"]).reshape(30, 3, -1, 3)
    assert np.isfinite(pos).all() and len({tuple(np.round(p[-1, 0], 1)) for p in pos.transpose(1, 0, 2, 3)}) == 3


def test_play_and_download(page):
    """play: one step per displayed frame at 30 fps with the frame time shown; download: the BVH from the server."""
    set_controls(page, {**REQUEST, "frames": 12})
    page.find_element("id", "play").click()
    status = page.execute_async_script("""
        const done = arguments[0], t0 = performance.now();
        (function wait() {
          const s = window.studio;
          if ((!s.playing && s.result && s.result.frames === 12) || performance.now() - t0 > 30000)
            done(document.getElementById('status').textContent);
          else setTimeout(wait, 50);
        })();""")
    assert "frame 12/12" in status and "step" in status and "ms" in status, status
    page.find_element("id", "download").click()
    msg = page.execute_async_script("""
        const done = arguments[0], t0 = performance.now();
        (function wait() {
          const m = document.getElementById('message');
          if (m.textContent || performance.now() - t0 > 20000) done(m.textContent);
          else setTimeout(wait, 50);
        })();""")
    assert msg == f"downloaded {SAMPLE}-transition.bvh", msg


def test_dropping_a_malformed_bvh_shows_the_message(page, url):
    msg = page.execute_async_script("""
        const done = arguments[1], dt = new DataTransfer();
        dt.items.add(new File([arguments[0]], 'broken.bvh', {type: 'text/plain'}));
        document.dispatchEvent(new DragEvent('drop', {dataTransfer: dt, bubbles: true, cancelable: true}));
        const t0 = performance.now();
        (function wait() {
          const m = document.getElementById('message');
          if (m.className === 'error' || performance.now() - t0 > 20000) done([m.textContent, m.className]);
          else setTimeout(wait, 50);
        })();""", MALFORMED)
    assert msg[1] == "error" and "broken.bvh" in msg[0], msg
    assert call(url, "/api/info")[0] == 200
    other = page.execute_async_script("window.studio.upload(new File([arguments[0]], 'snake.bvh'))"
                                      ".then(() => arguments[1](document.getElementById('message').textContent))",
                                      SNAKE)
    assert "snake.bvh" in other and "not a humanoid" in other, other
    # the page still works after it
    r = page.execute_async_script("window.studio.generate().then(arguments[0])")
    assert r["ok"], r


def bundled_strength() -> float:
    """The bundled sampler's default style strength, as its config records it (1 where it records none)."""
    chosen = (json.loads((bundled("sampler") / "config.json").read_text()).get("inference") or {}).get("style_strength")
    return 1.0 if chosen is None else chosen


def test_page_style_strength_slider_starts_at_the_bundled_models_default(page):
    slider = page.find_element("id", "style-strength")
    assert slider.get_attribute("type") == "range" and slider.get_attribute("min") == "0"
    assert slider.get_attribute("max") == "2" and float(slider.get_attribute("value")) == bundled_strength()
    assert slider.is_enabled()  # the bundled sampler has a null style


@pytest.fixture(scope="module")
def dropout_studio(dropout_engine, tmp_path_factory):
    """The studio on an untrained sampler with a null style (the test's dropout sampler), served."""
    from rsmt.studio.server import Studio

    studio = Studio(str(dropout_engine.folder), cache_dir=str(tmp_path_factory.mktemp("studio-dropout-cache")))
    for base in serve(studio):
        yield studio, base


@pytest.mark.slow  # a second studio and browser page (25 s): the full tier; the runners' strength is test_runner's
def test_page_style_strength_changes_the_poses_as_onnx_runner_does(page, url, dropout_studio):
    """On a model with a null style the slider is enabled; the page's poses at strength 0 and 2 are OnnxRunner's with
    style_strength 0 and 2 (the same tolerances as the float32 page test), and the strength moves the joints."""
    from rsmt.export.onnx import OnnxRunner

    studio, durl = dropout_studio
    runner = OnnxRunner(studio.model_dir / "rsmt.onnx", threads=1)
    J = studio.engine.skeleton.num_joints
    try:
        page.get(durl + f"?threads=1&token={TOKENS[durl]}")
        assert page.execute_async_script("window.studio.ready.then(arguments[0])"), \
            page.find_element("id", "message").text
        assert page.find_element("id", "style-strength").is_enabled()
        got = {}
        for w in (0.0, 2.0):
            set_controls(page, REQUEST)
            page.execute_script("document.getElementById('style-strength').value = arguments[0]", w)
            r = page.execute_async_script("window.studio.generate().then(arguments[0])")
            assert r["ok"], r
            res = page.execute_script("return window.studio.result")
            pos = got[w] = np.array(res["positions"], np.float32).reshape(30, 1, J, 3)
            rot = np.array(res["rotations"], np.float32).reshape(30, 1, J, 4)
            runner.start(*studio.arrays(REQUEST), style_strength=w)
            while not runner.done:
                runner.step()
            assert np.abs(pos - runner.positions).max() < 1e-3, (w, np.abs(pos - runner.positions).max())
            assert np.abs(rot - runner.rotations).max() < 1e-5, (w, np.abs(rot - runner.rotations).max())
        assert np.abs(got[0.0] - got[2.0]).max() > 1e-2
    finally:
        page.get(url + f"?threads=1&token={TOKENS[url]}")
        assert page.execute_async_script("window.studio.ready.then(arguments[0])")


def test_download_gltf(url, studio):
    """/api/glb: what /api/bvh writes, as binary glTF 2.0 (rsmt.export.gltf, metres): the same joints and frames,
    read back with pygltflib."""
    import pygltflib

    pos, rot = python_loop(studio, REQUEST)
    body = {**REQUEST, "positions": pos[:, 0].tolist(), "rotations": rot[:, 0].tolist()}
    status, h, glb = call(url, "/api/glb", body)
    assert status == 200 and h["Content-Type"] == "model/gltf-binary" and glb[:4] == b"glTF"
    assert h["Content-Disposition"].endswith('.glb"')
    gltf = pygltflib.GLTF2.load_from_bytes(glb)
    template = studio.clips[SAMPLE].bvh
    assert [n.name for n in gltf.nodes if n.name in template.names] == list(template.names)
    times = gltf.accessors[gltf.animations[0].samplers[0].input]
    assert times.count == 10 + 30
    status, _, err = call(url, "/api/glb", {**REQUEST, "positions": [1.0, 2.0], "rotations": []})
    assert status == 400 and "error" in err
