"""Failure classes of the blind london-unseen-v9 set (issue 11), one rule per test, on invented
sentences and an invented map: a place named after its address ("25 X Street Gardens") said
without its number; a named place inside a named whole."""

from __future__ import annotations

from types import MappingProxyType

import pytest
from shapely.geometry import LineString, box

from tests.agents.invented_maps import mapped
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.geo import LocalFrame
from worlds_flow.sws.model import WorldObject
from worlds_flow.sws.prior import PriorLayer
from worlds_flow.sws.state import StructuredWorldState


def _road(oid: str, x0: float, x1: float, y: float, name: str) -> WorldObject:
    return WorldObject(id=oid, cls="road", subtype="tertiary",
                       footprint=LineString([(x0, y), (x1, y)]),
                       names=MappingProxyType({"name": name}),
                       tags=MappingProxyType({"highway": "tertiary", "name": name}))


@pytest.fixture(scope="module")
def city() -> StructuredWorldState:
    """Bell Street (a street of two ways) and, beside it, the garden mapped "12 Bell Street
    Gardens", another unnamed garden and footways; Harvest Gardens, a garden with a lawn of the
    same name inside it, and an unnamed lawn of the same size east of it; the square Garden
    Court with one fountain in it and, 20 m outside it, a fountain that carries its name."""
    objs = [
        _road("osm:way/1", 0, 200, 0, "Bell Street"),
        _road("osm:way/2", 200, 400, 0, "Bell Street"),
        mapped("osm:way/10", box(100, 10, 140, 40), {"leisure": "garden",
                                                     "name": "12 Bell Street Gardens"}),
        mapped("osm:way/11", box(250, 10, 270, 30), {"leisure": "garden"}),
        mapped("osm:way/12", LineString([(150, 5), (150, 60)]), {"highway": "footway"}),
        mapped("osm:way/20", box(500, 0, 560, 40), {"leisure": "garden",
                                                    "name": "Harvest Gardens"}),
        mapped("osm:way/21", box(510, 10, 530, 30), {"landuse": "grass",
                                                     "name": "Harvest Gardens"}),
        mapped("osm:way/22", box(565, 80, 585, 100), {"landuse": "grass"}),
        mapped("osm:way/30", box(380, 60, 440, 120), {"amenity": "place_of_worship",
                                                      "building": "cathedral",
                                                      "name": "St Agnes Cathedral"}),
        mapped("osm:relation/40", box(700, 0, 740, 40), {"highway": "pedestrian", "area": "yes",
                                                         "name": "Garden Court"}),
        mapped("osm:way/41", box(710, 10, 712, 12), {"amenity": "fountain"}),
        mapped("osm:way/42", box(760, 10, 765, 15), {"amenity": "fountain",
                                                     "name": "Garden Court Fountain"}),
    ]
    prior = PriorLayer.from_objects(objs, LocalFrame(51.5, -0.1), source="memory:v9",
                                    content_hash="v9named001")
    return StructuredWorldState(prior)


def _leading(city: StructuredWorldState, text: str, seed: int = 0) -> str:
    interp, parse = interpret(text)
    g = ground(interp, parse, city, seed=seed, instruction=text)
    assert g.candidates, (interp, g.unresolved)
    return g.candidates[0].object_id


# --- a place named after its address, said without the number -----------------------------------
@pytest.mark.parametrize("text", ["12 Bell Street Gardens.", "Bell Street Gardens."])
def test_a_place_named_after_its_address_is_what_its_name_names(city, text: str) -> None:
    """"Bell Street Gardens" lost its class word to the street before the garden mapped "12
    Bell Street Gardens" was matched (london-unseen-v9 000 flew to the footways of Cannon
    Street): the name after a house number is the name, and a name is no class statement."""
    assert _leading(city, text) == "osm:way/10"


# --- a part inside a named whole whose name ends in a street word --------------------------------
def test_inside_a_name_of_a_street_word_that_is_an_area_noun_is_inside_that_area() -> None:
    """"Gardens" ends street names in Britain, but no one is inside a street: "inside Festival
    Gardens" is the garden (london-unseen-v9 006 read it "along" a road); "in X Gardens" stays
    the street's address. A spaced dash ends a name ("St Paul's Cathedral - only about ...")."""
    interp, _parse = interpret("The lawn inside Harvest Gardens, east of St Agnes Cathedral - "
                               "only about 400 m2, not the whole garden.")
    got = {(a.phrase, a.relation, a.cls) for a in interp.anchors}
    assert got == {("Harvest Gardens", "inside", "park"),
                   ("St Agnes Cathedral", "east_of", "place_of_worship")}, interp.anchors
    interp, _parse = interpret("The grass between the Bell Hall and the AETP - Creche do Rio.")
    assert interp.anchors[0].second is not None and \
        interp.anchors[0].second.phrase == "AETP - Creche do Rio", interp.anchors
    interp, _parse = interpret("The house in Rutland Gardens.")
    assert [(a.relation, a.cls) for a in interp.anchors] == [("along", "road")], interp.anchors


@pytest.mark.parametrize("seed", range(3))
def test_the_lawn_inside_a_named_garden_is_its_lawn(city, seed: int) -> None:
    """The lawn the garden holds, not a lawn of the same size outside it."""
    text = ("The lawn inside Harvest Gardens, east of St Agnes Cathedral - only about 400 m2, "
            "not the whole garden.")
    assert _leading(city, text, seed) == "osm:way/21"


# --- a descriptor word that opens a street's name -----------------------------------------------
@pytest.mark.parametrize("text", [
    "Come down Middle Harrow Lane and look for the Pear Court garden, beside the fountain.",
    "Walk along Upper Harrow Street and look for the Pear Court garden."])
def test_a_descriptor_word_opening_a_street_name_is_the_names(text: str) -> None:
    """"Middle" of "Middle Temple Lane" was read as a part word, the street as "Temple Lane",
    and "down Middle ..." made the lane the target (london-unseen-v9 002): a descriptor word
    before a capitalised name that ends in a street word opens the name ("High St" did)."""
    interp, _parse = interpret(text)
    assert (interp.target_class, interp.target_name) == ("park", "Pear Court garden"), interp
    streets = [a for a in interp.anchors if a.cls == "road"]
    assert [(a.phrase.split()[0], a.relation) for a in streets] == [
        (text.split()[2], "along")], interp.anchors


# --- the one object a named place has, pointed back at ------------------------------------------
@pytest.mark.parametrize("text", [
    "Garden Court in the Old Quarter has one fountain in it. Go to that fountain.",
    "Garden Court has one fountain in it. Go to that fountain."])
def test_the_one_object_a_named_court_has_is_sought_inside_it(city, text: str) -> None:
    """"Fountain Court" (two vocabulary words, capitalised at a sentence's start) was read as a
    pitch, and "X has one fountain in it. Go to that fountain" left X only near the fountain
    (london-unseen-v9 004 flew to the Elm Court Fountain beside the court): a capitalised
    court after a capitalised word is a name, and the one object a named place has, pointed
    back at ("that fountain"), is inside that place, as a group it has picked from was."""
    interp, _parse = interpret(text)
    court = [a for a in interp.anchors if a.phrase == "Garden Court"]
    assert [(a.relation, a.named) for a in court] == [("inside", True)], interp.anchors
    assert interp.target_subtype == "fountain", interp
    assert _leading(city, text) == "osm:way/41"
