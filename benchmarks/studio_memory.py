"""The studio server's memory for the largest uploads it takes (a benchmark, not a test): a BVH of a committed Bandai
clip's frames repeated to just under the 64 MiB body limit, uploaded three times (the kept uploads' bound of 128 MiB
of text drops the first at the third), each clip's positions fetched after its upload. Prints and writes
(benchmarks/results/studio-memory.json) the seconds, the resident memory above the server's start after each call
and its peak during it (VmHWM, reset before each call).

    OMP_NUM_THREADS=1 .venv/bin/python benchmarks/studio_memory.py [--frames 50000]

The server runs in this process (its memory is this process's).
"""

from __future__ import annotations

import argparse
import http.client
import json
import os
import platform
import threading
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
CLIP = ROOT / "tests" / "data" / "bandai" / "dataset-2_walk_normal_001.bvh"


def status_mib(key: str) -> float:
    for line in Path("/proc/self/status").read_text().splitlines():
        if line.startswith(key + ":"):
            return int(line.split()[1]) / 1024
    raise KeyError(key)


def reset_peak() -> None:
    Path("/proc/self/clear_refs").write_text("5")  # VmHWM back to the current VmRSS


def long_bvh(frames: int) -> bytes:
    text = CLIP.read_text()
    head, _, motion = text.partition("MOTION")
    lines = motion.strip().splitlines()
    data = lines[2:]
    rows = "\n".join(data[k % len(data)] for k in range(frames))
    return f"{head}MOTION\nFrames: {frames}\n{lines[1]}\n{rows}\n".encode()


def main() -> int:
    from rsmt.studio.server import make_server
    from rsmt.studio.session import Studio

    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--frames", type=int, default=50_000)
    ap.add_argument("--out", default=str(ROOT / "benchmarks" / "results" / "studio-memory.json"))
    args = ap.parse_args()
    server = make_server(Studio(), 0, token=None)
    threading.Thread(target=server.serve_forever, daemon=True).start()
    port = server.server_address[1]

    def call(method, path, body=None, headers=None):
        c = http.client.HTTPConnection("127.0.0.1", port, timeout=600)
        c.request(method, path, body=body, headers=headers or {})
        r = c.getresponse()
        raw = r.read()
        c.close()
        return r.status, raw

    body = long_bvh(args.frames)
    call("GET", "/api/clips")
    base = status_mib("VmRSS")
    rows = []
    for k in range(3):
        for what in ("upload", "clip"):
            reset_peak()
            t0 = time.perf_counter()
            if what == "upload":
                status, raw = call("POST", "/api/upload", body, {"X-Name": f"long-{k}.bvh"})
                info = json.loads(raw)
            else:
                status, raw = call("GET", f"/api/clip/{info['id']}")
            row = {"call": f"{what} {k + 1}", "status": status, "s": round(time.perf_counter() - t0, 1),
                   "answer_mib": round(len(raw) / 2**20, 1),
                   "rss_over_start_mib": round(status_mib("VmRSS") - base, 1),
                   "peak_over_start_mib": round(status_mib("VmHWM") - base, 1)}
            if what == "upload":
                row["dropped"] = info.get("dropped")
            rows.append(row)
            print(row, flush=True)
    server.shutdown()
    out = {"machine": f"{platform.machine()}, {os.cpu_count()} cores", "body_mib": round(len(body) / 2**20, 1),
           "frames": args.frames, "rss_at_start_mib": round(base, 1), "calls": rows}
    Path(args.out).write_text(json.dumps(out, indent=1) + "\n")
    print(f"body {out['body_mib']} MiB ({args.frames} frames); server RSS at the start {out['rss_at_start_mib']} MiB; "
          f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
