"""The dashboard's web server (standard library only, localhost by default).

Routes:

- ``GET /``, ``/dashboard.js``, ``/dashboard.css``: the page (``dashboards/static``;
  no external resource, it works without a network).
- ``GET /api/meta``: run name, mode, the network's lanes and junctions, ``d_min``
  and, in a replay, the time range.
- ``GET /api/frame``: the latest :meth:`~dashboards.model.Board.frame`.
- ``GET /api/stream``: the same frames as Server-Sent Events, at most ``fps`` per
  second and only when something changed.
- ``GET /api/paths``: the automated vehicles' reference paths.
- ``POST /api/control`` (replay only): ``{"action": "play"|"pause"|"seek"|"speed",
  "t": s, "speed": x}``.
"""

from __future__ import annotations

import json
import logging
import math
import socket
import sys
import threading
from http import HTTPStatus
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from pathlib import Path

from dashboards.model import Board
from dashboards.replay import ReplaySource

log = logging.getLogger(__name__)

STATIC = Path(__file__).resolve().parent / "static"
FILES = {
    "/": ("index.html", "text/html; charset=utf-8"),
    "/index.html": ("index.html", "text/html; charset=utf-8"),
    "/dashboard.js": ("dashboard.js", "text/javascript; charset=utf-8"),
    "/dashboard.css": ("dashboard.css", "text/css; charset=utf-8"),
}
MAX_BODY = 4096  # bytes of a control request


def _json_bytes(data: object) -> bytes:
    return json.dumps(data, allow_nan=False, separators=(",", ":")).encode()


class DashboardServer(ThreadingHTTPServer):
    """Serves ``board`` with ``meta``; ``replay`` (a ReplaySource) enables /api/control."""

    daemon_threads = True
    allow_reuse_address = True

    def __init__(
        self,
        address: tuple[str, int],
        board: Board,
        meta: dict,
        replay: ReplaySource | None = None,
        fps: float = 10.0,
    ) -> None:
        if not (math.isfinite(fps) and fps > 0):
            raise ValueError(f"--fps {fps!r}: expected a positive number")
        super().__init__(address, _Handler)
        self.board, self.meta, self.replay, self.fps = board, meta, replay, fps
        self.stopping = threading.Event()
        self.meta_bytes = _json_bytes(meta)

    @property
    def url(self) -> str:
        host, port = self.server_address[:2]
        host = host.decode() if isinstance(host, bytes) else host
        return f"http://{host}:{port}/"

    def shutdown(self) -> None:
        self.stopping.set()
        super().shutdown()

    def handle_error(
        self, request: socket.socket | tuple[bytes, socket.socket], client_address: tuple[str, int]
    ) -> None:
        """A browser that goes away mid-response is normal: one debug line, no traceback."""
        if isinstance(sys.exc_info()[1], (BrokenPipeError, ConnectionResetError)):
            log.debug("dashboard http: %s went away", client_address)
            return
        super().handle_error(request, client_address)


class _Handler(BaseHTTPRequestHandler):
    server: DashboardServer
    protocol_version = "HTTP/1.1"

    def log_message(self, format: str, *args: object) -> None:
        log.debug("dashboard http: " + format, *args)

    def _send(self, status: int, body: bytes, ctype: str = "application/json") -> None:
        self.send_response(status)
        self.send_header("Content-Type", ctype)
        self.send_header("Content-Length", str(len(body)))
        self.send_header("Cache-Control", "no-store")
        self.end_headers()
        self.wfile.write(body)

    def _error(self, status: int, text: str) -> None:
        self._send(status, _json_bytes({"error": text}))

    def do_GET(self) -> None:
        path = self.path.split("?", 1)[0]
        if path in FILES:
            name, ctype = FILES[path]
            self._send(HTTPStatus.OK, (STATIC / name).read_bytes(), ctype)
        elif path == "/api/meta":
            self._send(HTTPStatus.OK, self.server.meta_bytes)
        elif path == "/api/frame":
            self._send(HTTPStatus.OK, _json_bytes(self._frame()))
        elif path == "/api/paths":
            self._send(HTTPStatus.OK, _json_bytes(self.server.board.path_data()))
        elif path == "/api/stream":
            self._stream()
        elif path == "/favicon.ico":
            self._send(HTTPStatus.NO_CONTENT, b"", "image/x-icon")
        else:
            self._error(HTTPStatus.NOT_FOUND, f"{path}: no such page (try / or /api/frame)")

    def do_POST(self) -> None:
        path = self.path.split("?", 1)[0]
        if path != "/api/control":
            self._error(HTTPStatus.NOT_FOUND, f"{path}: no such endpoint (POST /api/control)")
            return
        if self.server.replay is None:
            self._error(HTTPStatus.CONFLICT, "live dashboard: play/pause/seek need --replay")
            return
        try:
            length = int(self.headers.get("Content-Length", "0"))
            if not 0 < length <= MAX_BODY:
                raise ValueError(f"body of {length} bytes: expected 1 to {MAX_BODY}")
            body = json.loads(self.rfile.read(length))
            if not isinstance(body, dict):
                raise ValueError("expected a JSON object")
            status = self.server.replay.control(
                str(body.get("action", "")),
                t=None if body.get("t") is None else float(body["t"]),
                speed=None if body.get("speed") is None else float(body["speed"]),
            )
        except (ValueError, TypeError) as exc:
            self._error(HTTPStatus.BAD_REQUEST, f"/api/control: {exc}")
            return
        self._send(HTTPStatus.OK, _json_bytes(status))

    def _frame(self, trail_since: int | None = None) -> dict:
        if self.server.replay is not None:
            return self.server.replay.frame(lambda: self.server.board.frame(trail_since))
        return self.server.board.frame(trail_since)

    def _stream(self) -> None:
        self.send_response(HTTPStatus.OK)
        self.send_header("Content-Type", "text/event-stream")
        self.send_header("Cache-Control", "no-store")
        self.send_header("Connection", "close")
        self.end_headers()
        self.close_connection = True
        period = 1.0 / self.server.fps
        last = None
        # live: trail points since the last frame of this page (none yet: all kept);
        # a replay's page draws trails from the frames' poses
        trail_since = -1 if self.server.replay is None else None
        try:
            while not self.server.stopping.wait(period):
                frame = self._frame(trail_since)
                if trail_since is not None:
                    trail_since = frame["trail_seq"]
                sig = (frame["step"], frame["ended"], frame["paths_version"], frame.get("replay"))
                if sig == last and not frame.get("trail"):
                    self.wfile.write(b": idle\n\n")  # keeps the connection checked
                else:
                    last = sig
                    self.wfile.write(b"data: " + _json_bytes(frame) + b"\n\n")
                self.wfile.flush()
        except (BrokenPipeError, ConnectionResetError):
            return
