"""The safety wrapper around a run whose observer flies a vehicle: operator abort (SIGINT /
SIGTERM) sends the vehicle home before the process exits, and whatever ends the run (finish,
error, abort) lands and disarms it. A no-op for observers that do not fly."""

from __future__ import annotations

import contextlib
import signal
import sys
import threading
from collections.abc import Iterator
from typing import Any


@contextlib.contextmanager
def flight_guard(observer: Any) -> Iterator[None]:
    end = getattr(observer, "end_flight", None)
    if end is None:
        yield
        return
    on_signal = getattr(observer, "on_signal", None)
    installed: dict[int, Any] = {}
    state: dict[str, Any] = {"aborting": False, "signal": None}

    def handler(signum: int, _frame: Any) -> None:
        if state["aborting"]:
            print("worlds: landing in progress, please wait (kill -9 leaves the vehicle to its "
                  "own failsafe)", file=sys.stderr, flush=True)
            return
        state["aborting"] = True
        state["signal"] = signal.Signals(signum).name
        print(f"worlds: {state['signal']}: sending the vehicle home, then exiting",
              file=sys.stderr, flush=True)
        if on_signal is None or not on_signal(signum):
            raise KeyboardInterrupt  # not inside a flight wait: stop the run here

    if threading.current_thread() is threading.main_thread():
        for sig in (signal.SIGINT, signal.SIGTERM):
            installed[sig] = signal.signal(sig, handler)
    error: BaseException | None = None
    try:
        yield
    except BaseException as e:
        error = e
    state["aborting"] = True  # a signal now only says "landing in progress"
    try:
        summary = end(error) or {}
    finally:
        for sig, prev in installed.items():
            signal.signal(sig, prev)
    if isinstance(error, KeyboardInterrupt) and state["signal"]:
        from worlds_flow.tools.mavlink.vehicle import FlightAborted

        raise FlightAborted(f"flight aborted by the operator ({state['signal']}); vehicle: "
                            f"{summary.get('end', 'not flying')}", where="worlds fly",
                            fix="`worlds resume RUN_ID` continues the mission") from error
    if error is not None:
        raise error
