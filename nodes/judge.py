"""Judge (Algorithm 1, lines 12-16): after each pass, read the Reasoners' latest records and all
verdicts; commit to any object with a world position, request another pass (at most
``flow.max_extensions``, each appending centroid stops), or make no commitment. The decision's ids
are validated against the SWS; an invalid one is recorded and handled by finalize's fallbacks.
Whatever the backend, a commitment to an anchor is refused, a commitment on a tie while an
extension is left becomes an extension over the tied objects (`nodes.judge_guard`), and a
commitment on a tie that the budget cannot fly to goes to a tied object it can reach."""

from __future__ import annotations

import math
from typing import Any

from langgraph.runtime import Runtime
from worlds_flow.nodes.budget import leader_xy, position, used_actions
from worlds_flow.nodes.common import ctx_of
from worlds_flow.nodes.judge_guard import refuse_anchor, tie_extension, tied_with

from worlds_flow.agents.base import validate_decision
from worlds_flow.context import FlowContext
from worlds_flow.errors import ServiceError, WorldsError
from worlds_flow.planning.budget import path_actions, stop_point
from worlds_flow.records import JudgeDecision, ReasonerRecord, Verdict
from worlds_flow.state import FlowState
from worlds_flow.sws.state import StructuredWorldState


def extends(state: FlowState) -> bool:
    """True when the last decision opened a new pass (the judge node advanced pass_index)."""
    d = state.decisions[-1] if state.decisions else None
    return d is not None and d.action == "extend" and d.pass_index < state.pass_index


def extension_fits(state: FlowState, ctx: FlowContext, d: JudgeDecision) -> bool:
    """Whether the extension's stops (over the named objects, from the last stop) and then the
    commitment leg to the leader fit what is left of the action budget; True when unbounded."""
    allowance = ctx.contract.action_allowance()
    if allowance is None:
        return True
    start = state.start or ctx.start
    sws = ctx.sws(state.runtime)
    records = [state.records[rid] for rid in state.retained if rid in state.records]
    here = stop_point(state.stops[-1]) if state.stops else (start.x, start.y, start.z)
    pts = [(*xy, here[2]) for i in d.extension_object_ids if (xy := position(sws, i)) is not None]
    goal = leader_xy(records, sws)
    if goal is not None:
        pts.append((goal[0], goal[1], here[2]))
    # The yaw after a leg is not tracked across nodes: charge the worst first turn (180°).
    back = math.radians(start.yaw_deg) + math.pi
    cost = used_actions(start, state.stops, ctx.contract) + path_actions(
        here, back, pts, ctx.contract.motion
    )
    return cost <= allowance


def leg_fits(state: FlowState, ctx: FlowContext, xy: tuple[float, float]) -> bool:
    """Whether the commitment leg from the last stop to ``xy`` fits what is left of the action
    budget; True when unbounded."""
    allowance = ctx.contract.action_allowance()
    if allowance is None:
        return True
    start = state.start or ctx.start
    here = stop_point(state.stops[-1]) if state.stops else (start.x, start.y, start.z)
    back = math.radians(start.yaw_deg) + math.pi  # the worst first turn, as extension_fits
    cost = used_actions(start, state.stops, ctx.contract) + path_actions(
        here, back, [(xy[0], xy[1], here[2])], ctx.contract.motion)
    return cost <= allowance


def _reachable_on_tie(d: JudgeDecision, state: FlowState, ctx: FlowContext,
                      records: list[ReasonerRecord], verdicts: list[Verdict],
                      sws: StructuredWorldState) -> tuple[JudgeDecision, str | None]:
    """A commitment the budget cannot fly to scores nothing; when the evidence ties it with an
    object the budget reaches (a same-named look-alike across the city against the one nearby),
    the commitment goes to the reachable one."""
    xy = position(sws, d.target_id) if d.target_id else None
    if xy is None or leg_fits(state, ctx, xy):
        return d, None
    cfg = ctx.agents.config
    for oid in tied_with(d.target_id, records, verdicts, sws, margin=cfg.commit_margin,
                         use_visual=cfg.examiner):
        other = position(sws, oid)
        if other is not None and leg_fits(state, ctx, other):
            note = (f"commitment to {d.target_id} is out of the budget's reach; {oid} ties "
                    "with it and is within reach")
            return d.model_copy(update={"target_id": oid, "target_xy": other,
                                        "rationale": f"{d.rationale} [{note}]"}), note
    return d, None


def _guard(d: JudgeDecision, state: FlowState, ctx: FlowContext,
           records: list[ReasonerRecord], sws: StructuredWorldState,
           left: int) -> tuple[JudgeDecision, str | None]:
    """Any backend's decision, held to the Judge's two rules (`nodes.judge_guard`): never commit
    to an anchor; never commit on a tie while an extension is left (and fits the budget)."""
    cfg = ctx.agents.config
    verdicts = list(state.verdicts)
    d, anchor_note = refuse_anchor(d, records, verdicts, sws, use_visual=cfg.examiner)
    ext, tie_note = tie_extension(d, records, verdicts, sws, extensions_left=left,
                                  margin=cfg.commit_margin, use_visual=cfg.examiner)
    if tie_note is not None:
        if extension_fits(state, ctx, ext):
            d = ext
        else:
            tie_note = "commitment on a tie kept: no tie-breaking extension fits the budget"
    reach_note = None
    if d.action == "commit" and d.target_id is not None:
        d, reach_note = _reachable_on_tie(d, state, ctx, records, verdicts, sws)
    notes = [n for n in (anchor_note, tie_note, reach_note) if n]
    return d, "; ".join(notes) if notes else None


def judge(state: FlowState, runtime: Runtime[FlowContext]) -> dict[str, Any]:
    ctx = ctx_of(runtime)
    ctx.count("judge")
    sws = ctx.sws(state.runtime)
    left = ctx.cfg.flow.max_extensions - state.extensions_used
    records = [state.records[rid] for rid in state.retained]
    error: str | None = None
    budget_note: str | None = None
    guard_note: str | None = None
    try:
        d = ctx.agents.judge.decide(
            instruction=ctx.cfg.mission.instruction,
            records=records,
            verdicts=list(state.verdicts),
            sws=sws,
            pass_index=state.pass_index,
            extensions_left=left,
        )
        d = validate_decision(d, sws)
        if d.action == "extend" and left > 0 and not extension_fits(state, ctx, d):
            # No extension the budget cannot pay for: decide again with none left.
            budget_note = "extension dropped: it and the commitment leg exceed the action budget"
            d = validate_decision(
                ctx.agents.judge.decide(
                    instruction=ctx.cfg.mission.instruction,
                    records=records,
                    verdicts=list(state.verdicts),
                    sws=sws,
                    pass_index=state.pass_index,
                    extensions_left=0,
                ),
                sws,
            )
            left = 0
        d, guard_note = _guard(d, state, ctx, records, sws, left)
        if d.action == "extend" and (left <= 0 or not d.extension_object_ids):
            error = (
                "the Judge asked for another pass with no extension left"
                if left <= 0
                else "the Judge asked for another pass naming no objects"
            )
    except ServiceError:  # the model server is down: stop, resumable
        raise
    except WorldsError as e:
        error = e.message
        # The message may name an unknown id: it goes to the trace, not into the state.
        d = JudgeDecision(
            pass_index=state.pass_index,
            action="none",
            rationale="invalid Judge decision (see trace.jsonl)",
            via="invalid",
        )
    out: dict[str, Any] = {"decisions": [d]}
    if error is not None:
        out["judge_errors"] = state.judge_errors + 1
    elif d.action == "extend":
        out["pass_index"] = state.pass_index + 1
        out["extensions_used"] = state.extensions_used + 1
    ctx.run.trace(
        "judge",
        pass_index=state.pass_index,
        action=d.action,
        target_id=d.target_id,
        extension_object_ids=list(d.extension_object_ids),
        ranking=[[c.object_id, round(c.score, 3)] for c in d.ranking[:8]],
        verdicts=len(state.verdicts),
        extensions_left=left,
        error=error,
        budget=budget_note,
        guard=guard_note,
    )
    what = {
        "commit": f"commit {d.target_id}",
        "extend": f"extend over {len(d.extension_object_ids)} objects",
        "none": "no commitment",
    }
    ctx.say(
        f"judge    pass {state.pass_index}: {what[d.action]}"
        + (f" [invalid: {error.splitlines()[0]}]" if error else "")
    )
    return out
