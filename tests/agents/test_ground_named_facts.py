"""Failure classes of grounding on real maps (issue 11, fourth round), one rule per test, on
invented sentences and an invented map: a stated storey count is asked as a check (its verdict
reaches the Judge, not only the prior ranking), the target's own name is resolved to an object of
the class sought, and an object whose tags state the kind sought is of that kind whatever class the
SWS filed it under (a theatre building), and a building that houses another use is no open match
for a subtype."""

from __future__ import annotations

from types import MappingProxyType

import pytest
from shapely.geometry import LineString, box

from worlds_flow.agents.geometric_requests import geo_tag, parse_geo
from worlds_flow.agents.geometry import check_relation, geometric_verdicts
from worlds_flow.agents.heuristic_ask import ask
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.geo import LocalFrame
from worlds_flow.records import Outcome, Request
from worlds_flow.sws.classify import classify_area
from worlds_flow.sws.model import WorldObject
from worlds_flow.sws.prior import PriorLayer
from worlds_flow.sws.state import StructuredWorldState


def _o(oid: str, cls: str, geom, subtype: str | None = None, *, tags: dict | None = None,
       **names: str) -> WorldObject:
    t = dict(tags or {})
    also: tuple[str, ...] = ()
    if cls == "building":  # classed by the loader's rule (secondary classes included)
        t.setdefault("building", subtype or "yes")
        classified = classify_area(t)
        assert classified is not None
        cls, subtype, also = classified
    return WorldObject(id=oid, cls=cls, subtype=subtype, footprint=geom, also=also,
                       names=MappingProxyType(dict(names)), tags=MappingProxyType(t))


@pytest.fixture(scope="module")
def town() -> StructuredWorldState:
    """"Mill Road" with two commercial blocks south of "The Grange Hotel" (a 9-storey one and a
    3-storey one that lies more exactly south of the hotel); "Ashby Wharf" with a theatre
    building (building=yes + amenity=theatre) named "The Lantern", a pub and a cafe beside it;
    "Orchard Gardens" both as a garden and as a grass patch inside it, and a second garden."""
    objs = [
        _o("osm:way/1", "road", LineString([(0, 0), (200, 0)]), "tertiary", name="Mill Road"),
        _o("osm:way/2", "building", box(60, 40, 90, 60), "hotel", name="The Grange Hotel"),
        _o("osm:way/10", "building", box(20, 3, 50, 20), "commercial",
           tags={"building:levels": "9"}),
        _o("osm:way/11", "building", box(65, 3, 85, 20), "commercial",
           tags={"building:levels": "3"}),
        _o("osm:way/20", "road", LineString([(0, 500), (200, 500)]), "primary",
           name="Ashby Wharf"),
        _o("osm:way/21", "building", box(60, 505, 110, 540), "yes", name="The Lantern",
           tags={"amenity": "theatre", "building:levels": "5"}),
        _o("osm:node/22", "amenity", box(40, 505, 41, 506), "pub", name="The Anchor"),
        _o("osm:node/23", "amenity", box(120, 505, 121, 506), "cafe", name="Wharf Cafe"),
        _o("osm:way/30", "road", LineString([(0, 1000), (300, 1000)]), "tertiary",
           name="Bell Street"),
        _o("osm:way/31", "park", box(100, 1005, 160, 1040), "garden", name="Orchard Gardens"),
        _o("osm:way/32", "grass", box(140, 1010, 155, 1030), "grass", name="Orchard Gardens"),
        _o("osm:way/33", "park", box(170, 1005, 230, 1040), "garden", name="Bell Gardens"),
        _o("osm:way/34", "place_of_worship", box(0, 1005, 40, 1040), "christian",
           name="St Olave's Church"),
    ]
    prior = PriorLayer.from_objects(objs, LocalFrame(51.5, -0.1), source="memory:named",
                                    content_hash="named00001")
    return StructuredWorldState(prior)


# --- a stated storey count is a check the Judge sees --------------------------------------------
def test_the_storey_check_reads_the_mapped_count(town) -> None:
    nine, three = town.get("osm:way/10"), town.get("osm:way/11")
    assert check_relation(nine, [], "levels", 9)[0] is Outcome.PASS
    assert check_relation(three, [], "levels", 9)[0] is Outcome.FAIL
    assert check_relation(town.get("osm:way/2"), [], "levels", 9)[0] is Outcome.UNKNOWN
    tag = geo_tag("levels", (), 9)
    assert parse_geo(f"Does it have 9 storeys? {tag}") == ("levels", (), 9.0)
    v = geometric_verdicts(Request(request_id="r0:q1", reasoner_id="r0", object_id="osm:way/11",
                                   question=f"Nine storeys? {tag}", kind="geometric"), town)
    assert v is not None and v.outcome is Outcome.FAIL


@pytest.mark.parametrize("text", [
    "The nine-storey commercial building on Mill Road, south of The Grange Hotel.",
    "The 9-storey office block on Mill Road, south of The Grange Hotel.",
])
def test_a_stated_storey_count_is_asked_of_every_candidate(town, text: str) -> None:
    """Both blocks pass "on Mill Road" and "south of the hotel" (the 3-storey one more exactly):
    without a storey question, the relations' verdicts alone rank the look-alike first."""
    interp, parse = interpret(text)
    assert interp.attributes.get("levels") == "9"
    g = ground(interp, parse, town, seed=0, instruction=text)
    reqs = ask(interp.model_copy(update={"anchors": tuple(g.anchors)}), tuple(g.anchors),
               tuple(g.candidates), town, reasoner_id="r0")
    asked = {r.object_id for r in reqs if (parse_geo(r.question) or ("",))[0] == "levels"}
    assert {"osm:way/10", "osm:way/11"} <= asked, [r.question for r in reqs]
    verdicts = {r.object_id: geometric_verdicts(r, town) for r in reqs
                if (parse_geo(r.question) or ("",))[0] == "levels"}
    assert verdicts["osm:way/10"].outcome is Outcome.PASS
    assert verdicts["osm:way/11"].outcome is Outcome.FAIL


# --- the target's own name is the target, of the class sought -----------------------------------
@pytest.mark.parametrize("seed", range(4))
def test_the_own_name_resolves_to_the_object_of_the_class_sought(town, seed: int) -> None:
    """Two objects carry the name: the garden and a grass patch inside it. The description's
    noun says which is sought; the patch is no anchor to check the candidates against."""
    text = "Orchard Gardens, the garden east of St Olave's Church beside Bell Street."
    interp, parse = interpret(text)
    g = ground(interp, parse, town, seed=seed, instruction=text)
    assert g.candidates[0].object_id == "osm:way/31", g.candidates
    own = next(a for a in g.anchors if a.phrase == "Orchard Gardens")
    assert own.object_ids == ("osm:way/31",)
    assert "near Orchard Gardens" not in g.candidates[0].justification


def test_a_building_that_houses_the_kind_sought_is_of_that_kind(town) -> None:
    """"a theatre" reads as amenity=theatre; the map draws the theatre as a building (building=yes
    + amenity=theatre): its own name and its footprint make it the target, not a pub node."""
    text = "The Lantern, a five-storey theatre on Ashby Wharf."
    interp, parse = interpret(text)
    assert (interp.target_class, interp.target_subtype) == ("amenity", "theatre")
    g = ground(interp, parse, town, seed=0, instruction=text)
    assert g.candidates[0].object_id == "osm:way/21", g.candidates
    text = "The theatre on Ashby Wharf."
    interp, parse = interpret(text)
    g = ground(interp, parse, town, seed=0, instruction=text)
    assert g.candidates[0].object_id == "osm:way/21", g.candidates


def test_a_building_housing_another_use_is_no_open_match_for_a_subtype(town) -> None:
    """building=yes leaves "the market" open; building=yes + amenity=theatre does not."""
    from worlds_flow.agents.grounding.kinds import SUBTYPE_OPEN, subtype_fact

    assert subtype_fact(town.get("osm:way/10"), "marketplace") < SUBTYPE_OPEN  # commercial
    assert subtype_fact(town.get("osm:way/21"), "marketplace") < SUBTYPE_OPEN  # a theatre
    assert subtype_fact(town.get("osm:way/21"), "theatre") == 1.0
    plain = _o("osm:way/99", "building", box(0, 0, 5, 5))
    assert subtype_fact(plain, "marketplace") == SUBTYPE_OPEN

