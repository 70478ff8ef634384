"""Helpers the stage nodes share: the context accessor and id validation at the node boundary.

Every id an agent cites is checked against the SWS before it enters the state. The agents' own
validators (`worlds_flow.agents.base.validate_*`) raise on the first unknown id; here the error is
handed back to the Reasoner when its backend can revise (``revise(record, errors, sws)``), and what
is still unknown afterwards is dropped from the record, so an unknown id is never stored.
"""

from __future__ import annotations

from typing import Any

from langgraph.runtime import Runtime

from worlds_flow.agents.base import validate_record
from worlds_flow.context import FlowContext
from worlds_flow.errors import AgentError, ServiceError, WorldsError
from worlds_flow.records import ReasonerRecord
from worlds_flow.sws.state import StructuredWorldState


def ctx_of(runtime: Runtime[FlowContext] | Any) -> FlowContext:
    ctx = getattr(runtime, "context", None)
    if not isinstance(ctx, FlowContext):  # a run the Agent Server (`langgraph dev`) started
        from worlds_flow.studio import context_for

        return context_for(ctx)
    return ctx


def _unknown(sws: StructuredWorldState, oid: str) -> bool:
    return not sws.exists(oid)


def strip_unknown_ids(
    record: ReasonerRecord, sws: StructuredWorldState
) -> tuple[ReasonerRecord, list[str]]:
    """Drop every item citing an id the SWS does not hold; return the record and the errors."""
    errors: list[str] = []
    rid = record.reasoner_id

    def bad(oid: str, where: str) -> bool:
        if _unknown(sws, oid):
            close = sws.close_matches(oid)
            hint = f" (did you mean: {', '.join(close)}?)" if close else ""
            errors.append(f"{rid}.{where}: unknown object id {oid!r}{hint}")
            return True
        return False

    interp = record.interpretation
    anchors = tuple(
        a.model_copy(
            update={"object_ids": tuple(o for o in a.object_ids if not bad(o, f"anchors[{i}]"))}
        )
        for i, a in enumerate(interp.anchors)
    )
    cands = tuple(
        c for i, c in enumerate(record.candidates) if not bad(c.object_id, f"candidates[{i}]")
    )
    reqs = tuple(r for i, r in enumerate(record.requests) if not bad(r.object_id, f"requests[{i}]"))
    notes = tuple(
        n for i, n in enumerate(record.evidence) if not bad(n.object_id, f"evidence[{i}]")
    )
    ctx_ids = tuple(o for i, o in enumerate(record.context_ids) if not bad(o, f"context_ids[{i}]"))
    if not errors:
        return record, errors
    clean = record.model_copy(
        update={
            "interpretation": interp.model_copy(update={"anchors": anchors}),
            "candidates": cands,
            "requests": reqs,
            "evidence": notes,
            "context_ids": ctx_ids,
        }
    )
    return clean, errors


def checked_record(
    record: ReasonerRecord, sws: StructuredWorldState, reasoner: Any
) -> tuple[ReasonerRecord, list[str]]:
    """Validate a Reasoner's record; hand errors back once (if it can revise), then strip."""
    errors: list[str] = []
    try:
        validate_record(record, sws)
        return record, errors
    except AgentError as e:
        errors.append(e.message)
    revise = getattr(reasoner, "revise", None)
    if callable(revise):
        try:
            revised = revise(record, list(errors), sws)
            if isinstance(revised, ReasonerRecord) and revised.reasoner_id == record.reasoner_id:
                record = revised
        except ServiceError:  # the model server is down: stop, resumable
            raise
        except WorldsError as e:
            errors.append(e.message)
    record, stripped = strip_unknown_ids(record, sws)
    # The stripped list names every unknown id (the first validation error is one of them).
    return record, (errors[1:] + stripped) if stripped else errors
