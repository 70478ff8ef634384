"""Progress lines stay whole when the L Reasoners say them from parallel threads (a printed line
is two writes, the text and its newline; a demo run once printed "6 requestsreason r2 ...")."""

from __future__ import annotations

import threading
import time
from types import SimpleNamespace

from worlds_flow.context import FlowContext
from worlds_flow.records import Pose


def test_lines_said_from_parallel_threads_are_not_split() -> None:
    out: list[str] = []

    def printer(line: str) -> None:  # like print(): the text, a pause, then the newline
        out.append(line)
        time.sleep(0.002)
        out.append("\n")

    ctx = FlowContext(cfg=SimpleNamespace(), prior=None, observer=None, segmenter=None,  # type: ignore[arg-type]
                      agents=None, contract=None, planner=None, run=None,  # type: ignore[arg-type]
                      start=Pose(x=0, y=0, z=50), progress=printer)
    start = threading.Barrier(5)

    def reasoner(i: int) -> None:
        start.wait()
        for k in range(4):
            ctx.say(f"reason   r{i} line {k}")

    threads = [threading.Thread(target=reasoner, args=(i,)) for i in range(5)]
    for t in threads:
        t.start()
    for t in threads:
        t.join(10)
    lines = "".join(out).splitlines()
    assert len(lines) == 20
    assert all(line.startswith("reason   r") and line.count("reason") == 1 for line in lines)
