"""Driving a run's thread to its end and reading that end into a RunResult: the LangGraph
metadata of each checkpoint, stepping the graph with per-stage wall times, the model usage summed
over every process that worked on the run, and the score against the mission's target.

Scoring happens here, after the graph ended: the target never enters the graph state or the
runtime context. `worlds_flow.runner` (run, resume, fork) sets a run up and calls `drive` and
`finish`.
"""

from __future__ import annotations

import math
import time
from dataclasses import asdict, dataclass, field
from typing import Any

from worlds_flow.checkpoint import run_metadata
from worlds_flow.config import MissionConfig
from worlds_flow.context import FlowContext
from worlds_flow.errors import WorldsError
from worlds_flow.runbinding import due_tasks, thread_config
from worlds_flow.runfolder import RunFolder
from worlds_flow.services import target_xy
from worlds_flow.state import check_schema

SUCCESS_RADIUS_M = 20.0  # CityNav's success region (scoring only)


@dataclass
class RunResult:
    """What a run decided, where its folder is, and (when the mission names a target) its score."""

    run_id: str
    status: str  # committed | no_commitment | aborted | interrupted
    target_id: str | None = None
    target_xy: tuple[float, float] | None = None
    via: str = "none"
    passes: int = 0
    stops: int = 0
    requests: int = 0
    retained: tuple[str, ...] = ()
    run_dir: str = ""
    config_hash: str = ""
    wall_s: float = 0.0
    resumed: bool = False
    reused: bool = False  # a finished run: result read back, nothing re-ran
    forked_from: dict[str, str] | None = None
    scoring: dict[str, Any] | None = None
    usage: dict[str, Any] = field(default_factory=dict)
    setup_s: float = 0.0  # building services (map, scene, agents) and loading the checkpoint
    stage_s: dict[str, float] = field(default_factory=dict)  # wall per stage, this process
    calls: dict[str, int] = field(default_factory=dict)  # node calls made by this process

    def to_dict(self) -> dict[str, Any]:
        d = asdict(self)
        d["retained"] = list(self.retained)
        return d

    @classmethod
    def from_dict(cls, d: dict[str, Any]) -> RunResult:
        known = {k: v for k, v in d.items() if k in cls.__dataclass_fields__}
        if known.get("target_xy") is not None:
            known["target_xy"] = tuple(known["target_xy"])
        known["retained"] = tuple(known.get("retained") or ())
        return cls(**known)


def run_meta(
    cfg: MissionConfig, ctx: FlowContext, run_id: str, fork: dict | None
) -> dict[str, Any]:
    """The metadata every checkpoint of the run carries (what `inspect` and bindings read)."""
    return run_metadata(
        run_id=run_id,
        config_hash=cfg.config_hash(),
        seed=cfg.flow.seed,
        scene_seed=cfg.mission.scene_seed,
        prior_hash=ctx.prior.content_hash,
        agents_meta=ctx.agents.metadata(),
        fork=fork,
        mission=cfg.mission.name,
    )


def drive(graph: Any, inp: Any, config: dict[str, Any], ctx: FlowContext) -> None:
    """Run to the end (or the next crash), writing every step before the next (durability sync);
    wall time per stage is summed from the step boundaries (node work + checkpoint write)."""
    t = time.perf_counter()
    for chunk in graph.stream(inp, config, context=ctx, stream_mode="updates", durability="sync"):
        now = time.perf_counter()
        names = [k for k in chunk if not k.startswith("__")] if isinstance(chunk, dict) else []
        for name in set(names):
            ctx.stage_s[name] = ctx.stage_s.get(name, 0.0) + (now - t) / len(set(names))
        t = now


def _run_usage(ctx: FlowContext) -> dict[str, Any]:
    """Model usage of the whole run: this process's plus that of every earlier process that
    worked on it (a killed one's up to its last finished task; a task it was in re-ran here)."""
    from worlds_flow.agents.base import Usage

    ctx.save_usage()
    return Usage.merge_snapshots(ctx.run.usage_sessions()).as_dict()


def finish(
    cfg: MissionConfig,
    ctx: FlowContext,
    graph: Any,
    run: RunFolder,
    t0: float,
    *,
    resumed: bool,
    forked_from: dict | None = None,
) -> RunResult:
    """The run's RunResult from its final state, scored against the mission's target when it
    names one, written to result.json and the manifest (a run that stopped early is an error)."""
    snap = graph.get_state(thread_config(run.run_id))
    values = check_schema(dict(snap.values))
    res = values.get("result")
    if res is None or due_tasks(snap):
        raise WorldsError(
            f"run {run.run_id!r} stopped before finalize (next: {due_tasks(snap)})",
            where=str(run.root),
            fix=f"worlds resume {run.run_id}",
        )
    scoring = None
    txy = target_xy(cfg, ctx.prior, ctx.scene)
    if txy is not None:
        start = values.get("start") or ctx.start
        d_start = math.dist((start.x, start.y), txy)
        d = math.dist(res.target_xy, txy) if res.target_xy else None
        scoring = {
            "target_xy": [round(txy[0], 3), round(txy[1], 3)],
            "target_object_id": cfg.mission.target.object_id if cfg.mission.target else None,
            "commit_error_m": round(d, 3) if d is not None else None,
            "commit_success": bool(d is not None and d <= SUCCESS_RADIUS_M),
            "start_distance_m": round(d_start, 3),
            "note": "distance from the committed object's centroid; trajectory metrics (SR, OSR, "
            "SPL) come from worlds_flow.eval replaying the recorded stops",
        }
    result = RunResult(
        run_id=run.run_id,
        status=res.status,
        target_id=res.target_id,
        target_xy=res.target_xy,
        via=res.via,
        passes=res.passes,
        stops=res.stops,
        requests=res.requests,
        retained=tuple(res.retained),
        run_dir=str(run.root),
        config_hash=cfg.config_hash(),
        wall_s=round(time.perf_counter() - t0, 3),
        resumed=resumed,
        forked_from=forked_from,
        scoring=scoring,
        usage=_run_usage(ctx),
        setup_s=round(ctx.setup_s, 4),
        stage_s={k: round(v, 4) for k, v in ctx.stage_s.items()},
        calls=dict(ctx.calls),
    )
    result.wall_s = round(time.perf_counter() - t0, 3)
    run.write_result(result.to_dict())
    run.update_manifest(
        status="finished",
        result_status=result.status,
        target_id=result.target_id,
        finished=time.time(),
    )
    return result
