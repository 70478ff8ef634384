"""kill -9 during the tour, then `worlds resume`: the same result as an uninterrupted run with the
same seed, and no completed stage runs again (counted from trace.jsonl and the per-process call
counter). Without durable per-step checkpoints this fails: the resumed process would start over."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
from collections import Counter
from pathlib import Path

import pytest

from tests.flow.support import MISSION, Finished
from worlds_flow.context import KILL_AT_STOP_ENV
from worlds_flow.runfolder import RunFolder
from worlds_flow.runs import inspect_run


def _worlds(args: list[str], env: dict[str, str]) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-m", "worlds_flow", *args], env=env,
                          capture_output=True, text=True, timeout=240)


def _per_stop(trace: list[dict]) -> Counter[tuple[str, object]]:
    return Counter((e["node"], e.get("stop", e.get("reasoner_id", e.get("pass_index"))))
                   for e in trace)


def test_kill_during_tour_then_resume_matches_uninterrupted(in_runs: Finished) -> None:
    base = in_runs.result
    assert base.stops >= 1
    k = 1 if base.stops >= 2 else 0  # kill at the second stop when there is one
    env = {**os.environ, "WORLDS_RUNS": str(in_runs.runs), KILL_AT_STOP_ENV: str(k)}

    killed = _worlds(["run", str(MISSION), "--run-id", "killed"], env)
    assert killed.returncode == -signal.SIGKILL, killed.stderr[-2000:]
    run = RunFolder("killed", in_runs.runs)
    before = run.node_counts()
    assert before["reason"] == 5 and before["tour"] == 1 and before["finalize"] == 0
    assert before["observe"] == k and before["update"] == k
    assert run.result() is None
    assert f"stop {k} (" not in killed.stdout

    env.pop(KILL_AT_STOP_ENV)
    resumed = _worlds(["resume", "killed", "--json"], env)
    assert resumed.returncode == 0, resumed.stderr[-3000:]
    r = json.loads(resumed.stdout)

    # Same decision as the uninterrupted run with the same seed.
    assert (r["status"], r["target_id"], r["via"], r["stops"], r["passes"]) == (
        base.status, base.target_id, base.via, base.stops, base.passes)
    assert r["target_xy"] == (list(base.target_xy) if base.target_xy else None)
    assert r["resumed"] is True

    # No completed stage ran again: the resumed process did not plan, retain or plan the tour,
    # and observed only the stops that had not been observed.
    calls = r["calls"]
    assert "reason" not in calls and "retain" not in calls and "tour" not in calls
    assert calls["observe"] == base.stops - k
    after = _per_stop(run.read_trace())
    assert all(n == 1 for n in after.values()), [k for k, n in after.items() if n > 1]
    base_counts = RunFolder(in_runs.run_id, in_runs.runs).node_counts()
    assert run.node_counts() == base_counts

    # The recorded decisions match the uninterrupted run's, verdict for verdict.
    a, b = inspect_run("killed", history=False), inspect_run(in_runs.run_id, history=False)
    assert a["decisions"] == b["decisions"]
    assert a["verdicts_by_stop"] == b["verdicts_by_stop"]
    assert [t["stops"] for t in a["tours"]] == [t["stops"] for t in b["tours"]]


def test_resume_of_finished_run_reruns_nothing(in_runs: Finished) -> None:
    from worlds_flow.runner import resume, run_mission

    run = RunFolder(in_runs.run_id, in_runs.runs)
    counts = run.node_counts()
    again = run_mission(MISSION, in_runs.run_id)
    assert again.reused and again.target_id == in_runs.result.target_id
    assert resume(in_runs.run_id).reused
    assert run.node_counts() == counts
    assert Path(run.result_path).is_file()


class _Killed(BaseException):
    """Stands for a kill -9: nothing in the runner may catch it as an error of its own."""


def test_kill_after_a_step_saved_its_writes_but_not_its_checkpoint_resumes(
    in_runs: Finished, monkeypatch: pytest.MonkeyPatch
) -> None:
    """LangGraph saves each task's writes as the task ends and the step's checkpoint after every
    task of the step: a kill in between leaves a thread whose next step has all its writes saved,
    so `next` is empty although the run has not finished. Resume must apply those writes and go on
    (it used to call the run finished and fail with "stopped before finalize (next: ())")."""
    from contextlib import contextmanager

    from worlds_flow import runbinding
    from worlds_flow.checkpoint import open_saver
    from worlds_flow.graph import compile_graph
    from worlds_flow.runbinding import thread_config
    from worlds_flow.runner import resume, run_mission

    with open_saver() as saver:
        history = list(compile_graph(saver).get_state_history(thread_config(in_runs.run_id)))
    observe_step = min(s.metadata["step"] for s in history if s.next == ("observe",))
    real_open = runbinding.open_saver

    @contextmanager
    def killed_before_the_next_checkpoint(cfg, **kw):  # noqa: ANN001, ANN003, ANN202
        with real_open(cfg, **kw) as saver:
            put = saver.put

            def put_or_die(config, checkpoint, metadata, new_versions):  # noqa: ANN001, ANN202
                if metadata.get("step") == observe_step + 1:
                    raise _Killed
                return put(config, checkpoint, metadata, new_versions)

            saver.put = put_or_die
            yield saver

    monkeypatch.setattr(runbinding, "open_saver", killed_before_the_next_checkpoint)
    with pytest.raises(_Killed):
        run_mission(MISSION, "between-writes")
    monkeypatch.setattr(runbinding, "open_saver", real_open)

    with open_saver() as saver:
        snap = compile_graph(saver).get_state(thread_config("between-writes"))
    assert snap.next == () and snap.values.get("result") is None  # the window this test is about
    assert [t.name for t in snap.tasks] == ["observe"]

    r = resume("between-writes")
    base = in_runs.result
    assert (r.status, r.target_id, r.via, r.stops, r.passes) == (
        base.status, base.target_id, base.via, base.stops, base.passes)
    assert r.calls.get("observe", 0) == base.stops - 1  # the saved observation is not made again
    run = RunFolder("between-writes", in_runs.runs)
    assert run.node_counts() == RunFolder(in_runs.run_id, in_runs.runs).node_counts()
