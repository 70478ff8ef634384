"""The benchmark timeline: the steady rate counts only the time every worker had work (no
start-up, no tail), tasks cut by the window count by the share inside it, and the FIFO bound is
what a perfect machine would give for the same tasks in the same order."""

from __future__ import annotations

import pytest

from worlds_flow.eval.throughput import fifo_bound, timeline


def _row(pid: int, a: float, b: float, cpu: float = 0.5) -> dict:
    return {"pid": pid, "t_start": a, "t_end": b, "task_cpu_s": cpu}


def test_steady_window_ends_when_the_first_worker_runs_out_of_work() -> None:
    # Worker 1: three 1 s tasks from t=10; worker 2: one 1 s task, then a 4 s one (the tail).
    rows = [_row(1, 10, 11), _row(1, 11, 12), _row(1, 12, 13),
            _row(2, 10, 11), _row(2, 11, 15)]
    t = timeline(rows, ready_at=10.0, workers=2)
    assert t["window_s"] == pytest.approx(3.0)  # worker 1's last finish
    assert t["tail_s"] == pytest.approx(2.0)
    # In the window: 3 + 1 tasks whole and 2 s of the 4 s task.
    assert t["steady_tasks_per_min"] == pytest.approx((4 + 0.5) / 3.0 * 60.0, abs=0.01)
    w1, w2 = t["per_worker"]
    assert (w1["tasks"], w1["busy_s"], w1["idle_at_end_s"]) == (3, 3.0, 2.0)
    assert (w2["tasks"], w2["busy_s"], w2["idle_at_end_s"]) == (2, 5.0, 0.0)
    assert w1["cpu_per_task_s"] == 0.5 and w1["gaps_s"] == 0.0


def test_dispatch_gaps_and_start_up_are_not_hidden() -> None:
    # The worker was warm at t=0 but got its first task at t=1 and waited 0.5 s between tasks.
    rows = [_row(7, 1.0, 2.0), _row(7, 2.5, 3.5)]
    t = timeline(rows, ready_at=0.0, workers=1)
    assert t["window_s"] == pytest.approx(3.5)
    assert t["steady_tasks_per_min"] == pytest.approx(2 / 3.5 * 60.0, abs=0.01)
    assert t["per_worker"][0]["gaps_s"] == pytest.approx(1.5)


def test_a_worker_without_work_leaves_no_steady_window() -> None:
    t = timeline([_row(1, 0.0, 1.0)], ready_at=0.0, workers=2)
    assert t["steady_tasks_per_min"] is None and t["workers_seen"] == 1
    assert timeline([], ready_at=0.0, workers=1)["steady_tasks_per_min"] is None


def test_fifo_bound() -> None:
    assert fifo_bound([1, 1, 1, 1], 2) == 2.0
    assert fifo_bound([1, 1, 4], 2) == pytest.approx(6 / 5)  # the long task comes last
    assert fifo_bound([4, 1, 1], 2) == pytest.approx(6 / 4)
    assert fifo_bound([2, 3], 1) == 1.0
    assert fifo_bound([], 2) is None
