"""The Judge and a target named by its own name (issue 11, vancouver set): a geometric check of a
relation to the object another reading takes as the target by its name places a look-alike beside
the target, which is no evidence that it is the target."""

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
    Outcome,
    ReasonerRecord,
    Request,
    Verdict,
)
from worlds_flow.sws.prior import PriorLayer
from worlds_flow.sws.runtime import Detection, PerceptionWriter, RuntimeLayer
from worlds_flow.sws.state import StructuredWorldState


def _rec(rid: str, cands: list[tuple[str, str]], reqs: tuple[Request, ...] = ()
         ) -> ReasonerRecord:
    return ReasonerRecord(
        reasoner_id=rid, seed=0, requests=reqs,
        interpretation=Interpretation(target="t", target_class="building", in_prior=True),
        candidates=tuple(Candidate(object_id=i, score=0.9, justification=j) for i, j in cands))


def test_a_pass_beside_the_named_target_does_not_outweigh_it(sws) -> None:
    """Two readings take house 5 as the target by its own name; a third anchored on that name
    and asked whether house 6 is next to it (PASS). The target itself was only seen UNKNOWN."""
    named = f"{OWN_NAME_NOTE} ('Rose House')"
    beside = Request(request_id="r2:q1", reasoner_id="r2", object_id="osm:way/6",
                     question=f"Is it next to Rose House? {geo_tag('next_to', ['osm:way/5'])}",
                     kind="geometric")
    recs = [_rec("r0", [("osm:way/5", named), ("osm:way/6", "")]),
            _rec("r1", [("osm:way/5", named), ("osm:way/6", "")]),
            _rec("r2", [("osm:way/6", ""), ("osm:way/5", "")], (beside,))]
    vs = [Verdict(request_id="r0:q1", object_id="osm:way/5", observation_ref="p0s0",
                  outcome=Outcome.UNKNOWN, confidence=0.2, source="visual"),
          Verdict(request_id="r2:q1", object_id="osm:way/6", observation_ref="p0s0",
                  outcome=Outcome.PASS, confidence=0.9, source="geometric")]
    d = make_agents().judge.decide(instruction="x", records=recs, verdicts=vs, sws=sws,
                                   pass_index=0, extensions_left=0)
    assert d.action == "commit" and d.target_id == "osm:way/5", d.ranking


# --- a named venue of the class sought (monaco-unseen-v3 002) ------------------------------------
def _venue_world() -> StructuredWorldState:
    """A public pool mapped as a named amenity=swimming_pool (the venue) holding its unnamed
    basin (leisure=swimming_pool), beside a road."""
    objs = [
        obj("osm:way/20", "amenity", "swimming_pool", box(0, 0, 60, 50), "Stade Nautique",
            amenity="swimming_pool"),
        obj("osm:way/21", "swimming_pool", None, box(10, 10, 50, 30), leisure="swimming_pool"),
        obj("osm:way/22", "road", "primary", LineString([(-50, -10), (100, -10)]), "Quay Road",
            highway="primary"),
        obj("osm:way/23", "amenity", "restaurant", box(70, 0, 80, 10), "Le Quai",
            amenity="restaurant"),
    ]
    return StructuredWorldState(PriorLayer.from_objects(
        objs, FRAME, source="memory:venue-world", content_hash="venueworld01"))


def test_a_pool_mapped_by_its_kind_is_of_the_class_sought() -> None:
    """The public pool is mapped as amenity=swimming_pool, the older tag: the Judge's class pool
    takes it as a swimming pool (`grounding.kinds.of_kind`, the grounding's own rule), so the
    named venue every reading ranks first is not passed over for an unnamed basin ranked
    second, of the class by its leisure tag only."""
    named = f"{OWN_NAME_NOTE} ('Stade Nautique')"
    interp = Interpretation(target="public pool", target_class="swimming_pool", in_prior=True,
                            concepts=("pool",))
    recs = [ReasonerRecord(
        reasoner_id=f"r{k}", seed=k, interpretation=interp,
        candidates=(Candidate(object_id="osm:way/20", score=1.0, justification=named),
                    Candidate(object_id="osm:way/21", score=0.4, justification="")))
        for k in range(3)]
    d = make_agents().judge.decide(instruction="x", records=recs, verdicts=[],
                                   sws=_venue_world(), pass_index=0, extensions_left=0)
    assert d.action == "commit" and d.target_id == "osm:way/20", d.ranking


def _pool_seen(x0: float, y0: float, x1: float, y1: float) -> Detection:
    return Detection(concept="pool", cls="swimming_pool", score=0.9, observation_ref="p0s0",
                     footprint_wkt=box(x0, y0, x1, y1).wkt)


def test_a_named_venue_of_the_kind_sought_is_committed_not_its_basin_seen() -> None:
    """"the public swimming stadium ..., the Stade Nautique": every reading ranks the named
    amenity=swimming_pool first (a pool by its kind, the older tag of a public pool); perception
    saw the basin inside it. The basin seen is the named venue seen, not a rival: the Judge
    commits to the venue, neither to the detection (which names the basin) nor to a
    neighbour."""
    base = _venue_world()
    layer, (seen,) = PerceptionWriter().apply(RuntimeLayer(), [_pool_seen(12, 12, 48, 28)])
    world = base.with_runtime(layer)
    named = f"{OWN_NAME_NOTE} ('Stade Nautique')"
    interp = Interpretation(
        target="public stadium", target_class="swimming_pool", in_prior=True, concepts=("pool",),
        anchors=(Anchor(phrase="Quay Road", relation="along", object_ids=("osm:way/22",)),
                 Anchor(phrase="Stade Nautique", relation="near", object_ids=("osm:way/20",))))
    along = Request(request_id="r0:q1", reasoner_id="r0", object_id="osm:way/20",
                    question=f"Is it along Quay Road? {geo_tag('along', ['osm:way/22'])}",
                    kind="geometric")
    recs = [ReasonerRecord(
        reasoner_id=f"r{k}", seed=k, interpretation=interp, requests=(along,) if k == 0 else (),
        candidates=(Candidate(object_id="osm:way/20", score=1.0, justification=named),
                    Candidate(object_id="osm:way/23", score=0.49, justification="")))
        for k in range(3)]
    vs = [Verdict(request_id="r0:q1", object_id="osm:way/20", observation_ref="p0s0",
                  outcome=Outcome.UNKNOWN, confidence=0.5, source="geometric")]
    d = make_agents().judge.decide(instruction="x", records=recs, verdicts=vs, sws=world,
                                   pass_index=0, extensions_left=2)
    assert d.action == "commit" and d.target_id == "osm:way/20", d.ranking
    assert seen not in {c.object_id for c in d.ranking}
