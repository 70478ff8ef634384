"""`worlds bench fly`: the demo missions flown on ArduCopter SITL, beside their synthetic runs.

Per mission: the synthetic run (baseline decisions), the discrete executor's arrival error on the
same tour (CityNav's 5 m / 30° lattice, budget unbounded so every leg completes), the tour flown
in flight at ``speedup`` (wall time, simulated time from takeoff to disarm, arrival error per stop
as the vehicle reported it, commands and retries, same decision as synthetic?), and the same tour
again through the loopback relay at ``loss`` packet loss each way. ``slow_speedup`` flies the first
mission once more at that speed-up (1 = real time).

SITL is not a real flight: no wind unless SIM_WIND_* is set, a simulated GPS and EKF, a simulated
battery, no camera (the capture is the synthetic scene rendered at the reported pose).
"""

from __future__ import annotations

import os
import statistics
import tempfile
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

EXECUTOR_BUDGET = 10_000  # arrival accuracy only: every leg completes


def default_missions() -> list[Path]:
    from worlds_flow.paths import REPO_ROOT

    return sorted((REPO_ROOT / "configs" / "missions").glob("*.yaml"))


def _flight_figures(wall_s: float, result: Any, flight: dict[str, Any],
                    base: Any) -> dict[str, Any]:
    errs = [a["horizontal_error_m"] for a in flight.get("arrivals") or []]
    ev = {e["event"]: e for e in flight.get("events") or []}
    sim = None
    if "takeoff" in ev and "landed" in ev:
        sim = round(ev["landed"]["sim_s"] - ev["takeoff"]["sim_s"], 1)
    cmds = flight.get("commands") or {}
    return {
        "wall_s": round(wall_s, 1),
        "sim_flight_s": sim,
        "stops": len(errs),
        "arrival_median_m": round(statistics.median(errs), 2) if errs else None,
        "arrival_max_m": round(max(errs), 2) if errs else None,
        "commands": cmds.get("total"),
        "retries": cmds.get("total_retries"),
        "end": flight.get("end"),
        "same_decision": (result.status, result.target_id) == (base.status, base.target_id),
        "target_id": result.target_id,
    }


def bench_fly(missions: list[str] | None = None, *, speedup: float = 10.0,
              slow_speedup: float | None = None, loss: float = 0.10,
              progress: Callable[[str], None] | None = None) -> dict[str, Any]:
    from worlds_flow.config import load_config
    from worlds_flow.eval.executor import execute
    from worlds_flow.flight.fly import flight_config, fly, mission_home
    from worlds_flow.flight.relay import Relay
    from worlds_flow.flight.sitl import Sitl
    from worlds_flow.records import View
    from worlds_flow.runner import run_mission
    from worlds_flow.runs import inspect_run
    from worlds_flow.services import prior_of, start_pose

    say = progress or (lambda _s: None)
    paths = [Path(m) for m in missions] if missions else default_missions()
    rows: list[dict[str, Any]] = []
    old_runs = os.environ.get("WORLDS_RUNS")
    with tempfile.TemporaryDirectory(prefix="worlds-bench-fly-") as tmp:
        os.environ["WORLDS_RUNS"] = tmp
        try:
            for i, path in enumerate(paths):
                cfg = load_config(path)
                name = cfg.mission.name
                say(f"{name}: synthetic run")
                base = run_mission(cfg, f"{name}-synthetic")
                info = inspect_run(base.run_id, history=False)
                views = [s["view"] for t in info["tours"] for s in t["stops"]]
                pose = start_pose(cfg, prior_of(cfg))
                traj = execute(pose, [View.model_validate(v) for v in views],
                               budget=EXECUTOR_BUDGET, motion=cfg.contract.motion)
                disc = traj.arrival_errors("sensing")
                row: dict[str, Any] = {
                    "mission": name, "stops": len(views), "synthetic_target": base.target_id,
                    "executor_median_m": round(disc.get("median_m", float("nan")), 2),
                    "executor_max_m": round(disc.get("max_m", float("nan")), 2),
                }
                runs = [("flown", speedup, 0.0)]
                if loss > 0:
                    runs.append(("lossy", speedup, loss))
                if slow_speedup is not None and i == 0:
                    runs.append(("slow", slow_speedup, 0.0))
                for label, sp, lo in runs:
                    say(f"{name}: flying at speedup {sp:g}" + (f", {lo:.0%} loss" if lo else ""))
                    t0 = time.perf_counter()
                    if lo:
                        with Sitl(mission_home(cfg), speedup=sp) as sitl, \
                                Relay(sitl.port, loss=lo, seed=i) as relay:
                            r, flight = fly(flight_config(cfg), connect=relay.url,
                                            run_id=f"{name}-{label}")
                            fig = _flight_figures(time.perf_counter() - t0, r, flight, base)
                            fig["dropped_frames"] = relay.dropped
                            fig["loss_seen"] = round(relay.dropped / max(
                                1, relay.dropped + relay.forwarded), 3)
                    else:
                        r, flight = fly(cfg, run_id=f"{name}-{label}", speedup=sp)
                        fig = _flight_figures(time.perf_counter() - t0, r, flight, base)
                    fig["speedup"] = sp
                    row[label] = fig
                rows.append(row)
        finally:
            if old_runs is None:
                os.environ.pop("WORLDS_RUNS", None)
            else:
                os.environ["WORLDS_RUNS"] = old_runs
    return {"speedup": speedup, "loss": loss, "missions": rows,
            "note": "SITL: no wind, simulated GPS/EKF and battery, no camera (scene rendered at "
            "the reported pose); wall time includes SITL boot and EKF wait"}


def print_report(rep: dict[str, Any]) -> None:
    print(f"worlds bench fly: demo missions on ArduCopter SITL (speedup {rep['speedup']:g}; "
          f"lossy = {rep['loss']:.0%} frame loss each way)")
    hdr = (f"{'mission':<28} {'run':<6} {'x':>4} {'wall s':>7} {'sim s':>6} {'stops':>5} "
           f"{'arr med':>7} {'arr max':>7} {'exec med':>8} {'exec max':>8} {'cmds':>5} "
           f"{'retry':>5} {'same':>5}")
    print(hdr)
    print("-" * len(hdr))
    for row in rep["missions"]:
        for label in ("flown", "lossy", "slow"):
            f = row.get(label)
            if f is None:
                continue
            med = f["arrival_median_m"]
            mx = f["arrival_max_m"]
            print(f"{row['mission']:<28} {label:<6} {f['speedup']:>4g} {f['wall_s']:>7.1f} "
                  f"{f['sim_flight_s'] if f['sim_flight_s'] is not None else '-':>6} "
                  f"{f['stops']:>5} {med if med is not None else '-':>7} "
                  f"{mx if mx is not None else '-':>7} {row['executor_median_m']:>8} "
                  f"{row['executor_max_m']:>8} {f['commands'] or 0:>5} {f['retries'] or 0:>5} "
                  f"{'yes' if f['same_decision'] else 'NO':>5}")
    print(rep["note"])
