"""Retain (Algorithm 1, line 5): keep the first M valid plans; freeze the concept union (<= 32).

A plan is valid when it holds at least one request naming a graph object. Order: completion
(the paper's first-to-finish, by wall-clock finish time) or deterministic (reasoner index), per
``flow.reasoners.order``. No valid plan: the episode aborts before flight (no commitment).
"""

from __future__ import annotations

from typing import Any

from langgraph.runtime import Runtime
from worlds_flow.nodes.common import ctx_of

from worlds_flow.context import FlowContext
from worlds_flow.state import FlowState, PlanEntry


def ordered_plans(plans: list[PlanEntry], order: str) -> list[PlanEntry]:
    """One entry per Reasoner, in completion or index order."""
    seen: dict[str, PlanEntry] = {}
    for p in plans:
        seen.setdefault(p.reasoner_id, p)
    key = (lambda p: (p.finished_ns, p.index)) if order == "completion" else (lambda p: p.index)
    return sorted(seen.values(), key=key)


def concept_union(plans: list[PlanEntry], cap: int) -> list[str]:
    """Union of every launched Reasoner's segmentation concepts, first-seen order, capped."""
    out: list[str] = []
    seen: set[str] = set()
    for p in plans:
        if p.record is None:
            continue
        for c in p.record.interpretation.concepts:
            k = " ".join(c.lower().split())
            if k and k not in seen:
                seen.add(k)
                out.append(k)
    return out[:cap]


def retain(state: FlowState, runtime: Runtime[FlowContext]) -> dict[str, Any]:
    ctx = ctx_of(runtime)
    ctx.count("retain")
    rcfg = ctx.cfg.flow.reasoners
    plans = ordered_plans(state.plans, rcfg.order)
    kept = [p for p in plans if p.valid][: rcfg.m]
    records = {
        p.reasoner_id: p.record.model_copy(update={"finished_order": rank})  # type: ignore[union-attr]
        for rank, p in enumerate(kept)
    }
    concepts = concept_union(plans, ctx.cfg.flow.concept_cap)
    aborted = not kept
    ctx.run.trace(
        "retain",
        order=rcfg.order,
        plans=[p.reasoner_id for p in plans],
        valid=[p.reasoner_id for p in plans if p.valid],
        retained=[p.reasoner_id for p in kept],
        concepts=concepts,
        aborted=aborted,
    )
    ctx.say(
        f"retain   {len(kept)}/{len(plans)} plans ({', '.join(records) or 'none valid'}); "
        f"{len(concepts)} concepts frozen" + ("; ABORT before flight" if aborted else "")
    )
    return {"retained": list(records), "records": records, "concepts": concepts, "aborted": aborted}
