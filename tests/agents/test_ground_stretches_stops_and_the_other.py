"""Failure classes of issue 11 found by the blind helsinki-unseen-v2 set (002, 013), one rule per
test, on invented sentences and an invented map: the place of "the other one" is the look-alike's,
a street's pedestrianised stretch drawn as an area is part of the street, and a stop named by
points is every platform of it."""

from __future__ import annotations

from types import MappingProxyType

import pytest
from shapely.geometry import LineString, Point, box

from tests.agents.invented_maps import building
from worlds_flow.agents.grounding.pools import near_any
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.geo import LocalFrame
from worlds_flow.sws.model import WorldObject
from worlds_flow.sws.prior import PriorLayer
from worlds_flow.sws.state import StructuredWorldState


def _o(oid: str, cls: str, geom, subtype: str | None = None, **names: str) -> WorldObject:
    return WorldObject(id=oid, cls=cls, subtype=subtype, footprint=geom,
                       names=MappingProxyType(dict(names)), tags=MappingProxyType({}))


# --- the place of "the other one" is the look-alike's ----------------------------------------
@pytest.mark.parametrize(("text", "place"), [
    ("The smaller of the two pitches, by Elm Market; the other one, in Oak Park, is ten times "
     "its size.", "Elm Market"),
    ("The smaller of the two gardens near Elm Hall, and the other garden is in Oak Park.",
     "Elm Hall"),
])
def test_the_place_of_the_other_one_is_no_anchor(text: str, place: str) -> None:
    """Before: "the other one, in Oak Park" placed the target inside Oak Park, and the big
    pitch there was committed (helsinki-unseen-v2 013): the clause places the look-alike."""
    interp, _ = interpret(text)
    assert [a.phrase for a in interp.anchors] == [place], interp


def test_the_other_one_sought_keeps_its_place() -> None:
    """"The one I mean is the other one, by the fountain": the target itself, its place stays."""
    interp, _ = interpret("There are two cafes on Elm Square; the one I mean is the other one, "
                          "by Oak Fountain.")
    assert "Oak Fountain" in [a.phrase for a in interp.anchors], interp


@pytest.fixture(scope="module")
def town() -> StructuredWorldState:
    """"Mill Street" mapped as two ways at its north end (x = 0, y 300..400) and its pedestrian
    stretch as two areas named after it (y 160..300, 20..150); the one seven-storey building
    beside the southern area, and two four-storey ones by the ways. "Elm Cross": three stop
    points 120 m apart and a district point of that name; a 900 m2 pitch 20 m from the east
    stop, 130 m from the others, and a 3000 m2 pitch 300 m off."""
    objs = [
        _o("osm:way/1", "road", LineString([(0, 300), (0, 350)]), "unclassified",
           name="Mill Street"),
        _o("osm:way/2", "road", LineString([(0, 350), (0, 400)]), "unclassified",
           name="Mill Street"),
        _o("osm:way/3", "plaza", box(-12, 160, 12, 300), "pedestrian", name="Mill Street"),
        _o("osm:way/4", "plaza", box(-12, 20, 12, 150), "pedestrian", name="Mill Street"),
        building("osm:way/10", box(12, 40, 50, 80), levels=7, name="Iron House"),
        building("osm:way/11", box(5, 320, 30, 340), levels=4),
        building("osm:way/12", box(-30, 360, -5, 380), levels=4),
        _o("osm:node/20", "poi", Point(1000, 0), "bus_stop", name="Elm Cross"),
        _o("osm:node/21", "poi", Point(1120, 0), "tram_stop", name="Elm Cross"),
        _o("osm:node/22", "poi", Point(1240, 0), "bus_stop", name="Elm Cross"),
        _o("osm:node/23", "poi", Point(1100, 60), "suburb", name="Elm Cross"),
        _o("osm:way/30", "pitch", box(1250, 20, 1280, 50), "pitch"),
        _o("osm:way/31", "pitch", box(1000, 300, 1060, 350), "pitch"),
    ]
    prior = PriorLayer.from_objects(objs, LocalFrame(60.17, 24.94), source="memory:stretch",
                                    content_hash="stretch00001")
    return StructuredWorldState(prior)


@pytest.mark.parametrize("seed", range(3))
def test_a_street_is_its_pedestrian_stretch_too(town, seed: int) -> None:
    """Before: "Mill Street" was only its two ways; the named seven-storey building on the
    street's pedestrian area (mapped as areas of its name) failed "near Mill Street", 200 m
    from the ways, and a look-alike was committed (helsinki-unseen-v2 002)."""
    text = "The seven-storey Iron House is the building on Mill Street."
    interp, parse = interpret(text)
    g = ground(interp, parse, town, seed=seed, instruction=text)
    street = next(a for a in g.anchors if a.phrase == "Mill Street")
    assert {"osm:way/3", "osm:way/4"} <= set(street.object_ids), street
    top = g.candidates[0]
    assert top.object_id == "osm:way/10"
    assert "Mill Street: pass" in top.justification, top.justification


@pytest.mark.parametrize("seed", range(3))
def test_a_stop_named_by_points_is_every_platform_of_it(town, seed: int) -> None:
    """Before: "the Elm Cross stops" was one of the stop points (the seed's pick), 130 m from
    the pitch by another platform: no pitch lay near it and the buildings around were sought
    as the place of an unmapped one (helsinki-unseen-v2 013)."""
    text = "The small pitch by the Elm Cross stops."
    interp, parse = interpret(text)
    g = ground(interp, parse, town, seed=seed, instruction=text)
    stop = next(a for a in g.anchors if a.phrase == "Elm Cross")
    assert {"osm:node/20", "osm:node/21", "osm:node/22"} <= set(stop.object_ids), stop
    assert g.candidates[0].object_id == "osm:way/30", g.candidates


def test_a_pool_by_any_object_of_an_anchor_is_near_it(town) -> None:
    """Before: only the anchor's lead object counted, so a pitch 22 m from one platform of a
    stop and 250 m from the platform that leads was "no pitch mapped near the anchors" and the
    places an unmapped one might be in were sought instead."""
    pitch = town.get("osm:way/30")
    stops = [town.get("osm:node/20"), town.get("osm:node/22")]
    _interp, parse = interpret("The small pitch by the Elm Cross stops.")
    assert near_any([pitch], [(parse.anchors[0], stops)], 120.0)


def test_a_street_piece_drawn_as_an_area_has_no_ends_and_raises_nothing() -> None:
    """Found by mutating mission texts on munich_altstadt ("fischbrunnen, 's marienplatz"): a
    road-class piece of the name drawn as a polygon raised NotImplementedError (a polygon has no
    coordinate sequence); its ways' ends still decide the stretch."""
    from worlds_flow.agents.grounding.parts import pedestrian_stretches

    way = _o("osm:way/1", "road", LineString([(0, 300), (0, 400)]), "unclassified",
             name="Elm Platz")
    piece = _o("osm:way/2", "road", box(-10, 400, 10, 420), "pedestrian", name="Elm Platz")
    stretch = _o("osm:way/3", "plaza", box(-10, 200, 10, 298), "pedestrian", name="Elm Platz")
    aside = _o("osm:way/4", "plaza", box(200, 200, 220, 298), "pedestrian", name="Elm Platz")
    out = pedestrian_stretches([way, piece], [way, piece, stretch, aside])
    assert [o.id for o in out] == ["osm:way/3"]
