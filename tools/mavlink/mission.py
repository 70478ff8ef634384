"""The MAVLink mission protocol, both directions, with retries.

On a lossy link ArduPilot answers a late duplicate item with MISSION_ACK INVALID_SEQUENCE (not
final: it re-requests the item it wants) and cancels after ~8 s of silence (the upload restarts).

Upload: MISSION_COUNT, then answer each MISSION_REQUEST (ArduPilot) or MISSION_REQUEST_INT (PX4)
with MISSION_ITEM_INT, until MISSION_ACK; the count is resent when no request comes. ArduPilot's
item 0 is home, so its upload starts with a placeholder home item. Download: MISSION_REQUEST_LIST
-> MISSION_COUNT, MISSION_REQUEST_INT per seq -> MISSION_ITEM_INT (each retried), MISSION_ACK.
Items are `worlds_flow.planning.export.MissionItem` (seq from 0 = the first after home), so what
`export.mission_items` writes is exactly what is uploaded and compared on read-back.
"""

from __future__ import annotations

import queue
import time
from typing import Any

from worlds_flow.tools.mavlink.commands import CommandStats, ask
from worlds_flow.tools.mavlink.link import MAV, Link

from worlds_flow.errors import FlightError, LinkError
from worlds_flow.planning.export import MAV_CMD_NAV_WAYPOINT, MAV_FRAME_GLOBAL, MissionItem

MISSION_TYPE = MAV.MAV_MISSION_TYPE_MISSION
FENCE_TYPE = MAV.MAV_MISSION_TYPE_FENCE  # the same protocol carries the geofence (fence.py)


def _ack_name(t: int) -> str:
    e = MAV.enums["MAV_MISSION_RESULT"].get(t)
    return e.name if e is not None else str(t)


def _to_int(v: float) -> int:
    return int(round(v * 1e7))


class MissionClient:
    def __init__(self, link: Link, *, timeout_s: float = 2.0, retries: int = 5,
                 stats: CommandStats | None = None, mission_type: int = MISSION_TYPE) -> None:
        self.link = link
        self.mission_type = mission_type
        self.timeout_s = timeout_s
        self.retries = retries
        self.stats = stats or CommandStats()

    @property
    def home_slot(self) -> bool:
        """ArduPilot's item 0 is home, in the mission list only (not in fence or rally lists)."""
        return self.link.flavour == "ardupilot" and self.mission_type == MISSION_TYPE

    @property
    def what(self) -> str:
        return "fence upload" if self.mission_type == FENCE_TYPE else "mission upload"

    def _send_item(self, seq: int, it: MissionItem, current: int = 0) -> None:
        self.stats.sent["MISSION_ITEM_INT"] += 1
        self.link.send("mission_item_int_send", self.link.target_system,
                       self.link.target_component, seq, it.frame, it.command, current,
                       int(it.autocontinue), *it.params, _to_int(it.lat), _to_int(it.lon),
                       float(it.alt), self.mission_type)

    def upload(self, items: list[MissionItem],
               home: tuple[float, float, float] = (0.0, 0.0, 0.0)) -> int:
        """Upload ``items`` (home slot added for ArduPilot); returns the count sent."""
        wire = list(items)
        if self.home_slot:
            lat, lon, alt = home
            wire = [MissionItem(0, MAV_CMD_NAV_WAYPOINT, MAV_FRAME_GLOBAL, (0, 0, 0, 0), lat,
                                lon, alt)] + wire
        n = len(wire)
        deadline = time.monotonic() + self.timeout_s * (self.retries + 1) * max(2, n)
        with self.link.listen("MISSION_REQUEST", "MISSION_REQUEST_INT", "MISSION_ACK") as q:
            self._count(n)
            silent_tries = 0
            while True:
                if time.monotonic() > deadline:
                    raise LinkError(f"{self.what} of {n} items timed out",
                                    where=f"vehicle {self.link.url}", fix="check the link")
                try:
                    msg = q.get(timeout=self.timeout_s)
                except queue.Empty:
                    silent_tries += 1
                    if silent_tries > self.retries:
                        raise LinkError(f"{self.what}: no MISSION_REQUEST after "
                                        f"{silent_tries} tries", where=f"vehicle {self.link.url}",
                                        fix="check the link") from None
                    self.stats.retries["MISSION_COUNT"] += 1
                    self._count(n)  # ArduPilot/PX4 restart the transfer on a repeated count
                    continue
                silent_tries = 0
                if msg.get_type() == "MISSION_ACK":
                    if getattr(msg, "mission_type", 0) != self.mission_type:
                        continue
                    if msg.type == MAV.MAV_MISSION_INVALID_SEQUENCE:
                        # an item arrived out of order (a late duplicate on a lossy link): not
                        # final, ArduPilot re-requests the item it wants
                        self.stats.retries["MISSION_ITEM_INT"] += 1
                        continue
                    if msg.type == MAV.MAV_MISSION_OPERATION_CANCELLED and \
                            silent_tries < self.retries:
                        silent_tries += 1  # the vehicle gave up waiting: start over
                        self.stats.retries["MISSION_COUNT"] += 1
                        self._count(n)
                        continue
                    if msg.type != MAV.MAV_MISSION_ACCEPTED:
                        raise FlightError(f"{self.what} refused ({_ack_name(msg.type)})",
                                          where=f"vehicle {self.link.url}",
                                          fix="check item frames, commands and the vehicle's "
                                          "messages")
                    return n
                seq = int(msg.seq)
                if 0 <= seq < n:
                    self._send_item(seq, wire[seq])

    def _count(self, n: int) -> None:
        self.stats.sent["MISSION_COUNT"] += 1
        self.link.send("mission_count_send", self.link.target_system,
                       self.link.target_component, n, self.mission_type)

    def download(self) -> list[MissionItem]:
        """The vehicle's mission (without ArduPilot's home slot), read with MISSION_REQUEST_LIST."""
        with self.link.listen("MISSION_COUNT") as q:
            count_msg = self._ask(q, lambda: self.link.send(
                "mission_request_list_send", self.link.target_system,
                self.link.target_component, self.mission_type), "MISSION_REQUEST_LIST")
        n = int(count_msg.count)
        items: list[Any] = []
        with self.link.listen("MISSION_ITEM_INT") as q:
            for seq in range(n):
                def ask(seq: int = seq) -> None:
                    self.link.send("mission_request_int_send", self.link.target_system,
                                   self.link.target_component, seq, self.mission_type)
                items.append(self._ask(q, ask, "MISSION_REQUEST_INT", seq=seq))
        self.link.send("mission_ack_send", self.link.target_system, self.link.target_component,
                       MAV.MAV_MISSION_ACCEPTED, self.mission_type)
        out = [MissionItem(int(m.seq), int(m.command), int(m.frame),
                           (float(m.param1), float(m.param2), float(m.param3), float(m.param4)),
                           m.x / 1e7, m.y / 1e7, float(m.z), bool(m.autocontinue))
               for m in items]
        if self.home_slot and out:
            out = [MissionItem(it.seq - 1, it.command, it.frame, it.params, it.lat, it.lon,
                               it.alt, it.autocontinue) for it in out[1:]]
        return out

    def _ask(self, q: queue.Queue, send, what: str, seq: int | None = None):  # type: ignore[no-untyped-def,type-arg]
        m = ask(q, send, lambda m: getattr(m, "mission_type", 0) == self.mission_type
                and (seq is None or int(m.seq) == seq),
                tries=self.retries + 1, timeout_s=self.timeout_s, stats=self.stats, what=what)
        if m is not None:
            return m
        raise LinkError(f"{what}{'' if seq is None else f' {seq}'}: no answer after "
                        f"{self.retries + 1} tries", where=f"vehicle {self.link.url}",
                        fix="check the link")

    def clear(self) -> None:
        with self.link.listen("MISSION_ACK") as q:
            self._ask_ack(q)

    def _ask_ack(self, q: queue.Queue) -> None:  # type: ignore[type-arg]
        for _ in range(self.retries + 1):
            self.stats.sent["MISSION_CLEAR_ALL"] += 1
            self.link.send("mission_clear_all_send", self.link.target_system,
                           self.link.target_component, self.mission_type)
            try:
                q.get(timeout=self.timeout_s)
                return
            except queue.Empty:
                continue
        raise LinkError("MISSION_CLEAR_ALL: no MISSION_ACK", where=f"vehicle {self.link.url}",
                        fix="check the link")


_INT_FRAMES = {5: 0, 6: 3, 11: 10}  # *_INT frame numbers mean the same as their float twins


def same_items(a: list[MissionItem], b: list[MissionItem], *, tol_deg: float = 2e-7,
               tol_alt: float = 0.01) -> bool:
    """Equal as the wire carries them (lat/lon at 1e-7 degrees, altitude as float32)."""
    if len(a) != len(b):
        return False
    for x, y in zip(a, b, strict=True):
        fx, fy = _INT_FRAMES.get(x.frame, x.frame), _INT_FRAMES.get(y.frame, y.frame)
        if (x.seq, x.command, fx, x.autocontinue) != (y.seq, y.command, fy, y.autocontinue):
            return False
        if abs(x.lat - y.lat) > tol_deg or abs(x.lon - y.lon) > tol_deg or \
                abs(x.alt - y.alt) > tol_alt:
            return False
        if any(abs(p - q) > 1e-3 for p, q in zip(x.params, y.params, strict=True)):
            return False
    return True
