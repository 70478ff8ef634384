"""Autopilot parameters over MAVLink: PARAM_SET answered by PARAM_VALUE (the vehicle echoes what
it stored), PARAM_REQUEST_READ for read-back; each try bounded, retried, a missing or different
answer is an error naming the parameter. ArduPilot carries every value as a float; PX4 packs
integer parameters bytewise into the float field (MAV_PROTOCOL_CAPABILITY_PARAM_ENCODE_BYTEWISE),
so the flavour picks the encoding."""

from __future__ import annotations

import struct

from worlds_flow.tools.mavlink.commands import CommandStats, ask
from worlds_flow.tools.mavlink.link import MAV, Link

from worlds_flow.errors import FlightError, LinkError

INT_TYPES = (MAV.MAV_PARAM_TYPE_INT8, MAV.MAV_PARAM_TYPE_INT16, MAV.MAV_PARAM_TYPE_INT32,
             MAV.MAV_PARAM_TYPE_UINT8, MAV.MAV_PARAM_TYPE_UINT16, MAV.MAV_PARAM_TYPE_UINT32)


def _name(p: object) -> str:
    return p.decode(errors="replace").rstrip("\0") if isinstance(p, bytes) else str(p).rstrip("\0")


class ParamClient:
    def __init__(self, link: Link, *, timeout_s: float = 1.5, retries: int = 3,
                 stats: CommandStats | None = None) -> None:
        self.link = link
        self.timeout_s = timeout_s
        self.retries = retries
        self.stats = stats or CommandStats()

    def _encode(self, value: float, ptype: int) -> float:
        if self.link.flavour == "px4" and ptype in INT_TYPES:
            return float(struct.unpack("<f", struct.pack("<i", int(value)))[0])
        return float(value)

    def _decode(self, msg: object) -> float:
        v, t = float(msg.param_value), int(msg.param_type)  # type: ignore[attr-defined]
        if self.link.flavour == "px4" and t in INT_TYPES:
            return float(struct.unpack("<i", struct.pack("<f", v))[0])
        return v

    def _exchange(self, name: str, send, what: str) -> object:  # type: ignore[no-untyped-def]
        with self.link.listen("PARAM_VALUE") as q:
            m = ask(q, send, lambda m: _name(m.param_id) == name, tries=self.retries + 1,
                    timeout_s=self.timeout_s, stats=self.stats, what=what)
        if m is not None:
            return m
        raise LinkError(f"{what} {name}: no PARAM_VALUE after {self.retries + 1} tries",
                        where=f"vehicle {self.link.url}",
                        fix="check the link; an unknown parameter name is not answered either "
                        "(check it exists on this firmware)")

    def get(self, name: str) -> float:
        m = self._exchange(name, lambda: self.link.send(
            "param_request_read_send", self.link.target_system, self.link.target_component,
            name.encode(), -1), "PARAM_REQUEST_READ")
        return self._decode(m)

    def set(self, name: str, value: float, *, ptype: int = MAV.MAV_PARAM_TYPE_REAL32,
            tol: float = 1e-3) -> float:
        """Set and confirm from the echoed PARAM_VALUE; returns the value the vehicle stored."""
        wire = self._encode(value, ptype)
        m = self._exchange(name, lambda: self.link.send(
            "param_set_send", self.link.target_system, self.link.target_component,
            name.encode(), wire, ptype), "PARAM_SET")
        got = self._decode(m)
        if abs(got - value) > tol:
            raise FlightError(f"parameter {name} set to {value:g} but the vehicle kept {got:g}",
                              where=f"vehicle {self.link.url}",
                              fix="the value may be out of the parameter's range on this firmware")
        return got
