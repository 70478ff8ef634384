"""Runtime context of a flow run: the services the nodes use, injected through LangGraph's
``context_schema`` / ``runtime.context`` and never stored in checkpoints.

The prior SWS (immutable; checkpoints refer to it by content hash), the observer, the segmenter,
the agent backend, the contract and planner settings, the run folder and the perception writer
(the only object that can change runtime facts; only the observe node touches it). The config held
here is the policy view: the mission's scoring target is removed before a context is built.
"""

from __future__ import annotations

import os
import secrets
import signal
import threading
from collections import Counter
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

from worlds_flow.agents.base import AgentBackend
from worlds_flow.config import MissionConfig, PlannerConfig
from worlds_flow.planning.contract import Contract
from worlds_flow.records import Pose
from worlds_flow.runfolder import RunFolder
from worlds_flow.sws.prior import PriorLayer
from worlds_flow.sws.runtime import PerceptionWriter, RuntimeLayer
from worlds_flow.sws.state import StructuredWorldState

# Test hook (documented for the reliability tests): SIGKILL this process when the observe node is
# about to run the stop with this index, to simulate a crash in the middle of the tour.
KILL_AT_STOP_ENV = "WORLDS_KILL_AT_STOP"


@dataclass
class FlowContext:
    """Services for one run. Built by `worlds_flow.services`; not part of any checkpoint."""

    cfg: MissionConfig  # policy view (no scoring target)
    prior: PriorLayer
    observer: Any  # Observer.observe(view, *, ref, out_dir) -> (Observation, image)
    segmenter: Any  # Segmenter.segment(image, concepts) -> SegmentResult
    agents: AgentBackend
    contract: Contract
    planner: PlannerConfig
    run: RunFolder
    start: Pose
    writer: PerceptionWriter = field(default_factory=PerceptionWriter)
    scene: Any = None
    progress: Callable[[str], None] | None = None
    calls: Counter[str] = field(default_factory=Counter)  # per-process node call counter
    stage_s: dict[str, float] = field(default_factory=dict)  # wall per stage (runner fills it)
    setup_s: float = 0.0
    # Names this context's usage file in the run folder: unique even when two contexts of one
    # process drive the same run one after the other (an id() can be reused once freed).
    session: str = field(default_factory=lambda: f"{os.getpid()}-{secrets.token_hex(6)}")
    _lock: threading.Lock = field(default_factory=threading.Lock, repr=False)
    _say_lock: threading.Lock = field(default_factory=threading.Lock, repr=False)
    _usage_lock: threading.Lock = field(default_factory=threading.Lock, repr=False)

    def sws(self, runtime: RuntimeLayer | None = None) -> StructuredWorldState:
        """The SWS as the agents see it: the prior plus this step's runtime layer."""
        return StructuredWorldState(self.prior, runtime)

    def count(self, node: str) -> None:
        with self._lock:
            self.calls[node] += 1

    def save_usage(self) -> None:
        """This process's model usage on the run, per task, to the run folder. Each node saves it
        as it returns, before LangGraph saves the node's writes: a task whose writes survive a
        kill is never re-run, so its counts must already be on disk. (Snapshot and write under
        one lock, so parallel Reasoners never leave an older snapshot last.)"""
        with self._usage_lock:
            self.run.save_usage(self.session, self.agents.usage.snapshot())

    def say(self, line: str) -> None:
        """One progress line, whole: the L Reasoners run in parallel threads, and a printed
        line is two writes (the text, then its newline) that other threads could split."""
        if self.progress is not None:
            with self._say_lock:
                self.progress(line)

    def fault_hook(self, stop_index: int) -> None:
        """Crash on purpose at a given stop (reliability tests only; unset in normal runs)."""
        at = os.environ.get(KILL_AT_STOP_ENV)
        if at is not None and at.strip() and int(at) == stop_index:
            os.kill(os.getpid(), signal.SIGKILL)
