"""The studio page's speed in headless Chromium (a benchmark, not a test): the per-frame step in onnxruntime-web (WASM)
at batch 1, and the largest crowd whose median step stays within 1/30 s, with 1 and 2 WASM threads; beside them the
same graphs in native onnxruntime (OnnxRunner) measured in the same run, and the draw time of a crowd's frame
(software WebGL in headless Chromium: SwiftShader on the CPU, not what a GPU browser draws). Writes benchmarks/results/studio-speed.json.

    OMP_NUM_THREADS=1 .venv/bin/python benchmarks/studio_speed.py [--out benchmarks/results/studio-speed.json]

Needs chromium and chromedriver (Debian: apt-get install chromium chromium-driver) and selenium.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import shutil
import sys
import tempfile
import threading
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
BUDGET_MS = 1000 / 30
CONTEXT = {"clip": "dataset-2_walk_active_031", "frame": 60}
TARGET = {"clip": "dataset-2_walk_normal_023", "frame": 90, "offset": [40.0, -25.0], "turn": 30.0}


def browser(url: str):
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service

    opts = webdriver.ChromeOptions()
    for a in ("--headless=new", "--no-sandbox", "--disable-dev-shm-usage", "--window-size=1200,800",
              "--use-angle=swiftshader", "--enable-unsafe-swiftshader"):
        opts.add_argument(a)
    opts.binary_location = shutil.which("chromium") or "/usr/bin/chromium"
    d = webdriver.Chrome(options=opts, service=Service(shutil.which("chromedriver") or "/usr/bin/chromedriver"))
    d.set_script_timeout(600)
    return d


def page_step(d, crowd: int, frames: int, styles: list[str]) -> dict:
    req = {"context": CONTEXT, "target": TARGET, "style": styles if crowd > 1 else styles[0], "frames": frames,
           "crowd": crowd}
    r = d.execute_async_script("window.studio.generate(arguments[0]).then(arguments[1])", req)
    if not r["ok"]:
        raise RuntimeError(r["error"])
    ms = np.array(r["stepMs"][min(5, frames // 4):])  # the first frames warm the kernels up
    return {"median_ms": round(float(np.median(ms)), 3), "p95_ms": round(float(np.percentile(ms, 95)), 3),
            "min_ms": round(float(ms.min()), 3), "character_frames_per_s": round(crowd * 1000 / float(np.median(ms)), 1)}


def native_step(studio, crowd: int, frames: int, styles: list[str], threads: int, int8: bool = False) -> dict:
    from rsmt.export.onnx import OnnxRunner

    if int8:
        studio.int8_step()
    runner = OnnxRunner(studio.model_dir / "rsmt.onnx", threads=threads, int8=int8)
    runner.start(*studio.arrays({"context": CONTEXT, "target": TARGET, "style": styles if crowd > 1 else styles[0],
                                 "frames": frames, "crowd": crowd}))
    ts = []
    while not runner.done:
        t = time.perf_counter()
        runner.step()
        ts.append((time.perf_counter() - t) * 1000)
    ms = np.array(ts[min(5, frames // 4):])
    return {"median_ms": round(float(np.median(ms)), 3), "p95_ms": round(float(np.percentile(ms, 95)), 3),
            "min_ms": round(float(ms.min()), 3), "character_frames_per_s": round(crowd * 1000 / float(np.median(ms)), 1)}


def best_of(measure, n: int = 2) -> dict:
    """The run with the lowest median of ``n`` (the machine is shared: a run can lose the CPU for a while)."""
    return min((measure() for _ in range(n)), key=lambda r: r["median_ms"])


def search(measure, first: int = 8, limit: int = 1024) -> dict:
    """The largest batch whose median step stays within 1/30 s: doubling, then bisection (as benchmarks/speed.py's
    realtime search, on fewer points)."""
    tried = {}

    def ok(b):
        if b not in tried:
            tried[b] = measure(b)
        return tried[b]["median_ms"] <= BUDGET_MS

    lo, hi = 0, None
    b = first
    while b <= limit:
        if ok(b):
            lo, b = b, b * 2
        else:
            hi = b
            break
    if lo == 0:
        b = first // 2
        while b >= 1 and not ok(b):
            b //= 2
        lo, hi = max(b, 0), first
    hi = hi or limit
    while hi - lo > max(1, lo // 16):
        mid = (lo + hi) // 2
        lo, hi = (mid, hi) if ok(mid) else (lo, mid)
    return {"batch": lo, "budget_ms": round(BUDGET_MS, 2), "tried": {str(k): v for k, v in sorted(tried.items())}}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--out", default=str(ROOT / "benchmarks" / "results" / "studio-speed.json"))
    ap.add_argument("--frames", type=int, default=60, help="frames per measured transition")
    ap.add_argument("--threads", type=int, nargs="*", default=[1, 2], help="WASM thread counts to measure")
    args = ap.parse_args()
    sys.path.insert(0, str(ROOT / "src"))
    from rsmt.studio.server import Studio, make_server

    t0 = time.time()
    load = [round(os.getloadavg()[0], 2)]
    studio = Studio(cache_dir=tempfile.mkdtemp(prefix="rsmt-studio-bench-"))
    server = make_server(studio, 0, token=None)  # a local script: no token (as --no-token)
    threading.Thread(target=server.serve_forever, daemon=True).start()
    url = f"http://127.0.0.1:{server.server_address[1]}/"
    styles = [c for c in studio.clips]
    d = browser(url)
    result = {"machine": f"{platform.machine()}, {os.cpu_count()} cores", "browser": d.capabilities.get("browserVersion"),
              "onnxruntime_web": "1.30.0 (WASM, SIMD)", "frames_per_transition": args.frames, "page": {},
              "native_onnxruntime": {}}
    try:
        for threads in args.threads:
            d.get(url + f"?threads={threads}")
            if not d.execute_async_script("window.studio.ready.then(arguments[0])"):
                raise RuntimeError(d.find_element("id", "message").text)
            engine = d.find_element("id", "engine").text
            batch1 = [page_step(d, 1, args.frames, styles) for _ in range(3)]
            best = min(batch1, key=lambda r: r["median_ms"])
            crowd = search(lambda b: best_of(lambda: page_step(d, b, 40, styles)))
            # the draw time of the crowd's frame (bone matrices + software WebGL), at the crowd found
            page_step(d, 1, 10, styles)
            draw1 = d.execute_script("return window.studio.drawMs(10)")
            page_step(d, max(1, crowd["batch"]), 10, styles)
            draw = d.execute_script("return window.studio.drawMs(10)")
            result["page"][f"{threads}_thread{'s' if threads > 1 else ''}"] = {
                "engine": engine, "batch1": best, "batch1_rounds": batch1,
                "realtime_characters_30fps": crowd["batch"], "realtime": crowd,
                "draw_ms_batch1": round(draw1, 2), "draw_ms_at_that_crowd": round(draw, 2)}
            print(f"page, {threads} WASM thread(s): batch 1 {best['median_ms']} ms, {crowd['batch']} characters "
                  f"within 1/30 s (draw {draw:.1f} ms)", flush=True)
        # the int8 step graph in the page, 1 thread
        d.get(url + "?threads=1")
        d.execute_async_script("window.studio.ready.then(arguments[0])")
        d.execute_script("document.getElementById('int8').checked = true")
        b1 = min((page_step(d, 1, args.frames, styles) for _ in range(3)), key=lambda r: r["median_ms"])
        crowd = search(lambda b: best_of(lambda: page_step(d, b, 40, styles)))
        result["page"]["int8_1_thread"] = {"batch1": b1, "realtime_characters_30fps": crowd["batch"], "realtime": crowd}
        print(f"page, int8, 1 WASM thread: batch 1 {b1['median_ms']} ms, {crowd['batch']} characters", flush=True)
        for threads in (1, 2):
            b1 = min((native_step(studio, 1, args.frames, styles, threads) for _ in range(3)),
                     key=lambda r: r["median_ms"])
            crowd = search(lambda b: best_of(lambda: native_step(studio, b, 40, styles, threads)), first=64)
            result["native_onnxruntime"][f"{threads}_thread{'s' if threads > 1 else ''}"] = {
                "batch1": b1, "realtime_characters_30fps": crowd["batch"], "realtime": crowd}
            print(f"native onnxruntime, {threads} thread(s): batch 1 {b1['median_ms']} ms, {crowd['batch']} characters",
                  flush=True)
        b1 = min((native_step(studio, 1, args.frames, styles, 1, int8=True) for _ in range(3)),
                 key=lambda r: r["median_ms"])
        crowd = search(lambda b: best_of(lambda: native_step(studio, b, 40, styles, 1, int8=True)), first=64)
        result["native_onnxruntime"]["int8_1_thread"] = {"batch1": b1, "realtime_characters_30fps": crowd["batch"],
                                                         "realtime": crowd}
        print(f"native onnxruntime, int8, 1 thread: batch 1 {b1['median_ms']} ms, {crowd['batch']} characters",
              flush=True)
    finally:
        d.quit()
        server.shutdown()
    load.append(round(os.getloadavg()[0], 2))
    result["load_average_1min"] = {"start": load[0], "end": load[1]}
    result["method"] = ("median step time over the frames of one transition after 5 warm-up frames (batch 1: best of "
                        "3 transitions, crowds: best of 2); realtime = largest batch whose median step stays within 1/30 s (doubling, "
                        "then bisection); the page's step is session.run of the step graph with the state fed back, "
                        "inputs copied into the WASM heap each frame")
    result["wall_s"] = round(time.time() - t0, 1)
    Path(args.out).write_text(json.dumps(result, indent=2) + "\n")
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
