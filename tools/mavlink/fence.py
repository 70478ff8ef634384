"""The geofence loaded into the autopilot, so it holds even if our process dies mid-flight.

`Geofence` (geofence.py) is what our side checks before upload and before every target; this
module gives the vehicle the same fence: the AOI polygon as MAV_MISSION_TYPE_FENCE items
(MAV_CMD_NAV_FENCE_POLYGON_VERTEX_INCLUSION, param1 = vertex count) over the mission protocol
(`MissionClient` with the fence type), the altitude ceiling and breach action as parameters, then
read back (MISSION_REQUEST_LIST of the fence, PARAM_REQUEST_READ) and compared before arming.

ArduPilot 4.6 (libraries/AC_Fence/AC_Fence.h, .cpp): FENCE_TYPE bitmask 1 = max altitude,
2 = circle, 4 = polygon, 8 = min altitude; FENCE_ACTION 0 report only, 1 RTL (else land),
2 always land, 4 brake (else land); FENCE_ALT_MAX metres above home; FENCE_ENABLE 1 turns the
configured fences on. PX4 (written from its docs, never flown here): the uploaded polygon is the
fence, GF_ACTION 2 hold / 3 return / 5 land, GF_MAX_VER_DIST the ceiling.
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from typing import Any

import numpy as np
from worlds_flow.tools.mavlink.commands import CommandStats
from worlds_flow.tools.mavlink.geofence import Geofence
from worlds_flow.tools.mavlink.link import MAV, Link
from worlds_flow.tools.mavlink.mission import FENCE_TYPE, MissionClient
from worlds_flow.tools.mavlink.params import ParamClient

from worlds_flow.errors import FlightError
from worlds_flow.geo import LocalFrame
from worlds_flow.planning.export import MAV_FRAME_GLOBAL, MissionItem

VERTEX_INCLUSION = int(MAV.MAV_CMD_NAV_FENCE_POLYGON_VERTEX_INCLUSION)  # 5001
ARDU_TYPE_ALT_MAX, ARDU_TYPE_POLYGON = 1, 4
ARDU_ACTIONS = {"rtl": 1, "land": 2, "brake": 4}
PX4_ACTIONS = {"rtl": 3, "land": 5, "brake": 2}
VERTEX_TOL_DEG = 1e-7


@dataclass(frozen=True)
class VehicleFencePlan:
    """What is sent: polygon vertices (lat, lon) and parameters (name -> (value, MAV type))."""

    vertices: tuple[tuple[float, float], ...]
    alt_max_m: float
    params: tuple[tuple[str, float, int], ...]

    def items(self) -> list[MissionItem]:
        n = float(len(self.vertices))
        return [MissionItem(k, VERTEX_INCLUSION, MAV_FRAME_GLOBAL, (n, 0.0, 0.0, 0.0), lat, lon,
                            0.0) for k, (lat, lon) in enumerate(self.vertices)]


def fence_plan(fence: Geofence, frame: LocalFrame, *, flavour: str, action: str,
               alt_headroom_m: float) -> VehicleFencePlan:
    """The vehicle's fence for our `Geofence`: its polygon in WGS84, ceiling = the contract's
    alt_max plus headroom (the position controller overshoots a target at the ceiling by a
    little; a breach there would send the vehicle home mid-tour)."""
    xs, ys = (np.asarray(c) for c in fence.polygon.exterior.xy)
    lon, lat = frame.to_wgs84(xs[:-1], ys[:-1])  # drop the closing vertex
    verts = tuple((float(a), float(o)) for a, o in zip(lat, lon, strict=True))
    ceiling = float(fence.alt_max_m + alt_headroom_m)
    i8, i32, f = MAV.MAV_PARAM_TYPE_INT8, MAV.MAV_PARAM_TYPE_INT32, MAV.MAV_PARAM_TYPE_REAL32
    if flavour == "px4":
        params = (("GF_ACTION", float(PX4_ACTIONS[action]), i32), ("GF_MAX_VER_DIST", ceiling, f))
    else:  # FENCE_ENABLE last: the fence is switched on once it is complete
        params = (("FENCE_TYPE", float(ARDU_TYPE_ALT_MAX | ARDU_TYPE_POLYGON), i8),
                  ("FENCE_ALT_MAX", ceiling, f), ("FENCE_ACTION", float(ARDU_ACTIONS[action]), i8),
                  ("FENCE_ENABLE", 1.0, i8))
    return VehicleFencePlan(verts, ceiling, params)


def fence_differences(plan: VehicleFencePlan, got: list[MissionItem]) -> list[str]:
    """What the vehicle holds that is not what was sent (vertices within 1e-7 degrees)."""
    sent = plan.items()
    if len(got) != len(sent):
        return [f"{len(got)} fence items read back, {len(sent)} sent"]
    out = []
    for s, g in zip(sent, got, strict=True):
        if g.command != s.command or int(round(g.params[0])) != int(s.params[0]):
            out.append(f"item {s.seq}: command {g.command} count {g.params[0]:g}, sent "
                       f"{s.command} count {s.params[0]:g}")
        elif abs(g.lat - s.lat) > VERTEX_TOL_DEG or abs(g.lon - s.lon) > VERTEX_TOL_DEG:
            out.append(f"vertex {s.seq}: ({g.lat:.7f}, {g.lon:.7f}) read back, "
                       f"({s.lat:.7f}, {s.lon:.7f}) sent")
    return out


def load_fence(link: Link, plan: VehicleFencePlan, *, stats: CommandStats | None = None,
               timeout_s: float = 1.5, retries: int = 3) -> dict[str, Any]:
    """Upload the polygon, set the parameters, read both back; a refusal or any difference is a
    `FlightError` (nothing has been armed: this runs before takeoff)."""
    stats = stats or CommandStats()
    fix = ("check the vehicle's fence support and messages, or set "
           "perception.mavlink.vehicle_fence.upload: false to fly with our-side checks only; "
           "nothing was armed")
    where = f"vehicle {link.url} (geofence upload)"
    t0 = time.monotonic()

    def refused(e: FlightError) -> FlightError:
        time.sleep(0.2)  # the vehicle's reason comes as STATUSTEXT around the ACK
        texts = link.statustexts_since(t0 - 0.5)
        said = f"; vehicle said: {' | '.join(texts[-3:])}" if texts else ""
        return FlightError(f"the vehicle refused the geofence: {e.what}{said}", where=where,
                           fix=fix)

    client = MissionClient(link, stats=stats, mission_type=FENCE_TYPE, timeout_s=timeout_s,
                           retries=retries)
    try:
        client.upload(plan.items())
    except FlightError as e:
        raise refused(e) from None
    diffs = fence_differences(plan, client.download())
    params = ParamClient(link, stats=stats, timeout_s=timeout_s, retries=retries)
    read: dict[str, float] = {}
    for name, value, ptype in plan.params:
        try:
            params.set(name, value, ptype=ptype)
        except FlightError as e:
            raise refused(e) from None
    for name, value, _ in plan.params:
        read[name] = params.get(name)
        if abs(read[name] - value) > 1e-3:
            diffs.append(f"{name} reads {read[name]:g}, {value:g} was set")
    if diffs:
        raise FlightError("the vehicle's geofence differs from what was sent: "
                          + "; ".join(diffs[:5]), where=where, fix=fix)
    return {"vertices": len(plan.vertices), "alt_max_m": plan.alt_max_m, "params": read}
