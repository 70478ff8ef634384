"""A bench episode stopped after any superstep and resumed by fresh services decides, and is
scored and counted, exactly as the uninterrupted episode: the results row the bench writes
(`decision_fields`) is the same. The Ray cluster test kills a driver at a random moment and
compares with the process pool; this walks every step boundary of the demo episodes instead, in
one process (the memoised services forgotten before each resume, as a killed worker loses them).

The kill falls after a step's checkpoint is written and before the runner hears of the step,
the window where a task's writes are durable but what the runner does per step is not."""

from __future__ import annotations

from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any

import pytest

from worlds_flow import runbinding, services
from worlds_flow.eval.arms import ARMS
from worlds_flow.eval.episodes import load_episode_set
from worlds_flow.eval.suite import decision_fields, run_task
from worlds_flow.paths import REPO_ROOT

DEMO = REPO_ROOT / "configs/bench/episodes/demo-v1.json"
CASES = [("k1", 0), ("k1", 1), ("k1", 2), ("control", 1)]


class _Killed(BaseException):
    """Stands for a kill -9: no handler of the runner or the bench may catch it."""


@contextmanager
def _killed_after_step(step: int | None, seen: list[int]) -> Iterator[None]:
    """Checkpointers that record each step they write and die right after writing ``step``."""
    real_open = runbinding.open_saver

    @contextmanager
    def opener(cfg: Any, **kw: Any) -> Iterator[Any]:
        with real_open(cfg, **kw) as saver:
            put = saver.put

            def put_then_die(config, checkpoint, metadata, new_versions):  # noqa: ANN001, ANN202
                out = put(config, checkpoint, metadata, new_versions)
                seen.append(int(metadata.get("step", -1)))
                if metadata.get("step") == step:
                    raise _Killed
                return out

            saver.put = put_then_die
            yield saver

    runbinding.open_saver = opener
    try:
        yield
    finally:
        runbinding.open_saver = real_open


def _task(arm: str, episode: Any, runs: Path, bench: str) -> dict[str, Any]:
    return {"bench": bench, "episode": episode.model_dump(mode="json"),
            "arm": ARMS[arm].model_dump(mode="json"), "budgets": [200],
            "mission": {"flow": {"seed": 0}}, "runs_dir": str(runs)}


def _row(task: dict[str, Any], kill_step: int | None = None) -> tuple[dict[str, Any], list[int]]:
    services.clear_memo()  # a fresh worker: no service memoised by an earlier run
    seen: list[int] = []
    with _killed_after_step(kill_step, seen):
        row = run_task(task)
    assert row["status"] == "done", row
    return {k: v for k, v in decision_fields(row).items() if k != "run_id"}, seen


@pytest.mark.slow
@pytest.mark.parametrize(("arm", "index"), CASES, ids=[f"{a}-{i:03d}" for a, i in CASES])
def test_a_resume_after_any_step_gives_the_uninterrupted_row(
    arm: str, index: int, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.setenv("WORLDS_RUNS", str(tmp_path / "runs"))  # run_task sets it per task
    episode = load_episode_set(DEMO).episodes[index]
    base, steps = _row(_task(arm, episode, tmp_path / "runs", "whole"))
    assert max(steps) >= 5  # plan, retain, tour, a stop, judge, finalize
    differ = {}
    for step in range(max(steps)):
        task = _task(arm, episode, tmp_path / "runs", f"stop{step}")
        with pytest.raises(_Killed):
            _row(task, kill_step=step)
        got, _ = _row(task)
        if got != base:
            differ[step] = {k: (base.get(k), got.get(k)) for k in base.keys() | got.keys()
                            if base.get(k) != got.get(k)}
    assert not differ, differ
