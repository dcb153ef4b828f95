"""Load on `rsmt studio`'s server (a benchmark, not a test): N concurrent clients (default 64) for a duration (default
60 s), each on its own keep-alive connection, sending a mix of transitions (a crowd of 1-4, 10-60 frames, random
sample clips), uploads of the bundled sample BVH files under new names, clip lists, a clip's positions and impossible
requests; every answer is checked (status, content). Prints and writes (benchmarks/results/studio-load.json) the
requests and errors per kind, latency percentiles, the server's resident memory (VmRSS) after a warm-up and at the
end (and a dozen times between), and its handler threads left once the clients are gone (none should be).

    OMP_NUM_THREADS=1 .venv/bin/python benchmarks/studio_load.py [--clients 64] [--seconds 60]

The server runs as `rsmt studio --port 0 --no-browser` in a subprocess (its printed URL's token used as the page
uses it); its memory and threads are read from /proc/PID/status. tests/test_studio_hostile.py runs :func:`load` for a
few seconds against a server in the test process.
"""

from __future__ import annotations

import argparse
import http.client
import json
import os
import platform
import random
import subprocess
import sys
import threading
import time
from pathlib import Path
from urllib.parse import urlparse

ROOT = Path(__file__).resolve().parent.parent
SAMPLES = ROOT / "src" / "rsmt" / "assets" / "samples"
KINDS = ("transition", "upload", "clips", "clip", "bad")
WEIGHTS = (0.45, 0.1, 0.15, 0.15, 0.15)


def proc_status(pid: int | str = "self") -> dict:
    """VmRSS (MiB) and Threads of a process, from /proc/PID/status."""
    out = {}
    for line in Path(f"/proc/{pid}/status").read_text().splitlines():
        k, _, v = line.partition(":")
        if k == "VmRSS":
            out["rss_mib"] = round(int(v.split()[0]) / 1024, 1)
        elif k == "Threads":
            out["threads"] = int(v)
    return out


class Client:
    """One keep-alive connection to the server, with the token on every call."""

    def __init__(self, base: str, token: str | None, timeout: float = 120.0):
        u = urlparse(base)
        self.host, self.port, self.timeout = u.hostname, u.port, timeout
        self.headers = {"X-Rsmt-Token": token} if token else {}
        self.conn = None

    def call(self, method: str, path: str, body: bytes | None = None, headers: dict | None = None):
        """(status, parsed JSON or bytes); reconnects once where the server closed the kept connection."""
        for attempt in (0, 1):
            if self.conn is None:
                self.conn = http.client.HTTPConnection(self.host, self.port, timeout=self.timeout)
            try:
                self.conn.request(method, path, body=body, headers={**self.headers, **(headers or {})})
                r = self.conn.getresponse()
                raw = r.read()
                if r.getheader("Connection", "").lower() == "close":
                    self.close()
                ctype = r.getheader("Content-Type", "")
                return r.status, json.loads(raw) if ctype.startswith("application/json") else raw
            except (ConnectionError, http.client.RemoteDisconnected, http.client.BadStatusLine):
                self.close()
                if attempt:
                    raise
        raise AssertionError("unreachable")

    def close(self):
        if self.conn is not None:
            self.conn.close()
            self.conn = None


def check(kind: str, status: int, body, want: dict) -> str | None:
    """None where the answer is right, else what is wrong (one line)."""
    if kind == "bad":
        if status == 400 and isinstance(body, dict) and "\n" not in body.get("error", "\n"):
            return None
        return f"bad request answered {status}: {str(body)[:200]}"
    if status != 200 or not isinstance(body, dict):
        return f"{kind} answered {status}: {str(body)[:200]}"
    if kind == "transition":
        ok = body.get("batch") == want["crowd"] and body.get("frames") == want["frames"] \
            and body["inputs"]["pose"]["dims"][0] == want["crowd"]
    elif kind == "upload":
        ok = body.get("source") == "upload" and body.get("frames", 0) > 100 and isinstance(body.get("dropped"), list)
    elif kind == "clips":
        ok = sum(c["source"] == "sample" for c in body.get("clips", [])) == want["samples"]
    else:
        ok = body.get("id") == want["id"] and len(body.get("positions", ())) == body["frames"] * want["joints"] * 3
    return None if ok else f"{kind}: unexpected answer {str(body)[:200]}"


def load(base: str, token: str | None, clients: int = 64, seconds: float = 60.0, probe=None, seed: int = 0,
         settle: float = 30.0) -> dict:
    """Run ``clients`` concurrent clients against the studio at ``base`` for ``seconds``; ``probe()``: the server's
    {"rss_mib", "threads"} (its handler threads, where the server runs in this process) before and after."""
    probe = probe or (lambda: {})
    c0 = Client(base, token)
    _, info = c0.call("GET", "/api/info")
    _, clips = c0.call("GET", "/api/clips")
    samples = [c for c in clips["clips"] if c["source"] == "sample"]
    texts = [p.read_bytes() for p in sorted(SAMPLES.glob("*.bvh"))]
    J = len(info["names"])
    for c in samples:  # warm-up: each sample's phase and style features computed once, as a session's first minutes
        st, x = c0.call("POST", "/api/transition", json.dumps(
            {"context": {"clip": c["id"], "frame": 20}, "target": {"clip": c["id"], "frame": 40},
             "style": c["id"], "frames": 10}).encode())
        assert st == 200, x
    c0.close()
    start = probe()
    stats = {k: {"requests": 0, "errors": 0, "ms": []} for k in KINDS}
    errors: list[str] = []
    lock = threading.Lock()
    stop_at = time.monotonic() + seconds

    def one(rng: random.Random, cl: Client, n: int):
        kind = rng.choices(KINDS, WEIGHTS)[0]
        want: dict = {}
        if kind == "transition":
            a, b, s = (rng.choice(samples) for _ in range(3))
            want = {"crowd": rng.randint(1, 4), "frames": rng.randint(10, 60)}
            req = {"context": {"clip": a["id"], "frame": rng.randint(9, a["frames"] - 1)},
                   "target": {"clip": b["id"], "frame": rng.randint(1, b["frames"] - 1),
                              "offset": [rng.uniform(-100, 100), rng.uniform(-100, 100)], "turn": rng.uniform(-90, 90)},
                   "style": s["id"], "seed": n, **want, "baseline": rng.random() < 0.3}
            args = ("POST", "/api/transition", json.dumps(req).encode())
        elif kind == "upload":
            args = ("POST", "/api/upload", rng.choice(texts), {"X-Name": f"load-{n}.bvh"})
        elif kind == "clips":
            want, args = {"samples": len(samples)}, ("GET", "/api/clips")
        elif kind == "clip":
            c = rng.choice(samples)
            want, args = {"id": c["id"], "joints": J}, ("GET", f"/api/clip/{c['id']}")
        else:
            bad = rng.choice([b"{not json", json.dumps({"frames": 10}).encode(),
                              json.dumps({"context": {"clip": "nope", "frame": 9}, "target": {"clip": "nope",
                                          "frame": 1}, "style": "nope", "frames": 10}).encode()])
            args = ("POST", "/api/transition", bad)
        t0 = time.perf_counter()
        try:
            status, body = cl.call(*args)
            wrong = check(kind, status, body, want)
        except Exception as e:  # noqa: BLE001 (a failed request is counted and named, the client goes on)
            wrong = f"{kind}: {type(e).__name__}: {e}"
        ms = (time.perf_counter() - t0) * 1000
        with lock:
            s = stats[kind]
            s["requests"] += 1
            s["ms"].append(ms)
            if wrong:
                s["errors"] += 1
                if len(errors) < 20:
                    errors.append(wrong)

    def client(k: int):
        rng, cl, n = random.Random(seed * 100003 + k), Client(base, token), 0
        try:
            while time.monotonic() < stop_at:
                one(rng, cl, k * 1_000_000 + n)
                n += 1
        finally:
            cl.close()

    series: list[tuple[float, float]] = []  # (s since the start, the server's RSS in MiB), a dozen times

    def sample():
        while time.monotonic() < stop_at:
            rss = probe().get("rss_mib")
            if rss is not None:
                series.append((round(time.monotonic() - t0, 1), rss))
            time.sleep(max(0.2, seconds / 12))

    threads = [threading.Thread(target=client, args=(k,), daemon=True) for k in range(clients)]
    t0 = time.monotonic()
    for t in threads:
        t.start()
    sampler = threading.Thread(target=sample, daemon=True)
    sampler.start()
    for t in threads:
        t.join(seconds + 300)
    sampler.join(seconds + 10)
    wall = time.monotonic() - t0
    clients_stuck = sum(t.is_alive() for t in threads)
    # the server's handler threads end once their connections close: wait for them (a stuck one stays)
    end = probe()
    deadline = time.monotonic() + settle
    while end.get("threads", 0) > start.get("threads", 0) and time.monotonic() < deadline:
        time.sleep(0.2)
        end = probe()

    def pct(ms, q):
        return round(sorted(ms)[min(len(ms) - 1, int(q * len(ms)))], 1) if ms else None

    by_kind = {k: {"requests": s["requests"], "errors": s["errors"], "p50_ms": pct(s["ms"], 0.5),
                   "p95_ms": pct(s["ms"], 0.95), "max_ms": pct(s["ms"], 1.0)} for k, s in stats.items()}
    return {"clients": clients, "seconds": seconds, "wall_s": round(wall, 1),
            "requests": sum(s["requests"] for s in stats.values()), "errors": sum(s["errors"] for s in stats.values()),
            "error_examples": errors, "by_kind": by_kind, "clients_stuck": clients_stuck,
            "server_start": start, "server_end": end, "rss_series": series,
            "threads_left": max(0, end.get("threads", 0) - start.get("threads", 0))}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--clients", type=int, default=64)
    ap.add_argument("--seconds", type=float, default=60.0)
    ap.add_argument("--out", default=str(ROOT / "benchmarks" / "results" / "studio-load.json"))
    ap.add_argument("--server-log", help="write the server's output (with RSMT_STUDIO_LOG: a line per request) here")
    args = ap.parse_args()
    env = {**os.environ, "OMP_NUM_THREADS": os.environ.get("OMP_NUM_THREADS", "1"),
           "PYTHONPATH": str(ROOT / "src") + os.pathsep + os.environ.get("PYTHONPATH", "")}
    p = subprocess.Popen([sys.executable, "-m", "rsmt", "studio", "--port", "0", "--no-browser"],
                         stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, env=env)
    try:
        url = None
        deadline = time.time() + 600
        while time.time() < deadline and url is None:
            line = p.stdout.readline()
            if not line:
                raise RuntimeError("rsmt studio ended before printing its URL")
            if "http://" in line:
                url = line.split("http://", 1)[1].split()[0]
        log = open(args.server_log, "w") if args.server_log else None

        def drain():  # the server's output: kept where asked, else dropped
            for line in p.stdout:
                if log:
                    log.write(line)
                    log.flush()

        threading.Thread(target=drain, daemon=True).start()
        base, _, query = ("http://" + url).partition("?")
        token = query.split("token=", 1)[1] if "token=" in query else None
        r = load(base, token, args.clients, args.seconds, probe=lambda: proc_status(p.pid))
    finally:
        p.terminate()
        p.wait(30)
    r = {"machine": f"{platform.machine()}, {os.cpu_count()} cores", "load_average_after": os.getloadavg()[0], **r}
    Path(args.out).parent.mkdir(parents=True, exist_ok=True)
    Path(args.out).write_text(json.dumps(r, indent=1) + "\n")
    print(f"{r['clients']} clients, {r['wall_s']} s: {r['requests']} requests, {r['errors']} errors "
          "(" + ", ".join(f"{k} {v['requests']}" for k, v in r["by_kind"].items()) + ")")
    for k, v in r["by_kind"].items():
        print(f"  {k}: p50 {v['p50_ms']} ms, p95 {v['p95_ms']} ms, max {v['max_ms']} ms")
    print(f"server RSS {r['server_start'].get('rss_mib')} MiB after warm-up, {r['server_end'].get('rss_mib')} MiB "
          f"at the end; threads {r['server_start'].get('threads')} -> {r['server_end'].get('threads')} "
          f"({r['threads_left']} left), clients stuck {r['clients_stuck']}")
    print("server RSS during the run (s: MiB): " + ", ".join(f"{t:g}: {m:g}" for t, m in r["rss_series"]))
    for e in r["error_examples"]:
        print("  error:", e)
    print(f"wrote {args.out}")
    return 0 if r["errors"] == 0 and r["threads_left"] == 0 and r["clients_stuck"] == 0 else 1


if __name__ == "__main__":
    sys.exit(main())
