"""Tour (Algorithm 1, lines 6 and 15): one shared tour over all retained requests for pass 0; on an
extension, centroid stops over the objects the Judge named, ordered from the last pose. The views
are placed for the route that ends at the leader (where the commitment leg would go), and placed
again when the action budget drops stops."""

from __future__ import annotations

from typing import Any

from langgraph.runtime import Runtime
from worlds_flow.nodes.budget import leader_xy, trim_pass, used_actions
from worlds_flow.nodes.common import ctx_of

from worlds_flow.context import FlowContext
from worlds_flow.planning.tour import extension_stops, place_tour, plan_tour
from worlds_flow.records import Pose
from worlds_flow.state import FlowState


def last_pose(state: FlowState, ctx: FlowContext) -> Pose:
    if state.tours:
        return state.tours[-1].end_pose()
    return state.start or ctx.start


def tour(state: FlowState, runtime: Runtime[FlowContext]) -> dict[str, Any]:
    ctx = ctx_of(runtime)
    ctx.count("tour")
    sws = ctx.sws(state.runtime)
    requests = state.all_requests()
    first = len(state.stops)
    retained = [state.records[rid] for rid in state.retained if rid in state.records]
    goal = leader_xy(retained, sws)
    if not state.tours:
        plan = plan_tour(
            requests,
            sws,
            ctx.contract,
            state.start or ctx.start,
            pass_index=state.pass_index,
            limits=ctx.planner,
            first_stop_index=first,
            goal=goal,
        )
    else:
        ids = state.decisions[-1].extension_object_ids
        plan = extension_stops(
            list(ids),
            sws,
            ctx.contract,
            last_pose(state, ctx),
            pass_index=state.pass_index,
            first_stop_index=first,
            requests=requests,
            limits=ctx.planner,
        )
    dropped: list[list[object]] = []
    allowance = ctx.contract.action_allowance()
    if allowance is not None and plan.stops:
        # Leave the commitment leg its share of the action budget: drop the stops that serve the
        # lowest-ranked candidates rather than run out on the way to the leader.
        start = state.start or ctx.start
        left = allowance - used_actions(start, state.stops, ctx.contract)
        kept, gone = trim_pass(
            plan.stops,
            {r.request_id: r.object_id for r in requests},
            retained,
            sws,
            ctx.contract,
            last_pose(state, ctx),
            left,
        )
        if gone:
            kept = list(place_tour(kept, requests, sws, ctx.contract, last_pose(state, ctx), goal))
            plan = plan.model_copy(update={"stops": tuple(kept)})
            dropped = [[s.view.view_id, list(s.request_ids)] for s in gone]
    ctx.run.trace(
        "tour",
        pass_index=state.pass_index,
        solver=plan.solver,
        requests=[r.request_id for r in requests],
        stops=[
            [
                s.index,
                s.view.view_id,
                round(s.view.x, 1),
                round(s.view.y, 1),
                round(s.view.alt, 1),
                list(s.request_ids),
            ]
            for s in plan.stops
        ],
        uncovered=[u.request_id or u.object_id for u in plan.uncovered],
        length_m=plan.length_m,
        optimal=plan.cover_optimal,
        cover_ended=plan.cover_ended,
        order_ended=plan.order_ended,
        cover_work=plan.cover_work,
        budget_dropped=dropped,
    )
    ctx.say(
        f"tour     pass {state.pass_index}: {len(plan.stops)} stops for {len(requests)} "
        f"requests ({plan.solver}{', optimal' if plan.cover_optimal else ''}), "
        f"{plan.length_m:.0f} m" + (f", {len(plan.uncovered)} uncovered" if plan.uncovered else "")
    )
    return {
        "tours": [plan],
        "stops": list(plan.stops),
        "stop_cursor": first,
    }
