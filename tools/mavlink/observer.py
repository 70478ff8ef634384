"""The flight observer: the MAVLink actuator as the observe step's tool node.

``observe(view)`` flies the vehicle to the stop, confirms arrival from GLOBAL_POSITION_INT, and
captures there. SITL has no camera, so the capture is the synthetic scene rendered at the
vehicle's *reported* pose (position and height from telemetry): the arrival error shows in the
image and in its georeference. A real camera plugs in behind the same `Observer` protocol.

In post-landing mode (the paper's case study) the first observe of a pass flies the whole pass as
an AUTO mission, lands, and the observes of that pass then run perception over the captures.

State kept in the run folder so a killed run can resume with the vehicle still flying:
``vehicle.json`` (armed/airborne, last reached stop, post-landing captures), ``flight.tlog``
(pymavlink telemetry log, appended on resume), ``flight.json`` (arrivals, commands and retries,
link outages, events) and one ``flight`` trace line per stop with its arrival error.
"""

from __future__ import annotations

import json
import os
import signal
import time
from pathlib import Path
from typing import Any

import numpy as np
from worlds_flow.tools.mavlink.fence import fence_plan, load_fence
from worlds_flow.tools.mavlink.geofence import Geofence
from worlds_flow.tools.mavlink.link import Link
from worlds_flow.tools.mavlink.vehicle import Arrival, FlightAborted, Vehicle

from worlds_flow.errors import ConfigError, WorldsError
from worlds_flow.flight.config import FlightSettings
from worlds_flow.planning.contract import Contract
from worlds_flow.records import Observation, Stop, View
from worlds_flow.runfolder import RunFolder
from worlds_flow.sim.observers import SyntheticObserver, map_extent

KILL_AT_CAPTURE_ENV = "WORLDS_KILL_AT_CAPTURE"


class FlightObserver:
    source = "mavlink"

    def __init__(self, settings: FlightSettings, prior: Any, scene: Any, contract: Contract,
                 *, run: RunFolder | None = None, image_format: str = "png") -> None:
        if not settings.connect:
            raise ConfigError("perception.observer is mavlink but no vehicle URL is set",
                              where="perception.mavlink.connect",
                              fix="set it (tcp:127.0.0.1:5760), pass `worlds fly --connect URL`,"
                              " or let `worlds fly` start a SITL")
        self.s = settings
        self.contract = contract
        self.camera = SyntheticObserver(prior, scene, contract, image_format=image_format)  # type: ignore[arg-type]
        geo = contract.observation
        self.fence = Geofence.from_extent(map_extent(prior), geo.alt_min_m, geo.alt_max_m,
                                          settings.fence_margin_m)
        self.frame = contract.frame()
        self.run = run
        self.root = run.root if run is not None else Path.cwd()
        self.link: Link | None = None
        self.vehicle: Vehicle | None = None
        self.arrivals: list[dict[str, Any]] = []
        self.captures: dict[str, dict[str, Any]] = {}
        self._current: Stop | None = None
        self._state: dict[str, Any] = self._read_state()
        self._resumed = bool(self._state)
        self.last_render_s = 0.0
        self.captures = dict(self._state.get("captures") or {})

    # --- persistence ------------------------------------------------------------------------
    @property
    def state_path(self) -> Path:
        return self.root / "vehicle.json"

    def _read_state(self) -> dict[str, Any]:
        try:
            return json.loads(self.state_path.read_text())
        except (OSError, json.JSONDecodeError):
            return {}

    def _write_state(self, **changes: Any) -> None:
        self._state.update(changes)
        v = self.vehicle
        if v is not None:
            self._state.update(armed=v.tel.armed, airborne=v.airborne(),
                               mode=v.tel.custom_mode, t=time.time())
        self._state["captures"] = self.captures
        tmp = self.state_path.with_suffix(".json.tmp")
        self.root.mkdir(parents=True, exist_ok=True)
        tmp.write_text(json.dumps(self._state, indent=1, default=str))
        tmp.replace(self.state_path)

    def _trace(self, node: str, **entry: Any) -> None:
        if self.run is not None:
            self.run.trace(node, **entry)

    # --- connection and pre-flight -----------------------------------------------------------
    def _ensure_vehicle(self) -> Vehicle:
        if self.vehicle is not None:
            return self.vehicle
        link = Link(self.s.connect or "", tlog=self.root / "flight.tlog",
                    link_timeout_s=self.s.link_timeout_s)
        link.open()
        self.link = link
        v = Vehicle(link, self.s, self.frame, self.fence, dwell_s=self.contract.motion.dwell_s)
        self.vehicle = v
        link.until(lambda t: t.position is not None, 10.0, wall_s=10.0)
        found = {"armed": v.tel.armed, "airborne": v.airborne(), "mode": v.tel.custom_mode,
                 "flavour": link.flavour}
        if v.tel.gps_fix >= 3 and v.tel.lat_lon not in (None, (0.0, 0.0)):
            found["pose"] = [round(a, 2) for a in v.local_pose()]
        if self._resumed:
            last = self._state.get("last_reached")
            self._trace("flight_resume", vehicle=found, last_reached=last,
                        recorded_armed=self._state.get("armed"))
            v.event("resume", vehicle=found, last_reached=last)
        else:
            self._trace("flight_connect", url=self.s.connect, vehicle=found)
        if not v.airborne():
            v.wait_ready()
        self._load_vehicle_fence(v)
        self._write_state(url=self.s.connect)
        return v

    def _load_vehicle_fence(self, v: Vehicle) -> None:
        """The same fence on the vehicle, read back equal, before anything is armed (again on a
        resume: the vehicle may have been rebooted or re-configured meanwhile)."""
        vf = self.s.vehicle_fence
        if not vf.upload:
            self._trace("vehicle_fence", uploaded=False)
            return
        assert self.link is not None
        plan = fence_plan(self.fence, self.frame, flavour=self.link.flavour, action=vf.action,
                          alt_headroom_m=vf.alt_headroom_m)
        got = load_fence(self.link, plan, stats=v.cmd.stats, timeout_s=self.s.command_timeout_s,
                         retries=self.s.command_retries)
        v.event("vehicle_fence", **got)
        self._trace("vehicle_fence", uploaded=True, action=vf.action, **got)

    # --- the observe protocol ---------------------------------------------------------------
    def prepare_tour(self, remaining: list[Stop]) -> None:
        """Called by the observe step with the stops left in this pass (the current one first):
        the geofence is checked on all of them before the vehicle is armed or sent anywhere; in
        post-landing mode the whole remainder is flown here, then the vehicle lands."""
        if not remaining:
            return
        self._current = remaining[0]
        self.fence.check(remaining)
        if self.s.post_landing and _ref(remaining[0]) not in self.captures:
            self._fly_pass([s for s in remaining if _ref(s) not in self.captures])

    def observe(self, view: View, *, ref: str, out_dir: Path) -> tuple[Observation, np.ndarray]:
        stop = self._current if self._current is not None and self._current.view == view \
            else Stop(index=-1, view=view)
        if self.s.post_landing:
            if ref not in self.captures:
                self._fly_pass([stop])
            cap = self.captures[ref]
            return self._render(view, ref, out_dir, tuple(cap["reported"]))  # type: ignore[arg-type]
        v = self._ensure_vehicle()
        if not v.airborne():
            v.takeoff(view.alt)
        arrival = v.goto(view, stop.index)
        self._record(arrival, stop, ref)
        return self._render(view, ref, out_dir, arrival.reported)

    def _render(self, view: View, ref: str, out_dir: Path,
                reported: tuple[float, float, float]) -> tuple[Observation, np.ndarray]:
        geo = self.contract.observation
        alt = min(max(reported[2], geo.alt_min_m), geo.alt_max_m)
        at = View(view_id=view.view_id, x=reported[0], y=reported[1], alt=alt)
        obs, img = self.camera.observe(at, ref=ref, out_dir=out_dir)
        self.last_render_s = self.camera.last_render_s
        return obs.model_copy(update={"source": self.source}), img

    def _record(self, a: Arrival, stop: Stop, ref: str) -> None:
        d = {"ref": ref, "pass_index": stop.pass_index, **a.as_dict()}
        self.arrivals.append(d)
        self._trace("flight", stop=stop.index, pass_index=stop.pass_index, ref=ref,
                    mode="post-landing" if self.s.post_landing else "in-flight",
                    arrival_error_m=round(a.horizontal_error_m, 3),
                    vertical_error_m=round(a.vertical_error_m, 3), reported=d["reported"],
                    target=d["target"], leg_sim_s=d["leg_sim_s"])
        self._write_state(last_reached={"ref": ref, "stop": stop.index,
                                        "pass_index": stop.pass_index})

    def _fly_pass(self, stops: list[Stop]) -> None:
        v = self._ensure_vehicle()
        self.fence.check(stops)
        if not v.airborne():
            v.takeoff(stops[0].view.alt)

        def captured(k: int, a: Arrival) -> None:
            # persisted before the next leg: a kill mid-mission loses no capture, and a resume
            # flies only the stops not captured yet
            s = stops[k]
            self.captures[_ref(s)] = {"reported": list(a.reported), "stop": s.index}
            self._record(a, s, _ref(s))
            _capture_fault_hook(s.index)

        v.fly_mission([(s.index, s.view) for s in stops], on_arrival=captured)
        how = v.finish()
        self._trace("flight_landed", after="post-landing pass", how=how)
        self._write_state()

    # --- safety hooks (worlds_flow.flight.guard) ---------------------------------------------
    def on_signal(self, signum: int) -> bool:
        """Operator abort. True when a flight wait will raise it (else the caller interrupts)."""
        v = self.vehicle
        name = signal.Signals(signum).name
        if v is None:
            return False
        v.abort_reason = name
        return v.busy.is_set()

    def end_flight(self, error: BaseException | None) -> dict[str, Any]:
        """Land and disarm whatever happened, write flight.json, close the link."""
        v = self.vehicle
        summary: dict[str, Any] = {"url": self.s.connect, "arrivals": self.arrivals,
                                   "error": None if error is None else str(error)[:400]}
        if v is None:
            return summary
        try:
            summary["end"] = v.finish()
        except (WorldsError, OSError) as e:
            summary["end"] = f"could not land: {e}"
        assert self.link is not None
        summary.update(
            flavour=self.link.flavour, commands=v.cmd.stats.as_dict(), events=v.events,
            link_outages=self.link.outages, sim_time_s=round(self.link.sim_time_s(), 2),
            messages={"sent": self.link.sent, "received": self.link.received},
            aborted=isinstance(error, FlightAborted), tlog=str(self.root / "flight.tlog"))
        errs = [a["horizontal_error_m"] for a in self.arrivals]
        if errs:
            summary["arrival_error_m"] = {"median": float(np.median(errs)),
                                          "max": float(np.max(errs)), "n": len(errs)}
        self._write_state(ended=summary["end"])
        self._trace("flight_end", end=summary["end"], error=summary["error"],
                    commands=summary["commands"], link_outages=self.link.outages)
        prev = {}
        path = self.root / "flight.json"
        if path.is_file():
            try:
                prev = json.loads(path.read_text())
            except json.JSONDecodeError:
                prev = {}
        summary["earlier_sessions"] = (prev.get("earlier_sessions") or []) + (
            [{k: prev[k] for k in prev if k != "earlier_sessions"}] if prev else [])
        path.write_text(json.dumps(summary, indent=1, default=str))
        self.link.close()
        self.vehicle = None
        return summary


def _capture_fault_hook(stop_index: int) -> None:
    """Crash on purpose right after a post-landing capture is persisted (reliability tests only;
    unset in normal runs), like the observe step's KILL_AT_STOP hook."""
    at = os.environ.get(KILL_AT_CAPTURE_ENV)
    if at is not None and at.strip() and int(at) == stop_index:
        os.kill(os.getpid(), signal.SIGKILL)


def _ref(stop: Stop) -> str:
    return f"p{stop.pass_index}s{stop.index}"

