"""Flight commands: `worlds fly`, `worlds sim ardupilot`, `worlds bench fly`."""

from __future__ import annotations

import signal
import sys
import time
from typing import Annotated

import typer

from worlds_flow.cli.app import app, bench_app
from worlds_flow.cli.flow import SetOpt, _print_result, _progress
from worlds_flow.errors import ConfigError
from worlds_flow.fileio import dumps_json

sim_app = typer.Typer(help="Simulators for other tools (MAVProxy, QGroundControl).",
                      no_args_is_help=True)
app.add_typer(sim_app, name="sim")


def _print_flight(f: dict) -> None:
    if not f:
        return
    err = f.get("arrival_error_m") or {}
    cmds = f.get("commands") or {}
    line = (f"flight:   {len(f.get('arrivals') or [])} stops flown, end: {f.get('end')}, "
            f"{cmds.get('total', 0)} commands ({cmds.get('total_retries', 0)} retries)")
    if err:
        line += f", arrival error median {err['median']:.2f} m / max {err['max']:.2f} m"
    print(line)
    for o in f.get("link_outages") or []:
        print(f"          link lost {o['seconds']:.1f} s")
    print(f"          telemetry log: {f.get('tlog')}")


@app.command("fly")
def fly_cmd(
    config: Annotated[str, typer.Argument(help="mission YAML (configs/missions/*.yaml)")],
    connect: Annotated[str | None, typer.Option(
        "--connect", help="vehicle URL (tcp:HOST:PORT, udpin:0.0.0.0:14550, /dev/ttyACM0,"
        "115200); default: start the configured ArduCopter SITL on loopback")] = None,
    post_landing: Annotated[bool, typer.Option(
        "--post-landing", help="fly each pass as an AUTO mission, land, then run perception")
    ] = False,
    run_id: Annotated[str | None, typer.Option("--run-id", help="run id (= thread id); an "
                                               "interrupted one resumes")] = None,
    speedup: Annotated[float | None, typer.Option("--speedup", help="SITL speed-up")] = None,
    set_: SetOpt = None,
    json_out: Annotated[bool, typer.Option("--json", help="print result + flight as JSON")] = False,
    quiet: Annotated[bool, typer.Option("--quiet", "-q")] = False,
) -> None:
    """Fly a mission over MAVLink: the observe step flies to each stop and captures there.

    Safety: the tour is checked against the geofence (map area, contract altitudes) before
    arming; Ctrl-C / SIGTERM sends the vehicle home (RTL/LAND) before exiting; a lost link
    commands RTL when it returns; the vehicle is never left armed on the ground."""
    from worlds_flow.flight.fly import fly

    if speedup is not None and not 0 < speedup <= 100:
        raise ConfigError(f"--speedup {speedup:g} is outside (0, 100]", where="--speedup",
                          fix="use e.g. --speedup 10")
    r, flight = fly(config, connect=connect, post_landing=post_landing or None, run_id=run_id,
                    overrides=set_, speedup=speedup,
                    progress=None if (quiet or json_out) else _progress)
    if json_out:
        print(dumps_json({"result": r.to_dict(), "flight": flight}, indent=2, default=str))
        return
    _print_result(r)
    _print_flight(flight)


def _parse_home(home: str) -> tuple[float, float, float, float]:
    parts = [p for p in home.split(",") if p.strip()]
    try:
        vals = [float(p) for p in parts]
    except ValueError:
        vals = []
    if len(vals) not in (2, 3, 4) or not (-90 <= vals[0] <= 90 and -180 <= vals[1] <= 180):
        raise ConfigError(f"--home {home!r} is not lat,lon[,alt_amsl[,yaw]]", where="--home",
                          fix="write e.g. --home 60.1699,24.9384")
    vals += [0.0] * (4 - len(vals))
    return (vals[0], vals[1], vals[2], vals[3])


@sim_app.command("ardupilot")
def sim_ardupilot_cmd(
    home: Annotated[str, typer.Option("--home", help="lat,lon[,alt_amsl[,yaw]]")] =
        "60.169900,24.938400",
    speedup: Annotated[float, typer.Option("--speedup")] = 1.0,
    instance: Annotated[int | None, typer.Option("--instance", "-I",
                                                 help="SITL -I N (port 5760+10N)")] = None,
    binary: Annotated[str | None, typer.Option("--binary", help="arducopter SITL binary")] = None,
    duration: Annotated[float | None, typer.Option(
        "--duration", help="stop after this many seconds (default: until Ctrl-C)")] = None,
) -> None:
    """Start ArduCopter SITL on loopback for other tools; print its URL; stop it on Ctrl-C."""
    from worlds_flow.flight.sitl import Sitl

    if not 0 < speedup <= 100:
        raise ConfigError(f"--speedup {speedup:g} is outside (0, 100]", where="--speedup",
                          fix="use e.g. --speedup 1")
    sitl = Sitl(_parse_home(home), speedup=speedup, binary=binary, instance=instance)
    stop = {"now": False}

    def on_signal(_s: int, _f: object) -> None:
        stop["now"] = True

    prev = {s: signal.signal(s, on_signal) for s in (signal.SIGINT, signal.SIGTERM)}
    try:
        with sitl:
            print(f"ArduCopter SITL pid {sitl.pid}: {sitl.url} (home {home}, speedup "
                  f"{speedup:g}); connect one client, e.g. mavproxy.py --master {sitl.url}",
                  flush=True)
            end = time.monotonic() + duration if duration else None
            while not stop["now"] and sitl.running() and (end is None or time.monotonic() < end):
                time.sleep(0.2)
            rc = sitl.proc.returncode if sitl.proc is not None else None
        print(f"SITL stopped (rc {rc if rc is not None else sitl.proc.returncode})", flush=True)  # type: ignore[union-attr]
    finally:
        for s, h in prev.items():
            signal.signal(s, h)


@bench_app.command("fly")
def bench_fly_cmd(
    missions: Annotated[list[str] | None, typer.Argument(help="mission YAMLs (default: the "
                                                        "demo missions)")] = None,
    speedup: Annotated[float, typer.Option("--speedup")] = 10.0,
    slow_speedup: Annotated[float | None, typer.Option(
        "--also-speedup", help="fly the first mission again at this speed-up (e.g. 1)")] = None,
    loss: Annotated[float, typer.Option("--loss", help="packet loss of the lossy run")] = 0.10,
    json_out: Annotated[bool, typer.Option("--json")] = False,
) -> None:
    """Demo missions flown on SITL: wall and simulated time, arrival error per stop (median,
    max) beside the discrete executor's, commands and retries, and the same tour at packet loss."""
    from worlds_flow.bench.fly import bench_fly, print_report

    rep = bench_fly(missions or None, speedup=speedup, slow_speedup=slow_speedup, loss=loss,
                    progress=lambda s: print(s, file=sys.stderr, flush=True))
    if json_out:
        sys.stdout.write(dumps_json(rep, indent=2))
        print()
    else:
        print_report(rep)
