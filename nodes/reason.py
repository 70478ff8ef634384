"""Reason (Algorithm 1, lines 1-4): one of the L parallel Reasoners runs Interpret -> Ground -> Ask.

Launched through a LangGraph ``Send`` whose payload is only ids and a seed; the instruction and the
SWS come from the runtime context. The record is validated against the SWS before it is returned:
an unknown id is handed back to the Reasoner and never stored.
"""

from __future__ import annotations

import time
from typing import Any

from langgraph.runtime import Runtime
from worlds_flow.nodes.common import checked_record, ctx_of

from worlds_flow.context import FlowContext
from worlds_flow.errors import ServiceError, WorldsError
from worlds_flow.state import PlanEntry


def reason(task: dict[str, Any], runtime: Runtime[FlowContext]) -> dict[str, Any]:
    ctx = ctx_of(runtime)
    ctx.count("reason")
    rid, seed, index = str(task["reasoner_id"]), int(task["seed"]), int(task["index"])
    sws = ctx.sws()
    t0 = time.perf_counter()
    record = None
    errors: list[str] = []
    rejected = 0
    try:
        raw = ctx.agents.reasoner.plan(ctx.cfg.mission.instruction, sws, reasoner_id=rid, seed=seed)
        record, errors = checked_record(raw, sws, ctx.agents.reasoner)
        rejected = len(errors)
    except ServiceError:  # the model server is down: stop, resumable
        raise
    except WorldsError as e:
        errors = [e.message]
    entry = PlanEntry(
        reasoner_id=rid,
        index=index,
        seed=seed,
        finished_ns=time.time_ns(),
        record=record,
        failed=record is None,
        rejected_items=rejected,
    )
    ctx.run.trace(
        "reason",
        reasoner_id=rid,
        seed=seed,
        valid=entry.valid,
        target_class=record.interpretation.target_class if record else None,
        anchors=[list(a.object_ids) for a in record.interpretation.anchors] if record else [],
        candidates=[c.object_id for c in record.candidates] if record else [],
        requests=[[r.request_id, r.object_id] for r in record.requests] if record else [],
        concepts=list(record.interpretation.concepts) if record else [],
        errors=errors,
        dur_s=round(time.perf_counter() - t0, 4),
    )
    ctx.say(
        f"reason   {rid} (seed {seed}): "
        + (
            f"{len(record.candidates)} candidates, {len(record.requests)} requests"
            if record
            else "failed"
        )
        + (f", {len(errors)} id errors handed back" if errors else "")
    )
    return {"plans": [entry]}
