"""A whole demo mission flown on ArduCopter SITL (home at the mission's start, speedup 20):
in-flight perception commits like the synthetic run of the same mission; post-landing mode too;
kill -9 of `worlds fly` mid-tour while SITL keeps flying, then `worlds resume` reconnects and
continues from the next stop with the same decisions."""

from __future__ import annotations

import json
import os
import subprocess
import sys
import time
from pathlib import Path

import pytest

from tests.flight.conftest import fresh_battery
from worlds_flow.config import load_config

MISSION = "configs/missions/helsinki_yellow_suv.yaml"
SPEEDUP = 20.0


@pytest.fixture(scope="module")
def sitl(sitl_factory):
    from worlds_flow.flight.fly import mission_home

    # a 10 Ah pack (copter.parm's 3.3 Ah lasts ~6 simulated minutes): a resume's start-up hover
    # at speedup 20 costs a simulated minute or two
    return sitl_factory(mission_home(load_config(MISSION)), SPEEDUP, {"BATT_CAPACITY": 10000})


@pytest.fixture(scope="module")
def synthetic(tmp_path_factory):
    from worlds_flow.runner import run_mission

    runs = tmp_path_factory.mktemp("synthetic-runs")
    with pytest.MonkeyPatch.context() as mp:
        mp.setenv("WORLDS_RUNS", str(runs))
        return run_mission(MISSION, "synthetic")


def _trace(run_dir: str | Path) -> list[dict]:
    lines = (Path(run_dir) / "trace.jsonl").read_text().splitlines()
    return [json.loads(ln) for ln in lines if ln.strip()]


def _vehicle_state(url: str) -> dict:
    from worlds_flow.tools.mavlink.link import Link

    link = Link(url, connect_timeout_s=15).open()
    try:
        link.until(lambda t: t.position is not None, 5.0, wall_s=5.0)
        return {"armed": link.tel.armed, "alt": link.tel.rel_alt_m}
    finally:
        link.close()


@pytest.fixture(autouse=True)
def _fresh_battery(sitl) -> None:
    assert not fresh_battery(sitl.url)["armed"]


def _detections(run_dir: str) -> list[tuple[int, int, int]]:
    return [(e["pass_index"], e["stop"], e["detections"]) for e in _trace(run_dir)
            if e["node"] == "observe"]


def _same_decisions(a, b) -> None:
    """The flown run decides like the synthetic one. The policy before flight is deterministic,
    so pass 0 is the same tour; the captures are renders at the *reported* pose (~0.4-0.9 m off
    the view centre), which can change a detection and, rarely (about 1 flight in 10 seen here),
    the Judge's path. A different decision is accepted only when the flown images really gave
    different detections (warned with the figures); with equal detections it must be equal."""
    import warnings

    assert a.status == b.status == "committed"
    assert a.retained == b.retained
    tour_a = [e["stops"] for e in _trace(a.run_dir) if e["node"] == "tour"][0]
    tour_b = [e["stops"] for e in _trace(b.run_dir) if e["node"] == "tour"][0]
    assert tour_a == tour_b
    same = (a.target_id, a.via, a.passes, a.stops) == (b.target_id, b.via, b.passes, b.stops)
    if same:
        assert a.scoring["commit_success"] == b.scoring["commit_success"]
        return
    da, db = _detections(a.run_dir), _detections(b.run_dir)
    first = [d for d in da if d[0] == 0]
    assert first != [d for d in db if d[0] == 0], (a, b)  # same evidence must decide the same
    warnings.warn(f"flown run decided {a.target_id} ({a.passes} passes) vs synthetic "
                  f"{b.target_id}: detections per stop {da} vs {db}", stacklevel=2)


def test_demo_mission_in_flight_commits_like_synthetic(sitl, synthetic) -> None:
    from pymavlink import mavutil

    from worlds_flow.flight.fly import fly

    r, flight = fly(MISSION, connect=sitl.url, run_id="flown")
    _same_decisions(r, synthetic)
    run_dir = Path(r.run_dir)
    assert (run_dir / "result.json").is_file() and (run_dir / "config.yaml").is_file()
    legs = [e for e in _trace(run_dir) if e["node"] == "flight"]
    assert [e["stop"] for e in legs] == list(range(r.stops))
    assert all(e["mode"] == "in-flight" and e["arrival_error_m"] <= 2.0 for e in legs)
    assert flight["end"] == "RTL and disarmed" and not flight["error"]
    assert flight["arrival_error_m"]["n"] == r.stops
    assert flight["commands"]["sent"]["MAV_CMD_NAV_TAKEOFF"] == 1
    # the geofence went onto the vehicle (read back equal) before it was armed
    fence = [e for e in _trace(run_dir) if e["node"] == "vehicle_fence"]
    assert fence and fence[0]["uploaded"] and fence[0]["vertices"] == 4
    assert fence[0]["params"]["FENCE_ENABLE"] == 1
    ev = [e["event"] for e in flight["events"]]
    assert ev.index("vehicle_fence") < ev.index("takeoff")
    # images rendered at the reported pose: their georeference is the vehicle's, not the plan's
    obs = [e for e in _trace(run_dir) if e["node"] == "observe"]
    assert len(obs) == r.stops
    log = mavutil.mavlink_connection(str(run_dir / "flight.tlog"))
    n = 0
    while log.recv_match(type="GLOBAL_POSITION_INT") is not None:
        n += 1
    assert n > 20
    assert not _vehicle_state(sitl.url)["armed"]


def test_post_landing_mode_flies_the_pass_then_perceives(sitl, synthetic) -> None:
    from worlds_flow.flight.fly import fly

    r, flight = fly(MISSION, connect=sitl.url, post_landing=True, run_id="post-landing")
    _same_decisions(r, synthetic)
    trace = _trace(r.run_dir)
    nodes = [e["node"] for e in trace]
    legs = [e for e in trace if e["node"] == "flight"]
    assert len(legs) == r.stops and all(e["mode"] == "post-landing" for e in legs)
    # the whole pass was flown and the vehicle landed before the first observation
    assert nodes.index("flight_landed") < nodes.index("observe")
    assert flight["commands"]["sent"]["MISSION_COUNT"] >= 1
    assert not _vehicle_state(sitl.url)["armed"]


def _multi_stop_variant(tmp_path: Path) -> tuple[str, object]:
    """The demo mission with views capped at 35 m above ground, so its tour has several stops
    (at the default ceiling one view covers the lot): a kill after stop 0 leaves stops to fly.
    Same start (the SITL home) and map; returns the YAML path and its synthetic run."""
    import yaml

    from worlds_flow.runner import run_mission

    doc = yaml.safe_load(Path(MISSION).read_text())
    doc.setdefault("contract", {}).setdefault("observation", {})["alt_max_m"] = 35.0
    path = tmp_path / "multi_stop.yaml"
    path.write_text(yaml.safe_dump(doc, sort_keys=False))
    runs = tmp_path / "synthetic-runs"
    with pytest.MonkeyPatch.context() as mp:
        mp.setenv("WORLDS_RUNS", str(runs))
        ref = run_mission(str(path), "synthetic-multi")
    assert ref.stops >= 2, "the variant must give a tour of several stops"
    return str(path), ref


def test_kill_9_mid_tour_then_resume_reconnects_and_finishes(sitl, tmp_path) -> None:
    mission, synthetic = _multi_stop_variant(tmp_path)
    env = {**os.environ, "WORLDS_KILL_AT_STOP": "1"}
    worlds = [sys.executable, "-m", "worlds_flow"]
    p = subprocess.run([*worlds, "fly", mission, "--connect", sitl.url, "--run-id", "killed",
                        "-q"], env=env, capture_output=True, text=True, timeout=240)
    assert p.returncode == -9, p.stderr[-2000:]
    state = _vehicle_state(sitl.url)  # SITL kept flying: hovering at stop 0, armed
    assert state["armed"] and state["alt"] > 5.0
    runs = Path(os.environ["WORLDS_RUNS"])
    vj = json.loads((runs / "killed" / "vehicle.json").read_text())
    assert vj["last_reached"]["stop"] == 0 and vj["armed"] is True
    env.pop("WORLDS_KILL_AT_STOP")
    q = subprocess.run([*worlds, "resume", "killed", "--json"], env=env, capture_output=True,
                       text=True, timeout=360)
    assert q.returncode == 0, q.stderr[-2000:]
    from worlds_flow.rundrive import RunResult

    r = RunResult.from_dict(json.loads(q.stdout))
    assert r.resumed
    _same_decisions(r, synthetic)
    trace = _trace(r.run_dir)
    resumed = [e for e in trace if e["node"] == "flight_resume"]
    assert len(resumed) == 1
    assert resumed[0]["vehicle"]["armed"] and resumed[0]["vehicle"]["airborne"]
    assert resumed[0]["last_reached"]["stop"] == 0
    legs = [e["stop"] for e in trace if e["node"] == "flight"]
    # stop 0 before the kill, then straight on from stop 1: no stop flown twice, no re-takeoff
    assert legs == list(range(r.stops))
    end = [e for e in trace if e["node"] == "flight_end"]
    assert end and end[-1]["end"] == "RTL and disarmed"
    assert "MAV_CMD_NAV_TAKEOFF" not in end[-1]["commands"]["sent"]
    deadline = time.monotonic() + 5
    while time.monotonic() < deadline and _vehicle_state(sitl.url)["armed"]:
        time.sleep(0.5)
    assert not _vehicle_state(sitl.url)["armed"]


def test_a_vehicle_that_never_takes_the_fence_stops_the_run_before_arming(sitl) -> None:
    """`worlds fly` to a vehicle that never answers the fence upload (a relay withholds
    MISSION_COUNT, as from firmware without the fence protocol): exit 2 with what/where/fix, no
    traceback, nothing armed, nothing flown. (A real refusal, MAV_MISSION_ERROR with the
    vehicle's reason, is tested on the actuator in test_vehicle_fence.py.)"""
    from worlds_flow.flight.relay import Relay

    worlds = [sys.executable, "-m", "worlds_flow"]
    with Relay(sitl.port, withhold_ids=frozenset({44})) as relay:
        p = subprocess.run([*worlds, "fly", MISSION, "--connect", relay.url, "--run-id",
                            "no-fence"], capture_output=True, text=True, timeout=180)
        assert relay.dropped > 0
    assert p.returncode == 2, p.stderr[-2000:]
    assert "Traceback" not in p.stderr
    assert "fence upload" in p.stderr and "fix:" in p.stderr, p.stderr[-2000:]
    runs = Path(os.environ["WORLDS_RUNS"])
    flight = json.loads((runs / "no-fence" / "flight.json").read_text())
    assert flight["end"] == "already disarmed" and not flight["arrivals"]
    assert "COMPONENT_ARM_DISARM" not in str(flight["commands"]["sent"])
    assert not (runs / "no-fence" / "result.json").exists()
    assert not _vehicle_state(sitl.url)["armed"]


def test_kill_9_mid_post_landing_mission_then_resume_loses_and_repeats_no_capture(
        sitl, tmp_path) -> None:
    """The paper's mode killed while the AUTO mission flies (right after stop 0's capture was
    persisted): the resume flies only the stops not captured, lands, perceives; every stop is
    captured exactly once; it decides exactly like an uninterrupted post-landing run over the same
    captures (and like the synthetic run, under the flight-sensitivity rule of _same_decisions)."""
    mission, synthetic = _multi_stop_variant(tmp_path)
    env = {**os.environ, "WORLDS_KILL_AT_CAPTURE": "0"}
    worlds = [sys.executable, "-m", "worlds_flow"]
    p = subprocess.run([*worlds, "fly", mission, "--connect", sitl.url, "--post-landing",
                        "--run-id", "pl-killed", "-q"], env=env, capture_output=True, text=True,
                       timeout=240)
    assert p.returncode == -9, p.stderr[-2000:]
    runs = Path(os.environ["WORLDS_RUNS"])
    vj = json.loads((runs / "pl-killed" / "vehicle.json").read_text())
    assert set(vj["captures"]) == {"p0s0"}, vj.get("captures")  # persisted before the kill
    assert _vehicle_state(sitl.url)["armed"]  # SITL flies on (AUTO) with nobody on the link
    env.pop("WORLDS_KILL_AT_CAPTURE")
    q = subprocess.run([*worlds, "resume", "pl-killed", "--json"], env=env,
                       capture_output=True, text=True, timeout=360)
    assert q.returncode == 0, q.stderr[-2000:]
    from worlds_flow.rundrive import RunResult

    r = RunResult.from_dict(json.loads(q.stdout))
    assert r.resumed
    # the resumed mission flies from its first stop, each arrival at its stop: ArduPilot re-enters
    # AUTO at the item the killed run's mission had reached, which had counted a far-off item's
    # MISSION_ITEM_REACHED as the first stop's (196 m away) and then timed out on the next
    arrivals = json.loads((runs / "pl-killed" / "flight.json").read_text())["arrivals"]
    assert arrivals and all(a["horizontal_error_m"] <= 2.0 for a in arrivals), arrivals
    _same_decisions(r, synthetic)
    trace = _trace(r.run_dir)
    legs = [(e["pass_index"], e["stop"]) for e in trace if e["node"] == "flight"]
    assert len(legs) == len(set(legs)) == r.stops, legs  # each stop captured once
    assert all(e["mode"] == "post-landing" for e in trace if e["node"] == "flight")
    vj = json.loads((runs / "pl-killed" / "vehicle.json").read_text())
    assert set(vj["captures"]) == {f"p{pi}s{si}" for pi, si in legs}
    # stop 0's image is the pose captured before the kill, not a second flight
    assert vj["captures"]["p0s0"]["reported"] == pytest.approx(vj_first_reported(trace), abs=0.01)
    observed = [(e["pass_index"], e["stop"]) for e in trace if e["node"] == "observe"]
    assert sorted(observed) == sorted(legs)  # perceived once each, after the landing
    nodes = [e["node"] for e in trace]
    resumed_at = nodes.index("flight_resume")
    assert "flight_landed" in nodes[resumed_at:]
    # the uninterrupted run with the same evidence: a fresh post-landing run handed these
    # captures decides exactly alike (it never flies: every stop is captured already)
    from worlds_flow.flight.fly import flight_config
    from worlds_flow.runner import run_mission

    replay = runs / "pl-replay"
    replay.mkdir()
    (replay / "vehicle.json").write_text(json.dumps({"captures": vj["captures"]}))
    u = run_mission(flight_config(mission, connect=sitl.url, post_landing=True), "pl-replay")
    assert (u.status, u.target_id, u.via, u.passes, u.stops) == \
        (r.status, r.target_id, r.via, r.passes, r.stops)
    assert _detections(u.run_dir) == _detections(r.run_dir)
    assert not [e for e in _trace(u.run_dir) if e["node"] in ("flight", "flight_connect")]
    deadline = time.monotonic() + 5
    while time.monotonic() < deadline and _vehicle_state(sitl.url)["armed"]:
        time.sleep(0.5)
    assert not _vehicle_state(sitl.url)["armed"]


def vj_first_reported(trace: list[dict]) -> list[float]:
    """Stop 0's reported pose as the killed process traced it (the resume must reuse it)."""
    return [e for e in trace if e["node"] == "flight" and e["stop"] == 0][0]["reported"]


def test_sigint_mid_tour_sends_the_vehicle_home_then_exits_130(sitl) -> None:
    import signal

    worlds = [sys.executable, "-m", "worlds_flow"]
    p = subprocess.Popen([*worlds, "fly", MISSION, "--connect", sitl.url, "--run-id", "aborted"],
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        assert p.stdout is not None
        deadline = time.monotonic() + 180
        for line in p.stdout:  # the first stop captured: the vehicle is up and flying on
            if line.startswith("observe  stop 0") or time.monotonic() > deadline:
                break
        p.send_signal(signal.SIGINT)  # by its PID
        rc = p.wait(timeout=240)
    finally:
        if p.poll() is None:
            p.kill()
    err = p.stderr.read() if p.stderr else ""
    assert rc == 130, err[-2000:]
    assert "sending the vehicle home" in err
    runs = Path(os.environ["WORLDS_RUNS"])
    flight = json.loads((runs / "aborted" / "flight.json").read_text())
    assert flight["end"] == "RTL and disarmed"
    assert flight["arrivals"] and flight["arrivals"][0]["stop"] == 0
    assert not _vehicle_state(sitl.url)["armed"]
    assert not (runs / "aborted" / "result.json").exists()  # interrupted, resumable
