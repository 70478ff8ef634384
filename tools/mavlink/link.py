"""One MAVLink link to one vehicle: a pymavlink connection, a reader thread that keeps the
latest telemetry and sends the GCS heartbeat, the flight's .tlog, waits with deadlines, and
link-loss detection (no vehicle heartbeat for ``link_timeout_s``) with reconnection.

Everything that waits for the vehicle goes through `Link.listen` (a queue of the message types
asked for, subscribed *before* the command is sent, so no answer is missed) or `Link.until` (a
condition on telemetry with both a simulated-time and a wall-clock bound). Times the autopilot
reports (``time_boot_ms``) give the simulated clock: at SITL --speedup 10, 40 simulated seconds
pass in 4 wall seconds, and flight bounds are written in the vehicle's time.
"""

from __future__ import annotations

import contextlib
import os
import queue
import threading
import time
from collections import deque
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

os.environ.setdefault("MAVLINK20", "1")
from pymavlink import mavutil  # noqa: E402  (LGPL: imported, never vendored)

from worlds_flow.errors import LinkError  # noqa: E402

MAV = mavutil.mavlink
GCS_SYSTEM, GCS_COMPONENT = 255, 190
# What the actuator watches, at modest rates (Hz in the vehicle's time).
STREAMS: tuple[tuple[int, float], ...] = (
    (MAV.MAVLINK_MSG_ID_GLOBAL_POSITION_INT, 4.0),
    (MAV.MAVLINK_MSG_ID_EKF_STATUS_REPORT, 1.0),
    (MAV.MAVLINK_MSG_ID_GPS_RAW_INT, 1.0),
    (MAV.MAVLINK_MSG_ID_SYS_STATUS, 1.0),
)

STREAM_STALE_S = 3.0  # a watched message unseen this long (wall) is asked for again


@dataclass
class Telemetry:
    """Latest vehicle state seen on the link (read under `Link.lock`)."""

    heartbeat: Any = None
    position: Any = None  # GLOBAL_POSITION_INT
    ekf_flags: int = 0
    gps_fix: int = 0
    battery_pct: int = -1
    boot_ms: int = 0
    last_heartbeat_wall: float = 0.0
    statustexts: deque[tuple[float, int, str]] = field(default_factory=lambda: deque(maxlen=64))

    @property
    def armed(self) -> bool:
        hb = self.heartbeat
        return hb is not None and bool(hb.base_mode & MAV.MAV_MODE_FLAG_SAFETY_ARMED)

    @property
    def custom_mode(self) -> int | None:
        return None if self.heartbeat is None else int(self.heartbeat.custom_mode)

    @property
    def rel_alt_m(self) -> float:
        return self.position.relative_alt / 1000.0 if self.position is not None else 0.0

    @property
    def lat_lon(self) -> tuple[float, float] | None:
        p = self.position
        return None if p is None else (p.lat / 1e7, p.lon / 1e7)


class Link:
    """A connection to one vehicle (system/component from its first heartbeat)."""

    def __init__(self, url: str, *, tlog: Path | None = None, link_timeout_s: float = 3.0,
                 connect_timeout_s: float = 30.0) -> None:
        self.url = url
        self.tlog_path = tlog
        self.link_timeout_s = link_timeout_s
        self.connect_timeout_s = connect_timeout_s
        self.tel = Telemetry()
        self.lock = threading.RLock()
        self._send_lock = threading.Lock()
        self._subs: list[tuple[frozenset[str], queue.Queue[Any]]] = []
        self._stop = threading.Event()
        self._thread: threading.Thread | None = None
        self._tlog: Any = None
        self._eof = False
        self.conn: Any = None
        self.target_system = 1
        self.target_component = 1
        self.autopilot = MAV.MAV_AUTOPILOT_ARDUPILOTMEGA
        self.vehicle_type = MAV.MAV_TYPE_QUADROTOR
        self.lost_since: float | None = None
        self.outages: list[dict[str, float]] = []  # {start, end, seconds} (wall, since open)
        self.sent = 0
        self.received = 0
        self._seen: dict[int, float] = {}  # message id -> wall time last received
        self._t0 = time.monotonic()

    # --- connection -------------------------------------------------------------------------
    @property
    def flavour(self) -> str:
        return "px4" if self.autopilot == MAV.MAV_AUTOPILOT_PX4 else "ardupilot"

    def _connect_once(self) -> Any:
        kw: dict[str, Any] = {"source_system": GCS_SYSTEM, "source_component": GCS_COMPONENT}
        if self.url.startswith("tcp:"):
            kw["retries"] = 0
        conn = mavutil.mavlink_connection(self.url, **kw)
        if self.url.startswith("tcp:"):
            conn.handle_eof = self._on_eof  # no reconnect-print loop: the reader reconnects
            conn.handle_disconnect = self._on_eof
        if self._tlog is not None:
            conn.logfile = self._tlog
        return conn

    def _on_eof(self) -> None:
        self._eof = True

    def open(self) -> Link:
        """Connect (bounded retries), wait for the vehicle's heartbeat, request the streams."""
        if self.tlog_path is not None:
            self.tlog_path.parent.mkdir(parents=True, exist_ok=True)
            self._tlog = open(self.tlog_path, "ab")  # noqa: SIM115 (closed in close())
        end = time.monotonic() + self.connect_timeout_s
        last: Exception | None = None
        while self.conn is None:
            try:
                self.conn = self._connect_once()
            except OSError as e:
                last = e
                if time.monotonic() > end:
                    raise LinkError(f"cannot connect to {self.url} ({e})", where="--connect",
                                    fix="check the URL and that the vehicle/SITL is up") from None
                time.sleep(0.5)
        del last
        hb = None
        while hb is None:
            if time.monotonic() > end:
                self.close()
                raise LinkError(f"no HEARTBEAT from a vehicle on {self.url} in "
                                f"{self.connect_timeout_s:.0f} s", where="--connect",
                                fix="check the URL (TCP port 5760+10*I for SITL -I I)")
            self.conn.mav.heartbeat_send(MAV.MAV_TYPE_GCS, MAV.MAV_AUTOPILOT_INVALID, 0, 0, 0)
            m = self.conn.recv_match(type="HEARTBEAT", blocking=True, timeout=0.5)
            if m is not None and m.type != MAV.MAV_TYPE_GCS and m.autopilot != \
                    MAV.MAV_AUTOPILOT_INVALID:
                hb = m
        self.target_system, self.target_component = hb.get_srcSystem(), hb.get_srcComponent()
        self.autopilot, self.vehicle_type = int(hb.autopilot), int(hb.type)
        with self.lock:
            self.tel.heartbeat = hb
            self.tel.last_heartbeat_wall = time.monotonic()
        self._thread = threading.Thread(target=self._reader, name="mavlink-reader", daemon=True)
        self._thread.start()
        self.request_streams()
        # the vehicle's clock (time_boot_ms) before any simulated-time bound is measured: a
        # vehicle booted long ago must not look as if all its time had just passed
        clock_end = time.monotonic() + min(10.0, self.connect_timeout_s)
        while self.sim_time_s() == 0.0 and time.monotonic() < clock_end:
            time.sleep(0.02)
        return self

    def request_streams(self, only: set[int] | None = None) -> None:
        """SET_MESSAGE_INTERVAL for the watched messages (the reader re-asks for any that stop
        arriving: a request can be lost, or come before the autopilot listens)."""
        for msg_id, hz in STREAMS:
            if only is not None and msg_id not in only:
                continue
            self.send("command_long_send", self.target_system, self.target_component,
                      MAV.MAV_CMD_SET_MESSAGE_INTERVAL, 0, msg_id, 1e6 / hz, 0, 0, 0, 0, 0)

    def close(self) -> None:
        self._stop.set()
        if self._thread is not None:
            self._thread.join(3)
        if self.conn is not None:
            with contextlib.suppress(Exception):
                self.conn.close()
        if self._tlog is not None:
            with contextlib.suppress(Exception):
                self._tlog.close()
            self._tlog = None

    # --- reader -----------------------------------------------------------------------------
    def _reader(self) -> None:
        last_hb_sent = 0.0
        last_reconnect = 0.0
        while not self._stop.is_set():
            now = time.monotonic()
            if now - last_hb_sent >= 1.0:
                last_hb_sent = now
                self.send("heartbeat_send", MAV.MAV_TYPE_GCS, MAV.MAV_AUTOPILOT_INVALID, 0, 0, 0)
                missing = {m for m, _hz in STREAMS
                           if now - self._seen.get(m, self._t0) > STREAM_STALE_S}
                if missing and self.link_ok():
                    self.request_streams(missing)
            self._watch_link(now)
            if self._eof and now - last_reconnect >= 1.0:
                last_reconnect = now
                self._reconnect()
                continue
            try:
                msg = self.conn.recv_match(blocking=True, timeout=0.1)
            except (OSError, ValueError):
                self._eof = True
                time.sleep(0.1)
                continue
            if msg is not None and msg.get_type() != "BAD_DATA":
                self._handle(msg)

    def _reconnect(self) -> None:
        """TCP peer closed: try once to reconnect (the reader retries every second)."""
        try:
            conn = self._connect_once()
        except OSError:
            return
        old, self.conn, self._eof = self.conn, conn, False
        with contextlib.suppress(Exception):
            old.close()
        self.request_streams()

    def _watch_link(self, now: float) -> None:
        with self.lock:
            silent = now - self.tel.last_heartbeat_wall
        if self.lost_since is None and silent > self.link_timeout_s:
            self.lost_since = now - silent

    def _handle(self, msg: Any) -> None:
        t = msg.get_type()
        if msg.get_srcSystem() != self.target_system:
            return
        self.received += 1
        self._seen[msg.get_msgId()] = time.monotonic()
        with self.lock:
            tel = self.tel
            if t == "HEARTBEAT":
                if msg.get_srcComponent() == self.target_component and \
                        msg.type != MAV.MAV_TYPE_GCS:
                    tel.heartbeat = msg
                    tel.last_heartbeat_wall = time.monotonic()
                    if self.lost_since is not None:
                        end = time.monotonic()
                        self.outages.append({
                            "start_s": round(self.lost_since - self._t0, 2),
                            "end_s": round(end - self._t0, 2),
                            "seconds": round(end - self.lost_since, 2)})
                        self.lost_since = None
            elif t == "GLOBAL_POSITION_INT":
                tel.position = msg
            elif t == "EKF_STATUS_REPORT":
                tel.ekf_flags = int(msg.flags)
            elif t == "GPS_RAW_INT":
                tel.gps_fix = int(msg.fix_type)
            elif t == "SYS_STATUS":
                tel.battery_pct = int(msg.battery_remaining)
            elif t == "STATUSTEXT":
                tel.statustexts.append((time.monotonic(), int(msg.severity), str(msg.text)))
            boot = getattr(msg, "time_boot_ms", None)
            if isinstance(boot, int) and boot > tel.boot_ms:
                tel.boot_ms = boot
            subs = [q for types, q in self._subs if t in types]
        for q in subs:
            q.put(msg)

    # --- sending and waiting ----------------------------------------------------------------
    def send(self, method: str, *args: Any) -> None:
        """``conn.mav.<method>(*args)``, serialised (the reader thread sends heartbeats)."""
        with self._send_lock:
            try:
                getattr(self.conn.mav, method)(*args)
                self.sent += 1
            except OSError:
                self._eof = True

    @contextlib.contextmanager
    def listen(self, *types: str) -> Iterator[queue.Queue[Any]]:
        """A queue that receives every message of these types while the block runs."""
        q: queue.Queue[Any] = queue.Queue()
        entry = (frozenset(types), q)
        with self.lock:
            self._subs.append(entry)
        try:
            yield q
        finally:
            with self.lock:
                self._subs.remove(entry)

    def sim_time_s(self) -> float:
        with self.lock:
            return self.tel.boot_ms / 1000.0

    def until(self, cond: Callable[[Telemetry], bool], sim_s: float, *,
              wall_s: float | None = None, every: Callable[[], None] | None = None,
              every_s: float = 1.0, abort: Callable[[], None] | None = None) -> bool:
        """Wait until ``cond(telemetry)``; False after ``sim_s`` of vehicle time or ``wall_s``
        wall seconds (default: ``sim_s`` + 10, i.e. as slow as speedup 1), whichever first.
        ``every`` is called every ``every_s`` wall seconds (resend a target); ``abort`` may raise
        (operator abort, link loss, battery floor) and is checked on each poll."""
        t_sim0 = self.sim_time_s()
        end = time.monotonic() + (wall_s if wall_s is not None else sim_s + 10.0)
        last = 0.0
        while True:
            with self.lock:
                if cond(self.tel):
                    return True
            now = time.monotonic()
            sim = self.sim_time_s()
            if t_sim0 == 0.0:  # no vehicle clock yet: start counting at its first reading
                t_sim0 = sim
            if now > end or sim - t_sim0 > sim_s:
                return False
            if abort is not None:
                abort()
            if every is not None and now - last >= every_s:
                last = now
                every()
            time.sleep(0.02)

    def statustexts_since(self, t: float) -> list[str]:
        with self.lock:
            return [txt for ts, _sev, txt in self.tel.statustexts if ts >= t]

    def link_ok(self) -> bool:
        return self.lost_since is None

    def wall_since_open(self) -> float:
        return time.monotonic() - self._t0
