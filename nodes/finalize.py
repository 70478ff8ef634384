"""Finalize (Algorithm 1, line 17): validate the committed target, apply the fallback chain when
the Judge gave no valid id: re-run the Judge under tighter constraints, then the candidate the
Reasoners agree on most, then the best-ranked candidate before flight, then no commitment.

A target is valid when the SWS (prior or runtime) holds it and it has a finite world position. A
runtime node that is a detection of a mapped object (its prior twin, `sws.runtime.twin_of`) is
committed as that map object: one thing, named by its map id."""

from __future__ import annotations

from collections import defaultdict
from typing import Any

from langgraph.runtime import Runtime
from worlds_flow.nodes.common import ctx_of

from worlds_flow.agents.base import validate_decision
from worlds_flow.context import FlowContext
from worlds_flow.errors import ServiceError, WorldsError
from worlds_flow.state import FlowResult, FlowState
from worlds_flow.sws.state import StructuredWorldState


def position(sws: StructuredWorldState, oid: str | None) -> tuple[float, float] | None:
    if oid is None or not sws.exists(oid):
        return None
    xy = sws.get(oid).scoring_point  # CityNav's success point of an area
    return None if xy is None else (round(xy[0], 3), round(xy[1], 3))


def agreement(state: FlowState, sws: StructuredWorldState) -> str | None:
    """The leading candidate most Reasoners share (ties: summed score, then retain order)."""
    votes: dict[str, list[float]] = defaultdict(list)
    order: dict[str, int] = {}
    for k, rid in enumerate(state.retained):
        lead = state.records[rid].leading
        if lead is not None and position(sws, lead.object_id) is not None:
            votes[lead.object_id].append(lead.score)
            order.setdefault(lead.object_id, k)
    if not votes:
        return None
    return max(votes, key=lambda o: (len(votes[o]), sum(votes[o]), -order[o]))


def prior_rank(state: FlowState, sws: StructuredWorldState) -> str | None:
    """The best-ranked candidate before flight (the retained plans as they were at retain)."""
    best: tuple[float, int, str] | None = None
    plans = {p.reasoner_id: p for p in state.plans}
    for k, rid in enumerate(state.retained):
        rec = plans[rid].record
        if rec is None:
            continue
        for c in rec.candidates:
            if position(sws, c.object_id) is None:
                continue
            key = (c.score, -k, c.object_id)
            if best is None or key[:2] > best[:2]:
                best = key
            break  # a Reasoner's own first valid candidate is its best
    return best[2] if best else None


def finalize(state: FlowState, runtime: Runtime[FlowContext]) -> dict[str, Any]:
    ctx = ctx_of(runtime)
    ctx.count("finalize")
    sws = ctx.sws(state.runtime)
    requests = len(state.all_requests())
    common = {
        "passes": state.pass_index + (1 if state.tours else 0),
        "stops": len(state.stops),
        "requests": requests,
        "retained": tuple(state.retained),
    }
    chain: list[str] = []
    detected: str | None = None  # the runtime node committed as its prior twin
    if state.aborted:
        result = FlowResult(
            status="aborted", via="none", rationale="no valid plan: aborted before flight", **common
        )
    else:
        d = state.decisions[-1] if state.decisions else None
        target, via, why = None, "none", ""
        if d is not None and d.action == "commit" and position(sws, d.target_id) is not None:
            target, via, why = d.target_id, "judge", d.rationale
        else:
            chain.append("judge: no valid target")
            try:
                tight = ctx.agents.judge.decide(
                    instruction=ctx.cfg.mission.instruction,
                    records=[state.records[r] for r in state.retained],
                    verdicts=list(state.verdicts),
                    sws=sws,
                    pass_index=state.pass_index,
                    extensions_left=0,
                    tighter=True,
                )
                tight = validate_decision(tight, sws)
                if tight.action == "commit" and position(sws, tight.target_id) is not None:
                    target, via, why = tight.target_id, "judge_tight", tight.rationale
                else:
                    chain.append(f"judge_tight: {tight.action}, no valid target")
            except ServiceError:  # the model server is down: stop, resumable
                raise
            except WorldsError as e:
                chain.append(f"judge_tight: {e.message.splitlines()[0]}")
            if target is None:
                target = agreement(state, sws)
                via, why = "agreement", "the candidate the Reasoners agree on most"
            if target is None:
                chain.append("agreement: no shared valid candidate")
                target = prior_rank(state, sws)
                via, why = "prior_rank", "the best-ranked candidate before flight"
            if target is None:
                chain.append("prior_rank: no valid candidate")
                via, why = "none", "no groundable target"
        twin = sws.prior_twin(target) if target is not None else None
        if twin is not None and position(sws, twin.id) is not None:
            # A detection of a mapped object is evidence about that object: the commitment
            # names the map object it coincides with (`sws.runtime.twin_of`).
            detected = target
            why = f"{why} [{target} coincides with the mapped {twin.cls} {twin.id}]"
            target = twin.id
        xy = position(sws, target)
        result = FlowResult(
            status="committed" if xy else "no_commitment",
            target_id=target if xy else None,
            target_xy=xy,
            via=via if xy else "none",
            rationale=why,
            **common,
        )
    ctx.run.trace(
        "finalize",
        status=result.status,
        target_id=result.target_id,
        target_xy=result.target_xy,
        via=result.via,
        fallback_chain=chain,
        detection=detected,
    )
    ctx.say(
        f"finalize {result.status}"
        + (
            f": {result.target_id} at ({result.target_xy[0]:.1f}, {result.target_xy[1]:.1f})"
            f" via {result.via}"
            if result.target_xy
            else ""
        )
    )
    return {"result": result}
