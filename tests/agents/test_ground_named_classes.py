"""Failure classes of grounding on the vancouver missions v2 (issue 11), one rule per test, on
invented sentences and an invented map: a class read only from the head word of the target's
own name gives way to the class of the object the map gives that exact name (a square named a
park); a bare name at a corner of two streets is the street ("the corner of Larch and Mill
Street"), not a building called just that; a class word written as a name inside a sentence ("the
Parkade") is the object the map so names; look-alikes of a named full match are not flown to;
the corner of A and B is checked at the part of A that meets B; a bare name after "at" is the
street it begins when the other places named lie by that street, not by the object so named."""

from __future__ import annotations

from types import MappingProxyType

import pytest
from shapely.geometry import LineString, box

from tests.agents.invented_maps import building, tagged, world
from worlds_flow.agents.grounding.facts import FULL_MATCH_NOTE, OWN_NAME_NOTE
from worlds_flow.agents.heuristic_ask import ask
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.geo import LocalFrame
from worlds_flow.records import Candidate, Interpretation
from worlds_flow.sws.classify import classify_area, classify_line
from worlds_flow.sws.model import WorldObject
from worlds_flow.sws.prior import PriorLayer
from worlds_flow.sws.state import StructuredWorldState


def _o(oid: str, cls: str, geom, subtype: str | None = None, **names: str) -> WorldObject:
    return WorldObject(id=oid, cls=cls, subtype=subtype, footprint=geom,
                       names=MappingProxyType(dict(names)), tags=MappingProxyType({}))


@pytest.fixture(scope="module")
def town() -> StructuredWorldState:
    """"Mill Street" with "Crow Park", a paved pedestrian square (a plaza), at its west end, two
    unnamed parks along it and a building "Otter Pool" (an office block, no pool)."""
    objs = [
        _o("osm:way/1", "road", LineString([(0, 0), (400, 0)]), "residential",
           name="Mill Street"),
        _o("osm:way/2", "plaza", box(10, 5, 40, 30), "pedestrian", name="Crow Park"),
        _o("osm:way/3", "park", box(60, 5, 120, 60), "park"),
        _o("osm:way/4", "park", box(200, -70, 260, -5), "park"),
        building("osm:way/5", box(300, 5, 330, 40), "office", name="Otter Pool"),
        _o("osm:way/6", "swimming_pool", box(340, -40, 360, -20), None),
        # Larch Street crosses Mill Street at x = 200; a building named just "Larch" far off
        _o("osm:way/20", "road", LineString([(200, -300), (200, 300)]), "residential",
           name="Larch Street"),
        building("osm:way/21", box(2000, 2000, 2030, 2030), name="Larch"),
        _o("osm:node/22", "shop", box(205, 5, 215, 15), "bakery"),
        _o("osm:node/23", "shop", box(2040, 2000, 2050, 2010), "bakery"),
        # "Parkade", a car park so named, and an unnamed one nearer the office block
        _o("osm:way/30", "parking", box(100, -200, 140, -160), "multi-storey", name="Parkade"),
        _o("osm:way/31", "parking", box(300, -60, 330, -45), "multi-storey"),
        building("osm:way/32", box(100, -150, 130, -120), "office"),
        building("osm:way/33", box(300, -100, 330, -70), "office"),
    ]
    prior = PriorLayer.from_objects(objs, LocalFrame(49.28, -123.1), source="memory:town",
                                    content_hash="town00000001")
    return StructuredWorldState(prior)


@pytest.mark.parametrize("seed", range(3))
@pytest.mark.parametrize(("text", "target"), [
    ("Can you find Crow Park? It is on Mill Street.", "osm:way/2"),
    ("Fly to Crow Park on Mill Street.", "osm:way/2"),
    ("Head for Otter Pool on Mill Street.", "osm:way/5"),
])
def test_a_square_named_a_park_is_the_target(town, text: str, target: str, seed: int) -> None:
    interp, parse = interpret(text)
    g = ground(interp, parse, town, seed=seed, instruction=text)
    assert g.candidates and g.candidates[0].object_id == target
    assert g.target_class == town.get(target).cls


def test_a_name_is_no_class_only_when_the_map_has_that_exact_name(town) -> None:
    """A near spelling is no evidence against the class read: "Crow Parks" is not the square."""
    text = "Fly to Crow Parks on Mill Street."
    interp, parse = interpret(text)
    g = ground(interp, parse, town, seed=0, instruction=text)
    assert g.target_class != "plaza"
    assert all(c.object_id != "osm:way/2" for c in g.candidates[:1])


@pytest.mark.parametrize("seed", range(3))
def test_a_bare_name_at_a_corner_of_two_streets_is_the_street(town, seed: int) -> None:
    text = "The bakery at the corner of Larch and Mill Street."
    interp, parse = interpret(text)
    g = ground(interp, parse, town, seed=seed, instruction=text)
    assert g.anchor_objects["Larch"][0].id == "osm:way/20"
    assert g.candidates[0].object_id == "osm:node/22"


@pytest.mark.parametrize("seed", range(3))
def test_a_class_word_written_as_a_name_is_the_object_so_named(town, seed: int) -> None:
    text = "The office building close to the Parkade, south of Mill Street."
    interp, parse = interpret(text)
    g = ground(interp, parse, town, seed=seed, instruction=text)
    assert [o.id for o in g.anchor_objects["Parkade"]] == ["osm:way/30"]
    assert g.candidates[0].object_id == "osm:way/32"


def test_look_alikes_of_a_named_full_match_are_not_flown_to(town) -> None:
    """The one object the description names leads and satisfies every stated fact: unnamed
    look-alikes that satisfy them too get no question (a stop cannot tell a name); with two
    objects of that name, both are asked."""
    it = Interpretation(target="office building", target_class="building")
    full = f"along Mill Street: pass; satisfies all 1 {FULL_MATCH_NOTE}"
    lead = Candidate(object_id="osm:way/5", score=1.0,
                     justification=f"{full}; {OWN_NAME_NOTE} ('Otter Pool')")
    alike = Candidate(object_id="osm:way/33", score=0.9, justification=full)
    asked = {r.object_id for r in ask(it, (), (lead, alike), town, reasoner_id="r0")}
    assert asked == {"osm:way/5"}
    twin = Candidate(object_id="osm:way/32", score=1.0,
                     justification=f"{full}; {OWN_NAME_NOTE} ('Otter Pool')")
    asked = {r.object_id for r in ask(it, (), (lead, twin, alike), town, reasoner_id="r0")}
    assert asked == {"osm:way/5", "osm:way/32", "osm:way/33"}


@pytest.fixture(scope="module")
def grid() -> StructuredWorldState:
    """"Ash Street" mapped as four ways along y = 0, of which only the one from x = 600 to 800
    meets "Pine Street" (x = 700); a cafe at that corner and one by the first way."""
    objs = [
        *[_o(f"osm:way/{40 + k}", "road", LineString([(200 * k, 0), (200 * k + 200, 0)]),
             "residential", name="Ash Street") for k in range(4)],
        _o("osm:way/50", "road", LineString([(700, -300), (700, 300)]), "residential",
           name="Pine Street"),
        _o("osm:node/51", "amenity", box(705, 5, 715, 15), "cafe"),
        _o("osm:node/52", "amenity", box(100, 5, 110, 15), "cafe"),
    ]
    prior = PriorLayer.from_objects(objs, LocalFrame(49.28, -123.1), source="memory:grid",
                                    content_hash="grid00000001")
    return StructuredWorldState(prior)


@pytest.mark.parametrize("seed", range(8))
def test_the_corner_of_a_and_b_is_checked_at_the_part_of_a_at_b(grid, seed: int) -> None:
    """Whichever way of A a Reasoner's seed leads with, the corner is where A meets B."""
    text = "The cafe at the corner of Ash Street and Pine Street."
    interp, parse = interpret(text)
    g = ground(interp, parse, grid, seed=seed, instruction=text)
    assert g.anchor_objects["Ash Street"][0].id == "osm:way/43"
    assert g.candidates[0].object_id == "osm:node/51"


def _bare_street_town() -> StructuredWorldState:
    """"Morrow Street" in two ways along y = 0, with "Quill Hall" and an unnamed chapel by it; a
    hospital building named just "Morrow" 170 m north, with "Pell House" and a second chapel
    beside it."""
    church = {"building": "church", "amenity": "place_of_worship", "religion": "christian"}
    objs = [
        tagged("osm:way/1", LineString([(0, 0), (200, 0)]), classify_line,
               highway="residential", name="Morrow Street"),
        tagged("osm:way/2", LineString([(200, 0), (400, 0)]), classify_line,
               highway="residential", name="Morrow Street"),
        tagged("osm:way/3", box(150, 200, 190, 240), classify_area, building="hospital",
               name="Morrow"),
        tagged("osm:way/4", box(240, 10, 270, 40), classify_area, building="yes",
               name="Quill Hall"),
        tagged("osm:way/5", box(280, 10, 300, 30), classify_area, **church),
        tagged("osm:way/6", box(200, 200, 230, 230), classify_area, building="yes",
               name="Pell House"),
        tagged("osm:way/7", box(150, 250, 170, 270), classify_area, **church),
    ]
    return world(objs, "morrow01", origin=(49.28, -123.12))


@pytest.mark.parametrize("seed", range(3))
def test_a_bare_name_after_at_is_the_street_by_the_other_places(seed: int) -> None:
    """"at Morrow" beside Quill Hall, which lies on Morrow Street: the street, named bare as
    people name streets, not the hospital building "Morrow" 170 m off."""
    text = "The chapel next to Quill Hall, at Morrow."
    interp, parse = interpret(text)
    g = ground(interp, parse, _bare_street_town(), seed=seed, instruction=text)
    assert g.anchor_objects["Morrow"][0].cls == "road", g.anchor_objects["Morrow"]
    assert g.candidates[0].object_id == "osm:way/5"


def test_a_bare_name_by_the_other_places_stays_the_object_so_named() -> None:
    """Beside Pell House the building named "Morrow" lies by the other place named: it is meant."""
    text = "The chapel next to Pell House, at Morrow."
    interp, parse = interpret(text)
    g = ground(interp, parse, _bare_street_town(), seed=0, instruction=text)
    assert [o.id for o in g.anchor_objects["Morrow"]] == ["osm:way/3"]
    assert g.candidates[0].object_id == "osm:way/7"


def test_the_targets_own_bare_name_is_no_street() -> None:
    """"Find Morrow pool": "Morrow" names the pool sought, not Morrow Street beside Quill Hall
    (the target's own name is grounded as the target's, `own_name`)."""
    text = "Find Morrow pool. It is next to Quill Hall."
    interp, parse = interpret(text)
    assert parse.target_name == "Morrow"
    g = ground(interp, parse, _bare_street_town(), seed=0, instruction=text)
    assert all(o.cls != "road" for o in g.anchor_objects.get("Morrow", ()))
