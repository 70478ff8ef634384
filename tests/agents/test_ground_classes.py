"""Failure classes of candidate recall on real maps (issue 11, third round), one rule per test, on
invented sentences and an invented map: an address is not a name, a relation word after a street
name is no part of it, "the edge of" a place borders it, a sentence that picks from a group is
about the target, building-use adjectives are the map's subtype, generic anchors of an umbrella
class are found by their kind, and the superlative request ranks the set grounding ranked."""

from __future__ import annotations

from types import MappingProxyType

import pytest
from shapely.geometry import LineString, box

from worlds_flow.agents.geometric_requests import parse_geo
from worlds_flow.agents.geometry import check_relation
from worlds_flow.agents.heuristic_ask import ask
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret, parse_from_interpretation
from worlds_flow.agents.superlatives import superlative_rank
from worlds_flow.geo import LocalFrame
from worlds_flow.records import Anchor, Candidate, Interpretation, Outcome, Superlative
from worlds_flow.sws.model import WorldObject
from worlds_flow.sws.prior import PriorLayer
from worlds_flow.sws.state import StructuredWorldState


def _o(oid: str, cls: str, geom, subtype: str | None = "yes", **names: str) -> WorldObject:
    tags = {"building": subtype} if cls == "building" and subtype else {}
    return WorldObject(id=oid, cls=cls, subtype=subtype, footprint=geom,
                       names=MappingProxyType(dict(names)), tags=MappingProxyType(tags))


@pytest.fixture(scope="module")
def world() -> StructuredWorldState:
    """"Sunny Lane" (two segments) with houses along it, one of which carries the street in its
    address; a restaurant beside the lane's west end and a bank at its east end."""
    objs = [
        _o("osm:way/1", "road", LineString([(0, 0), (150, 0)]), "residential", name="Sunny Lane"),
        _o("osm:way/2", "road", LineString([(150, 0), (300, 0)]), "residential",
           name="Sunny Lane"),
        _o("osm:way/10", "building", box(10, 5, 30, 20),
           **{"addr:street": "Sunny Lane", "addr:housenumber": "3"}),
        _o("osm:way/11", "building", box(40, 5, 60, 20)),
        _o("osm:way/12", "building", box(270, 5, 290, 20)),
        _o("osm:way/13", "building", box(240, 5, 262, 20)),
        _o("osm:node/20", "amenity", box(20, -20, 22, -18), "restaurant", name="Trattoria"),
        _o("osm:node/21", "amenity", box(280, -20, 282, -18), "bank", name="First Bank"),
    ]
    prior = PriorLayer.from_objects(objs, LocalFrame(48.1, 11.5), source="memory:classes",
                                    content_hash="classes0001")
    return StructuredWorldState(prior)


def _ground(interp: Interpretation, sws: StructuredWorldState, seed: int = 0):
    return ground(interp, parse_from_interpretation(interp), sws, seed=seed)


# --- names: an address names the street the object stands on, not the object -------------------
def test_a_street_name_resolves_to_the_street_not_to_a_house_with_that_address(world) -> None:
    lane = Anchor(phrase="Sunny Lane", relation="along", named=True, cls="road")
    for seed in range(4):
        g = _ground(Interpretation(target="house", target_class="building", anchors=(lane,)),
                    world, seed)
        ids = g.anchors[0].object_ids
        assert set(ids) == {"osm:way/1", "osm:way/2"}, (seed, ids)
        assert "osm:way/10" in {c.object_id for c in g.candidates}  # a candidate, not the anchor


# --- reading ------------------------------------------------------------------------------------
@pytest.mark.parametrize(("text", "street", "other", "rel"), [
    ("A house on Elm Street close to the church.", "Elm Street", "church", "near"),
    ("The flats on Klenzestraße close to Nero.", "Klenzestraße", "Nero", "near"),
])
def test_a_relation_word_after_a_street_name_is_no_part_of_it(text, street, other, rel) -> None:
    """"close" is also a street word (Priory Close), but "close to" opens a relation."""
    it, _ = interpret(text)
    rels = {a.phrase: a.relation for a in it.anchors}
    assert rels.get(street) == "along", rels
    assert rels.get(other) == rel, rels


def test_the_edge_of_a_place_borders_it_but_a_vehicle_stays_inside() -> None:
    it, _ = interpret("Of the two buildings on the edge of the Market Square, go to the smaller.")
    assert [(a.phrase, a.relation) for a in it.anchors] == [("Market Square", "next_to")]
    assert it.superlative is not None and it.superlative.kind == "smallest"
    it, _ = interpret("The red car on the edge of the parking lot.")
    assert [a.relation for a in it.anchors] == ["inside"]


@pytest.mark.parametrize(("text", "kind"), [
    ("There is a row of small houses on Elm Street. The one we want is the smallest of them.",
     "smallest"),
    ("Three cottages stand by the church. We want the largest.", "largest"),
])
def test_a_sentence_that_picks_from_the_group_is_about_the_target(text: str, kind: str) -> None:
    it, _ = interpret(text)
    assert it.superlative is not None and it.superlative.kind == kind, it
    assert it.count == 1


@pytest.mark.parametrize(("text", "sub"), [
    ("A public building near the Town Hall.", "public"),
    ("The residential building on Elm Street.", "residential"),
    ("Two office buildings near the station.", "office"),
])
def test_a_building_use_adjective_is_the_maps_subtype(text: str, sub: str) -> None:
    it, _ = interpret(text)
    assert (it.target_class, it.target_subtype) == ("building", sub), it


def test_a_bank_is_an_anchor_but_the_bank_of_a_river_is_not() -> None:
    it, _ = interpret("A building on King Street near the bank.")
    got = {(a.phrase, a.relation, a.cls, a.subtype) for a in it.anchors}
    assert ("bank", "near", "amenity", "bank") in got, got
    assert ("King Street", "along", "road", None) in got, got
    it, _ = interpret("A car parked on the bank of the river.")
    assert all(a.subtype != "bank" for a in it.anchors), it.anchors


# --- generic anchors: by kind, along every segment of a street ----------------------------------
def test_a_generic_anchor_of_an_umbrella_class_is_found_by_its_kind(world) -> None:
    """"the bank" is amenity=bank at the far end of the lane, not the restaurant beside the
    lane's lead segment; and the houses next to it lead."""
    it, parse = interpret("A building on Sunny Lane near the bank.")
    for seed in range(3):
        g = ground(it, parse, world, seed=seed)
        bank = next(a for a in g.anchors if a.phrase == "bank")
        assert bank.object_ids[:1] == ("osm:node/21",), (seed, g.anchors)
        assert g.candidates[0].object_id in ("osm:way/12", "osm:way/13"), g.candidates


# --- the superlative request ranks the set grounding ranked --------------------------------------
def test_the_superlative_request_ranks_only_the_candidates_that_match_every_fact(world) -> None:
    lane = Anchor(phrase="Sunny Lane", relation="along", named=True, cls="road",
                  object_ids=("osm:way/1", "osm:way/2"))
    interp = Interpretation(target="house", target_class="building", anchors=(lane,),
                            superlative=Superlative(kind="largest"))
    full = "along Sunny Lane: pass; satisfies all 1 stated map fact(s)"
    cands = (Candidate(object_id="osm:way/13", score=0.95, justification=full),
             Candidate(object_id="osm:way/12", score=0.94, justification=full),
             Candidate(object_id="osm:way/11", score=0.5, justification="along Sunny Lane: fail"))
    reqs = ask(interp, (lane,), cands, world, reasoner_id="r0")
    sup = [parse_geo(r.question) for r in reqs if r.object_id == "osm:way/13"
           and "largest_of" in r.question]
    assert sup and sup[0] is not None
    assert sup[0][1] == ("osm:way/12",), sup  # not osm:way/11, which misses the stated fact


# --- "across X from Y": the named street X must lie between them --------------------------------
@pytest.fixture(scope="module")
def crossing() -> StructuredWorldState:
    """The Grand Hotel between Elm Street (south) and Oak Street (north): one house across Elm
    Street from it, one across Oak Street; both the same distance away."""
    objs = [
        _o("osm:way/1", "road", LineString([(-100, 0), (100, 0)]), "residential",
           name="Elm Street"),
        _o("osm:way/2", "road", LineString([(-100, 40), (100, 40)]), "residential",
           name="Oak Street"),
        _o("osm:way/10", "building", box(-10, 8, 10, 32), "hotel", name="Grand Hotel"),
        _o("osm:way/11", "building", box(-10, -30, 10, -8)),  # south, across Elm Street
        _o("osm:way/12", "building", box(-10, 48, 10, 70)),  # north, across Oak Street
    ]
    prior = PriorLayer.from_objects(objs, LocalFrame(48.1, 11.5), source="memory:across",
                                    content_hash="across0001")
    return StructuredWorldState(prior)


@pytest.mark.parametrize(("street", "want", "other"), [
    ("Elm Street", "osm:way/11", "osm:way/12"), ("Oak Street", "osm:way/12", "osm:way/11")])
def test_across_a_named_street_from_a_landmark_crosses_that_street(crossing, street, want,
                                                                    other) -> None:
    it, parse = interpret(f"A house across {street} from the Grand Hotel.")
    for seed in range(3):
        g = ground(it, parse, crossing, seed=seed)
        scores = {c.object_id: c.score for c in g.candidates}
        assert scores[want] - scores.get(other, 0.0) >= 0.1, (seed, g.candidates)
        hotel = next(a for a in g.anchors if a.phrase == "Grand Hotel")
        assert hotel.second is not None and hotel.second.phrase == street
    rec_reqs = ask(it.model_copy(update={"anchors": tuple(g.anchors)}), tuple(g.anchors),
                   tuple(g.candidates), crossing, reasoner_id="r0")
    geo = [parse_geo(r.question) for r in rec_reqs if "across_from" in r.question]
    assert geo and all(len(x[1]) >= 2 for x in geo if x), geo  # the street travels with Y


# --- ordinals: the n-th member of the matching set, counted as stated ---------------------------
@pytest.fixture(scope="module")
def row() -> StructuredWorldState:
    """Elm Street (west-east) meets Oak Street (north-south) at its west end; seven buildings in a
    row on its north side, the fourth the Grand Hotel."""
    objs = [
        _o("osm:way/1", "road", LineString([(0, 0), (300, 0)]), "residential", name="Elm Street"),
        _o("osm:way/2", "road", LineString([(0, -100), (0, 0), (0, 100)]), "residential",
           name="Oak Street"),
        *[_o(f"osm:way/{10 + i}", "building", box(x, 5, x + 25, 25))
          for i, x in enumerate((10, 50, 90))],
        _o("osm:way/13", "building", box(130, 5, 155, 25), "hotel", name="Grand Hotel"),
        *[_o(f"osm:way/{14 + i}", "building", box(x, 5, x + 25, 25))
          for i, x in enumerate((170, 210, 250))],
    ]
    prior = PriorLayer.from_objects(objs, LocalFrame(48.1, 11.5), source="memory:row",
                                    content_hash="row0000001")
    return StructuredWorldState(prior)


@pytest.mark.parametrize(("text", "want"), [
    ("The second building from the corner of Elm Street and Oak Street.", {"osm:way/11"}),
    ("On Elm Street, the 3rd building from the west.", {"osm:way/12"}),
    # left and right are not known from above: the third in each direction along the street
    ("The third house from the Grand Hotel on Elm Street.", {"osm:way/10", "osm:way/16"}),
])
def test_an_ordinal_counts_the_matching_set_from_its_anchor_or_side(row, text, want) -> None:
    it, parse = interpret(text)
    assert it.ordinals, it
    for seed in range(3):
        g = ground(it, parse, row, seed=seed)
        lead = {c.object_id for c in g.candidates[:len(want)]}
        assert lead == want, (seed, g.candidates[:4])
        assert all("number" in c.justification for c in g.candidates[:len(want)])
        top = g.candidates[0].score  # scores are capped at 1.0: the lead shows above that band
        rest = [c.score for c in g.candidates if c.object_id not in want]
        assert top - max(rest) >= 0.05, g.candidates[:4]


# --- named targets and streets in the requests ----------------------------------------------------
@pytest.fixture(scope="module")
def plazas() -> StructuredWorldState:
    """"Mill Street" is two road segments and also the name of a pedestrian area beside its
    first segment; the Elm School stands on the second segment, the Oak School on the first,
    both next to St Anne's church."""
    objs = [
        _o("osm:way/1", "road", LineString([(0, 0), (100, 0)]), "residential",
           name="Mill Street"),
        _o("osm:way/2", "road", LineString([(100, 0), (200, 0)]), "residential",
           name="Mill Street"),
        _o("osm:way/3", "plaza", box(10, -40, 60, -5), "pedestrian", name="Mill Street"),
        _o("osm:way/10", "school", box(150, 5, 180, 30), "school", name="Elm School"),
        _o("osm:way/11", "school", box(20, 5, 50, 30), "school", name="Oak School"),
        _o("osm:way/12", "place_of_worship", box(55, 35, 140, 60), "christian",
           name="St Anne's"),
    ]
    prior = PriorLayer.from_objects(objs, LocalFrame(48.1, 11.5), source="memory:plazas",
                                    content_hash="plazas0001")
    return StructuredWorldState(prior)


def test_the_class_the_words_say_beats_a_footprint_of_the_same_name(plazas) -> None:
    street = Anchor(phrase="Mill Street", relation="along", named=True, cls="road")
    for seed in range(4):
        g = _ground(Interpretation(target="school", target_class="school", anchors=(street,)),
                    plazas, seed)
        assert set(g.anchors[0].object_ids) == {"osm:way/1", "osm:way/2"}, (seed, g.anchors)


def test_along_a_street_is_checked_against_every_segment(plazas) -> None:
    elm = plazas.get("osm:way/10")
    segs = [plazas.get("osm:way/1"), plazas.get("osm:way/2")]
    out, _c, _w = check_relation(elm, segs, "along", None, plazas)
    assert out is Outcome.PASS  # along the second segment, far from the first
    it, parse = interpret("A school on Mill Street.")
    g = ground(it, parse, plazas, seed=0)
    reqs = ask(it.model_copy(update={"anchors": tuple(g.anchors)}), tuple(g.anchors),
               tuple(g.candidates), plazas, reasoner_id="r0")
    along = [parse_geo(r.question) for r in reqs if "[geo:along" in r.question]
    assert along and all(set(x[1]) == {"osm:way/1", "osm:way/2"} for x in along if x), along


def test_no_relation_is_asked_to_the_targets_own_name(plazas) -> None:
    """"The Elm School, near St Anne's": the Oak School must not earn a PASS for being near the
    Elm School (the target's own name stays in the reading as an anchor)."""
    it, parse = interpret("The Elm School, near St Anne's.")
    assert it.target_name == "Elm School"
    g = ground(it, parse, plazas, seed=0, instruction="The Elm School, near St Anne's.")
    reqs = ask(it.model_copy(update={"anchors": tuple(g.anchors)}), tuple(g.anchors),
               tuple(g.candidates), plazas, reasoner_id="r0")
    geo = [parse_geo(r.question) for r in reqs if r.kind == "geometric"]
    assert geo and all("osm:way/10" not in x[1] for x in geo if x), geo


# --- the more exact name form wins ---------------------------------------------------------------
@pytest.fixture(scope="module")
def named() -> StructuredWorldState:
    """A point named "The Old Archive" (with its article) and a building whose English name is
    "Old Archive"; a hotel building mapped as "Linden Palace" and a hotel point "Hotel Linden
    Palace Inn" elsewhere."""
    objs = [
        _o("osm:node/1", "amenity", box(0, 0, 1, 1), "public_building", name="The Old Archive"),
        _o("osm:way/2", "building", box(300, 0, 340, 40), **{"name": "Vanha Arkisto",
                                                             "name:en": "Old Archive"}),
        _o("osm:way/3", "building", box(0, 300, 40, 340), name="Linden Palace"),
        _o("osm:node/4", "poi", box(500, 500, 501, 501), "hotel", name="Hotel Linden Palace Inn"),
    ]
    prior = PriorLayer.from_objects(objs, LocalFrame(48.1, 11.5), source="memory:named",
                                    content_hash="named00001")
    return StructuredWorldState(prior)


@pytest.mark.parametrize(("phrase", "want"), [
    ("The Old Archive", "osm:node/1"),  # as written, article included
    ("the old archive", "osm:node/1"),
    ("Old Archive", "osm:way/2"),
    ("Linden Palace hotel", "osm:way/3"),  # the building's name without the class noun
])
def test_the_more_exact_name_form_wins(named, phrase: str, want: str) -> None:
    a = Anchor(phrase=phrase, relation="near", named=True)
    for seed in range(3):
        g = _ground(Interpretation(target="building", target_class="building", anchors=(a,)),
                    named, seed)
        assert g.anchors[0].object_ids[:1] == (want,), (seed, g.anchors)


def test_a_use_subtype_gets_no_visual_question(plazas) -> None:
    """"an apartment building": building=apartments is a map fact; from above it looks like any
    building, so asking the Examiner "is it an apartments?" only adds noise to the Judge."""
    it, _ = interpret("An apartment building on Mill Street.")
    assert it.target_subtype == "apartments"
    cands = (Candidate(object_id="osm:way/10", score=0.9, justification="along Mill Street"),)
    reqs = ask(it, (), cands, plazas, reasoner_id="r0")
    assert not [r for r in reqs if r.kind == "visual" and "apartments" in r.question], reqs


def test_a_point_tagged_building_is_no_building_to_find() -> None:
    """An entrance node tagged building=entrance beside a house is neither a candidate house
    nor "the smallest building" (a point has no mapped size)."""
    objs = [
        _o("osm:way/1", "building", box(0, 0, 20, 20), name="Linden Palace"),
        _o("osm:way/2", "building", box(25, 0, 40, 12)),
        _o("osm:way/3", "building", box(45, 0, 70, 25)),
        _o("osm:node/4", "building", box(41, 5, 41.1, 5.1).centroid, "entrance"),
    ]
    sws = StructuredWorldState(PriorLayer.from_objects(
        objs, LocalFrame(48.1, 11.5), source="memory:entrance", content_hash="entrance01"))
    out = superlative_rank([sws.get(o.id) for o in objs], "smallest")
    assert [o.id for o in out] == ["osm:way/2", "osm:way/1", "osm:way/3"]
    it, parse = interpret("The smallest building near Linden Palace.")
    for seed in range(3):
        g = ground(it, parse, sws, seed=seed)
        ids = [c.object_id for c in g.candidates]
        assert "osm:node/4" not in ids and ids[0] == "osm:way/2", (seed, g.candidates)


def test_a_subtype_the_map_leaves_open_does_not_hand_the_superlative_to_a_misfit() -> None:
    """"The smallest of the houses on Elm Street near the bank": the houses are building=yes
    (the map leaves "house" open). The small shed off the street must not win the superlative
    over the houses that are on the street and near the bank."""
    objs = [
        _o("osm:way/1", "road", LineString([(0, 0), (300, 0)]), "residential", name="Elm Street"),
        _o("osm:node/2", "amenity", box(100, 30, 101, 31), "bank", name="First Bank"),
        _o("osm:way/10", "building", box(60, 5, 90, 25)),  # on the street, near the bank: 600 m²
        _o("osm:way/11", "building", box(110, 5, 130, 25)),  # on the street, near: 400 m²
        _o("osm:way/12", "building", box(95, 60, 101, 66)),  # 36 m², near the bank, off street
        _o("osm:way/13", "building", box(150, 5, 185, 25), "house"),  # a tagged house, 700 m²
    ]
    sws = StructuredWorldState(PriorLayer.from_objects(
        objs, LocalFrame(48.1, 11.5), source="memory:open", content_hash="opensub001"))
    it, parse = interpret("There is a row of houses on Elm Street close to the First Bank. "
                          "The one we want is the smallest of them.")
    assert it.target_subtype == "house" and it.superlative is not None
    for seed in range(3):
        g = ground(it, parse, sws, seed=seed)
        assert g.candidates[0].object_id == "osm:way/11", (seed, g.candidates[:3])


@pytest.mark.parametrize(("text", "street"), [
    ("The building along the Alameda das Flores, by the old barracks.", "Alameda das Flores"),
    ("A house on Estrada da Circunvalação near the school.", "Estrada da Circunvalação"),
    ("The shop on Carrer de Mallorca.", "Carrer de Mallorca"),
])
def test_street_words_of_more_languages_make_a_street(text: str, street: str) -> None:
    """Iberian / Romance street words (Alameda, Estrada, Carrer, ...) lead a street's name like
    Rua and Avenida: "along" / "on" it reads as along (15 m), not near (60 m)."""
    it, _ = interpret(text)
    rels = {a.phrase: a.relation for a in it.anchors}
    assert rels.get(street) == "along", rels


def test_by_a_place_is_near_it_not_touching_it() -> None:
    """"the building by the old barracks": beside, within sight (near, 60 m), not sharing a wall
    (next_to, 3 m), which dropped every building a street's width away."""
    it, _ = interpret("The building along Elm Street, by the Grand Hotel.")
    rels = {a.phrase: a.relation for a in it.anchors}
    assert rels == {"Elm Street": "along", "Grand Hotel": "near"}, rels
