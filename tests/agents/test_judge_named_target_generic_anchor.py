"""The Judge, a target named by its own name and a generic anchor (issue 11, read31:
london-unseen-v14 001 "the National Submarine War Memorial ... on the Victoria Embankment, right
by the river"): which river the words mean is the reading's guess (the waterway nearest the named
street), the target's name is not, so the named object failing "near the river" does not hand
the commitment to an unnamed look-alike; where two objects carry the name, the relation still
tells them apart. Invented map and names."""

from __future__ import annotations

from shapely.geometry import LineString, Point

from tests.agents.conftest import FRAME, obj
from worlds_flow.agents.base import make_agents
from worlds_flow.agents.geometric_requests import geo_tag
from worlds_flow.agents.grounding.facts import OWN_NAME_NOTE
from worlds_flow.records import (
    Anchor,
    Candidate,
    Interpretation,
    Outcome,
    ReasonerRecord,
    Request,
    Verdict,
)
from worlds_flow.sws.prior import PriorLayer
from worlds_flow.sws.state import StructuredWorldState

_WALK, _BROOK = "osm:way/31", "osm:way/32"


def _world() -> StructuredWorldState:
    """Tarnby Walk running east; the Tarnby Anchor Memorial on it at x=0 and a second object of
    that name at x=390; a brook 400 m east of the first, an unnamed memorial beside the brook."""
    objs = [
        obj(_WALK, "road", "footway", LineString([(-50, 0), (450, 0)]), "Tarnby Walk",
            highway="footway"),
        obj(_BROOK, "waterway", "river", LineString([(400, -50), (400, 50)]), "Mill Brook",
            waterway="river"),
        obj("osm:node/1", "poi", "memorial", Point(0, 2), "Tarnby Anchor Memorial",
            historic="memorial"),
        obj("osm:node/2", "poi", "memorial", Point(390, 2), historic="memorial"),
        obj("osm:node/3", "poi", "memorial", Point(385, -3), "Tarnby Anchor Memorial",
            historic="memorial"),
    ]
    return StructuredWorldState(PriorLayer.from_objects(
        objs, FRAME, source="memory:tarnby", content_hash="tarnby000001"))


def _decide(named_ids: tuple[str, ...]):
    named = f"{OWN_NAME_NOTE} ('Tarnby Anchor Memorial')"
    interp = Interpretation(
        target="Tarnby Anchor Memorial", target_class="poi", target_subtype="memorial",
        in_prior=True,
        anchors=(Anchor(phrase="Tarnby Walk", relation="inside", object_ids=(_WALK,),
                        named=True, cls="road"),
                 Anchor(phrase="river", relation="near", object_ids=(_BROOK,),
                        cls="waterway", subtype="river")))
    recs, vs = [], []
    for k in range(3):
        reqs = []
        for j, oid in enumerate(named_ids):
            reqs += [Request(request_id=f"r{k}:q{2 * j + 1}", reasoner_id=f"r{k}", object_id=oid,
                             question=f"Is it on Tarnby Walk? {geo_tag('inside', [_WALK])}",
                             kind="geometric"),
                     Request(request_id=f"r{k}:q{2 * j + 2}", reasoner_id=f"r{k}", object_id=oid,
                             question=f"Is it near the river? {geo_tag('near', [_BROOK])}",
                             kind="geometric")]
            near = oid == "osm:node/3"
            vs += [Verdict(request_id=f"r{k}:q{2 * j + 1}", object_id=oid, observation_ref="p0s0",
                           outcome=Outcome.PASS, confidence=0.7, source="geometric"),
                   Verdict(request_id=f"r{k}:q{2 * j + 2}", object_id=oid, observation_ref="p0s0",
                           outcome=Outcome.PASS if near else Outcome.FAIL, confidence=0.9,
                           source="geometric")]
        cands = [Candidate(object_id=i, score=1.0, justification=named) for i in named_ids]
        cands.append(Candidate(object_id="osm:node/2", score=0.69, justification=""))
        recs.append(ReasonerRecord(reasoner_id=f"r{k}", seed=k, interpretation=interp,
                                   requests=tuple(reqs), candidates=tuple(cands)))
    return make_agents().judge.decide(instruction="x", records=recs, verdicts=vs, sws=_world(),
                                      pass_index=0, extensions_left=0)


def test_a_generic_anchor_does_not_overrule_the_target_named_exactly() -> None:
    d = _decide(("osm:node/1",))
    assert d.action == "commit" and d.target_id == "osm:node/1", d.ranking


def test_between_two_of_the_name_the_generic_anchor_still_tells() -> None:
    d = _decide(("osm:node/1", "osm:node/3"))
    assert d.action == "commit" and d.target_id == "osm:node/3", d.ranking
