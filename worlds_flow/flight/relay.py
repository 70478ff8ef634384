"""A loopback MAVLink relay for fault injection (the flight tests, `worlds bench fly`): a TCP
proxy between the actuator and SITL that forwards whole MAVLink frames, drops each with
probability ``loss`` (seeded), and can withhold everything for a while (a link cut: the TCP
connection stays up, nothing gets through). Binds 127.0.0.1 only."""

from __future__ import annotations

import contextlib
import random
import socket
import threading
import time


def _frames(buf: bytearray) -> list[bytes]:
    """Split complete MAVLink v1/v2 frames off the front of ``buf`` (garbage is skipped)."""
    out = []
    while buf:
        if buf[0] not in (0xFD, 0xFE):
            del buf[0]
            continue
        if len(buf) < 3:
            break
        n = buf[1]
        size = 12 + n + (13 if buf[2] & 1 else 0) if buf[0] == 0xFD else 8 + n
        if len(buf) < size:
            break
        out.append(bytes(buf[:size]))
        del buf[:size]
    return out


class Relay:
    """``with Relay(upstream_port, loss=0.1) as r: connect(r.url)``; ``r.cut(seconds)``."""

    def __init__(self, upstream_port: int, *, loss: float = 0.0, seed: int = 0,
                 cut_on: tuple[int, float] | None = None,
                 withhold_ids: frozenset[int] = frozenset()) -> None:
        self.upstream = ("127.0.0.1", upstream_port)
        # message ids from the client that never reach the vehicle (e.g. 44 MISSION_COUNT: a
        # vehicle that never takes a mission/fence upload)
        self.withhold_ids = withhold_ids
        self.loss = loss
        # (message id, seconds): the first such frame from the client starts a cut (e.g. 86,
        # SET_POSITION_TARGET_GLOBAL_INT: the link goes down once a leg has begun)
        self.cut_on = cut_on
        self.rng = random.Random(seed)
        self.cut_until = 0.0
        self.dropped = 0
        self.forwarded = 0
        self._lock = threading.Lock()
        self._stop = threading.Event()
        self._server = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
        self._server.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
        self._server.bind(("127.0.0.1", 0))
        self._server.listen(4)
        self._server.settimeout(0.2)
        self.port = self._server.getsockname()[1]
        self._threads: list[threading.Thread] = []
        self._socks: list[socket.socket] = []

    @property
    def url(self) -> str:
        return f"tcp:127.0.0.1:{self.port}"

    def cut(self, seconds: float) -> None:
        self.cut_until = time.monotonic() + seconds

    def _pass(self) -> bool:
        with self._lock:
            if time.monotonic() < self.cut_until or self.rng.random() < self.loss:
                self.dropped += 1
                return False
            self.forwarded += 1
            return True

    def _trigger(self, frame: bytes) -> bool:
        """Start a cut on the trigger message; False for a frame that is withheld."""
        msgid = int.from_bytes(frame[7:10], "little") if frame[0] == 0xFD else frame[5]
        if msgid in self.withhold_ids:
            with self._lock:
                self.dropped += 1
            return False
        if self.cut_on is None:
            return True
        if msgid == self.cut_on[0]:
            self.cut(self.cut_on[1])
            self.cut_on = None
        return True

    def _pump(self, src: socket.socket, dst: socket.socket, from_client: bool) -> None:
        buf = bytearray()
        src.settimeout(0.2)
        while not self._stop.is_set():
            try:
                data = src.recv(65536)
            except TimeoutError:
                continue
            except OSError:
                break
            if not data:
                break
            buf.extend(data)
            for f in _frames(buf):
                if from_client and not self._trigger(f):
                    continue
                if self._pass():
                    try:
                        dst.sendall(f)
                    except OSError:
                        return
        for s in (src, dst):
            with contextlib.suppress(OSError):
                s.shutdown(socket.SHUT_RDWR)

    def _accept(self) -> None:
        while not self._stop.is_set():
            try:
                client, _ = self._server.accept()
            except TimeoutError:
                continue
            except OSError:
                break
            up = socket.create_connection(self.upstream, timeout=5)
            self._socks += [client, up]
            for a, b, c in ((client, up, True), (up, client, False)):
                t = threading.Thread(target=self._pump, args=(a, b, c), daemon=True)
                t.start()
                self._threads.append(t)

    def __enter__(self) -> Relay:
        t = threading.Thread(target=self._accept, daemon=True)
        t.start()
        self._threads.append(t)
        return self

    def __exit__(self, *exc: object) -> None:
        self._stop.set()
        self._server.close()
        for s in self._socks:
            with contextlib.suppress(OSError):
                s.close()
        for t in self._threads:
            t.join(2)
