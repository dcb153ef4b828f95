"""``rsmt studio``'s server under hostile input (issue 44): every malformed, oversized, lying or unauthorised request,
sent as raw bytes on its own connection, is answered with a 4xx and a one-line JSON message, the server keeps
serving, and its resident memory stays within :data:`RSS_BOUND_MIB` of what it was before the battery; a 10 GB
``Content-Length`` is refused unread without moving it. Then a few seconds of concurrent load
(``benchmarks/studio_load.py``'s :func:`load`)."""

import http.client
import importlib.util
import io
import json
import socket
import threading
import time
import zipfile
from pathlib import Path

import pytest

from conftest import DATA

ROOT = Path(__file__).resolve().parent.parent
TOKEN = "hostile-battery-token"
SAMPLE = "dataset-2_walk_active_031"
OTHER = "dataset-2_walk_normal_023"
STYLE = "dataset-2_walk_elderly_017"
GOOD = {"context": {"clip": SAMPLE, "frame": 60}, "target": {"clip": OTHER, "frame": 90}, "style": STYLE,
        "frames": 30}
TIMEOUT = 1.5  # the battery server's request timeout (s): a stalled body is answered 408 after it
RSS_BOUND_MIB = 96  # the battery's whole run moves the server's (this process's) resident memory by less than this


def rss_mib() -> float:
    for line in Path("/proc/self/status").read_text().splitlines():
        if line.startswith("VmRSS:"):
            return int(line.split()[1]) / 1024
    raise AssertionError("no VmRSS")


@pytest.fixture(scope="module")
def studio(tmp_path_factory):
    from rsmt.studio.session import Studio

    return Studio(cache_dir=str(tmp_path_factory.mktemp("studio-cache")))


@pytest.fixture(scope="module")
def port(studio):
    from rsmt.studio.server import make_server

    server = make_server(studio, 0, token=TOKEN, timeout=TIMEOUT)
    threading.Thread(target=server.serve_forever, daemon=True).start()
    try:
        yield server.server_address[1]
    finally:
        server.shutdown()
        server.server_close()


def exchange(port, data: bytes, shut: bool = False, wait: float = 30.0, closing: bool = False):
    """Raw bytes sent on a fresh connection (``shut``: our side closed after them): (status, headers, body, whether
    the server closed the connection after its answer (asked where ``closing``, else None), seconds to the
    answer)."""
    s = socket.create_connection(("127.0.0.1", port), timeout=wait)
    try:
        t0 = time.monotonic()
        try:
            s.sendall(data)
        except (BrokenPipeError, ConnectionResetError):  # the server answered and closed before taking it all
            pass
        if shut:
            s.shutdown(socket.SHUT_WR)
        r = http.client.HTTPResponse(s)
        r.begin()
        body = r.read()
        took = time.monotonic() - t0
        closed = None
        if closing:
            s.settimeout(3.0)
            try:
                closed = s.recv(1) == b""
            except (ConnectionResetError, socket.timeout):
                closed = False
        return r.status, dict(r.getheaders()), body, closed, took
    finally:
        s.close()


def request(port, method="POST", path="/api/transition", body=b"", headers=None, length="auto", host="auto",
            token=True, shut=False, closing=False):
    """A request as raw bytes: ``length`` "auto" (the body's), None (no Content-Length) or the header's text;
    ``headers`` values None remove that header."""
    h = {"Host": f"127.0.0.1:{port}" if host == "auto" else host,
         "X-Rsmt-Token": TOKEN if token is True else token,
         "Content-Length": str(len(body)) if length == "auto" else length}
    if method == "GET" and length == "auto":
        h["Content-Length"] = None
    h.update(headers or {})
    head = f"{method} {path} HTTP/1.1\r\n" + "".join(f"{k}: {v}\r\n" for k, v in h.items() if v is not None)
    return exchange(port, head.encode("latin-1") + b"\r\n" + body, shut=shut, closing=closing)


def post_json(port, obj, path="/api/transition"):
    return request(port, body=json.dumps(obj).encode())


def good_call(port):
    status, _, body, _, _ = request(port, "GET", "/api/clips")
    assert status == 200 and len(json.loads(body)["clips"]) >= 7


# --- the battery -----------------------------------------------------------------------------------------------------

HEAD = "HIERARCHY\nROOT Hips\n{\n OFFSET 0 0 0\n CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"


def _zip() -> bytes:
    buf = io.BytesIO()
    with zipfile.ZipFile(buf, "w", zipfile.ZIP_DEFLATED) as z:
        z.write(DATA / "bandai" / "dataset-2_walk_normal_001.bvh", "walk.bvh")
    return buf.getvalue()


def upload(body: bytes, name="hostile.bvh", **kw):
    return dict(path="/api/upload", body=body, headers={"X-Name": name}, **kw)


def tx(**change):
    return dict(body=json.dumps({**GOOD, **change}).encode())


def tgt(**change):
    return tx(target={**GOOD["target"], **change})


# (id, request() arguments, status, words in the message)
CASES = [
    # lengths
    ("length-10GB", dict(body=b"{}" * 100, length=str(10 * 2**30)), 413, "larger than 8 MiB"),
    ("upload-over-64MiB", upload(b"HIERARCHY", length=str(64 * 2**20 + 1)), 413, "larger than 64 MiB"),
    ("json-over-8MiB", dict(body=b"{", length=str(8 * 2**20 + 1)), 413, "larger than 8 MiB"),
    ("length-missing", dict(body=b"", length=None), 400, "needs one Content-Length"),
    ("length-negative", dict(body=b"{}", length="-1"), 400, "is not a byte count"),
    ("length-non-numeric", dict(body=b"{}", length="ten"), 400, "is not a byte count"),
    ("length-float", dict(body=b"{}", length="2.0"), 400, "is not a byte count"),
    ("length-hex", dict(body=b"{}", length="0x2"), 400, "is not a byte count"),
    ("length-huge-digits", dict(body=b"{}", length="9" * 40), 400, "is not a byte count"),
    ("length-twice", dict(body=b"{}", headers={"content-length": "2"}), 400, "more than one Content-Length"),
    ("chunked", dict(body=b"2\r\n{}\r\n0\r\n\r\n", length=None, headers={"Transfer-Encoding": "chunked"}), 400,
     "chunked body is not accepted"),
    ("length-lies-body-ends", dict(body=b'{"frames": 1', length="1000", shut=True), 400,
     "ended after 12 of its 1000 bytes"),
    ("length-lies-body-stalls", dict(body=b'{"frames": 1', length="1000"), 408, "than the server waits"),
    # JSON
    ("json-malformed", dict(body=b"{not json"), 400, "not valid JSON"),
    ("json-truncated", dict(body=json.dumps(GOOD).encode()[:-7]), 400, "not valid JSON"),
    ("json-not-utf8", dict(body=b'{"frames": "\xff\xfe"}'), 400, "not valid JSON"),
    ("json-deep", dict(body=b"[" * 200_000 + b"]" * 200_000), 400, "not valid JSON"),
    ("json-giant-int", dict(body=b'{"frames": ' + b"9" * 5000 + b"}"), 400, "not valid JSON"),
    ("json-array", dict(body=b"[1, 2, 3]"), 400, "must be a JSON object"),
    ("json-null", dict(body=b"null"), 400, "must be a JSON object"),
    ("json-empty-object", dict(body=b"{}"), 400, "a transition request needs"),
    # wrong types
    ("type-context-list", tx(context=[SAMPLE, 60]), 400, "a transition request needs"),
    ("type-frames-string", tx(frames="thirty"), 400, "a transition request needs"),
    ("type-frames-list", tx(frames=[30]), 400, "a transition request needs"),
    ("type-crowd-dict", tx(crowd={"n": 4}), 400, "a transition request needs"),
    ("type-offset-number", tgt(offset=5), 400, "a transition request needs"),
    ("type-turn-list", tgt(turn=[30]), 400, "a transition request needs"),
    ("type-clip-object", tx(context={"clip": {"id": SAMPLE}, "frame": 60}), 400, "no clip"),
    ("type-strength-string", tx(style_strength="strong"), 400, "style strength must be a finite number"),
    # NaN and infinities (Python's JSON reads NaN and Infinity)
    ("nan-offset", dict(body=json.dumps({**GOOD, "target": {**GOOD["target"], "offset": [float("nan"), 0]}})
                        .encode()), 400, "must be finite"),
    ("inf-turn", dict(body=json.dumps({**GOOD, "target": {**GOOD["target"], "turn": float("inf")}}).encode()),
     400, "must be finite"),
    ("inf-spacing", dict(body=json.dumps({**GOOD, "crowd": 3, "spacing": float("-inf")}).encode()), 400,
     "must be finite"),
    ("nan-frames", dict(body=json.dumps({**GOOD, "frames": float("nan")}).encode()), 400, "a transition request needs"),
    ("inf-frames", dict(body=b'{"context": {"clip": "%s", "frame": 60}, "target": {"clip": "%s", "frame": 90}, '
                        b'"style": "%s", "frames": 1e400}' % (SAMPLE.encode(), OTHER.encode(), STYLE.encode())), 400,
     "a transition request needs"),
    ("nan-strength", dict(body=json.dumps({**GOOD, "style_strength": float("nan")}).encode()), 400,
     "style strength must be a finite number"),
    ("nan-judge-poses", dict(path="/api/judge", body=json.dumps({**GOOD, "positions": [float("nan")] * (30 * 21 * 3),
                                                                "rotations": [1.0] * (30 * 21 * 4)}).encode()),
     400, "non-finite"),
    # huge numbers
    ("frames-huge", tx(frames=10**9), 400, "transition length must be 1..1000"),
    ("frames-negative", tx(frames=-30), 400, "transition length must be 1..1000"),
    ("crowd-huge", tx(crowd=10**6), 400, "crowd must be 1..1024"),
    ("crowd-just-over", tx(crowd=1025), 400, "crowd must be 1..1024"),
    ("offset-far", tgt(offset=[1e12, 0]), 400, "within 1e+06 cm"),
    ("seed-huge", tx(seed=10**30), 400, "seed must be"),
    ("frame-huge", tx(context={"clip": SAMPLE, "frame": 10**18}), 400, "context frame"),
    ("bvh-positions-wrong-size", dict(path="/api/bvh", body=json.dumps({**GOOD, "positions": [0.0] * 7,
                                                                       "rotations": []}).encode()),
     400, "generated positions"),
    # paths
    ("path-dotdot", dict(method="GET", path="/static/../server.py"), 404, "not found"),
    ("path-dotdot-deep", dict(method="GET", path="/static/../../../../../../etc/passwd"), 404, "not found"),
    ("path-encoded", dict(method="GET", path="/static/%2e%2e/server.py"), 404, "not found"),
    ("path-encoded-slash", dict(method="GET", path="/static/%2e%2e%2f%2e%2e%2fcli.py"), 404, "not found"),
    ("path-double-encoded", dict(method="GET", path="/static/%252e%252e/server.py"), 404, "not found"),
    ("path-absolute", dict(method="GET", path="/static//etc/passwd"), 404, "not found"),
    ("path-encoded-absolute", dict(method="GET", path="/static/%2fetc%2fpasswd"), 404, "not found"),
    ("path-backslash", dict(method="GET", path="/static/..\\server.py"), 404, "not found"),
    ("path-encoded-backslash", dict(method="GET", path="/static/..%5c..%5cserver.py"), 404, "not found"),
    ("path-nul", dict(method="GET", path="/static/app.js%00.png"), 404, "not found"),
    ("path-too-long", dict(method="GET", path="/static/" + "a" * 5000), 404, "not found"),
    ("path-model-dotdot", dict(method="GET", path="/model/../model/step.onnx/../../sidecar.json"), 404, "not found"),
    ("clip-dotdot", dict(method="GET", path="/api/clip/../../etc/passwd"), 400, "no clip"),
    ("clip-encoded", dict(method="GET", path="/api/clip/%2e%2e%2f%2e%2e%2fetc%2fpasswd"), 400, "no clip"),
    ("clip-unknown", dict(method="GET", path="/api/clip/no-such-clip"), 400, "no clip 'no-such-clip'"),
    ("clip-unknown-in-transition", tx(style="../" + SAMPLE), 400, "no clip '../"),
    ("endpoint-unknown", dict(method="GET", path="/api/nothing"), 404, "not found"),
    ("method-unknown", dict(method="DELETE", path="/api/clips", length=None), 405, "is not served"),
    # uploads
    ("upload-binary", upload(bytes(range(256)) * 64), 400, "binary data"),
    ("upload-zip", upload(_zip(), "walk.zip"), 400, "binary data"),
    ("upload-utf16", upload((DATA / "bandai" / "dataset-2_walk_normal_001.bvh").read_text().encode("utf-16")), 400,
     "binary data"),
    ("upload-empty", upload(b""), 400, "not a BVH file"),
    ("upload-not-bvh", upload(b"<html><script>alert(1)</script></html>"), 400, "not a BVH file"),
    ("upload-million-joints", upload((HEAD + "JOINT j\n{\n" * 10**6).encode()), 400, "more than 1000 joints"),
    ("upload-ten-million-frames", upload((HEAD + "}\nMOTION\nFrames: 10000000\nFrame Time: 0.0333\n"
                                          + "0 0 0 0 0 0\n" * 3).encode()), 400, "declares 10000000 frames"),
    ("upload-ten-million-lines", upload((HEAD + "}\nMOTION\nFrames: 100\nFrame Time: 0.0333\n").encode()
                                        + b"0\n" * 10**7), 400, "lines of motion"),
    ("upload-vertical-tab-lines", upload((HEAD + "}\nMOTION\nFrames: 100\nFrame Time: 0.0333\n").encode()
                                         + b"0\x0b" * 10**6), 400, "lines of motion"),
    ("upload-too-many-values", upload((HEAD.replace("CHANNELS 6", "CHANNELS 999") + "}\nMOTION\nFrames: 190000\n"
                                       "Frame Time: 0.0333\n").encode()), 400, "values"),
    ("upload-deep-chain", upload((HEAD + "".join(f"JOINT j{k}\n{{\n OFFSET 0 1 0\n CHANNELS 3 Zrotation Xrotation "
                                                 "Yrotation\n" for k in range(999)) + "}\n" * 1000
                                  + "MOTION\nFrames: 2\nFrame Time: 0.0333\n" + ("0 " * 3003 + "\n") * 2).encode()),
     400, "hostile.bvh"),
    ("upload-nan-motion", upload((HEAD + "}\nMOTION\nFrames: 2\nFrame Time: 0.0333\n0 0 0 nan 0 0\n0 0 0 0 0 0\n")
                                 .encode()), 400, "NaN or infinite"),
    # who may ask
    ("host-other-site", dict(method="GET", path="/api/clips", host="evil.example:80"), 403, "is not this server"),
    ("host-rebinding", dict(method="GET", path="/api/clips", host="attacker.example"), 403, "is not this server"),
    ("host-other-port", dict(method="GET", path="/api/clips", host="127.0.0.1:1"), 403, "is not this server"),
    ("host-lookalike", dict(method="GET", path="/api/clips", host="localhost.evil.example"), 403,
     "is not this server"),
    ("host-missing", dict(method="GET", path="/api/clips", host=None), 403, "is not this server"),
    ("origin-other-site", dict(method="GET", path="/api/clips", headers={"Origin": "http://evil.example"}), 403,
     "are not served"),
    ("origin-null", dict(method="GET", path="/api/clips", headers={"Origin": "null"}), 403, "are not served"),
    ("token-missing", dict(method="GET", path="/api/clips", token=None), 403, "missing token"),
    ("token-wrong", dict(method="GET", path="/api/clips", token="guess"), 403, "wrong token"),
    ("token-missing-model", dict(method="GET", path="/model/step.onnx", token=None), 403, "missing token"),
    ("token-missing-upload", upload(b"HIERARCHY", token=None), 403, "missing token"),
    ("token-in-wrong-case-header", dict(method="GET", path="/api/clips", token=None,
                                        headers={"X-Rsmt-Token": TOKEN.upper()}), 403, "wrong token"),
    # http.server's own refusals, in JSON
    ("header-too-long", dict(method="GET", path="/api/clips", headers={"X-Junk": "a" * 70_000}), 431, "Line too long"),
    ("request-line-too-long", dict(method="GET", path="/api/clip/" + "a" * 70_000), 414, "URI Too Long"),
]


def test_the_battery_is_large():
    assert len(CASES) >= 30 and len({c[0] for c in CASES}) == len(CASES)


@pytest.fixture(scope="module")
def baseline(port):
    """The server's resident memory once it has served what a session serves first (an upload, a transition)."""
    good_call(port)
    text = (DATA / "bandai" / "dataset-2_walk_normal_001.bvh").read_bytes()
    assert request(port, **upload(text, "warm.bvh"))[0] == 200
    assert post_json(port, GOOD)[0] == 200
    return rss_mib()


@pytest.mark.parametrize("case, kw, code, words", CASES, ids=[c[0] for c in CASES])
def test_hostile_request_is_refused_in_one_line(port, baseline, case, kw, code, words):
    status, headers, body, closed, took = request(port, **kw, closing=code == 413)
    assert status == code, (status, body[:300])
    assert headers["Content-Type"] == "application/json"
    assert body.count(b"\n") == 0 and len(body) < 600, body
    message = json.loads(body)["error"]
    assert words in message, message
    if code == 413:  # refused before the body is read: at once, and the connection closed
        assert closed and took < 2.0, (closed, took)
    good_call(port)  # still serving
    assert rss_mib() - baseline < RSS_BOUND_MIB


def test_ten_gigabytes_announced_do_not_move_memory(port, baseline):
    """A 10 GB upload announced and its first MiB sent: 413 at once, the connection closed, memory as it was."""
    before = rss_mib()
    for _ in range(5):
        status, _, body, closed, took = request(port, **upload(b"HIERARCHY\n" + b"0" * 2**20, length=str(10**10)),
                                                     closing=True)
        assert status == 413 and closed and took < 2.0, (status, body, closed, took)
    assert rss_mib() - before < 4.0
    good_call(port)


def test_an_idle_or_stalled_connection_holds_no_thread(port, baseline):
    """Slowloris: a connection that sends nothing, or half a request line, is closed after the timeout."""
    for data in (b"", b"GET /api/cl"):
        s = socket.create_connection(("127.0.0.1", port), timeout=TIMEOUT + 5)
        try:
            s.sendall(data)
            t0 = time.monotonic()
            assert s.recv(65536) == b""  # closed (http.server answers a timed-out request line with nothing)
            assert time.monotonic() - t0 < TIMEOUT + 2
        finally:
            s.close()
    good_call(port)


@pytest.mark.parametrize("head", [b"GET /api/cl", b"GET /api/clips HTTP/1.1\r\nHost: 127.0.0.1\r\nX-Slow: "])
def test_a_head_trickled_a_byte_at_a_time_is_cut_at_the_timeout(port, baseline, head):
    """Slowloris: the request line or a header sent a byte every 0.3 s (each read well within the socket timeout)
    is cut once the head has taken the timeout, with nothing served."""
    s = socket.create_connection(("127.0.0.1", port), timeout=10)
    t0 = time.monotonic()
    try:
        s.sendall(head)
        got = b""
        while time.monotonic() - t0 < TIMEOUT + 5:
            try:
                s.sendall(b"a")
            except (BrokenPipeError, ConnectionResetError):
                break
            s.settimeout(0.3)
            try:
                chunk = s.recv(65536)
            except socket.timeout:
                continue
            except ConnectionResetError:
                break
            got += chunk
            if not chunk:
                break
        took = time.monotonic() - t0
        assert TIMEOUT - 0.1 < took < TIMEOUT + 1.5 and b"200 OK" not in got, (took, got[:200])
    finally:
        s.close()
    good_call(port)


def test_upload_names_cannot_escape(port, studio):
    """An X-Name with a path (any form) names the clip by its last part; nothing is written anywhere."""
    text = (DATA / "bandai" / "dataset-2_walk_normal_001.bvh").read_bytes()
    for name, shown in [("../../etc/passwd.bvh", "passwd.bvh"), ("..\\..\\win.bvh", "win.bvh"),
                        ("/abs/path/x.bvh", "x.bvh"), ("%2e%2e%2fenc.bvh", "enc.bvh"), ("..", "upload.bvh"),
                        ("a\x01b.bvh", "a_b.bvh")]:
        status, _, body, _, _ = request(port, **upload(text, name.encode("latin-1").decode("latin-1")))
        assert status == 200 and json.loads(body)["name"] == shown, (name, body[:200])


def test_token_in_the_url_and_no_token(port, studio):
    """The page's URL carries the token (?token=); the page itself is served without one; --no-token serves all."""
    from rsmt.cli import _parser
    from rsmt.studio.server import make_server

    assert _parser().parse_args(["studio", "--no-token"]).no_token is True
    assert _parser().parse_args(["studio"]).no_token is False
    assert request(port, "GET", f"/api/clips?token={TOKEN}", token=None)[0] == 200
    assert request(port, "GET", "/api/clips?token=nope", token=None)[0] == 403
    assert request(port, "GET", "/", token=None)[0] == 200
    assert request(port, "GET", "/", token=None, host="evil.example")[0] == 403  # the page too: no rebinding
    server = make_server(studio, 0, token=None)
    threading.Thread(target=server.serve_forever, daemon=True).start()
    try:
        p = server.server_address[1]
        assert server.url == f"http://127.0.0.1:{p}/"
        assert request(p, "GET", "/api/clips", token=None)[0] == 200
        assert request(p, "GET", "/api/clips", token=None, host=f"localhost:{p}")[0] == 200
        assert request(p, "GET", "/api/clips", token=None, host="evil.example")[0] == 403  # the Host check stays
    finally:
        server.shutdown()
        server.server_close()


def test_uploads_are_bounded_least_recently_used_first(studio, monkeypatch, port):
    from rsmt.studio import session

    monkeypatch.setattr(session, "MAX_UPLOADS", 3)
    text = (DATA / "bandai" / "dataset-2_walk_normal_001.bvh").read_bytes()
    ids = []
    for k in range(3):
        status, _, body, _, _ = request(port, **upload(text, f"lru-{k}.bvh"))
        assert status == 200
        ids.append(json.loads(body)["id"])
    # the first one used again: the second is the least recently used
    assert request(port, "GET", f"/api/clip/{ids[0]}")[0] == 200
    status, _, body, _, _ = request(port, **upload(text, "lru-3.bvh"))
    out = json.loads(body)
    assert status == 200 and ids[1] in out["dropped"], out
    assert len(studio.uploads) <= 3 and ids[1] not in studio.clips and ids[0] in studio.clips
    status, _, body, _, _ = request(port, "GET", f"/api/clip/{ids[1]}")
    assert status == 400 and "no clip" in json.loads(body)["error"]
    monkeypatch.setattr(session, "MAX_UPLOAD_BYTES", 2 * len(text))  # the bytes bound: two of them kept
    status, _, body, _, _ = request(port, **upload(text, "lru-4.bvh"))
    assert status == 200 and len(studio.uploads) == 2 and sum(studio.uploads.values()) <= 2 * len(text)


def test_bodies_held_at_once_are_bounded(studio):
    """Two connections announcing bodies that together pass the budget: the second waits, then gets 503 unread."""
    from rsmt.studio.server import make_server

    server = make_server(studio, 0, token=TOKEN, timeout=1.0)
    server.budget.limit = 2**20
    threading.Thread(target=server.serve_forever, daemon=True).start()
    p = server.server_address[1]
    try:
        first = socket.create_connection(("127.0.0.1", p), timeout=10)
        first.sendall(f"POST /api/transition HTTP/1.1\r\nHost: 127.0.0.1:{p}\r\nX-Rsmt-Token: {TOKEN}\r\n"
                      f"Content-Length: {700_000}\r\n\r\n".encode())

        def trickle():  # its body held and coming, a byte every 0.3 s (within the timeout of each read)
            for _ in range(5):
                first.sendall(b" ")
                time.sleep(0.3)

        t = threading.Thread(target=trickle)
        t.start()
        time.sleep(0.2)
        status, _, body, closed, _ = request(p, body=b" " * 400_000, closing=True)
        assert status == 503 and closed and "too many request bodies" in json.loads(body)["error"]
        t.join()
        first.close()
        time.sleep(0.8)  # the first refused (408) once its whole-body deadline passed, its budget given back
        assert server.budget.used == 0
        assert post_json(p, GOOD)[0] == 200
    finally:
        server.shutdown()
        server.server_close()


# --- load ------------------------------------------------------------------------------------------------------------

def test_short_load_every_answer_right_and_no_thread_left(port, baseline):
    """benchmarks/studio_load.py's load for a few seconds: 8 clients, every answer checked, no client or server
    thread left, memory within the battery's bound."""
    spec = importlib.util.spec_from_file_location("studio_load", ROOT / "benchmarks" / "studio_load.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)

    def probe():
        return {"rss_mib": rss_mib(), "threads": sum(t.name.startswith("Thread-") and "process_request" in t.name
                                                      for t in threading.enumerate())}

    r = mod.load(f"http://127.0.0.1:{port}/", TOKEN, clients=8, seconds=4.0, probe=probe, settle=10.0)
    assert r["errors"] == 0, r["error_examples"]
    assert r["requests"] > 20 and r["clients_stuck"] == 0 and r["threads_left"] == 0, r
    assert r["by_kind"]["transition"]["requests"] > 0 and r["by_kind"]["upload"]["requests"] > 0
    assert rss_mib() - baseline < RSS_BOUND_MIB
