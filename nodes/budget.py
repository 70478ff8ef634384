"""The action budget seen from the flow: the leader the commitment leg would fly to, the actions the
recorded stops already cost, and trimming a planned pass so the commitment leg still fits."""

from __future__ import annotations

import math
from collections.abc import Sequence

from worlds_flow.planning.budget import Point3, fit_stops, path_actions, stop_point
from worlds_flow.planning.contract import Contract
from worlds_flow.records import Pose, ReasonerRecord, Stop
from worlds_flow.sws.state import StructuredWorldState


def candidate_scores(records: Sequence[ReasonerRecord]) -> dict[str, float]:
    """Best score each object gets from any retained Reasoner."""
    out: dict[str, float] = {}
    for r in records:
        for c in r.candidates:
            out[c.object_id] = max(out.get(c.object_id, -math.inf), c.score)
    return out


def position(sws: StructuredWorldState, oid: str) -> tuple[float, float] | None:
    if not sws.exists(oid):
        return None
    return sws.get(oid).scoring_point


def leader_xy(
    records: Sequence[ReasonerRecord], sws: StructuredWorldState
) -> tuple[float, float] | None:
    """Where the commitment leg would go now: the best-scored candidate with a position."""
    scores = candidate_scores(records)
    for oid in sorted(scores, key=lambda o: -scores[o]):
        xy = position(sws, oid)
        if xy is not None:
            return xy
    return None


def pose_point(p: Pose) -> Point3:
    return (p.x, p.y, p.z)


def used_actions(start: Pose, stops: Sequence[Stop], contract: Contract) -> int:
    """Estimated actions the recorded stops cost, from the start pose, in order."""
    return path_actions(
        pose_point(start), math.radians(start.yaw_deg), [stop_point(s) for s in stops],
        contract.motion,
    )


def trim_pass(
    stops: Sequence[Stop],
    requests_object: dict[str, str],
    records: Sequence[ReasonerRecord],
    sws: StructuredWorldState,
    contract: Contract,
    start: Pose,
    allowance: int,
) -> tuple[list[Stop], list[Stop]]:
    """Drop the stops whose requests concern the lowest-scored candidates until the pass plus the
    commitment leg to the leader fit ``allowance`` actions. Stops keep their order; indices are
    renumbered from the first one's."""
    scores = candidate_scores(records)

    def value(s: Stop) -> float:
        vals = [scores.get(requests_object.get(r, ""), -1.0) for r in s.request_ids]
        return max(vals, default=-1.0)

    kept, dropped = fit_stops(
        stops, pose_point(start), math.radians(start.yaw_deg), leader_xy(records, sws),
        contract.motion, allowance, value,
    )
    first = stops[0].index if stops else 0
    kept = [s.model_copy(update={"index": first + i}) for i, s in enumerate(kept)]
    return kept, dropped
