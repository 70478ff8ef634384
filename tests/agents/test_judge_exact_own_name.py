"""The Judge and the target's exact name (issue 11, porto-unseen-v6 003 / 010): a square the
description names, which the map gives exactly that name, is the strongest map fact; an unnamed
look-alike that passes the one relation the named square narrowly misses ("beside" a few
decimetres past its limit, or the end of a way whose last piece the map spells otherwise) does
not outrank it. A look-alike that passes two relations the named square fails still does, and a
near-spelling of the name earns nothing. Invented map and names."""

from __future__ import annotations

from shapely.geometry import LineString, box

from tests.agents.conftest import FRAME, obj
from worlds_flow.agents.base import make_agents
from worlds_flow.agents.geometric_requests import geo_tag
from worlds_flow.agents.grounding.facts import OWN_NAME_NOTE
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
from worlds_flow.sws.state import StructuredWorldState

_LANE, _HALL = "osm:way/41", "osm:way/42"
_NAMED, _OTHER = "osm:way/51", "osm:way/52"


def _world(name: str) -> StructuredWorldState:
    """Corvel Lane running east; the Brask Hall on its north side; a square of ``name`` just
    past the hall's corner, an unnamed square touching the hall."""
    objs = [
        obj(_LANE, "road", "residential", LineString([(-100, 0), (100, 0)]), "Corvel Lane",
            highway="residential"),
        obj(_HALL, "building", "university", box(0, 5, 30, 30), "Brask Hall",
            building="university"),
        obj(_NAMED, "plaza", "pedestrian", box(-25, 1, -3.4, 20), name, highway="pedestrian"),
        obj(_OTHER, "plaza", "pedestrian", box(30, 1, 40, 12), highway="pedestrian"),
    ]
    return StructuredWorldState(PriorLayer.from_objects(
        objs, FRAME, source="memory:corvel", content_hash="corvel000001"))


def _decide(map_name: str, named_fails: int) -> JudgeDecision:
    """Three readings, each asking both squares: along Corvel Lane, beside Brask Hall, and near
    the lane again as a second relation; the named square misses the first ``named_fails`` of
    the two relations after the lane (UNKNOWN past a limit, then FAIL), the other passes all."""
    interp = Interpretation(
        target="little square", target_class="plaza", in_prior=True,
        anchors=(Anchor(phrase="Corvel Lane", relation="along", object_ids=(_LANE,), named=True,
                        cls="road"),
                 Anchor(phrase="Brask Hall", relation="next_to", object_ids=(_HALL,),
                        named=True, cls="building"),
                 Anchor(phrase="Corvel Square", relation="near", object_ids=(_NAMED,),
                        named=True)))
    checks = [("along", _LANE), ("next_to", _HALL), ("north_of", _LANE)]
    recs, vs = [], []
    for k in range(3):
        reqs = []
        for j, oid in enumerate((_NAMED, _OTHER)):
            for m, (rel, anchor) in enumerate(checks):
                rid = f"r{k}:q{3 * j + m + 1}"
                reqs.append(Request(request_id=rid, reasoner_id=f"r{k}", object_id=oid,
                                    question=f"Is it {rel}? {geo_tag(rel, [anchor])}",
                                    kind="geometric"))
                out, conf = Outcome.PASS, 0.9
                if oid == _NAMED and 1 <= m <= named_fails:
                    out, conf = (Outcome.UNKNOWN, 0.5) if m == 1 else (Outcome.FAIL, 0.7)
                vs.append(Verdict(request_id=rid, object_id=oid, observation_ref="p0s0",
                                  outcome=out, confidence=conf, source="geometric"))
        cands = (Candidate(object_id=_NAMED, score=1.0,
                           justification=f"{OWN_NAME_NOTE} ({map_name!r})"),
                 Candidate(object_id=_OTHER, score=0.8, justification="satisfies all"))
        recs.append(ReasonerRecord(reasoner_id=f"r{k}", seed=k, interpretation=interp,
                                   requests=tuple(reqs), candidates=cands))
    return make_agents().judge.decide(instruction="x", records=recs, verdicts=vs,
                                      sws=_world(map_name), pass_index=0, extensions_left=0)


def test_the_exact_name_outweighs_one_relation_narrowly_missed() -> None:
    d = _decide("Corvel Square", named_fails=1)
    assert d.action == "commit" and d.target_id == _NAMED, d.ranking


def test_two_relations_failed_still_hand_it_to_the_look_alike() -> None:
    d = _decide("Corvel Square", named_fails=2)
    assert d.action == "commit" and d.target_id == _OTHER, d.ranking


def test_a_near_spelling_of_the_name_earns_nothing() -> None:
    d = _decide("Corvell Square East", named_fails=1)
    assert d.action == "commit" and d.target_id == _OTHER, d.ranking
