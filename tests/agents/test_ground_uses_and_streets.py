"""Failure classes of grounding on a third city (issue 11, the monaco missions), one rule per test,
on invented sentences and an invented map: a function noun before a building noun is the
building's use ("the school building"), a class word reaches the buildings whose tags say they
house that kind (a museum mapped on its building), a long street is checked along the part of it
by the other places named, a compass relation prefers objects near its anchor, a candidate
trailing a full match on the facts is not flown to, "between" two streets holds along the
whole of both, and a storey count said of grounds is read through the buildings on them."""

from __future__ import annotations

from types import MappingProxyType

import pytest
from shapely.geometry import LineString, Point, box

from tests.agents.invented_maps import building
from worlds_flow.agents.geometry import check_relation
from worlds_flow.agents.grounding.facts import FULL_MATCH_NOTE
from worlds_flow.agents.grounding.kinds import subtype_fact
from worlds_flow.agents.heuristic_ask import ask
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.geo import LocalFrame
from worlds_flow.records import Candidate, Interpretation, Outcome
from worlds_flow.sws.model import WorldObject
from worlds_flow.sws.prior import PriorLayer
from worlds_flow.sws.state import StructuredWorldState


def _o(oid: str, cls: str, geom, subtype: str | None = None, **names: str) -> WorldObject:
    return WorldObject(id=oid, cls=cls, subtype=subtype, footprint=geom,
                       names=MappingProxyType(dict(names)), tags=MappingProxyType({}))


@pytest.fixture(scope="module")
def harbour() -> StructuredWorldState:
    """"Dock Street" with the "Harbour Museum" (building=yes + tourism=museum) beside the "Rose
    Garden", a plaque point near it, and along the street a school building (building=yes +
    amenity=school) among three untagged ones, all near the museum. "Quay Road", mapped as 20
    ways, with untagged buildings along it and, at its far east end, a hotel (building=hotel +
    tourism=hotel) just west of "Seaview Tower". "The Lighthouse" with one building close to
    it, 30 degrees south of west, and one due west further off."""
    dock = LineString([(0, 0), (300, 0)])
    objs = [
        _o("osm:way/1", "road", dock, "residential", name="Dock Street"),
        building("osm:way/2", box(100, 5, 150, 40), tags={"tourism": "museum"},
                 name="Harbour Museum"),
        _o("osm:way/3", "park", box(155, 5, 200, 40), "garden", name="Rose Garden"),
        _o("osm:node/4", "poi", Point(120, 60).buffer(0.5), "memorial", name="Old Pier"),
        building("osm:way/10", box(100, -40, 125, -5), tags={"amenity": "school"},
                 name="Seafarers' Academy"),
        building("osm:way/11", box(130, -40, 150, -5)),
        building("osm:way/12", box(70, -40, 95, -5)),
        building("osm:way/13", box(155, -40, 175, -5)),
        # Quay Road: 20 ways of 100 m, y = 1000
        *[_o(f"osm:way/{100 + k}", "road", LineString([(100 * k, 1000), (100 * k + 100, 1000)]),
             "primary", name="Quay Road") for k in range(20)],
        *[building(f"osm:way/{200 + k}", box(100 * k + 10, 1005, 100 * k + 30, 1025))
          for k in range(1, 18)],
        building("osm:way/300", box(1900, 1020, 1930, 1050), "commercial", name="Seaview Tower"),
        building("osm:way/301", box(1840, 1005, 1870, 1030), "hotel",
                 tags={"tourism": "hotel"}),
        # The Lighthouse, far from the rest
        building("osm:way/400", box(5000, 5000, 5020, 5020), "yes", name="The Lighthouse"),
        building("osm:way/401", box(4960, 4977, 4980, 4997)),  # 20 m off, 30 deg south of west
        building("osm:way/402", box(4870, 5000, 4890, 5020)),  # 110 m off, due west
    ]
    prior = PriorLayer.from_objects(objs, LocalFrame(43.7, 7.4), source="memory:harbour",
                                    content_hash="harbour0001")
    return StructuredWorldState(prior)


def _first(text: str, sws: StructuredWorldState, seed: int) -> tuple[str, object]:
    interp, parse = interpret(text)
    g = ground(interp, parse, sws, seed=seed, instruction=text)
    assert g.candidates, g.unresolved
    return g.candidates[0].object_id, g


# --- a function noun before a building noun is the building's use ------------------------------
@pytest.mark.parametrize(("text", "sub"), [
    ("The school building on Dock Street.", "school"),
    ("the library building next to the pub", "library"),
    ("The hotel tower on West Street.", "hotel"),
    ("The church building by the square.", "place_of_worship"),
])
def test_a_function_noun_before_a_building_noun_is_its_use(text: str, sub: str) -> None:
    it, _ = interpret(text)
    assert it.target_class == "building" and it.target_subtype == sub


@pytest.mark.parametrize("seed", range(4))
def test_the_school_building_is_the_one_the_map_says_is_a_school(harbour, seed: int) -> None:
    first, _g = _first("The school building on Dock Street, near the Harbour Museum.",
                       harbour, seed)
    assert first == "osm:way/10"


def test_what_a_building_houses_is_not_asked_of_the_eye(harbour) -> None:
    """Nothing seen from above shows a school: the map's tags settle it, no visual question
    crowds out the relation checks (a look-alike would be credited by a guess)."""
    it = Interpretation(target="school building", target_class="building",
                        target_subtype="school")
    reqs = ask(it, (), (Candidate(object_id="osm:way/11", score=0.7, justification="x"),),
               harbour, reasoner_id="r0")
    assert not [r for r in reqs if "a school?" in r.question]


# --- a class word reaches the buildings that house its kind ------------------------------------
@pytest.mark.parametrize("seed", range(4))
def test_a_named_museum_mapped_on_its_building_is_the_target(harbour, seed: int) -> None:
    first, g = _first("The Harbour Museum, the museum on Dock Street, next to the Rose Garden.",
                      harbour, seed)
    assert first == "osm:way/2"
    assert g.target_class == "building"


def test_an_unnamed_museum_is_found_on_its_building(harbour) -> None:
    first, _g = _first("The museum on Dock Street.", harbour, 0)
    assert first == "osm:way/2"


# --- a long street is checked along the part of it by the other places named -------------------
@pytest.mark.parametrize("seed", range(4))
def test_a_long_street_is_checked_where_the_other_place_is(harbour, seed: int) -> None:
    first, g = _first("The hotel on Quay Road just west of Seaview Tower.", harbour, seed)
    assert first == "osm:way/301"
    assert "along Quay Road: pass" in g.candidates[0].justification


# --- a compass relation prefers objects near its anchor ----------------------------------------
@pytest.mark.parametrize("seed", range(4))
def test_west_of_prefers_the_near_building_to_a_far_one_due_west(harbour, seed: int) -> None:
    first, _g = _first("The building just west of The Lighthouse.", harbour, seed)
    assert first == "osm:way/401"


def test_west_of_a_large_anchor_reaches_as_far_as_half_its_length() -> None:
    """Beside a 180 m station, 80 m off is still beside it: the fade starts at half the anchor's
    longer side when that exceeds the near radius (the demo's lot west of the railway station
    lost a fifth of its score and cost a second stop); a small anchor fades from 60 m as before."""
    from worlds_flow.agents.grounding.relation_facts import direction_reach

    station = building("osm:way/900", box(0, 0, 120, 180))
    kiosk = building("osm:way/901", box(0, 0, 10, 10))
    assert direction_reach(80.0, station) == 1.0
    assert direction_reach(80.0, kiosk) < 0.75
    assert direction_reach(150.0, station) < direction_reach(80.0, station)


def test_a_use_of_the_class_the_map_gives_is_confirmed() -> None:
    """"The university building": the reading's use is the noun's class (school); a building
    tagged amenity=university is of that class, so the map confirms the use."""
    it, _ = interpret("The university building on Dock Street.")
    uni = building("osm:way/9", box(0, 0, 10, 10), tags={"amenity": "university"})
    assert it.target_subtype == "school" and uni.is_a("school")
    assert subtype_fact(uni, it.target_subtype) == 1.0


# --- behind a full match, a candidate that misses a fact by more than the bonus is not flown to --
def test_a_candidate_trailing_a_full_match_on_the_facts_is_not_asked(harbour) -> None:
    it = Interpretation(target="building", target_class="building")
    full = f"along Dock Street: pass; satisfies all 2 {FULL_MATCH_NOTE}"
    lead = Candidate(object_id="osm:way/11", score=0.9, justification=full)
    trailing = Candidate(object_id="osm:way/12", score=0.6, justification="along: fail")
    also_full = Candidate(object_id="osm:way/13", score=0.6, justification=full)
    reqs = ask(it, (), (lead, trailing, also_full), harbour, reasoner_id="r0")
    asked = {r.object_id for r in reqs}
    assert asked == {"osm:way/11", "osm:way/13"}


# --- "between A Street and B Street" holds along the whole of both streets ----------------------
@pytest.fixture(scope="module")
def lanes() -> StructuredWorldState:
    """"North Lane" (y = 100) and "South Lane" (y = 0), each mapped as six ways of 100 m; a
    building between them at their east end and one north of North Lane there."""
    objs = [
        *[_o(f"osm:way/{10 + k}", "road", LineString([(100 * k, 100), (100 * k + 100, 100)]),
             "residential", name="North Lane") for k in range(1, 7)],
        *[_o(f"osm:way/{20 + k}", "road", LineString([(100 * k, 0), (100 * k + 100, 0)]),
             "residential", name="South Lane") for k in range(1, 7)],
        building("osm:way/30", box(660, 40, 690, 60)),
        building("osm:way/31", box(660, 130, 690, 150)),
    ]
    prior = PriorLayer.from_objects(objs, LocalFrame(43.7, 7.4), source="memory:lanes",
                                    content_hash="lanes00001")
    return StructuredWorldState(prior)


def test_between_two_streets_is_checked_at_their_nearest_parts(lanes) -> None:
    west_n, west_s = lanes.get("osm:way/11"), lanes.get("osm:way/21")  # far west ways
    inside, outside = lanes.get("osm:way/30"), lanes.get("osm:way/31")
    assert check_relation(inside, [west_n, west_s], "between", None, lanes)[0] is Outcome.PASS
    assert check_relation(outside, [west_n, west_s], "between", None, lanes)[0] is Outcome.FAIL


def test_a_street_of_between_is_found_once_per_world_state(lanes, monkeypatch) -> None:
    """Ranking many candidates against "between A and B" looks each street up once per state
    (a state is never changed in place), not once per candidate and end."""
    from worlds_flow.agents import geometry

    calls: list[str] = []
    real = geometry.find
    monkeypatch.setattr(geometry, "find", lambda sws, **kw: calls.append(kw["name"]) or real(
        sws, **kw))
    state = StructuredWorldState(lanes.prior)
    ends = [state.get("osm:way/11"), state.get("osm:way/21")]
    for oid in ("osm:way/30", "osm:way/31", "osm:way/30"):
        check_relation(state.get(oid), ends, "between", None, state)
    assert sorted(calls) == ["North Lane", "South Lane"]
    check_relation(state.get("osm:way/30"), ends, "between", None, StructuredWorldState(
        lanes.prior))
    assert len(calls) == 4  # a new state looks again


def test_the_nearest_of_a_class_are_ranked_by_footprint_gap_then_id() -> None:
    """`pools.nearest` re-ranks Find's hits (by centroid distance) by the gap to the anchor's
    footprint, equal gaps by id; a building mapped as a point is no footprint to rank."""
    from worlds_flow.agents.grounding.pools import nearest

    road = _o("osm:way/1", "road", LineString([(0, 0), (200, 0)]), "residential", name="Long Rd")
    objs = [road,
            building("osm:way/5", box(180, 10, 190, 20)),  # gap 10, centroid 90 m off
            building("osm:way/4", box(95, 30, 105, 40)),  # gap 30, centroid 35 m off
            building("osm:way/3", box(0, -20, 10, -10)),  # gap 10, the smaller id
            building("osm:node/6", Point(100, 5))]  # a point: not ranked
    sws = StructuredWorldState(PriorLayer.from_objects(objs, LocalFrame(43.7, 7.4),
                                                       source="memory:long", content_hash="long1"))
    ranked = [o.id for o in nearest(sws, "building", road, 100.0, 3)]
    assert ranked == ["osm:way/3", "osm:way/5", "osm:way/4"]
    assert [o.id for o in nearest(sws, "building", road, 100.0, 1)] == ["osm:way/3"]
    assert nearest(sws, "park", road, 100.0, 3) == []


@pytest.mark.parametrize("seed", range(4))
def test_the_building_between_two_streets_is_found_far_from_their_lead_ways(lanes,
                                                                           seed: int) -> None:
    first, _g = _first("The building between North Lane and South Lane.", lanes, seed)
    assert first == "osm:way/30"


# --- a storey count said of grounds is read through the buildings standing on them -------------
@pytest.fixture(scope="module")
def campus() -> StructuredWorldState:
    """"Elm Road" with two school grounds (amenity=school areas, no building themselves): one
    holds a 5-storey building, the other a 2-storey one; an open-air market area with no building,
    and a 2-storey market hall (building + amenity=marketplace) on a market area of its own."""
    objs = [
        _o("osm:way/1", "road", LineString([(0, 0), (400, 0)]), "residential", name="Elm Road"),
        _o("osm:way/2", "school", box(10, 5, 110, 80), "school"),
        building("osm:way/3", box(30, 20, 60, 50), levels=5),
        _o("osm:way/4", "school", box(130, 5, 230, 80), "school"),
        building("osm:way/5", box(150, 20, 180, 50), levels=2),
        _o("osm:way/6", "amenity", box(300, 5, 360, 60), "marketplace"),
        building("osm:way/7", box(250, 10, 290, 55), levels=2, tags={"amenity": "marketplace"}),
        _o("osm:way/8", "amenity", box(245, 5, 295, 65), "marketplace"),  # the hall's area
    ]
    prior = PriorLayer.from_objects(objs, LocalFrame(43.7, 7.4), source="memory:campus",
                                    content_hash="campus0001")
    return StructuredWorldState(prior)


@pytest.mark.parametrize("seed", range(4))
def test_the_storeys_of_a_school_are_those_of_the_building_on_its_grounds(campus,
                                                                         seed: int) -> None:
    first, g = _first("The five-storey school on Elm Road.", campus, seed)
    assert first == "osm:way/2"
    assert g.candidates[0].score - g.candidates[1].score > 0.08  # clear of the 2-storey one


@pytest.mark.parametrize("seed", range(4))
def test_a_market_area_does_not_take_the_storeys_of_the_market_hall_on_it(campus,
                                                                          seed: int) -> None:
    """The 2-storey hall is a market itself, a candidate of its own: the area around it gets no
    credit from the hall's count, and the open-air market with no building fails the count."""
    first, g = _first("The two-storey market on Elm Road.", campus, seed)
    assert first == "osm:way/7"
    why = {c.object_id: c.justification for c in g.candidates}
    assert "stands on it" not in why.get("osm:way/8", "")
    assert "no building stands on it" in why["osm:way/6"]
