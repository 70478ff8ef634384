"""Commands with acknowledgements: COMMAND_LONG / COMMAND_INT wait for their COMMAND_ACK (bounded
tries), modes are confirmed from the heartbeat, and a refusal is a `FlightError` naming the
command, the MAV_RESULT and what the vehicle said about it (STATUSTEXT), never a silent hang."""

from __future__ import annotations

import queue
import time
from collections import Counter
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

from worlds_flow.tools.mavlink.link import MAV, Link, Telemetry

from worlds_flow.errors import FlightError, LinkError

ARDUCOPTER_MODES = {"STABILIZE": 0, "AUTO": 3, "GUIDED": 4, "LOITER": 5, "RTL": 6, "LAND": 9,
                    "BRAKE": 17}
# PX4 custom_mode = main_mode << 16 | sub_mode << 24 (px4_custom_mode.h)
PX4_MODES = {"AUTO": (4 << 16) | (4 << 24), "GUIDED": (4 << 16) | (3 << 24),
             "RTL": (4 << 16) | (5 << 24), "LAND": (4 << 16) | (6 << 24)}


CONFIRMED = object()  # a command seen to take effect in telemetry before its ACK arrived


def result_name(result: int | None) -> str:
    if result is None:
        return "no COMMAND_ACK"
    entry = MAV.enums["MAV_RESULT"].get(result)
    return entry.name if entry is not None else str(result)


def command_name(cmd: int) -> str:
    entry = MAV.enums["MAV_CMD"].get(cmd)
    return entry.name if entry is not None else str(cmd)


@dataclass
class CommandStats:
    """Commands sent and retried, per command name (for the trace and `worlds bench fly`)."""

    sent: Counter[str] = field(default_factory=Counter)
    retries: Counter[str] = field(default_factory=Counter)

    def as_dict(self) -> dict[str, object]:
        return {"sent": dict(self.sent), "retries": dict(self.retries),
                "total": sum(self.sent.values()), "total_retries": sum(self.retries.values())}


def ask(q: queue.Queue, send: Callable[[], None], accept: Callable[[Any], bool], *,  # type: ignore[type-arg]
        tries: int, timeout_s: float, stats: CommandStats, what: str) -> Any | None:
    """Send, then wait up to ``timeout_s`` on ``q`` for a message ``accept`` takes; ``tries``
    times in all, counted in ``stats`` under ``what``. None when no try was answered: the caller
    names the error (it knows what the request was). The one request/answer loop of the mission
    and parameter protocols."""
    for k in range(tries):
        stats.sent[what] += 1
        if k:
            stats.retries[what] += 1
        send()
        end = time.monotonic() + timeout_s
        while (left := end - time.monotonic()) > 0:
            try:
                m = q.get(timeout=left)
            except queue.Empty:
                break
            if accept(m):
                return m
    return None


class Commander:
    """Sends commands on a `Link` and waits for the vehicle's answer."""

    def __init__(self, link: Link, *, timeout_s: float = 3.0, retries: int = 3) -> None:
        self.link = link
        self.timeout_s = timeout_s
        self.retries = retries
        self.stats = CommandStats()

    def _denied(self, what: str, result: int | None, since: float) -> FlightError:
        time.sleep(0.2)  # the vehicle sends its reason just before/after the ACK
        texts = self.link.statustexts_since(since - 0.5)
        said = f"; vehicle said: {' | '.join(texts[-4:])}" if texts else ""
        return FlightError(f"{what} refused ({result_name(result)}){said}",
                           where=f"vehicle {self.link.url}",
                           fix="see the vehicle's message; pre-arm checks, mode and position "
                           "limits are the usual causes")

    def long(self, cmd: int, *params: float, retries: int | None = None,
             accept_in_progress: bool = True, raise_on_deny: bool = True,
             confirm: Callable[[Telemetry], bool] | None = None) -> int:
        """COMMAND_LONG, retried (confirmation counter incremented) until a COMMAND_ACK for it,
        or until ``confirm(telemetry)`` shows it took effect (a lost ACK must not cost a retry
        round: at SITL speedup 10 one wall second is ten of the vehicle's)."""
        p = [float(x) for x in params] + [0.0] * (7 - len(params))
        name = command_name(cmd)
        tries = 1 + (self.retries if retries is None else retries)
        t0 = time.monotonic()
        with self.link.listen("COMMAND_ACK") as q:
            for k in range(tries):
                self.stats.sent[name] += 1
                if k:
                    self.stats.retries[name] += 1
                self.link.send("command_long_send", self.link.target_system,
                               self.link.target_component, cmd, k, *p)
                ack = self._wait_ack(q, cmd, confirm)
                if ack is CONFIRMED:
                    return int(MAV.MAV_RESULT_ACCEPTED)
                if ack is None:
                    continue
                ok = ack.result == MAV.MAV_RESULT_ACCEPTED or (
                    accept_in_progress and ack.result == MAV.MAV_RESULT_IN_PROGRESS)
                if not ok and raise_on_deny:
                    raise self._denied(name, int(ack.result), t0)
                return int(ack.result)
        raise LinkError(f"{name}: no COMMAND_ACK after {tries} tries of "
                        f"{self.timeout_s:g} s", where=f"vehicle {self.link.url}",
                        fix="check the link (packet loss, wrong system id) and retry")

    def int_(self, cmd: int, frame: int, params: tuple[float, float, float, float],
             x: int, y: int, z: float) -> int:
        """COMMAND_INT (DO_REPOSITION and friends), retried until its COMMAND_ACK."""
        name = command_name(cmd)
        t0 = time.monotonic()
        with self.link.listen("COMMAND_ACK") as q:
            for k in range(1 + self.retries):
                self.stats.sent[name] += 1
                if k:
                    self.stats.retries[name] += 1
                self.link.send("command_int_send", self.link.target_system,
                               self.link.target_component, frame, cmd, 0, 0, *params, x, y, z)
                ack = self._wait_ack(q, cmd)
                if ack is None:
                    continue
                if ack.result != MAV.MAV_RESULT_ACCEPTED:
                    raise self._denied(name, int(ack.result), t0)
                return int(ack.result)
        raise LinkError(f"{name}: no COMMAND_ACK", where=f"vehicle {self.link.url}",
                        fix="check the link and retry")

    def _wait_ack(self, q: queue.Queue, cmd: int,  # type: ignore[type-arg]
                  confirm: Callable[[Telemetry], bool] | None = None) -> Any:
        end = time.monotonic() + self.timeout_s
        while (left := end - time.monotonic()) > 0:
            try:
                ack = q.get(timeout=min(left, 0.05))
            except queue.Empty:
                if confirm is not None:
                    with self.link.lock:
                        if confirm(self.link.tel):
                            return CONFIRMED
                continue
            if ack.command == cmd:
                return ack
        return None

    # --- modes, arming ----------------------------------------------------------------------
    def mode_number(self, name: str) -> int:
        table = PX4_MODES if self.link.flavour == "px4" else ARDUCOPTER_MODES
        if name not in table:
            raise FlightError(f"mode {name} is not known for {self.link.flavour}",
                              where="set_mode", fix=f"use one of {', '.join(table)}")
        return table[name]

    def set_mode(self, name: str) -> None:
        """MAV_CMD_DO_SET_MODE (ACK'd), then confirmed from the heartbeat's custom_mode."""
        mode = self.mode_number(name)
        if self.link.tel.custom_mode == mode:
            return
        flag = MAV.MAV_MODE_FLAG_CUSTOM_MODE_ENABLED
        if self.link.flavour == "px4":
            main, sub = (mode >> 16) & 0xFF, (mode >> 24) & 0xFF
            self.long(MAV.MAV_CMD_DO_SET_MODE, flag, main, sub)
        else:
            self.long(MAV.MAV_CMD_DO_SET_MODE, flag, mode, confirm=lambda t: t.custom_mode == mode)
        if not self.link.until(lambda t: t.custom_mode == mode, 10.0, wall_s=10.0):
            raise FlightError(f"mode {name} acknowledged but not entered (heartbeat still shows "
                              f"custom_mode {self.link.tel.custom_mode})",
                              where=f"vehicle {self.link.url}", fix="check the vehicle's mode")

    def arm(self, *, attempts: int = 1) -> None:
        """Arm (pre-arm refusals retried ``attempts`` times, 1 s apart, then reported)."""
        for k in range(attempts):
            res = self.long(MAV.MAV_CMD_COMPONENT_ARM_DISARM, 1, raise_on_deny=k == attempts - 1,
                            confirm=lambda t: t.armed)
            if res == MAV.MAV_RESULT_ACCEPTED:
                break
            time.sleep(1.0)
        if not self.link.until(lambda t: t.armed, 5.0, wall_s=5.0):
            raise FlightError("arm acknowledged but the heartbeat does not show armed",
                              where=f"vehicle {self.link.url}", fix="check pre-arm messages")

    def disarm(self) -> None:
        self.long(MAV.MAV_CMD_COMPONENT_ARM_DISARM, 0, confirm=lambda t: not t.armed)
