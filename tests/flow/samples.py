"""One value of every type the flow state can hold (for the checkpoint round-trip test)."""

from __future__ import annotations

from typing import Any

from worlds_flow.planning.tour import TourPlan, UncoveredRequest
from worlds_flow.records import (
    Anchor,
    Candidate,
    EvidenceNote,
    Interpretation,
    JudgeDecision,
    Observation,
    Ordinal,
    Outcome,
    Pose,
    ReasonerRecord,
    Request,
    Stop,
    Superlative,
    Verdict,
    View,
)
from worlds_flow.state import FlowResult, PlanEntry, StopLog
from worlds_flow.sws.model import EvidenceSummary
from worlds_flow.sws.runtime import RuntimeLayer, RuntimeNode


def sample_values() -> dict[str, Any]:
    pose = Pose(x=1.5, y=-2.25, z=50.0, yaw_deg=30.0)
    view = View(view_id="v0", x=10.0, y=20.0, alt=35.0)
    req_v = Request(
        request_id="r0:q0",
        reasoner_id="r0",
        object_id="osm:way/1",
        question="Is its roof red?",
        concept="red roof",
    )
    req_g = Request(
        request_id="r0:q1",
        reasoner_id="r0",
        object_id="osm:way/1",
        question="adjacent osm:way/2",
        kind="geometric",
    )
    stop = Stop(index=0, view=view, request_ids=("r0:q0", "r0:q1"), pass_index=0)
    interp = Interpretation(
        target="red SUV",
        target_class="vehicle",
        target_subtype="suv",
        target_name="Old Mill car park",
        attributes={"colour": "red"},
        anchors=(Anchor(phrase="the garage", relation="on_top_of", object_ids=("osm:way/1",)),
                 Anchor(phrase="Leslie Road", relation="between", named=True, cls="road",
                        second=Anchor(phrase="the school", cls="school",
                                      object_ids=("osm:way/2",)))),
        readings=("top deck",),
        concepts=("red suv",),
        in_prior=False,
        superlative=Superlative(kind="closest_to", anchor=1),
        ordinals=(Ordinal(n=3, unit="row", side="bottom"),),
        count=2,
    )
    rec = ReasonerRecord(
        reasoner_id="r0",
        seed=7,
        interpretation=interp,
        candidates=(Candidate(object_id="osm:way/1", score=0.8, justification="on the lot"),),
        requests=(req_v, req_g),
        evidence=(EvidenceNote(object_id="osm:way/1", note="red seen", weight=0.5, source="p0s0"),),
        unresolved=("top deck",),
        context_ids=("osm:way/1",),
        finished_order=1,
    )
    obs = Observation(
        ref="p0s0",
        view=view,
        image_path="/tmp/p0s0.png",
        sha256="ab" * 32,
        width_px=2016,
        height_px=2016,
        x_min=-25.0,
        y_max=55.0,
        gsd_m=0.0347,
    )
    verdict = Verdict(
        request_id="r0:q0",
        object_id="osm:way/1",
        observation_ref="p0s0",
        outcome=Outcome.PASS,
        confidence=0.75,
        other_object_id="rt:1",
        rationale="red pixels",
    )
    node = RuntimeNode(
        id="rt:1",
        cls="vehicle",
        subtype="suv",
        concepts=("red suv",),
        attributes={"colour": "red"},
        footprint_wkt="POLYGON ((0 0, 2 0, 2 5, 0 5, 0 0))",
        evidence=EvidenceSummary(observation_count=1, confidence=0.9, observation_refs=("p0s0",)),
    )
    tour = TourPlan(
        stops=(stop,),
        uncovered=(
            UncoveredRequest(request_id="r1:q0", object_id="osm:way/3", reason="too large"),
        ),
        start=pose,
        cover_size=1,
        cover_optimal=True,
        solver="cp-sat",
        length_m=12.5,
        flight_time_s=3.0,
    )
    decision = JudgeDecision(
        pass_index=0,
        action="commit",
        target_id="rt:1",
        target_xy=(1.0, 2.5),
        ranking=(Candidate(object_id="rt:1", score=0.9, justification="PASS"),),
        rationale="red suv seen",
        via="judge",
    )
    return {
        "run_id": "roundtrip",
        "instruction": "find my red SUV on the top deck of the garage",
        "seed": 3,
        "prior_hash": "f" * 64,
        "start": pose,
        "launched": ["r0", "r1"],
        "plans": [
            PlanEntry(
                reasoner_id="r0", index=0, seed=7, finished_ns=123, record=rec, rejected_items=1
            ),
            PlanEntry(reasoner_id="r1", index=1, seed=8, finished_ns=124, failed=True),
        ],
        "retained": ["r0"],
        "records": {"r0": rec},
        "concepts": ["red suv"],
        "tours": [tour],
        "stops": [stop],
        "stop_cursor": 1,
        "observations": [obs],
        "stop_logs": [
            StopLog(
                stop_index=0,
                pass_index=0,
                observation_ref="p0s0",
                node_ids=("rt:1",),
                detections_path="/tmp/p0s0.detections.json",
                detections_sha256="cd" * 32,
                unsupported_concepts=("top deck",),
            )
        ],
        "runtime": RuntimeLayer(nodes=(node,), next_index=2),
        "verdicts": [verdict],
        "decisions": [decision],
        "judge_errors": 1,
        "result": FlowResult(
            status="committed",
            target_id="rt:1",
            target_xy=(1.0, 2.5),
            via="judge",
            passes=1,
            stops=1,
            requests=2,
            retained=("r0",),
        ),
    }
