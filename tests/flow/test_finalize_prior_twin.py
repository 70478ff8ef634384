"""(issue 11) A detection of a mapped object is evidence about that object: a commitment to a
runtime node that coincides with a prior feature of its class (the merge rule's test, a point
feature under the node's footprint included) names the map object. The SWS keeps the two apart
(detections are never merged into prior features); only the committed id changes."""

from __future__ import annotations

from types import MappingProxyType, SimpleNamespace

import pytest
from shapely.geometry import Point, box
from worlds_flow.nodes.finalize import finalize

from worlds_flow.agents.base import AgentBackend, AgentsConfig
from worlds_flow.context import FlowContext
from worlds_flow.geo import LocalFrame
from worlds_flow.planning.contract import Contract
from worlds_flow.records import JudgeDecision, Pose
from worlds_flow.state import FlowState
from worlds_flow.sws.model import WorldObject
from worlds_flow.sws.prior import PriorLayer
from worlds_flow.sws.runtime import Detection, PerceptionWriter, RuntimeLayer
from worlds_flow.sws.state import StructuredWorldState

TREE, OTHER_TREE, POOL, HOUSE = "osm:node/1", "osm:node/2", "osm:way/3", "osm:way/4"


def _o(oid: str, cls: str, geom, subtype: str | None = None) -> WorldObject:
    return WorldObject(id=oid, cls=cls, subtype=subtype, footprint=geom,
                       names=MappingProxyType({}), tags=MappingProxyType({}))


@pytest.fixture(scope="module")
def prior() -> PriorLayer:
    objs = [_o(TREE, "tree", Point(0, 0), "broadleaved"), _o(OTHER_TREE, "tree", Point(30, 0)),
            _o(POOL, "water", box(60, -5, 70, 5), "swimming_pool"),
            _o(HOUSE, "building", box(-40, -10, -20, 10))]
    return PriorLayer.from_objects(objs, LocalFrame(48.1, 11.5), source="memory:twin",
                                   content_hash="twin000001")


def _detect(prior: PriorLayer, *dets: tuple[str, object]) -> RuntimeLayer:
    layer, _ids = PerceptionWriter().apply(RuntimeLayer(), [
        Detection(concept=cls, cls=cls, footprint_wkt=geom.wkt, score=0.8,  # type: ignore[attr-defined]
                  observation_ref=f"p0s{k}") for k, (cls, geom) in enumerate(dets)])
    return layer


@pytest.fixture(scope="module")
def runtime(prior: PriorLayer) -> RuntimeLayer:
    return _detect(prior,
                   ("tree", Point(1.2, 0).buffer(3.0)),  # rt:1, the crown over the mapped trunk
                   ("tree", Point(15, 0).buffer(3.0)),  # rt:2, a tree the map does not hold
                   ("water", box(61, -4, 70, 5)),  # rt:3, the mapped pool seen again
                   ("tree", box(-35, -5, -25, 5)))  # rt:4, on the house: another class


def test_a_detection_over_a_mapped_object_of_its_class_is_its_twin(prior, runtime) -> None:
    sws = StructuredWorldState(prior, runtime)
    assert sws.prior_twin("rt:1").id == TREE
    assert sws.prior_twin("rt:3").id == POOL
    assert sws.prior_twin("rt:2") is None  # 15 m from either mapped tree
    assert sws.prior_twin("rt:4") is None  # a building is no tree
    assert sws.prior_twin(TREE) is None  # a prior object has no twin
    # the facts stay apart: the runtime node is still there, the prior unchanged
    assert sws.exists("rt:1") and len(list(sws.objects())) == 8


def _finalize(prior: PriorLayer, runtime: RuntimeLayer, target: str):
    trace: list[dict] = []
    ctx = FlowContext(cfg=SimpleNamespace(mission=SimpleNamespace(instruction="the tree")),  # type: ignore[arg-type]
                      prior=prior, observer=None, segmenter=None,
                      agents=AgentBackend(reasoner=None, examiner=None, judge=None,  # type: ignore[arg-type]
                                          name="stub", config=AgentsConfig()),
                      contract=Contract(), planner=None,  # type: ignore[arg-type]
                      run=SimpleNamespace(trace=lambda node, **kw: trace.append(kw)),  # type: ignore[arg-type]
                      start=Pose(x=0, y=-200, z=50))
    state = FlowState(start=Pose(x=0, y=-200, z=50), runtime=runtime, decisions=[
        JudgeDecision(pass_index=0, action="commit", target_id=target, rationale="closest")])
    out = finalize(state, SimpleNamespace(context=ctx))  # type: ignore[arg-type]
    return out["result"], trace[-1]


def test_a_commitment_to_a_detection_of_a_mapped_object_names_the_map_object(
        prior, runtime) -> None:
    result, tr = _finalize(prior, runtime, "rt:1")
    assert result.target_id == TREE and result.via == "judge", result
    assert result.target_xy == (0.0, 0.0)
    assert tr["detection"] == "rt:1" and "rt:1 coincides with the mapped tree" in result.rationale


def test_a_detection_the_map_does_not_hold_stays_committed_as_itself(prior, runtime) -> None:
    result, tr = _finalize(prior, runtime, "rt:2")
    assert result.target_id == "rt:2" and tr["detection"] is None
    result, _tr = _finalize(prior, runtime, OTHER_TREE)
    assert result.target_id == OTHER_TREE
