"""What an arm hands the scorer: the recorded sensing stops and the commitment, plus the numbers the
report tables need. Every arm (the flow's and the adapted baselines) produces this one shape, so the
executor scores all of them identically.

A commitment leg is flown only when the target was committed *before motion ended*: a Judge
commitment (``via`` judge or judge_tight, the Judge re-asked in the same adjudication). A later
fallback selection (agreement, prior_rank) leaves the scored pose where motion ended
(paper §IV-A, "Trajectory scoring").
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence
from typing import Any

from pydantic import BaseModel, ConfigDict, Field

from worlds_flow.eval.executor import DEFAULT_BUDGET, execute
from worlds_flow.eval.metrics import SUCCESS_RADIUS_M, EpisodeScore, score
from worlds_flow.planning.contract import Motion
from worlds_flow.records import Pose, Stop

COMMIT_LEG_VIA = frozenset({"judge", "judge_tight"})


class ArmOutcome(BaseModel):
    """Recorded decisions of one episode under one arm (never fed back to the policy)."""

    model_config = ConfigDict(frozen=True, extra="forbid")

    run_id: str
    start: Pose
    stops: tuple[Stop, ...] = ()  # every sensing stop, all passes, in flown order
    initial_stops: int = 0  # stops of the initial tour (pass 0)
    committed: bool = False
    target_id: str | None = None
    target_xy: tuple[float, float] | None = None
    via: str = "none"
    selected_provenance: str | None = None  # prior | runtime
    requested_objects: int = 0  # distinct map objects named by retained pre-flight requests
    candidate_xys: tuple[tuple[float, float], ...] = ()  # Reasoner-ranked at adjudication
    candidate_ids: tuple[str, ...] = ()  # every object any Reasoner ranked (plans and updates)
    requests: int = 0
    input_tokens: int = 0
    output_tokens: int = 0
    wall_s: float = 0.0
    status: str = ""  # the policy's own status (committed / no_commitment / aborted)
    notes: dict[str, Any] = Field(default_factory=dict)

    @property
    def commitment_leg_xy(self) -> tuple[float, float] | None:
        if self.committed and self.target_xy is not None and self.via in COMMIT_LEG_VIA:
            return self.target_xy
        return None

    def coverage(self, target_xy: tuple[float, float], radius_m: float = SUCCESS_RADIUS_M) -> bool:
        """Some Reasoner-ranked candidate lies inside the target's 20 m region (positional)."""
        tx, ty = target_xy
        return any(math.hypot(x - tx, y - ty) <= radius_m for x, y in self.candidate_xys)

    def identity(self, target_id: str | None) -> bool | None:
        """The committed object is the episode's target object (None: the target has no id)."""
        if target_id is None:
            return None
        return self.committed and self.target_id == target_id

    def candidate_recall(self, target_id: str | None) -> bool | None:
        """The target object is among some Reasoner's candidates (None: no target id)."""
        if target_id is None:
            return None
        return target_id in self.candidate_ids


def score_outcome(
    outcome: ArmOutcome,
    target_xy: tuple[float, float],
    budgets: Sequence[int] = (DEFAULT_BUDGET,),
    motion: Motion | None = None,
) -> tuple[dict[str, EpisodeScore], list[tuple[float, float]]]:
    """Scores per budget, and (planar, altitude) arrival errors of completed sensing legs at the
    primary (first) budget."""
    scores: dict[str, EpisodeScore] = {}
    legs: list[tuple[float, float]] = []
    views = [s.view for s in outcome.stops]
    for i, b in enumerate(budgets):
        traj = execute(outcome.start, views, outcome.commitment_leg_xy, budget=b, motion=motion)
        scores[str(b)] = score(traj, target_xy)
        if i == 0:
            legs = [
                (g.planar_error_m, g.altitude_error_m)
                for g in traj.legs
                if g.kind == "sensing" and g.completed
            ]
    return scores, legs


def object_xy(sws: Any, object_id: str) -> tuple[float, float] | None:
    """Where a commitment to a prior or runtime object aims (its scoring point), None when
    unknown."""
    if not sws.exists(object_id):
        return None
    return sws.get(object_id).scoring_point


def candidate_positions(sws: Any, object_ids: Iterable[str]) -> tuple[tuple[float, float], ...]:
    out = []
    for oid in dict.fromkeys(object_ids):
        xy = object_xy(sws, oid)
        if xy is not None:
            out.append(xy)
    return tuple(out)
