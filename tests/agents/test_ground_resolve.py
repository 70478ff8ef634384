"""Resolving a reading on the map (issue 11): exact names before fuzzy, typo-tolerant names, map
facts (storeys, subtype) that separate candidates, superlatives as predicates over the candidate
set, the Judge's tie / anchor / unreadable rules and the commitment point of an area."""

from __future__ import annotations

from types import MappingProxyType

import pytest
from shapely.geometry import LineString, Polygon, box

from worlds_flow.agents.base import make_agents
from worlds_flow.agents.geometric_requests import geo_tag, parse_geo
from worlds_flow.agents.geometry import check_relation
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import parse_from_interpretation
from worlds_flow.geo import LocalFrame, commitment_point
from worlds_flow.records import (
    Anchor,
    Candidate,
    Interpretation,
    Outcome,
    ReasonerRecord,
    Request,
    Superlative,
    Verdict,
)
from worlds_flow.sws.model import WorldObject
from worlds_flow.sws.prior import PriorLayer
from worlds_flow.sws.state import StructuredWorldState


def _o(oid: str, cls: str, geom, name: str | None = None, subtype: str | None = "yes",
       **tags: str) -> WorldObject:
    return WorldObject(id=oid, cls=cls, subtype=subtype, footprint=geom,
                       names=MappingProxyType({"name": name} if name else {}),
                       tags=MappingProxyType(dict(tags)))


# A U-shaped building far from the rest: its centroid falls in the empty courtyard.
_U = Polygon([(1000, 1000), (1030, 1000), (1030, 1030), (1020, 1030), (1020, 1010), (1010, 1010),
              (1010, 1030), (1000, 1030)])


@pytest.fixture(scope="module")
def world() -> StructuredWorldState:
    """Plaza 'New Street Square' with buildings on its east edge (5, 3 and 5 storeys; the last
    one an office); far away the garden 'New Square' (as in London: a garden, not a plaza) with
    its own building; 'Hotel Alpha' with a shed beside it."""
    objs = [
        _o("osm:way/100", "plaza", box(0, 0, 40, 40), "New Street Square", "pedestrian"),
        _o("osm:way/101", "building", box(41, 0, 51, 10), None, "yes",
           **{"building": "yes", "building:levels": "5"}),
        _o("osm:way/102", "building", box(41, 12, 61, 30), None, "yes",
           **{"building": "yes", "building:levels": "3"}),
        _o("osm:way/103", "building", box(41, 31, 49, 39), None, "office",
           **{"building": "office", "building:levels": "5"}),
        _o("osm:way/200", "park", box(600, 600, 640, 640), "New Square", "garden",
           leisure="garden"),
        _o("osm:way/201", "building", box(641, 600, 651, 610), None, "yes",
           **{"building": "yes", "building:levels": "5"}),
        _o("osm:way/300", "building", box(-200, -200, -180, -180), "Hotel Alpha", "hotel",
           building="hotel"),
        _o("osm:way/301", "building", box(-178, -200, -170, -190), None, "yes", building="yes"),
        _o("osm:way/500", "building", _U, None, "yes", building="yes"),
    ]
    prior = PriorLayer.from_objects(objs, LocalFrame(48.1, 11.5), source="memory:resolve",
                                    content_hash="resolve0001")
    return StructuredWorldState(prior)


def _interp(target_class: str = "building", anchors=(), **kw) -> Interpretation:
    return Interpretation(target="building", target_class=target_class,
                          anchors=tuple(anchors), **kw)


def _ground(interp: Interpretation, sws, seed: int = 0):
    return ground(interp, parse_from_interpretation(interp), sws, seed=seed)


def _nss(rel: str = "next_to") -> Anchor:
    return Anchor(phrase="New Street Square", relation=rel, named=True, cls="plaza")


# --- names ---------------------------------------------------------------------------------------
def test_an_exact_name_beats_a_near_homonym_for_every_seed(world) -> None:
    # The words say "Square" (class plaza); the exact name is a garden, the homonym a plaza.
    ns = Anchor(phrase="New Square", relation="next_to", named=True, cls="plaza")
    for seed in range(6):
        g = _ground(_interp(anchors=[ns]), world, seed)
        assert g.anchors[0].object_ids[0] == "osm:way/200", seed
        g = _ground(_interp(anchors=[_nss()]), world, seed)
        assert g.anchors[0].object_ids[0] == "osm:way/100", seed


def test_a_typo_in_a_name_is_matched_by_edit_distance(world) -> None:
    typo = Anchor(phrase="Hotle Alpha", relation="next_to", named=True)
    g = _ground(_interp(anchors=[typo]), world)
    assert g.anchors[0].object_ids[:1] == ("osm:way/300",)
    far = Anchor(phrase="Hostel Omega", relation="next_to", named=True)
    assert not _ground(_interp(anchors=[far]), world).anchors[0].object_ids


# --- map facts -----------------------------------------------------------------------------------
def test_candidates_with_every_stated_fact_rank_clearly_above(world) -> None:
    interp = _interp(anchors=[_nss()], attributes={"levels": "5"}, target_subtype="office")
    for seed in range(4):
        g = _ground(interp, world, seed)
        scores = {c.object_id: c.score for c in g.candidates}
        assert g.candidates[0].object_id == "osm:way/103", (seed, scores)
        others = [s for i, s in scores.items() if i != "osm:way/103"]
        assert scores["osm:way/103"] - max(others) >= 0.1, scores
    g = _ground(_interp(anchors=[_nss()], attributes={"levels": "3"}), world)
    assert g.candidates[0].object_id == "osm:way/102"
    assert "3 storeys" in g.candidates[0].justification


# --- superlatives --------------------------------------------------------------------------------
def test_superlative_is_a_predicate_over_the_candidate_set(world) -> None:
    members = [world.get(i) for i in ("osm:way/101", "osm:way/102", "osm:way/103")]
    big = world.get("osm:way/102")
    others = [m.id for m in members if m is not big]
    out, _c, _w = check_relation(big, [world.get(i) for i in others], "largest_of", None, world)
    assert out is Outcome.PASS
    out, _c, _w = check_relation(members[0], [big, members[2]], "largest_of", None, world)
    assert out is Outcome.FAIL
    tag = geo_tag("smallest_of", others)
    assert parse_geo(f"Is it the smallest? {tag}") == ("smallest_of", tuple(others), None)


def test_ground_and_ask_use_the_superlative(world) -> None:
    for kind, want in (("largest", "osm:way/102"), ("smallest", "osm:way/103")):
        interp = _interp(anchors=[_nss()], superlative=Superlative(kind=kind))
        g = _ground(interp, world)
        assert g.candidates[0].object_id == want, (kind, g.candidates)
    rec = make_agents().reasoner.plan("the largest building next to New Street Square", world,
                                      reasoner_id="r0", seed=0)
    geo = [parse_geo(r.question) for r in rec.requests if r.kind == "geometric"]
    if rec.interpretation.superlative is not None:
        assert any(g and g[0] == "largest_of" for g in geo)


# --- Judge ---------------------------------------------------------------------------------------
def _rec(rid: str, ids, anchors=(), cls: str | None = "building",
         notes: dict[str, str] | None = None) -> ReasonerRecord:
    notes = notes or {}
    return ReasonerRecord(
        reasoner_id=rid, seed=0,
        interpretation=Interpretation(target="t", target_class=cls, anchors=tuple(anchors)),
        candidates=tuple(Candidate(object_id=i, score=0.5, justification=notes.get(i, ""))
                         for i in ids),
        requests=tuple(Request(request_id=f"{rid}:q{k + 1}", reasoner_id=rid, object_id=i,
                               question="?") for k, i in enumerate(ids)))


def _v(rid: str, oid: str, out: Outcome) -> Verdict:
    return Verdict(request_id=rid, object_id=oid, observation_ref="p0s0", outcome=out,
                   confidence=0.9, source="visual")


def test_judge_never_commits_on_a_tie_while_an_extension_is_left(world) -> None:
    judge = make_agents().judge
    recs = [_rec("r0", ["osm:way/101", "osm:way/103"]), _rec("r1", ["osm:way/103", "osm:way/101"])]
    vs = [_v("r0:q1", "osm:way/101", Outcome.PASS), _v("r1:q1", "osm:way/103", Outcome.PASS)]
    d = judge.decide(instruction="x", records=recs, verdicts=vs, sws=world, pass_index=0,
                     extensions_left=1)
    assert d.action == "extend", d.rationale
    assert set(d.extension_object_ids) == {"osm:way/101", "osm:way/103"}
    d = judge.decide(instruction="x", records=recs, verdicts=vs, sws=world, pass_index=1,
                     extensions_left=0)
    assert d.action == "commit"
    # Seen from two views and still tied: another look gives the same verdicts; commit.
    again = [v.model_copy(update={"observation_ref": "p1s0"}) for v in vs]
    d = judge.decide(instruction="x", records=recs, verdicts=vs + again, sws=world,
                     pass_index=1, extensions_left=1)
    assert d.action == "commit", d.rationale


def test_judge_never_commits_to_an_anchor(world) -> None:
    judge = make_agents().judge
    anchor = Anchor(phrase="the hotel", relation="next_to", object_ids=("osm:way/300",))
    recs = [_rec("r0", ["osm:way/300", "osm:way/301"], anchors=[anchor])]
    vs = [_v("r0:q1", "osm:way/300", Outcome.PASS), _v("r0:q2", "osm:way/300", Outcome.PASS)]
    d = judge.decide(instruction="x", records=recs, verdicts=vs, sws=world, pass_index=0,
                     extensions_left=0)
    assert d.action == "commit" and d.target_id == "osm:way/301"
    # ...unless a Reasoner proposes it as the named target itself.
    named = [_rec("r0", ["osm:way/300", "osm:way/301"], anchors=[anchor],
                  notes={"osm:way/300": "named in the instruction ('Hotel Alpha')"})]
    d = judge.decide(instruction="x", records=named, verdicts=vs, sws=world, pass_index=0,
                     extensions_left=0)
    assert d.target_id == "osm:way/300"


def test_an_unreadable_instruction_is_never_committed(world) -> None:
    judge = make_agents().judge
    recs = [_rec("r0", ["osm:way/101"], cls=None)]
    d = judge.decide(instruction="zzz", records=recs, verdicts=[], sws=world, pass_index=0,
                     extensions_left=0)
    assert d.action == "none" and d.target_id is None
    rec = make_agents().reasoner.plan("qwxz plorb", world, reasoner_id="r0", seed=0)
    # No candidate at all, so no fallback (agreement, prior rank) can commit either.
    assert not rec.candidates and not rec.requests
    d = judge.decide(instruction="qwxz plorb", records=[rec], verdicts=[], sws=world,
                     pass_index=0, extensions_left=0)
    assert d.action == "none"


# --- commitment point ----------------------------------------------------------------------------
def test_commitment_point_is_the_centroid_inside_else_the_nearest_interior_point() -> None:
    sq = box(0, 0, 10, 10)
    assert commitment_point(sq) == (5.0, 5.0)
    # A U: two 10 m legs joined at the bottom; the centroid falls in the empty middle.
    u = Polygon([(0, 0), (30, 0), (30, 30), (20, 30), (20, 10), (10, 10), (10, 30), (0, 30)])
    c = u.centroid
    assert not u.contains(c)
    x, y = commitment_point(u)
    assert u.contains(type(c)(x, y))
    best = u.exterior.distance(c)
    assert abs(type(c)(x, y).distance(c) - best) <= 0.6  # the nearest interior point (0.5 m in)
    rp = u.representative_point()
    assert rp.distance(c) > type(c)(x, y).distance(c) + 1.0  # not point_on_surface


def test_the_judge_commits_at_the_commitment_point_of_an_area(world) -> None:
    judge = make_agents().judge
    recs = [_rec("r0", ["osm:way/500"])]
    d = judge.decide(instruction="x", records=recs, verdicts=[_v("r0:q1", "osm:way/500",
                                                               Outcome.PASS)],
                     sws=world, pass_index=0, extensions_left=0)
    assert d.action == "commit" and d.target_xy == commitment_point(_U)
    assert d.target_xy != (_U.representative_point().x, _U.representative_point().y)


# --- streets, named targets, relation synonyms ---------------------------------------------------
@pytest.fixture(scope="module")
def street() -> StructuredWorldState:
    """'Long Lane' in two 400 m segments with two rows of 3-storey houses every 12 m on both
    sides; one 5-storey house near the far end; the hotel 'Casa Uno' at the start."""
    objs = [
        _o("osm:way/1", "road", LineString([(0, 0), (400, 0)]), "Long Lane", "residential",
           highway="residential"),
        _o("osm:way/2", "road", LineString([(400, 0), (800, 0)]), "Long Lane", "residential",
           highway="residential"),
        _o("osm:way/3", "building", box(-40, 20, -10, 50), "Casa Uno", "hotel", building="hotel"),
    ]
    n = 10
    for x in range(0, 790, 12):
        for y0 in (6.0, -16.0):
            n += 1
            lv = "5" if (x, y0) == (780, 6.0) else "3"
            objs.append(_o(f"osm:way/{n}", "building", box(x, y0, x + 10, y0 + 10), None, "yes",
                           **{"building": "yes", "building:levels": lv}))
    prior = PriorLayer.from_objects(objs, LocalFrame(41.1, -8.6), source="memory:street",
                                    content_hash="street00001")
    return StructuredWorldState(prior)


def _five_storey(sws: StructuredWorldState) -> str:
    return next(o.id for o in sws.prior if o.tags.get("building:levels") == "5")


def test_every_house_along_a_named_street_is_a_candidate(street) -> None:
    lane = Anchor(phrase="Long Lane", relation="along", named=True, cls="road")
    g = _ground(_interp(anchors=[lane], attributes={"levels": "5"}), street)
    assert g.candidates[0].object_id == _five_storey(street), g.candidates[:3]


def test_a_description_that_opens_with_a_name_names_its_target(street) -> None:
    text = "Casa Uno, the hotel at the start of Long Lane."
    interp = Interpretation(target="hotel", target_class=None, anchors=(
        Anchor(phrase="Casa Uno", relation="near", named=True),
        Anchor(phrase="Long Lane", relation="near", named=True, cls="road")))
    g = ground(interp, parse_from_interpretation(interp), street, seed=0, instruction=text)
    assert g.candidates[0].object_id == "osm:way/3" and g.target_class == "building"
    # A reading that gives the target's name (Interpretation.target_name) is used as such.
    interp = Interpretation(target="hotel", target_class=None, target_name="Casa Uno")
    g = ground(interp, parse_from_interpretation(interp), street, seed=0)
    assert g.candidates[0].object_id == "osm:way/3" and g.target_class == "building"
    assert "named in the instruction" in g.candidates[0].justification
    # The same name after a relation word is an anchor, not the target.
    text = "A building near Casa Uno."
    interp = _interp(anchors=[Anchor(phrase="Casa Uno", relation="near", named=True)])
    g = ground(interp, parse_from_interpretation(interp), street, seed=0, instruction=text)
    assert g.candidates[0].object_id != "osm:way/3"


def test_neighbour_relations_without_their_own_check_read_as_next_to(world) -> None:
    for rel in ("next_door", "attached_to", "on_side_of", "left_of", "right_of"):
        hotel = Anchor(phrase="Hotel Alpha", relation=rel, named=True)
        g = _ground(_interp(anchors=[hotel]), world)
        assert g.anchors[0].relation == "next_to", rel
        assert g.candidates[0].object_id == "osm:way/301", rel


def test_judge_does_not_extend_again_over_an_object_no_verdict_names(world) -> None:
    judge = make_agents().judge
    recs = [_rec("r0", ["osm:way/101", "osm:way/103", "osm:way/102"])]
    vs = [_v("r0:q1", "osm:way/101", Outcome.UNKNOWN), _v("r0:q2", "osm:way/103", Outcome.UNKNOWN)]
    d = judge.decide(instruction="x", records=recs, verdicts=vs, sws=world, pass_index=0,
                     extensions_left=2)
    assert d.action == "extend" and "osm:way/102" in d.extension_object_ids
    d = judge.decide(instruction="x", records=recs, verdicts=vs, sws=world, pass_index=1,
                     extensions_left=1)
    assert "osm:way/102" not in d.extension_object_ids, d.rationale


def test_ask_spends_no_stop_on_candidates_the_map_rules_out(world) -> None:
    from worlds_flow.agents.heuristic_ask import ask

    interp = _interp(anchors=[_nss()])
    cands = (Candidate(object_id="osm:way/103", score=1.0, justification="all facts"),
             Candidate(object_id="osm:way/101", score=0.9, justification="all facts"),
             Candidate(object_id="osm:way/201", score=0.3, justification="far"))
    reqs = ask(interp, (), cands, world, reasoner_id="r0")
    asked = {r.object_id for r in reqs}
    assert asked == {"osm:way/103", "osm:way/101"}
