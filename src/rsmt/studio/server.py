"""``rsmt studio``: a local web server for the transition editor in the browser.

The page (``static/``, built from ``studio/`` by ``make studio-build``) runs the exported step graph itself in
onnxruntime-web; this server only does what needs the Python library once per transition:

- ``GET /`` and ``/static/...``: the page; ``GET /model/step.onnx``, ``/model/prepare.onnx``, ``/model/sidecar.json``:
  the checkpoint exported with :func:`rsmt.export.onnx.export` on start (cached by the weights' digest and the export
  code); ``/model/step.int8.onnx``: the int8 step graph, quantized on first request;
- ``GET /api/info``: skeleton, fps, limits; ``GET /api/clips``: the clip list; ``GET /api/clip/ID``: a clip's world
  joint positions per frame (model fps) for drawing;
- ``POST /api/upload`` (body: BVH text, ``X-Name`` header): adds a clip read with the project's BVH reader; a clip of
  another humanoid skeleton is retargeted onto the checkpoint's as the commands do (:meth:`rsmt.Transition.load_clip`,
  ``docs/retarget.md``);
- ``POST /api/transition``: the once-per-transition inputs of :func:`rsmt.studio.inputs.step_inputs` for the step
  graph (and, on request, the interpolation baseline), for one character or a crowd; with the request's
  ``style_strength`` (checked as the runners check it) as the prepare graph's ``style_strength`` input where the model
  has a null style (``null_style`` in ``/api/info`` and the sidecar);
- ``POST /api/bvh`` (``/api/glb``): the context and the page's generated world poses written as BVH (binary glTF 2.0)
  in the context clip's layout (retargeted back onto its own skeleton, at its rate, when it is another one);
- ``POST /api/judge`` (the same body): what the bundled style judges (the benchmark's two, docs/design.md §5.6)
  call the page's generated frames: per judge, its most likely style (or ``static``) and every class's probability.

The state (clips, uploads, a transition's arrays) is :class:`rsmt.studio.session.Studio`; this module is HTTP alone.
Every input mistake (a malformed BVH, a skeleton the checkpoint cannot take, impossible frames) is answered with
status 400 and ``{"error": "..."}`` on one line (the :class:`rsmt.errors.RsmtError` message); the server keeps
serving. It listens on 127.0.0.1 only and sends the cross-origin isolation headers, so the page's WASM may use threads.

What it guards (docs in the README's studio section): a request whose ``Host`` is not ``127.0.0.1``, ``localhost`` or
``[::1]`` at the served port (DNS rebinding), or whose ``Origin`` is another site's, is refused (403); ``/api/`` and
``/model/`` need the per-launch token of the printed URL (``?token=`` or the ``X-Rsmt-Token`` header; the page sends
it from its URL), unless started with ``--no-token``; a body needs a ``Content-Length`` (400 otherwise) of at most
:data:`MAX_BODY` for an upload, :data:`MAX_JSON_BODY` for the others (413, refused unread and the connection
closed); the bodies held at once are at most :data:`BODY_BUDGET` bytes in all (a request waits its turn, 503 after
the timeout); a connection idle, or a request head (line and headers) not in, within the timeout is shut, however
slowly its bytes come (:class:`HeadWatch`), a body slower than the timeout is refused (408); at most
:data:`MAX_CONNECTIONS` connections are served at once (503 past it).
"""

from __future__ import annotations

import contextlib
import json
import os
import secrets
import socket
import threading
import time
import traceback
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from pathlib import Path
from urllib.parse import parse_qs, unquote, urlparse

from rsmt.errors import RsmtError
from rsmt.studio.inputs import step_inputs  # noqa: F401 (the page's inputs, imported from here by tests and tools)
from rsmt.studio.session import Studio

STATIC = Path(__file__).parent / "static"
MAX_BODY = 64 * 1024 * 1024  # an upload's body (BVH text)
MAX_JSON_BODY = 8 * 1024 * 1024  # any other POST's (JSON: the page's generated poses are a few MiB at most)
BODY_BUDGET = 192 * 1024 * 1024  # the bodies of all connections held in memory at once (a request waits its turn)
BIG_JSON = 1024 * 1024  # JSON bodies over this are parsed one at a time (a parse takes some 10x its text)
BIG_CLIP_VALUES = 300_000  # a clip with more position values than this (some 5 MiB of JSON) is sent one at a time
# (under the lock that serialises the big JSON parses, StudioServer.big_json; a bundled sample has 9,450)
MAX_CONNECTIONS = 256  # served at once; each is a daemon thread
TIMEOUT = 30.0  # s: a connection's idle wait or stalled read; a body's whole read gets this plus 1 s per MiB
TYPES = {".html": "text/html; charset=utf-8", ".js": "text/javascript", ".mjs": "text/javascript",
         ".css": "text/css", ".wasm": "application/wasm", ".json": "application/json", ".onnx": "application/octet-stream",
         ".png": "image/png", ".map": "application/json"}
MODELS = {"/model/step.onnx": "rsmt.onnx", "/model/prepare.onnx": "rsmt.prepare.onnx",
          "/model/sidecar.json": "rsmt.json"}


class Budget:
    """The bytes of request bodies held at once, across connections: :meth:`take` waits (at most ``wait`` s) for
    room, else refuses (503, the body unread)."""

    def __init__(self, limit: int):
        self.limit, self.used = limit, 0
        self._cond = threading.Condition()

    def take(self, n: int, wait: float):
        deadline = time.monotonic() + wait
        with self._cond:
            while self.used + n > self.limit:
                left = deadline - time.monotonic()
                if left <= 0:
                    raise Refused(503, "the studio holds too many request bodies at once; try again", True)
                self._cond.wait(left)
            self.used += n

    def give(self, n: int):
        with self._cond:
            self.used -= n
            self._cond.notify_all()


class Refused(Exception):
    """An HTTP answer other than 400: status, one-line message, whether the connection is closed after it."""

    def __init__(self, code: int, message: str, close: bool = False):
        super().__init__(message)
        self.code, self.close = code, close


def one_line(text: str, limit: int = 400) -> str:
    text = " ".join(str(text).split())
    return text if len(text) <= limit else text[:limit] + "..."


class Handler(BaseHTTPRequestHandler):
    studio: Studio
    token: str | None = None
    server_version = "rsmt-studio"
    protocol_version = "HTTP/1.1"
    timeout = TIMEOUT  # set on the socket by StreamRequestHandler.setup: every read and write of the connection

    def handle_one_request(self):
        self.server.heads.watch(self.connection, self.timeout)  # the idle wait and the head: within the timeout
        try:
            super().handle_one_request()
        finally:
            if self.server.heads.done(self.connection):
                self.close_connection = True

    def parse_request(self) -> bool:
        ok = super().parse_request()
        if self.server.heads.done(self.connection):  # the head came too late: its socket is shut, nothing served
            self.close_connection = True
            return False
        return ok

    def log_message(self, fmt, *args):  # quiet: errors are answered in JSON
        if os.environ.get("RSMT_STUDIO_LOG"):
            super().log_message(fmt, *args)

    def _send(self, code: int, body: bytes, ctype: str, extra: dict | None = None):
        self.send_response(code)
        self.send_header("Content-Type", ctype)
        self.send_header("Content-Length", str(len(body)))
        self.send_header("Cross-Origin-Opener-Policy", "same-origin")
        self.send_header("Cross-Origin-Embedder-Policy", "require-corp")
        self.send_header("Cross-Origin-Resource-Policy", "same-origin")
        self.send_header("X-Content-Type-Options", "nosniff")
        self.send_header("Cache-Control", "no-cache")
        if self.close_connection:
            self.send_header("Connection", "close")
        for k, v in (extra or {}).items():
            self.send_header(k, v)
        self.end_headers()
        if self.command != "HEAD":
            self.wfile.write(body)

    def _json(self, obj, code: int = 200):
        self._send(code, json.dumps(obj, separators=(",", ":")).encode(), "application/json")

    def _error(self, code: int, message: str, close: bool = False):
        if close:
            self.close_connection = True
        self._json({"error": one_line(message)}, code)

    def send_error(self, code, message=None, explain=None):
        """http.server's own refusals (a malformed request line, headers too long, an unknown method) in JSON too;
        an unknown method is a 405 (a client's mistake), not http.server's 501."""
        self.close_connection = True
        if code == 501:
            code, message = 405, f"method {str(self.command)[:20]!r} is not served (GET, HEAD and POST are)"
        try:
            self._error(code, message or self.responses.get(code, ("error",))[0], close=True)
        except OSError:
            pass

    def _file(self, path: Path):
        try:
            found = "\x00" not in str(path) and path.is_file()
        except (OSError, ValueError):  # a name too long for the file system, say
            found = False
        if not found:
            return self._error(404, f"not found: {urlparse(self.path).path}")
        self._send(200, path.read_bytes(), TYPES.get(path.suffix, "application/octet-stream"))

    def _guard(self, fn):
        self._held = 0
        try:
            self._check()
            fn()
        except Refused as e:
            self._error(e.code, str(e), e.close)
            if e.close:
                self._linger()
        except RsmtError as e:
            self._error(400, str(e))
        except (TimeoutError, socket.timeout):
            self.close_connection = True
            try:
                self._error(408, "the request took longer than the server waits; the connection is closed", True)
            except OSError:
                pass
        except (BrokenPipeError, ConnectionResetError):
            self.close_connection = True
        except Exception as e:  # a bug: answered, logged, and the server keeps serving
            traceback.print_exc()
            self._error(500, f"internal error: {type(e).__name__}: {e}")
        finally:
            if self._held:
                self.server.budget.give(self._held)
                self._held = 0

    def _linger(self):
        """After refusing an unread body: our answer flushed and our side shut, then at most 1 MiB or 1 s of what
        the client still sends discarded, so that its socket sees the answer rather than a reset."""
        try:
            self.wfile.flush()
            self.connection.shutdown(socket.SHUT_WR)
            self.connection.settimeout(1.0)
            deadline, left = time.monotonic() + 1.0, 2**20
            while left > 0 and time.monotonic() < deadline:
                chunk = self.connection.recv(min(left, 65536))
                if not chunk:
                    break
                left -= len(chunk)
        except OSError:
            pass

    # --- who may ask ---------------------------------------------------------------------------------------------
    def _check(self):
        """The Host (and Origin, where sent) must be this server at 127.0.0.1, localhost or [::1] (DNS rebinding);
        the API and the model need the token."""
        port = self.server.server_address[1]
        hosts = {f"127.0.0.1:{port}", f"localhost:{port}", f"[::1]:{port}"}
        host = (self.headers.get("Host") or "").strip().lower()
        if host not in hosts:
            raise Refused(403, f"host {host[:100]!r} is not this server: open http://127.0.0.1:{port}/", True)
        origin = self.headers.get("Origin")
        if origin is not None and origin.strip().lower() not in {f"http://{h}" for h in hosts}:
            raise Refused(403, f"requests from {origin[:100]!r} are not served", True)
        url = urlparse(self.path)
        if self.token and url.path.startswith(("/api/", "/model/")):
            given = self.headers.get("X-Rsmt-Token") or (parse_qs(url.query).get("token") or [""])[0]
            if not secrets.compare_digest(given.encode(), self.token.encode()):
                raise Refused(403, ("wrong" if given else "missing") + " token: open the URL that `rsmt studio` "
                              "printed (with its ?token=...)")

    def _body(self) -> bytes:
        """The request body: its Content-Length checked before anything is read, then read within the timeout."""
        if self.headers.get("Transfer-Encoding"):
            raise Refused(400, "a chunked body is not accepted: send a Content-Length", True)
        lengths = self.headers.get_all("Content-Length") or []
        if len(lengths) != 1:
            raise Refused(400, "a POST needs one Content-Length header" if not lengths else
                          "more than one Content-Length header", True)
        raw = lengths[0].strip()
        if not (raw.isascii() and raw.isdigit()) or len(raw) > 20:
            raise Refused(400, f"Content-Length {raw[:30]!r} is not a byte count", True)
        n = int(raw)
        limit = MAX_BODY if urlparse(self.path).path == "/api/upload" else MAX_JSON_BODY
        if n > limit:
            raise Refused(413, f"request body of {n} bytes is larger than {limit // 2**20} MiB", True)
        self.server.budget.take(n, self.timeout)  # given back when the request is answered (_guard)
        self._held = n
        buf = bytearray()
        deadline = time.monotonic() + self.timeout + n / 2**20
        while len(buf) < n:
            chunk = self.rfile.read1(min(n - len(buf), 2**20))
            if not chunk:
                raise Refused(400, f"the request body ended after {len(buf)} of its {n} bytes", True)
            buf += chunk
            if time.monotonic() > deadline:
                raise Refused(408, "the request body came slower than the server waits; the connection is closed",
                              True)
        return bytes(buf)

    # --- methods ---------------------------------------------------------------------------------------------------
    def do_HEAD(self):
        self.do_GET()

    def do_GET(self):
        self._guard(self._get)

    def do_POST(self):
        self._guard(self._post)

    def _get(self):
        st = self.studio
        path = unquote(urlparse(self.path).path)
        if path in ("/", "/index.html"):
            return self._file(STATIC / "index.html")
        if path.startswith("/static/"):
            rel = path[len("/static/"):]
            f = None if "\x00" in rel else (STATIC / rel).resolve()  # a NUL: no file name (resolve would raise)
            if f is None or STATIC.resolve() not in f.parents:
                return self._error(404, "not found")
            return self._file(f)
        if path in MODELS:
            return self._file(st.model_dir / MODELS[path])
        if path == "/model/step.int8.onnx":
            return self._file(st.int8_step())
        if path == "/api/info":
            info = st.info()
            if self.token:  # the model's URLs carry the token: onnxruntime-web fetches them without our headers
                info["model"] = {k: f"{v}?token={self.token}" for k, v in info["model"].items()}
            return self._json(info)
        if path == "/api/clips":
            return self._json({"clips": st.clip_list()})
        if path.startswith("/api/clip/"):
            # a long clip's positions (tens of MiB as JSON for a long upload) built one at a time; sent after, unlocked
            cid = path[len("/api/clip/"):]
            c = st.clips.get(cid)
            big = c is not None and c.motion.num_frames * len(c.motion.skeleton.parents) * 3 > BIG_CLIP_VALUES
            with self.server.big_json if big else contextlib.nullcontext():
                body = json.dumps(st.clip_positions(cid), separators=(",", ":")).encode()
            return self._send(200, body, "application/json")
        return self._error(404, f"not found: {path}")

    def _post(self):
        st = self.studio
        path = urlparse(self.path).path
        body = self._body()
        if path == "/api/upload":
            return self._json(st.upload(body, unquote(self.headers.get("X-Name") or "upload.bvh")))
        try:
            if len(body) > BIG_JSON:
                with self.server.big_json:
                    req = json.loads(body)
            else:
                req = json.loads(body or b"{}")
        except (ValueError, RecursionError) as e:  # JSONDecodeError, bad UTF-8, an integer of 4300 digits or more
            raise RsmtError(f"the request body is not valid JSON ({type(e).__name__}: {e})") from None
        del body
        if not isinstance(req, dict):
            raise RsmtError("the request body must be a JSON object")
        if path == "/api/transition":
            return self._json(st.transition(req))
        if path == "/api/judge":
            return self._json(st.judge(req))
        if path == "/api/bvh":
            name, text = st.bvh(req)
            return self._send(200, text.encode(), "text/plain; charset=utf-8",
                              {"Content-Disposition": f'attachment; filename="{name}"'})
        if path == "/api/glb":
            name, data = st.glb(req)
            return self._send(200, data, "model/gltf-binary", {"Content-Disposition": f'attachment; filename="{name}"'})
        return self._error(404, f"not found: {path}")


class HeadWatch:
    """The deadline of each connection's request head (request line and headers, from the moment the server waits
    for it): one thread, waking twice a second, shuts the socket of a head not in by then, so that a client sending
    a byte now and then (slowloris, each read within the socket's timeout) holds no thread past it."""

    def __init__(self):
        self._due: dict = {}  # socket -> deadline (time.monotonic)
        self._late: set = set()
        self._lock = threading.Lock()
        self._thread = None

    def watch(self, sock, seconds: float) -> None:
        with self._lock:
            self._due[sock] = time.monotonic() + seconds
            self._late.discard(sock)
            if self._thread is None:
                self._thread = threading.Thread(target=self._run, name="rsmt-studio-head-watch", daemon=True)
                self._thread.start()

    def done(self, sock) -> bool:
        """Stop watching ``sock``; True where its head came too late (its socket shut)."""
        with self._lock:
            self._due.pop(sock, None)
            late = sock in self._late
            self._late.discard(sock)
            return late

    def _run(self) -> None:
        while True:
            time.sleep(0.5)
            now = time.monotonic()
            with self._lock:
                late = [s for s, t in self._due.items() if t < now]
                for s in late:
                    del self._due[s]
                    self._late.add(s)
            for s in late:
                try:
                    s.shutdown(socket.SHUT_RDWR)
                except OSError:
                    pass


class StudioServer(ThreadingHTTPServer):
    """ThreadingHTTPServer with daemon threads and at most :data:`MAX_CONNECTIONS` of them: past it a connection is
    answered 503 and closed. A request's head must come within the timeout (:class:`HeadWatch`)."""

    daemon_threads = True
    request_queue_size = 128  # the listen backlog (socketserver's 5 drops a crowd of clients connecting at once)

    def __init__(self, address, handler, max_connections: int = MAX_CONNECTIONS, budget: int = BODY_BUDGET):
        self._slots = threading.BoundedSemaphore(max_connections)
        self.budget, self.big_json = Budget(budget), threading.Lock()
        self.heads = HeadWatch()
        super().__init__(address, handler)

    def process_request(self, request, client_address):
        if not self._slots.acquire(blocking=False):
            try:
                body = b'{"error":"the studio is serving too many connections; try again"}'
                request.sendall(b"HTTP/1.1 503 Service Unavailable\r\nContent-Type: application/json\r\n"
                                b"Connection: close\r\nContent-Length: %d\r\n\r\n%s" % (len(body), body))
            except OSError:
                pass
            self.shutdown_request(request)
            return
        try:
            super().process_request(request, client_address)
        except BaseException:
            self._slots.release()
            raise

    def process_request_thread(self, request, client_address):
        try:
            super().process_request_thread(request, client_address)
        finally:
            self._slots.release()

    @property
    def url(self) -> str:
        """The page's URL, with the token where there is one."""
        token = self.RequestHandlerClass.token
        return f"http://127.0.0.1:{self.server_address[1]}/" + (f"?token={token}" if token else "")


def make_server(studio: Studio, port: int = 0, token: str | bool | None = True, timeout: float = TIMEOUT,
                max_connections: int = MAX_CONNECTIONS) -> StudioServer:
    """The HTTP server on 127.0.0.1:``port`` (0: a free port; ``server.server_address[1]`` is the port).
    ``token``: True, a fresh random one (``server.token``, in ``server.url``); a string, that one; None or False, none
    (every local client may call the API). ``timeout``: seconds a connection may sit idle or stall a read."""
    if token is True:
        token = secrets.token_urlsafe(32)
    handler = type("StudioHandler", (Handler,), {"studio": studio, "token": token or None, "timeout": timeout})
    server = StudioServer(("127.0.0.1", port), handler, max_connections)
    server.token = token or None
    return server


def run(args) -> int:
    """``rsmt studio``: export, serve, print the URL (with its token unless ``--no-token``), open a browser unless
    ``--no-browser``."""
    if not (STATIC / "index.html").is_file():
        raise RsmtError(f"{STATIC}: the studio page is not built (run `make studio-build`)")
    if not 0 <= args.port <= 65535:
        raise RsmtError(f"--port must be 0..65535, got {args.port}")
    studio = Studio(args.checkpoint, args.clips)
    try:
        server = make_server(studio, args.port, token=not getattr(args, "no_token", False))
    except OSError as e:
        raise RsmtError(f"--port {args.port}: cannot listen on 127.0.0.1 ({e.strerror or e})") from None
    url = server.url
    for s in studio.skipped:
        print(f"skipped {s}")
    print(f"rsmt studio: {url} ({len(studio.clips)} clips; Ctrl-C stops)", flush=True)
    if not args.no_browser:
        import webbrowser

        threading.Thread(target=webbrowser.open, args=(url,), daemon=True).start()
    try:
        server.serve_forever()
    except KeyboardInterrupt:
        pass
    finally:
        server.server_close()
    return 0
