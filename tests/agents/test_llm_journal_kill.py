"""The kill-during-a-call hook under parallel Reasoners: when the Nth reply arrives, exactly the
N-1 replies before it are in the journal, however the threads interleave. The real-server test
(test_llm_real_server) rests on this; there, two Reasoner threads racing on the reply counter
sometimes left 3 replies journaled at KILL_AT=3 (a lost count) or 1 (a reply counted but not yet
written when the kill came)."""

from __future__ import annotations

import random
import sys
import threading
import time
from pathlib import Path

import pytest

pytest.importorskip("langchain_core", reason="the llm extra is not installed")

from langchain_core.messages import AIMessage, HumanMessage  # noqa: E402

from worlds_flow.agents.base import AgentsConfig, Usage  # noqa: E402
from worlds_flow.agents.llm_transport import JOURNAL, KILL_AT_CALL_ENV, ModelSession  # noqa: E402

KILL_AT = 3
THREADS = 6


class Killed(BaseException):
    """Stands for SIGKILL: it ends the thread that met it (not caught by the session)."""


class SlowModel:
    """Answers after a random few microseconds, so replies of parallel calls interleave."""

    def __init__(self, rng: random.Random) -> None:
        self.rng = rng

    def invoke(self, messages):
        time.sleep(self.rng.uniform(0.0, 0.0005))
        return AIMessage(content='{"ok": true}')


def _one_trial(tmp: Path, seed: int) -> int:
    """Journal lines on disk at the moment the KILL_AT-th reply arrived."""
    at_kill: list[int] = []
    stop = threading.Event()

    def kill() -> None:
        at_kill.append(len((tmp / JOURNAL).read_text().splitlines())
                       if (tmp / JOURNAL).is_file() else 0)
        stop.set()
        raise Killed

    session = ModelSession(AgentsConfig(), Usage(), sleep=lambda s: None, kill=kill)
    session.attach(tmp, None)
    model = SlowModel(random.Random(seed))
    barrier = threading.Barrier(THREADS)

    def reasoner(i: int) -> None:
        barrier.wait(timeout=10)
        for k in range(3):
            if stop.is_set():
                return
            try:
                session.invoke(model, [HumanMessage(f"r{i} call {k}")], role="reasoner",
                               stage="ground", mode="json", model_name="m", agent=f"r{i}")
            except Killed:
                return

    threads = [threading.Thread(target=reasoner, args=(i,)) for i in range(THREADS)]
    for t in threads:
        t.start()
    for t in threads:
        t.join(timeout=30)
    assert not any(t.is_alive() for t in threads)
    assert len(at_kill) == 1, at_kill  # the hook fires once, at the KILL_AT-th reply only
    return at_kill[0]


def test_exactly_the_replies_before_the_killed_one_are_journaled(tmp_path, monkeypatch) -> None:
    monkeypatch.setenv(KILL_AT_CALL_ENV, str(KILL_AT))
    old = sys.getswitchinterval()
    sys.setswitchinterval(1e-6)  # switch threads as often as the interpreter can
    seen = []
    try:
        for seed in range(60):
            (tmp_path / f"t{seed}").mkdir()
            seen.append(_one_trial(tmp_path / f"t{seed}", seed))
    finally:
        sys.setswitchinterval(old)
    assert set(seen) == {KILL_AT - 1}, sorted(seen)
