"""SWS tools for the agents (paper §III-B, "Agentic retrieval"): Find, Inspect and the per-agent
record tool, as plain functions (the heuristic backend) and as LangChain tools (the llm backend).

Both backends retrieve through the same `worlds_flow.sws.find` / `inspect`. Tool inputs are
validated by pydantic; a bad query or an unknown id is returned to the model as an error string
(what / where / fix, with close matches), never raised into the loop and never stored: the record
tool writes into an `AgentRecordStore`, which refuses unknown ids.
"""

from __future__ import annotations

import json
from collections.abc import Callable, Sequence
from typing import Any

from pydantic import BaseModel, ConfigDict, Field, ValidationError

from worlds_flow.errors import WorldsError
from worlds_flow.sws import find, inspect
from worlds_flow.sws.model import ObjectSummary, WorldObject
from worlds_flow.sws.records import AgentRecordStore
from worlds_flow.sws.state import StructuredWorldState


# --------------------------------------------------------------------------------------------
# Plain functions (heuristic backend)
# --------------------------------------------------------------------------------------------
def find_objects(
    sws: StructuredWorldState,
    *,
    near: str | Sequence[str] | None = None,
    **filters: Any,
) -> list[tuple[WorldObject, ObjectSummary]]:
    """`sws.find` returning the objects with their summaries (score, distance, bearing).

    ``near=id`` is shorthand for ``relation="near", anchors=[id]`` (footprint distance <=
    within_m)."""
    if near is not None:
        filters.setdefault("relation", "near")
        filters["anchors"] = [near] if isinstance(near, str) else list(near)
    return [(sws.get(s.id), s) for s in find(sws, **filters)]


# --------------------------------------------------------------------------------------------
# Tool argument schemas (what the model fills in)
# --------------------------------------------------------------------------------------------
class FindArgs(BaseModel):
    """Find objects of the Structured World State matching every filter given."""

    model_config = ConfigDict(extra="forbid")

    name: str | None = Field(None, description="name to match (fuzzy, accent-insensitive)")
    cls: str | None = Field(None, description="semantic class: building, parking, road, park, "
                            "water, pitch, swimming_pool, place_of_worship, school, shop, vehicle, "
                            "tree, ...")
    subtype: str | None = Field(None, description="subtype, e.g. house, multi-storey, residential")
    relation: str | None = Field(None, description="contains | inside | overlaps | adjacent | near "
                                 "(needs anchors)")
    anchors: list[str] | None = Field(None, description="ids of anchor objects")
    within_m: float | None = Field(None, ge=0, description="metres from the nearest anchor")
    bearing: str | None = Field(None, description="N, NE, E, SE, S, SW, W, NW from the anchor")
    provenance: str | None = Field(None, description="prior | runtime")
    min_area: float | None = Field(None, ge=0)
    max_area: float | None = Field(None, ge=0)
    limit: int = Field(15, ge=1, le=50)


class InspectArgs(BaseModel):
    """Inspect one object: attributes, neighbours with distances and bearings, relations,
    observation context."""

    model_config = ConfigDict(extra="forbid")

    object_id: str = Field(description="an id returned by find, e.g. osm:way/123 or rt:4")


class RecordCandidate(BaseModel):
    model_config = ConfigDict(extra="forbid")

    object_id: str
    score: float = Field(ge=0.0, le=1.0)
    justification: str


class RecordArgs(BaseModel):
    """Record candidates (with justifications), evidence and a ranking in your own record."""

    model_config = ConfigDict(extra="forbid")

    candidates: list[RecordCandidate] = Field(default_factory=list)
    ranking: list[str] | None = Field(None, description="object ids, best first")
    evidence: list[dict[str, Any]] = Field(default_factory=list, description="[{object_id, note, "
                                           "weight}]")


def error_text(e: Exception) -> str:
    """A tool error as the model sees it."""
    if isinstance(e, WorldsError):
        return f"error: {e.message}"
    if isinstance(e, ValidationError):
        return "error: invalid arguments: " + "; ".join(
            f"{'.'.join(str(p) for p in err['loc'])}: {err['msg']}" for err in e.errors())
    return f"error: {e}"


def run_find(sws: StructuredWorldState, args: dict[str, Any]) -> str:
    try:
        a = FindArgs.model_validate(args)
        hits = find(sws, **a.model_dump(exclude_none=True))
    except (WorldsError, ValidationError) as e:
        return error_text(e)
    return json.dumps([h.model_dump(mode="json", exclude_none=True) for h in hits])


def run_inspect(sws: StructuredWorldState, args: dict[str, Any]) -> str:
    try:
        a = InspectArgs.model_validate(args)
        res = inspect(sws, a.object_id, k=8, max_related=10)
    except (WorldsError, ValidationError) as e:
        return error_text(e)
    d = res.model_dump(mode="json", exclude_none=True)
    d["tags"] = dict(list(d.get("tags", {}).items())[:20])
    return json.dumps(d)


def run_record(store: AgentRecordStore, agent_id: str, args: dict[str, Any]) -> str:
    """Validate everything first, store only when every id exists (all or nothing)."""
    try:
        a = RecordArgs.model_validate(args)
        ids = [c.object_id for c in a.candidates] + list(a.ranking or []) + [
            str(e.get("object_id")) for e in a.evidence]
        store.validate(ids)
        for c in a.candidates:
            store.add_candidate(agent_id, c.object_id, c.score, c.justification)
        for e in a.evidence:
            store.add_evidence(agent_id, str(e["object_id"]), str(e.get("note", "")),
                               weight=float(e.get("weight", 0.0)), source="reasoner")
        if a.ranking:
            store.set_ranking(agent_id, a.ranking)
    except (WorldsError, ValidationError, ValueError, TypeError) as e:
        return error_text(e) + " (nothing was recorded; fix the ids and call record again)"
    rec = store.record(agent_id)
    return f"recorded: {len(rec.candidates)} candidates, {len(rec.evidence)} evidence notes"


# --------------------------------------------------------------------------------------------
# LangChain tools (llm backend)
# --------------------------------------------------------------------------------------------
def make_sws_tools(
    sws_of: Callable[[], StructuredWorldState],
    *,
    store: AgentRecordStore | None = None,
    agent_id: str | None = None,
) -> list[Any]:
    """Find / Inspect (and record, given a store) as LangChain StructuredTools.

    ``sws_of`` returns the current SWS (the runtime layer changes between stops)."""
    from langchain_core.tools import StructuredTool

    tools = [
        StructuredTool.from_function(
            func=lambda **kw: run_find(sws_of(), kw), name="find", args_schema=FindArgs,
            description=FindArgs.__doc__ or "find"),
        StructuredTool.from_function(
            func=lambda **kw: run_inspect(sws_of(), kw), name="inspect",
            args_schema=InspectArgs, description=InspectArgs.__doc__ or "inspect"),
    ]
    if store is not None and agent_id is not None:
        tools.append(StructuredTool.from_function(
            func=lambda **kw: run_record(store, agent_id, kw), name="record",
            args_schema=RecordArgs, description=RecordArgs.__doc__ or "record"))
    return tools


def dispatch(tools: Sequence[Any], name: str, args: dict[str, Any]) -> str:
    """Run one tool call by name; unknown tools and bad arguments become error strings."""
    for t in tools:
        if t.name == name:
            try:
                return str(t.invoke(args))
            except (ValidationError, WorldsError) as e:
                return error_text(e)
            except Exception as e:  # a tool bug must reach the model, not kill the loop
                return f"error: {type(e).__name__}: {e}"
    return f"error: unknown tool {name!r}; available: {', '.join(t.name for t in tools)}"


__all__ = [
    "FindArgs",
    "InspectArgs",
    "RecordArgs",
    "dispatch",
    "error_text",
    "find_objects",
    "make_sws_tools",
    "run_find",
    "run_inspect",
    "run_record",
]
