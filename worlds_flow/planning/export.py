"""Export a tour for ground stations and autopilots, through the contract's map-to-world frame.

Two formats, each with a parser so the files can be read back:

- QGroundControl ``.plan`` (JSON): ``fileType "Plan"``, ``version 1``, ``groundStation``,
  ``mission`` {items: SimpleItem, plannedHomePosition [lat, lon, alt AMSL], firmwareType,
  vehicleType, cruiseSpeed, hoverSpeed, version 2}, ``geoFence``, ``rallyPoints``.
- QGC WPL 110 text (what MAVProxy's ``wp load`` and ArduPilot GCSs read): a header line, then one
  tab-separated line per item ``seq current frame command p1 p2 p3 p4 lat lon alt autocontinue``;
  item 0 is home (frame 0, absolute altitude).

Every stop becomes a MAV_CMD_NAV_WAYPOINT (16) in MAV_FRAME_GLOBAL_RELATIVE_ALT (3), hold time
(param 1) = the contract's dwell time, altitude relative to home = view.alt − home.z (home.z is the
home's height above the flat ground: 0 for a ground launch). ``takeoff=True`` prepends a
MAV_CMD_NAV_TAKEOFF (22) to the first stop's altitude, for an AUTO mission from the ground.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from worlds_flow.errors import PlanningError
from worlds_flow.geo import LocalFrame
from worlds_flow.planning.tour import TourPlan
from worlds_flow.records import Pose

MAV_CMD_NAV_WAYPOINT = 16
MAV_CMD_NAV_TAKEOFF = 22
MAV_FRAME_GLOBAL = 0
MAV_FRAME_GLOBAL_RELATIVE_ALT = 3
MAV_AUTOPILOT_ARDUPILOTMEGA = 3
MAV_TYPE_QUADROTOR = 2
WPL_HEADER = "QGC WPL 110"


@dataclass(frozen=True)
class MissionItem:
    """One mission item as both formats carry it (seq counts from 0 = first item after home)."""

    seq: int
    command: int
    frame: int
    params: tuple[float, float, float, float]
    lat: float
    lon: float
    alt: float
    autocontinue: bool = True


@dataclass(frozen=True)
class Mission:
    home_lat: float
    home_lon: float
    home_alt_amsl: float
    items: tuple[MissionItem, ...]


def mission_items(
    tour: TourPlan, frame: LocalFrame, home: Pose, *, hold_s: float = 0.0, takeoff: bool = False
) -> Mission:
    """The tour as mission items in WGS84 (the single place the frame conversion happens)."""
    import numpy as np

    xs = np.array([s.view.x for s in tour.stops] + [home.x], dtype=float)
    ys = np.array([s.view.y for s in tour.stops] + [home.y], dtype=float)
    lon, lat = frame.to_wgs84(xs, ys)
    items: list[MissionItem] = []
    if takeoff and tour.stops:
        first_alt = tour.stops[0].view.alt - home.z
        items.append(
            MissionItem(
                0,
                MAV_CMD_NAV_TAKEOFF,
                MAV_FRAME_GLOBAL_RELATIVE_ALT,
                (0.0, 0.0, 0.0, 0.0),
                float(lat[-1]),
                float(lon[-1]),
                float(first_alt),
            )
        )
    for k, s in enumerate(tour.stops):
        rel = s.view.alt - home.z
        if rel <= 0:
            raise PlanningError(
                f"stop {s.index} would be at or below home ({rel:.1f} m relative)",
                where="export.home.z",
                fix="give home's height above ground (0 for a ground launch)",
            )
        items.append(
            MissionItem(
                len(items),
                MAV_CMD_NAV_WAYPOINT,
                MAV_FRAME_GLOBAL_RELATIVE_ALT,
                (float(hold_s), 0.0, 0.0, 0.0),
                float(lat[k]),
                float(lon[k]),
                float(rel),
            )
        )
    return Mission(float(lat[-1]), float(lon[-1]), float(frame.h0 + home.z), tuple(items))


# --- QGroundControl .plan ---------------------------------------------------------------------
def to_qgc_plan(
    tour: TourPlan,
    frame: LocalFrame,
    home: Pose,
    *,
    hold_s: float = 0.0,
    takeoff: bool = False,
    cruise_speed: float = 5.0,
    hover_speed: float = 5.0,
) -> dict[str, Any]:
    m = mission_items(tour, frame, home, hold_s=hold_s, takeoff=takeoff)
    items = [
        {
            "AMSLAltAboveTerrain": None,
            "Altitude": it.alt,
            "AltitudeMode": 1,  # relative to home
            "autoContinue": it.autocontinue,
            "command": it.command,
            "doJumpId": it.seq + 1,
            "frame": it.frame,
            "params": [*it.params, it.lat, it.lon, it.alt],
            "type": "SimpleItem",
        }
        for it in m.items
    ]
    return {
        "fileType": "Plan",
        "version": 1,
        "groundStation": "worlds-flow",
        "mission": {
            "cruiseSpeed": cruise_speed,
            "firmwareType": MAV_AUTOPILOT_ARDUPILOTMEGA,
            "globalPlanAltitudeMode": 1,
            "hoverSpeed": hover_speed,
            "items": items,
            "plannedHomePosition": [m.home_lat, m.home_lon, m.home_alt_amsl],
            "vehicleType": MAV_TYPE_QUADROTOR,
            "version": 2,
        },
        "geoFence": {"circles": [], "polygons": [], "version": 2},
        "rallyPoints": {"points": [], "version": 2},
    }


def write_qgc_plan(
    path: str | Path, tour: TourPlan, frame: LocalFrame, home: Pose, **kw: Any
) -> Path:
    from worlds_flow.fileio import write_json

    return write_json(path, to_qgc_plan(tour, frame, home, **kw), indent=2)


def parse_qgc_plan(doc: dict[str, Any] | str | Path) -> Mission:
    """Read a .plan (a parsed dict, JSON text or a path) back into mission items."""
    where = "plan"
    if isinstance(doc, Path) or (isinstance(doc, str) and not doc.lstrip().startswith("{")):
        where = str(doc)
        doc = Path(doc).read_text()
    if isinstance(doc, str):
        try:
            doc = json.loads(doc)
        except json.JSONDecodeError as e:
            raise PlanningError(
                f"not JSON: {e}", where=where, fix="pass a QGC .plan file"
            ) from None
    if not isinstance(doc, dict) or doc.get("fileType") != "Plan" or "mission" not in doc:
        raise PlanningError(
            "not a QGroundControl plan (fileType != 'Plan')",
            where=where,
            fix="pass a .plan file written by QGC or write_qgc_plan",
        )
    mission = doc["mission"]
    items = []
    for i, it in enumerate(mission.get("items", [])):
        if it.get("type") != "SimpleItem":
            raise PlanningError(
                f"item {i} is a {it.get('type')!r}, only SimpleItem is supported",
                where=f"{where}:mission.items[{i}]",
                fix="flatten complex items",
            )
        p = [math.nan if v is None else float(v) for v in it["params"]]
        items.append(
            MissionItem(
                i,
                int(it["command"]),
                int(it["frame"]),
                tuple(p[:4]),  # type: ignore[arg-type]
                p[4],
                p[5],
                p[6],
                bool(it.get("autoContinue", True)),
            )
        )
    h = mission["plannedHomePosition"]
    return Mission(float(h[0]), float(h[1]), float(h[2]), tuple(items))


# --- QGC WPL 110 -----------------------------------------------------------------------------
def _fmt(v: float) -> str:
    return f"{v:.8f}".rstrip("0").rstrip(".") if v == v else "nan"


def to_wpl(
    tour: TourPlan, frame: LocalFrame, home: Pose, *, hold_s: float = 0.0, takeoff: bool = False
) -> str:
    m = mission_items(tour, frame, home, hold_s=hold_s, takeoff=takeoff)
    lines = [WPL_HEADER]
    home_row = (
        0,
        1,
        MAV_FRAME_GLOBAL,
        MAV_CMD_NAV_WAYPOINT,
        0.0,
        0.0,
        0.0,
        0.0,
        m.home_lat,
        m.home_lon,
        m.home_alt_amsl,
        1,
    )
    rows = [home_row] + [
        (
            it.seq + 1,
            0,
            it.frame,
            it.command,
            *it.params,
            it.lat,
            it.lon,
            it.alt,
            int(it.autocontinue),
        )
        for it in m.items
    ]
    for r in rows:
        lines.append("\t".join(str(v) if isinstance(v, int) else _fmt(float(v)) for v in r))
    return "\n".join(lines) + "\n"


def write_wpl(path: str | Path, tour: TourPlan, frame: LocalFrame, home: Pose, **kw: Any) -> Path:
    p = Path(path)
    p.write_text(to_wpl(tour, frame, home, **kw))
    return p


def parse_wpl(text: str | Path) -> Mission:
    """Read QGC WPL 110 text (or a path to it); line 1 after the header is home."""
    where = "wpl"
    if isinstance(text, Path) or (
        isinstance(text, str) and not text.startswith(WPL_HEADER) and "\n" not in text
    ):
        where = str(text)
        text = Path(text).read_text()
    lines = [ln for ln in str(text).splitlines() if ln.strip()]
    if not lines or not lines[0].startswith("QGC WPL 110"):
        raise PlanningError(
            "missing 'QGC WPL 110' header", where=where, fix="pass a QGC WPL 110 waypoint file"
        )
    rows = []
    for n, ln in enumerate(lines[1:], start=2):
        f = ln.split("\t") if "\t" in ln else ln.split()
        if len(f) != 12:
            raise PlanningError(
                f"line {n} has {len(f)} fields, expected 12",
                where=where,
                fix="seq current frame command p1 p2 p3 p4 lat lon alt autocontinue",
            )
        rows.append(f)
    if not rows:
        raise PlanningError("no home line", where=where, fix="the first item must be home")
    home = rows[0]
    items = tuple(
        MissionItem(
            int(f[0]) - 1,
            int(f[3]),
            int(f[2]),
            (float(f[4]), float(f[5]), float(f[6]), float(f[7])),
            float(f[8]),
            float(f[9]),
            float(f[10]),
            f[11].strip() != "0",
        )
        for f in rows[1:]
    )
    return Mission(float(home[8]), float(home[9]), float(home[10]), items)
