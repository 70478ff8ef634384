"""Tag facts the words state of the target (a surface: "car parks with asphalt surface"),
checked against the map's tags as a stated access is, and ranked by a superlative only among
the candidates whose map says them; and an anchor named by a place and the noun of a small
thing in it ("near the Arden Gardens drinking fountain": the fountain the map names after
its garden). Issue 11, blind london-unseen-v11 016 / 017. Invented sentences and maps."""

from __future__ import annotations

import pytest
from shapely.geometry import Point, box

from tests.agents.invented_maps import mapped, world
from worlds_flow.agents.heuristic_ask import ask
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret


@pytest.mark.parametrize(("text", "surface"), [
    ("Two small private car parks with asphalt surface sit side by side.", "asphalt"),
    ("The asphalt car park behind the church.", "asphalt"),
    ("A gravel-surfaced car park next to the allotments.", "gravel"),
    ("The smaller of the two unpaved pitches by the school.", "unpaved"),
])
def test_a_stated_surface_is_read_as_the_maps_tag(text: str, surface: str) -> None:
    interp, _ = interpret(text)
    assert interp.attributes.get("surface") == surface, interp.attributes


@pytest.mark.parametrize("text", [
    "The paved pedestrian square beside the south end of Fetter Walk.",  # what a square is
    "The asphalt-grey office building on Mill Road.",  # a building has no surface tag
])
def test_no_surface_where_the_word_tells_nothing_apart(text: str) -> None:
    interp, _ = interpret(text)
    assert "surface" not in interp.attributes, interp.attributes


def _car_parks():
    """Four car parks of about 200 m2: the asphalt private one (199 m2), a private one of no
    mapped surface (204 m2), and a larger one the map tags with neither (213 m2)."""
    return world([
        mapped("w:asphalt", box(0, 0, 19.9, 10), {"amenity": "parking", "access": "private",
                                                  "surface": "asphalt"}),
        mapped("w:private", box(40, 0, 60.4, 10), {"amenity": "parking", "access": "private"}),
        mapped("w:bare", box(0, 40, 21.3, 50), {"amenity": "parking"}),
        mapped("w:gravel", box(40, 40, 60, 50), {"amenity": "parking", "access": "private",
                                                 "surface": "gravel"}),
    ], "tagfacts-carparks")


def test_the_larger_of_two_asphalt_car_parks_is_among_those_the_map_says_are_asphalt() -> None:
    """Before: the surface went unread, the access left open counted as met, and the 213 m2 car
    park the map tags with neither was "the larger of the two"."""
    text = ("Two small private car parks with asphalt surface sit side by side; I want the "
            "larger of the two, about 200 m2.")
    interp, parse = interpret(text)
    g = ground(interp, parse, _car_parks(), seed=0, instruction=text)
    assert g.candidates[0].object_id == "w:asphalt", g.candidates
    gravel = next(c for c in g.candidates if c.object_id == "w:gravel")
    assert gravel.score < g.candidates[0].score
    # nor is "the largest" asked of it against those the words do not say (a FAIL against the
    # untagged 213 m2 one dropped it in the run)
    reqs = ask(interp, tuple(g.anchors), tuple(g.candidates), _car_parks(), reasoner_id="r0")
    assert not any("largest_of" in q.question and "w:bare" in q.question for q in reqs), reqs


def test_a_surface_no_candidate_tags_is_not_asked() -> None:
    """With no surface mapped on any candidate the fact tells none apart (as an access none
    tags): the reading keeps it, the scores do not carry it."""
    text = "The largest asphalt car park, about 200 m2."
    sws = world([mapped("w:a", box(0, 0, 20, 10), {"amenity": "parking"}),
                 mapped("w:b", box(40, 0, 61, 10), {"amenity": "parking"})], "tagfacts-none")
    interp, parse = interpret(text)
    g = ground(interp, parse, sws, seed=0, instruction=text)
    assert g.candidates[0].object_id == "w:b", g.candidates
    assert all("surface" not in c.justification for c in g.candidates), g.candidates


def _garden_with_fountain():
    """Arden Gardens (a park), its drinking fountain named after it at its west edge, a lawn
    40 m from the fountain (330 m2) and a larger one (430 m2) by the park's east edge, 100 m
    from the fountain."""
    return world([
        mapped("w:park", box(0, 0, 120, 40), {"leisure": "park", "name": "Arden Gardens"}),
        mapped("n:fountain", Point(2, 20), {"amenity": "drinking_water",
                                            "name": "Arden Gardens"}),
        mapped("w:near", box(-55, 10, -22, 20), {"landuse": "grass"}),
        mapped("w:far", box(122, 0, 165, 10), {"landuse": "grass"}),
    ], "namedfeature-fountain")


def test_a_place_named_fountain_is_one_anchor_of_the_fountains_class() -> None:
    interp, _ = interpret("The biggest patch of grass near the Arden Gardens drinking fountain.")
    assert len(interp.anchors) == 1, interp.anchors
    a = interp.anchors[0]
    assert (a.phrase, a.named, a.relation, a.cls) == ("Arden Gardens", True, "near", "amenity")


def test_the_lawn_near_the_fountain_named_after_its_garden() -> None:
    """Before: "Arden Gardens" was read as a street the lawn ran along and "drinking fountain"
    as a water feature of its own; the larger lawn by the garden was "the biggest"."""
    text = "The biggest patch of grass near the Arden Gardens drinking fountain, around 330 m2."
    interp, parse = interpret(text)
    g = ground(interp, parse, _garden_with_fountain(), seed=0, instruction=text)
    assert g.anchors[0].object_ids[:1] == ("n:fountain",), g.anchors
    assert g.candidates[0].object_id == "w:near", g.candidates


def test_a_small_thing_no_object_is_named_for_falls_back_to_the_place() -> None:
    """"near the Arden Gardens bench": no bench carries the name; the garden is the anchor."""
    text = "The lawn near the Arden Gardens bench."
    interp, parse = interpret(text)
    g = ground(interp, parse, _garden_with_fountain(), seed=0, instruction=text)
    assert g.anchors[0].object_ids[:1] == ("w:park",), g.anchors
