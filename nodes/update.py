"""Update (Algorithm 1, line 10): each retained Reasoner revises its leading candidate, alternatives
and evidence from this stop's verdicts (weighted evidence, not decisions); ids are validated."""

from __future__ import annotations

from typing import Any

from langgraph.runtime import Runtime
from worlds_flow.nodes.common import checked_record, ctx_of

from worlds_flow.context import FlowContext
from worlds_flow.errors import ServiceError, WorldsError
from worlds_flow.state import FlowState


def update(state: FlowState, runtime: Runtime[FlowContext]) -> dict[str, Any]:
    ctx = ctx_of(runtime)
    ctx.count("update")
    sws = ctx.sws(state.runtime)
    records = dict(state.records)
    errors: list[str] = []
    for rid in state.retained:
        try:
            new = ctx.agents.reasoner.update(records[rid], list(state.pending_verdicts), sws)
            rec, errs = checked_record(new, sws, ctx.agents.reasoner)
            records[rid] = rec
            errors += errs
        except ServiceError:  # the model server is down: stop, resumable
            raise
        except WorldsError as e:  # keep the previous record; the error is traced
            errors.append(e.message)
    stop = state.stops[state.stop_cursor]
    ctx.run.trace(
        "update",
        stop=stop.index,
        leading={rid: (r.leading.object_id if r.leading else None) for rid, r in records.items()},
        verdicts=[v.request_id for v in state.pending_verdicts],
        errors=errors,
    )
    lead = ", ".join(
        f"{rid}->{r.leading.object_id if r.leading else '-'}" for rid, r in records.items()
    )
    ctx.say(f"update   stop {stop.index}: {lead}")
    return {"records": records, "pending_verdicts": [], "stop_cursor": state.stop_cursor + 1}
