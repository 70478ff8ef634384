"""A finished demo mission shared by the flow tests (real services end to end)."""

from __future__ import annotations

import pytest

from tests.flow.support import MISSION, Finished


@pytest.fixture(scope="session")
def finished_run(tmp_path_factory: pytest.TempPathFactory) -> Finished:
    from worlds_flow.runner import run_mission

    runs = tmp_path_factory.mktemp("flow-runs")
    with pytest.MonkeyPatch.context() as mp:
        mp.setenv("WORLDS_RUNS", str(runs))
        mp.setenv("WORLDS_CACHE", str(runs.parent / "cache"))
        r = run_mission(MISSION, "baseline")
    return Finished(runs=runs, run_id="baseline", result=r)


@pytest.fixture
def in_runs(finished_run: Finished, monkeypatch: pytest.MonkeyPatch) -> Finished:
    """Point WORLDS_RUNS at the shared finished run's folder for this test."""
    monkeypatch.setenv("WORLDS_RUNS", str(finished_run.runs))
    return finished_run
