"""The Judge and a detection no request was about (issue 11, london-unseen-v16 006 before the
Examiner's way-and-area rule): the sought tree is on the map and the Reasoners asked about it; the
eye passed one question and failed the other. A tree perception saw near the anchor, which no
request is about and no verdict names, is not committed while that requested tree is still open
(it has a PASS): its credit is only having been seen. Once every requested tree is refuted (FAIL
only), the detection may be committed. Invented map and names."""

from __future__ import annotations

from shapely.geometry import Point, box

from tests.agents.conftest import FRAME, obj
from worlds_flow.agents.base import make_agents
from worlds_flow.records import (
    Anchor,
    Candidate,
    Interpretation,
    JudgeDecision,
    Outcome,
    ReasonerRecord,
    Request,
    Verdict,
)
from worlds_flow.sws.prior import PriorLayer
from worlds_flow.sws.runtime import Detection, PerceptionWriter, RuntimeLayer
from worlds_flow.sws.state import StructuredWorldState

_GREEN, _OAK, _ASH = "osm:way/61", "osm:node/62", "osm:node/63"


def _world() -> StructuredWorldState:
    """Harl Green, a small garden; two mapped trees in it; perception saw a third tree."""
    objs = [
        obj(_GREEN, "park", "garden", box(0, 0, 60, 40), "Harl Green", leisure="garden"),
        obj(_OAK, "tree", None, Point(20, 20).buffer(2.0), natural="tree"),
        obj(_ASH, "tree", None, Point(45, 15).buffer(2.0), natural="tree"),
    ]
    base = StructuredWorldState(PriorLayer.from_objects(
        objs, FRAME, source="memory:harl-green", content_hash="harlgreen001"))
    seen = Detection(concept="tree", cls="tree", score=0.95, observation_ref="p0s0",
                     footprint_wkt=Point(30, 30).buffer(2.5).wkt)
    layer, _ids = PerceptionWriter().apply(RuntimeLayer(), [seen])
    return base.with_runtime(layer)


def _decide(ash_outcomes: tuple[Outcome, Outcome]) -> tuple[JudgeDecision, StructuredWorldState]:
    """Three readings rank the oak, then the ash, and ask both trees two questions for the eye;
    the oak fails both, the ash gets ``ash_outcomes``."""
    world = _world()
    interp = Interpretation(
        target="tree", target_class="tree", in_prior=True, concepts=("tree",),
        anchors=(Anchor(phrase="Harl Green", relation="inside", object_ids=(_GREEN,),
                        named=True, cls="park"),))
    recs, vs = [], []
    for k in range(3):
        reqs = []
        for j, (oid, outs) in enumerate(((_OAK, (Outcome.FAIL, Outcome.FAIL)),
                                          (_ASH, ash_outcomes))):
            for m, out in enumerate(outs):
                rid = f"r{k}:q{2 * j + m + 1}"
                reqs.append(Request(request_id=rid, reasoner_id=f"r{k}", object_id=oid,
                                    question="Is it the tree closest to the gate?",
                                    kind="visual"))
                vs.append(Verdict(request_id=rid, object_id=oid, observation_ref="p0s0",
                                  outcome=out, confidence=0.9, source="visual"))
        recs.append(ReasonerRecord(
            reasoner_id=f"r{k}", seed=k, interpretation=interp, requests=tuple(reqs),
            candidates=(Candidate(object_id=_OAK, score=0.9, justification="inside Harl Green"),
                        Candidate(object_id=_ASH, score=0.8, justification="inside Harl Green"))))
    d = make_agents().judge.decide(instruction="x", records=recs, verdicts=vs, sws=world,
                                   pass_index=1, extensions_left=0)
    return d, world


def test_a_requested_tree_still_open_is_committed_not_an_unasked_detection() -> None:
    d, world = _decide((Outcome.PASS, Outcome.FAIL))
    seen = world.runtime_objects()[0].id
    assert d.action == "commit" and d.target_id == _ASH, d.ranking
    assert d.target_id != seen


def test_a_detection_may_be_committed_once_every_requested_tree_is_refuted() -> None:
    d, world = _decide((Outcome.FAIL, Outcome.FAIL))
    seen = world.runtime_objects()[0].id
    assert d.action == "commit" and d.target_id == seen, d.ranking
