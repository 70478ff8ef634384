"""Bounds of the tour's solves, in deterministic work rather than wall-clock time, so that one seed
and one config give one tour on a quiet machine and on a loaded one (a benchmark, a resumed or
forked run, and the two arms of a pair re-plan the same).

- CP-SAT (the set cover, then the shortest-tour cover; `cover`): ``cover_work`` is CP-SAT's
  ``max_deterministic_time`` for both solves together, with one worker (one worker is
  deterministic). The path solve gets what the cover solve left of it, measured by the solver's
  own deterministic time, never by elapsed time.
- Routing for more than ``order.EXACT_MAX`` stops (guided local search; `order`):
  ``order_solutions`` is OR-Tools' ``solution_limit``, the number of solutions the search may
  generate (guided local search never stops by itself).
- ``wall_s``: a wall-clock safety net per solve only, generous so that it never binds on a
  working machine. A solve it ends is NOT repeatable; the plan records which bound ended each
  solve (`TourPlan.cover_ended`, `TourPlan.order_ended`), so such a plan can be told apart.

Calibration (deterministic time the solves used, `TourPlan.cover_work`): the 395 cover plans of
real-maps, the thirteen unseen sets and demo's eight arms, every one proven, use median 0, p99
0.034, at most 0.49 (demo-v1/015, arm k8: the episode that was not repeatable under the wall
clock); `worlds bench tour`'s random London sets of 2..100 objects at most 0.07, but for one
clustered 20-object set whose path solve needs 5.0 to prove (the old 2 s wall limit cut it too).
2.0 lets every such solve finish, four times over, and keeps the worst plan near the old wall
limit's length. 200 routing solutions reach or beat the
length the old time limit (0.005 s per stop) reached on 13..50 random stops (10 sets).
"""

from __future__ import annotations

from typing import Any, Literal

from pydantic import BaseModel, ConfigDict, Field, model_validator

# Which bound ended a solve: "proven" (optimal or infeasible), "work" (the deterministic bound),
# "wall" (the safety net: not repeatable), "exact" (an exact method, no search), "not run".
Ended = Literal["proven", "work", "wall", "exact", "not run"]

DEFAULT_COVER_WORK = 2.0
DEFAULT_ORDER_SOLUTIONS = 200
DEFAULT_WALL_S = 30.0


class SolveLimits(BaseModel):
    """The deterministic bounds and the wall-clock safety net (module docstring). The old key
    ``time_limit_s`` (a wall-clock limit on the cover) is still read, as ``wall_s``."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    cover_work: float = Field(DEFAULT_COVER_WORK, gt=0)
    order_solutions: int = Field(DEFAULT_ORDER_SOLUTIONS, ge=1)
    wall_s: float = Field(DEFAULT_WALL_S, gt=0)

    @model_validator(mode="before")
    @classmethod
    def _old_time_limit(cls, data: Any) -> Any:
        """Configs written before the work bound set ``time_limit_s``: it was a wall-clock bound,
        so it is the safety net now (a small one binds, and that solve is not repeatable)."""
        if isinstance(data, dict) and "time_limit_s" in data:
            data = dict(data)
            old = data.pop("time_limit_s")
            if "wall_s" in data:
                raise ValueError("give wall_s or the old time_limit_s, not both")
            data["wall_s"] = old
        return data
