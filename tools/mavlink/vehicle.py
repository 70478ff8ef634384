"""The flight sequence a person flying a real drone expects, on top of `Link`/`Commander`:
pre-flight (EKF/GPS ready, bounded), GUIDED + arm + NAV_TAKEOFF, a position target per stop with
arrival from GLOBAL_POSITION_INT, the tour as an AUTO mission with MISSION_ITEM_REACHED, RTL or
LAND until disarmed, and the safety guard every wait runs: operator abort, link loss (RTL when it
returns, then report), battery floor, per-leg timeout. Our side never leaves it armed on the
ground: a failed takeoff disarms, `finish` lands whatever happened before.
"""

from __future__ import annotations

import math
import queue
import threading
import time
from collections.abc import Callable
from dataclasses import asdict, dataclass
from typing import Any

from worlds_flow.tools.mavlink.commands import Commander
from worlds_flow.tools.mavlink.geofence import Geofence
from worlds_flow.tools.mavlink.link import MAV, Link, Telemetry
from worlds_flow.tools.mavlink.mission import MissionClient

from worlds_flow.errors import FlightError, LinkError
from worlds_flow.flight.config import FlightSettings
from worlds_flow.geo import LocalFrame
from worlds_flow.planning.export import (
    MAV_CMD_NAV_WAYPOINT,
    MAV_FRAME_GLOBAL_RELATIVE_ALT,
    MissionItem,
)
from worlds_flow.records import View

EKF_NEEDED = (MAV.EKF_ATTITUDE | MAV.EKF_VELOCITY_HORIZ | MAV.EKF_POS_HORIZ_ABS
              | MAV.EKF_POS_VERT_ABS)
AIRBORNE_M = 1.0  # above this relative altitude the vehicle counts as flying


class FlightAborted(FlightError):
    """The operator stopped the flight (Ctrl-C / SIGTERM): the vehicle was sent home first."""

    exit_code = 130


class LinkLost(FlightError):
    """No heartbeat for longer than the link timeout; RTL was commanded when the link returned."""


@dataclass(frozen=True)
class Arrival:
    """Where a stop was asked for and where the vehicle reported itself when capturing."""

    stop: int
    view_id: str
    target: tuple[float, float, float]  # local x, y, alt above home
    reported: tuple[float, float, float]
    lat: float
    lon: float
    horizontal_error_m: float
    vertical_error_m: float
    leg_sim_s: float
    leg_wall_s: float
    sim_time_s: float

    def as_dict(self) -> dict[str, Any]:
        d = asdict(self)
        d["target"] = [round(v, 2) for v in self.target]
        d["reported"] = [round(v, 2) for v in self.reported]
        for k in ("horizontal_error_m", "vertical_error_m", "leg_sim_s", "leg_wall_s"):
            d[k] = round(d[k], 3)
        return d


class Vehicle:
    """Flies views given in the local frame (the contract's map-to-WGS84 transform)."""

    def __init__(self, link: Link, settings: FlightSettings, frame: LocalFrame,
                 fence: Geofence, *, dwell_s: float = 2.0) -> None:
        self.link = link
        self.s = settings
        self.frame = frame
        self.fence = fence
        self.dwell_s = dwell_s
        self.cmd = Commander(link, timeout_s=settings.command_timeout_s,
                             retries=settings.command_retries)
        self.mission = MissionClient(link, stats=self.cmd.stats)
        self.abort_reason: str | None = None
        self.busy = threading.Event()  # a guarded wait is running (signals are handled there)
        self.events: list[dict[str, Any]] = []
        self.home: tuple[float, float] | None = None
        self._finishing = False

    # --- state ------------------------------------------------------------------------------
    @property
    def tel(self) -> Telemetry:
        return self.link.tel

    def airborne(self) -> bool:
        return self.tel.armed and self.tel.rel_alt_m > AIRBORNE_M

    def local_pose(self) -> tuple[float, float, float]:
        ll = self.tel.lat_lon
        if ll is None:
            raise LinkError("no GLOBAL_POSITION_INT yet", where=f"vehicle {self.link.url}",
                            fix="wait for telemetry (EKF/GPS) before flying")
        x, y = self.frame.to_local(ll[1], ll[0])
        return float(x), float(y), self.tel.rel_alt_m

    def event(self, kind: str, **data: Any) -> dict[str, Any]:
        e = {"event": kind, "wall_s": round(self.link.wall_since_open(), 2),
             "sim_s": round(self.link.sim_time_s(), 2), **data}
        self.events.append(e)
        return e

    # --- the guard every wait runs ----------------------------------------------------------
    def guard(self) -> None:
        if self._finishing:  # another thread is landing the vehicle: no new targets
            raise FlightAborted("the vehicle is returning home", where="worlds fly",
                                fix="wait for the landing")
        if self.abort_reason is not None:
            raise FlightAborted(f"flight aborted by the operator ({self.abort_reason})",
                                where="worlds fly", fix="the vehicle was sent home (RTL/LAND); "
                                "`worlds resume RUN_ID` continues the mission")
        if not self.link.link_ok():
            self._link_lost()
        pct = self.tel.battery_pct
        if 0 <= pct < self.s.battery_floor_pct and self.airborne():
            self.event("battery_floor", battery_pct=pct)
            raise FlightError(f"battery at {pct} % is below the floor of "
                              f"{self.s.battery_floor_pct:g} %", where="battery",
                              fix="the vehicle returns home; charge or swap the battery")

    def _link_lost(self) -> None:
        since = self.link.lost_since or time.monotonic()
        self.event("link_lost", after_s=round(self.link.link_timeout_s, 2))
        if not self._wait_link_back():
            raise LinkError(f"link lost for more than {self.s.link_return_timeout_s:g} s "
                            "and not back", where=f"vehicle {self.link.url}",
                            fix="the vehicle's own failsafe is in charge; reconnect a GCS")
        out = round(time.monotonic() - since, 2)
        self.event("link_back", outage_s=out, action=self.s.finish.upper())
        self._go_home()
        self.event("link_loss_landed")
        raise LinkLost(f"link lost for {out:.1f} s (no heartbeat for over "
                       f"{self.link.link_timeout_s:g} s); {self.s.finish.upper()} commanded "
                       "when it returned and the vehicle landed", where=f"vehicle {self.link.url}",
                       fix="check the radio link; `worlds resume RUN_ID` flies the rest")

    def _wait_link_back(self) -> bool:
        end = time.monotonic() + self.s.link_return_timeout_s
        while time.monotonic() < end:
            if self.link.link_ok():
                return True
            time.sleep(0.05)
        return False

    def wait(self, cond, sim_s: float, **kw: Any) -> bool:  # type: ignore[no-untyped-def]
        self.busy.set()
        try:
            return self.link.until(cond, sim_s, abort=self.guard, **kw)
        finally:
            self.busy.clear()

    # --- pre-flight -------------------------------------------------------------------------
    def wait_ready(self) -> None:
        def ready(t: Telemetry) -> bool:
            return (t.gps_fix >= 3 and (t.ekf_flags & EKF_NEEDED) == EKF_NEEDED
                    and not t.ekf_flags & MAV.EKF_CONST_POS_MODE and t.position is not None)

        t0 = time.monotonic()
        if not self.wait(ready, self.s.ekf_timeout_s):
            t = self.tel
            texts = self.link.statustexts_since(t0)
            raise FlightError(f"EKF/GPS not ready after {self.s.ekf_timeout_s:g} s (GPS fix "
                              f"{t.gps_fix}, EKF flags 0x{t.ekf_flags:x})"
                              + (f"; vehicle said: {' | '.join(texts[-3:])}" if texts else ""),
                              where=f"vehicle {self.link.url}",
                              fix="wait for a GPS fix outdoors (SITL: ~40 s simulated after boot)")
        ll = self.tel.lat_lon
        self.home = ll
        self.event("ready", lat=ll[0] if ll else None, lon=ll[1] if ll else None)

    # --- flight -----------------------------------------------------------------------------
    def takeoff(self, alt_m: float) -> None:
        """GUIDED, arm, NAV_TAKEOFF at once (ArduCopter disarms 10 s after an idle arm: at
        speedup 10 that is one wall second, so a lost takeoff can find it disarmed again; the
        sequence is retried then, at most three times)."""
        for attempt in range(3):
            self.guard()
            self.cmd.set_mode("GUIDED")
            self.cmd.arm(attempts=3)
            try:
                self._takeoff_command(alt_m)
            except (FlightError, LinkError):
                if not self.tel.armed and attempt < 2:
                    self.event("takeoff_retry", reason="disarmed before NAV_TAKEOFF took")
                    continue
                self._disarm_if_grounded()
                raise
            if self.wait(lambda t: t.rel_alt_m > 0.5 or not t.armed, 10.0) and self.tel.armed:
                break
            self.event("takeoff_retry", reason="no climb after NAV_TAKEOFF")
        else:
            self._disarm_if_grounded()
            raise FlightError("takeoff failed three times (the vehicle disarmed each time)",
                              where="NAV_TAKEOFF", fix="check the link and the vehicle's messages")
        self.event("takeoff", alt_m=alt_m)
        ok = self.wait(lambda t: t.rel_alt_m >= alt_m - self.s.alt_tolerance_m,
                       self.s.leg_timeout_s)
        if not ok:
            raise FlightError(f"takeoff to {alt_m:g} m not reached in {self.s.leg_timeout_s:g} s "
                              f"(at {self.tel.rel_alt_m:.1f} m)", where="NAV_TAKEOFF",
                              fix="check the vehicle (motors, pre-arm, EKF)")

    def _takeoff_command(self, alt_m: float) -> None:
        climbing = lambda t: t.rel_alt_m > 0.3  # noqa: E731
        if self.link.flavour == "px4":
            amsl = self.tel.position.alt / 1000.0 - self.tel.rel_alt_m + alt_m
            self.cmd.long(MAV.MAV_CMD_NAV_TAKEOFF, 0, 0, 0, math.nan, math.nan, math.nan, amsl,
                          confirm=climbing)
        else:
            self.cmd.long(MAV.MAV_CMD_NAV_TAKEOFF, 0, 0, 0, 0, 0, 0, alt_m, confirm=climbing)

    def _target(self, lat: float, lon: float, alt: float) -> None:
        if self.link.flavour == "px4":
            self.cmd.int_(MAV.MAV_CMD_DO_REPOSITION, MAV.MAV_FRAME_GLOBAL_RELATIVE_ALT_INT,
                          (-1, MAV.MAV_DO_REPOSITION_FLAGS_CHANGE_MODE, 0, math.nan),
                          int(round(lat * 1e7)), int(round(lon * 1e7)), alt)
            return
        self.cmd.stats.sent["SET_POSITION_TARGET_GLOBAL_INT"] += 1
        self.link.send("set_position_target_global_int_send", 0, self.link.target_system,
                       self.link.target_component, MAV.MAV_FRAME_GLOBAL_RELATIVE_ALT_INT,
                       0x0DF8, int(round(lat * 1e7)), int(round(lon * 1e7)), alt,
                       0, 0, 0, 0, 0, 0, 0, 0)

    def errors_to(self, view: View) -> tuple[float, float]:
        x, y, z = self.local_pose()
        return math.hypot(x - view.x, y - view.y), z - view.alt

    def goto(self, view: View, stop: int) -> Arrival:
        """Fly to a view (GUIDED position target, resent every 2 s: ArduPilot sends no ACK for
        it), confirm arrival from telemetry, hold ``dwell_s``, and report the pose."""
        self.fence.check_view(view)
        self.guard()
        if self.link.flavour == "ardupilot":
            self.cmd.set_mode("GUIDED")
        lon, lat = (float(v) for v in self.frame.to_wgs84(view.x, view.y))
        t_wall, t_sim = time.monotonic(), self.link.sim_time_s()

        def there(_t: Telemetry) -> bool:
            h, v = self.errors_to(view)
            return h <= self.s.arrival_tolerance_m and abs(v) <= self.s.alt_tolerance_m

        ardu = self.link.flavour == "ardupilot"
        if not ardu:
            self._target(lat, lon, view.alt)
        ok = self.wait(there, self.s.leg_timeout_s,
                       every=(lambda: self._target(lat, lon, view.alt)) if ardu else None,
                       every_s=2.0)
        if not ok:
            h, v = self.errors_to(view)
            raise FlightError(f"stop {stop} ({view.view_id}) not reached in "
                              f"{self.s.leg_timeout_s:g} s (still {h:.1f} m away, {v:+.1f} m)",
                              where="per-leg timeout", fix="the vehicle returns home; check "
                              "wind, speed limits (WPNAV_SPEED) or raise leg_timeout_s")
        leg_sim = self.link.sim_time_s() - t_sim
        self.hold(self.dwell_s)
        return self.arrival(view, stop, leg_sim, time.monotonic() - t_wall)

    def hold(self, sim_s: float) -> None:
        if sim_s > 0:
            t0 = self.link.sim_time_s()
            self.wait(lambda _t: self.link.sim_time_s() - t0 >= sim_s, sim_s + 1.0)

    def arrival(self, view: View, stop: int, leg_sim_s: float, leg_wall_s: float) -> Arrival:
        x, y, z = self.local_pose()
        ll = self.tel.lat_lon or (math.nan, math.nan)
        return Arrival(stop, view.view_id, (view.x, view.y, view.alt), (x, y, z), ll[0], ll[1],
                       math.hypot(x - view.x, y - view.y), z - view.alt, leg_sim_s, leg_wall_s,
                       self.link.sim_time_s())

    def fly_mission(self, views: list[tuple[int, View]],
                    on_arrival: Callable[[int, Arrival], None] | None = None) -> list[Arrival]:
        """The views as an AUTO mission (hold = dwell at each), captured at MISSION_ITEM_REACHED;
        the vehicle must be airborne. ``on_arrival(k, arrival)`` runs at each capture (so it can
        be persisted before the next leg). Returns one arrival per view."""
        self.fence.check([_stop(i, v) for i, v in views], what="mission")
        items = []
        for k, (_i, v) in enumerate(views):
            lon, lat = (float(a) for a in self.frame.to_wgs84(v.x, v.y))
            items.append(MissionItem(k, MAV_CMD_NAV_WAYPOINT, MAV_FRAME_GLOBAL_RELATIVE_ALT,
                                     (float(self.dwell_s), 0.0, 0.0, 0.0), lat, lon, v.alt))
        ll = self.home or self.tel.lat_lon or (0.0, 0.0)
        if self.link.flavour == "ardupilot" and self.tel.custom_mode == 3:
            # still in AUTO (a resumed run: the killed one's mission flies on): hold in GUIDED
            # first, so the new mission starts at its first item on entering AUTO
            self.cmd.set_mode("GUIDED")
        self.mission.upload(items, (ll[0], ll[1], 0.0))
        offset = 1 if self.mission.home_slot else 0
        if self.link.flavour == "ardupilot":
            # ArduPilot re-enters AUTO at the item it last ran (MIS_RESTART 0, the default), and a
            # new upload keeps that index: a resumed run's mission would start where the killed
            # one's had got to, skipping stops. Point it at the first stop before AUTO.
            self.cmd.long(MAV.MAV_CMD_DO_SET_MISSION_CURRENT, offset)
        arrivals: list[Arrival] = []
        t_wall, t_sim = time.monotonic(), self.link.sim_time_s()
        with self.link.listen("MISSION_ITEM_REACHED") as q:
            self.cmd.set_mode("AUTO")
            if self.link.flavour == "px4":
                self.cmd.long(MAV.MAV_CMD_MISSION_START, 0, 0)
            for k, (i, v) in enumerate(views):
                seq = k + offset
                got = self._reached(q, seq)
                if not got:
                    h, dz = self.errors_to(v)
                    raise FlightError(f"mission item {seq} (stop {i}) not reached in "
                                      f"{self.s.leg_timeout_s:g} s ({h:.1f} m away)",
                                      where="per-leg timeout", fix="the vehicle returns home")
                self.hold(min(self.dwell_s / 2.0, 1.0))  # mid-hold: the pose the image gets
                now_sim = self.link.sim_time_s()
                arrivals.append(self.arrival(v, i, now_sim - t_sim, time.monotonic() - t_wall))
                if on_arrival is not None:
                    on_arrival(k, arrivals[-1])
                t_wall, t_sim = time.monotonic(), now_sim
        if self.link.flavour == "ardupilot":
            self.cmd.set_mode("GUIDED")
        return arrivals

    def _reached(self, q: queue.Queue, seq: int) -> bool:  # type: ignore[type-arg]
        t0 = self.link.sim_time_s()
        end = time.monotonic() + self.s.leg_timeout_s + 10.0
        self.busy.set()
        try:
            while time.monotonic() < end and self.link.sim_time_s() - t0 < self.s.leg_timeout_s:
                self.guard()
                try:
                    m = q.get(timeout=0.1)
                except queue.Empty:
                    continue
                if int(m.seq) >= seq:
                    return True
            return False
        finally:
            self.busy.clear()

    # --- the end of every flight ------------------------------------------------------------
    def _disarm_if_grounded(self) -> None:
        if self.tel.armed and self.tel.rel_alt_m <= AIRBORNE_M:
            try:
                self.cmd.disarm()
            except (FlightError, LinkError) as e:
                self.event("disarm_failed", error=str(e))

    def _go_home(self) -> None:
        mode = self.s.finish.upper()
        self._finishing = True
        try:
            if self.link.flavour == "px4":
                cmd = MAV.MAV_CMD_NAV_RETURN_TO_LAUNCH if mode == "RTL" else MAV.MAV_CMD_NAV_LAND
                self.cmd.long(cmd)
            else:
                self.cmd.set_mode(mode)
            if not self.link.until(lambda t: not t.armed, self.s.land_timeout_s):
                raise FlightError(f"{mode} commanded but still armed after "
                                  f"{self.s.land_timeout_s:g} s", where=f"vehicle {self.link.url}",
                                  fix="take over with the RC transmitter / a GCS")
        finally:
            self._finishing = False

    def finish(self) -> str:
        """Land and disarm whatever state the vehicle is in; returns what was done."""
        if not self.tel.armed:
            return "already disarmed"
        if not self.airborne():
            self._disarm_if_grounded()
            return "disarmed on the ground"
        self._go_home()
        self.event("landed", mode=self.s.finish.upper())
        return f"{self.s.finish.upper()} and disarmed"


def _stop(i: int, v: View):  # type: ignore[no-untyped-def]
    from worlds_flow.records import Stop

    return Stop(index=i, view=v)
