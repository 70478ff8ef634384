"""Reading and grounding classes of issue 11 found by blind london-unseen-v8: named small places
and objects at a named place. Invented sentences and invented maps."""

from __future__ import annotations

from types import MappingProxyType

import pytest
from shapely.geometry import LineString, Point, box

from tests.agents.invented_maps import mapped, world
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.sws.model import WorldObject
from worlds_flow.sws.state import StructuredWorldState


def _road(oid: str, coords: list[tuple[float, float]], name: str) -> WorldObject:
    return WorldObject(id=oid, cls="road", subtype="residential", footprint=LineString(coords),
                       also=(), names=MappingProxyType({"name": name}),
                       tags=MappingProxyType({"highway": "residential", "name": name}))


def _world(objs: list[WorldObject], tag: str) -> StructuredWorldState:
    return world(objs, tag)


@pytest.mark.parametrize("text", [
    "Lots of trees around Elm Gardens. Pick the single tree closest to the fountain there.",
    "There are lots of trees in Elm Gardens. Pick the tree closest to the fountain.",
])
def test_lots_of_is_a_quantity(text: str) -> None:
    """Before: "lots" was read as parking lots (the target a car park, the trees its anchor),
    as "a lot of trees" already was not."""
    interp, _ = interpret(text)
    assert interp.target_class == "tree", interp
    assert interp.superlative is not None and interp.superlative.kind == "closest_to", interp
    assert "fountain" in [a.phrase for a in interp.anchors], interp.anchors


@pytest.mark.parametrize("text", [
    "I'm looking for a primary school's grounds, a bit over 3,000 m2. It's on Elm Lane.",
    "Find the school's grounds on Elm Lane.",
])
def test_a_school_s_grounds_are_the_school(text: str) -> None:
    """Before: "a primary school's grounds" read as a place named so (a pitch), "the school's
    grounds" as grass; "the school grounds" already read as the school's mapped area."""
    interp, _ = interpret(text)
    assert interp.target_class == "school", interp
    assert [a.phrase for a in interp.anchors] == ["Elm Lane"], interp.anchors


_MEANT = ("Could you take me over to Elm Inn? I mean the little park itself, roughly 2,500 m2, "
          "not the chapel or the buildings around it.")


def test_i_mean_the_park_says_which_namesake() -> None:
    """Before: "Elm Inn" read as a pub (its name's head word) and "I mean the little park" was
    lost: the Judge took the pub of that name."""
    interp, _ = interpret(_MEANT)
    assert (interp.target_class, interp.target_name) == ("park", "Elm Inn"), interp
    assert interp.attributes.get("area"), interp.attributes


def test_i_mean_the_park_grounds_the_park_of_the_name() -> None:
    """The park carrying the name leads, not the pub or the chapel of that name by it."""
    sws = _world([
        mapped("park", box(0, 0, 50, 50), {"leisure": "park", "name": "Elm Inn"}),
        mapped("pub", box(60, 0, 80, 20), {"building": "yes", "amenity": "pub",
                                            "name": "Elm Inn"}),
        mapped("chapel", box(0, 60, 20, 80), {"building": "chapel",
                                               "amenity": "place_of_worship",
                                               "name": "Elm Inn Chapel"}),
        mapped("other", box(300, 300, 350, 350), {"leisure": "park"}),
    ], "v8-meant")
    interp, parse = interpret(_MEANT)
    g = ground(interp, parse, sws, seed=0, instruction=_MEANT)
    assert g.candidates and g.candidates[0].object_id == "park", g.candidates


_OFF = "So there's a pedestrian square called Ash Place, just off Elm Street."


def test_just_off_a_street_is_near_it() -> None:
    """Before: "just off X" read as along X (15 m): the square called Ash Place, 40 m back from
    the street, failed it, and an unnamed square on the street was committed."""
    interp, _ = interpret(_OFF)
    assert interp.target_class == "plaza" and interp.target_name == "Ash Place", interp
    assert ("near", "Elm Street") in [(a.relation, a.phrase) for a in interp.anchors], \
        interp.anchors


def test_just_off_grounds_the_square_of_the_name() -> None:
    sws = _world([
        _road("elm", [(-200, 0), (200, 0)], "Elm Street"),
        _road("ash", [(60, 20), (60, 120)], "Ash Place"),
        mapped("named", box(0, 40, 40, 80), {"highway": "pedestrian", "area": "yes",
                                              "name": "Ash Place"}),
        mapped("onstreet", box(100, 5, 140, 30), {"highway": "pedestrian", "area": "yes"}),
        mapped("tree", Point(500, 500).buffer(2), {"natural": "tree"}),
    ], "v8-off")
    interp, parse = interpret(_OFF)
    g = ground(interp, parse, sws, seed=0, instruction=_OFF)
    top = g.candidates[0]
    assert top.object_id == "named", g.candidates
    assert "fail" not in top.justification, top.justification



def test_i_mean_another_object_by_the_name_is_not_of_that_name() -> None:
    """"I mean the pond next to it" places another object by the named one: the pond is never
    sought under the park's name (the rule reads only "I mean the <X> (itself)")."""
    interp, _ = interpret("Could you take me over to Elm Park? I mean the pond next to it.")
    assert not (interp.target_class == "water" and interp.target_name == "Elm Park"), interp
