"""Budget-aware sensing: the policy's action estimate, dropping the lowest-value stops so the
commitment leg still fits, and the Judge not extending past what is left."""

from __future__ import annotations

import math
from types import SimpleNamespace

import pytest
from shapely.geometry import Point
from worlds_flow.nodes.budget import trim_pass
from worlds_flow.nodes.judge import extension_fits

from worlds_flow.eval.executor import ExecPose, plan_leg
from worlds_flow.geo import commitment_point
from worlds_flow.planning.budget import fit_stops, leg_actions
from worlds_flow.planning.contract import Contract, Motion
from worlds_flow.records import (
    Candidate,
    Interpretation,
    JudgeDecision,
    Pose,
    ReasonerRecord,
    Stop,
    View,
)
from worlds_flow.state import FlowState


def _stop(i: int, x: float, y: float, rid: str = "", alt: float = 20.0) -> Stop:
    return Stop(index=i, view=View(view_id=f"v{i}", x=x, y=y, alt=alt),
                request_ids=(rid,) if rid else ())


@pytest.mark.parametrize(
    "goal", [(100.0, 0.0, 20.0), (0.0, 250.0, 30.0), (-180.0, -40.0, 10.0), (73.0, 311.0, 20.0)]
)
@pytest.mark.parametrize("yaw", [0.0, 1.2, math.pi])
def test_leg_estimate_bounds_the_replayed_leg(goal: tuple[float, float, float], yaw: float) -> None:
    """The estimate is not below what the faithful replay spends, and not far above it."""
    m = Motion()
    real = len(plan_leg(ExecPose(0.0, 0.0, 20.0, yaw), goal, m))
    est, _ = leg_actions((0.0, 0.0, 20.0), goal, yaw, m)
    assert real <= est <= real * 1.25 + 3


def test_unbounded_contract_has_no_allowance() -> None:
    assert Contract().action_allowance() is None
    assert Contract(action_budget=200).action_allowance() == 180


def test_fit_drops_lowest_value_stops_and_keeps_order() -> None:
    stops = [_stop(0, 0, 200, "a"), _stop(1, 200, 200, "b"), _stop(2, 200, 0, "c")]
    value = {"a": 0.9, "b": 0.1, "c": 0.5}
    kept, dropped = fit_stops(stops, (0.0, 0.0, 20.0), 0.0, (250.0, 0.0), Motion(), 130,
                              lambda s: value[s.request_ids[0]])
    assert [s.view.view_id for s in dropped] == ["v1"]
    assert [s.view.view_id for s in kept] == ["v0", "v2"]
    # Everything fits a large allowance: nothing dropped.
    kept, dropped = fit_stops(stops, (0.0, 0.0, 20.0), 0.0, (250.0, 0.0), Motion(), 10_000,
                              lambda s: 0.0)
    assert dropped == [] and len(kept) == 3


class _Obj:
    def __init__(self, x: float, y: float) -> None:
        self.footprint = Point(x, y).buffer(3.0)

    @property
    def scoring_point(self) -> tuple[float, float]:
        """As `WorldObject.scoring_point`: where the commitment leg aims."""
        return commitment_point(self.footprint)


class _Sws:
    def __init__(self, objs: dict[str, _Obj]) -> None:
        self.objs = objs

    def exists(self, oid: str) -> bool:
        return oid in self.objs

    def get(self, oid: str) -> _Obj:
        return self.objs[oid]


def _record(scores: dict[str, float]) -> ReasonerRecord:
    return ReasonerRecord(
        reasoner_id="r0", seed=0, interpretation=Interpretation(target="house"),
        candidates=tuple(Candidate(object_id=o, score=s, justification="") for o, s in
                         scores.items()),
    )


def test_trim_pass_drops_requests_on_the_lowest_ranked_candidates() -> None:
    """The leader (o1) sits far east; the stop over the weakest candidate (o3, far north) goes."""
    sws = _Sws({"o1": _Obj(300, 0), "o2": _Obj(150, 20), "o3": _Obj(0, 300)})
    rec = _record({"o1": 0.9, "o2": 0.6, "o3": 0.2})
    stops = [_stop(4, 0, 300, "q3"), _stop(5, 150, 20, "q2"), _stop(6, 300, 0, "q1")]
    kept, dropped = trim_pass(stops, {"q1": "o1", "q2": "o2", "q3": "o3"}, [rec], sws,
                              Contract(action_budget=200), Pose(x=0, y=0, z=20), 120)
    assert [s.request_ids for s in dropped] == [("q3",)]
    assert [s.request_ids for s in kept] == [("q2",), ("q1",)]
    assert [s.index for s in kept] == [4, 5]  # renumbered from the pass's first index


def _ctx(budget: int | None, sws: _Sws) -> SimpleNamespace:
    return SimpleNamespace(contract=Contract(action_budget=budget), start=Pose(x=0, y=0, z=20),
                           sws=lambda _rt: sws)


def test_judge_extension_must_fit_the_budget_left() -> None:
    sws = _Sws({"o1": _Obj(100, 0), "o2": _Obj(-400, 0)})
    state = FlowState(start=Pose(x=0, y=0, z=20), retained=["r0"],
                      records={"r0": _record({"o1": 0.8, "o2": 0.7})},
                      stops=[_stop(0, 100, 0, "q1")])
    far = JudgeDecision(pass_index=0, action="extend", extension_object_ids=("o2",))
    near = JudgeDecision(pass_index=0, action="extend", extension_object_ids=("o1",))
    assert not extension_fits(state, _ctx(200, sws), far)  # 500 m out and 500 m back
    assert extension_fits(state, _ctx(200, sws), near)
    assert extension_fits(state, _ctx(None, sws), far)  # unbounded: as before
