"""Blind london-unseen-v10 014 and 017 (issue 11): a member picked out of a counted group by
its name ("Two places of worship stand here: A and a B one. I need the B one"), a saint's name
that says where its church stands ("St Andrew by the Wardrobe"), and a name ending in its number
before a verb of going ("From Midtown 322 go west"). Invented map: no ../shared."""

from __future__ import annotations

import pytest
from shapely.geometry import Point, box

from tests.agents.invented_maps import mapped, world
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret

PICK = ("Two places of worship stand a few steps apart here: St Andrew by the Wardrobe and a "
        "Scientology one. I need the Scientology one.")
WEST = ("From Midtown 322 go west, the target is the 9-storey building there with a footprint of "
        "about 150 m2.")


def test_the_member_a_pick_names_is_sought_by_that_name() -> None:
    """Before: "Two places of worship" was no noun phrase (the plural of "place of worship"
    unknown), so no target was read; then the colon's "St Andrew" was taken as the group's own
    name, though a counted group's colon lists its members."""
    interp, _ = interpret(PICK)
    assert interp.target_class == "place_of_worship", interp
    assert interp.target_name == "Scientology", interp
    assert [a.phrase for a in interp.anchors if a.relation == "near"][:1] == [
        "St Andrew by the Wardrobe"], interp.anchors


@pytest.mark.parametrize(("text", "faith"), [
    ("There are two churches here: St Mary and a Baptist one. I need the Baptist one.",
     "baptist"),
    ("Two churches stand here: St Bride's and a Methodist one. I want the methodist one.",
     "methodist"),
])
def test_the_faith_a_pick_says_is_the_picked_members(text: str, faith: str) -> None:
    """Before: the colon's "St Mary" was read as the group's own name and the pick's faith was
    lost (only the target's own noun phrase was read for one)."""
    interp, _ = interpret(text)
    assert (interp.target_class, interp.target_subtype) == ("place_of_worship", faith), interp
    assert interp.target_name is None, interp


@pytest.mark.parametrize(("text", "name"), [
    ("Find the garden next to St Botolph without Aldgate.", "St Botolph without Aldgate"),
    ("The fountain outside St Peter upon Cornhill.", "St Peter upon Cornhill"),
    ("The garden beside St Martin within Ludgate.", "St Martin within Ludgate"),
    ("The garden behind St Andrew by the Wardrobe.", "St Andrew by the Wardrobe"),
])
def test_a_saints_name_goes_on_through_where_its_church_stands(text: str, name: str) -> None:
    """Before: the name was cut at a lower-case relation word ("St Andrew" near "Wardrobe",
    "St Martin" inside "Ludgate"); "without", "upon" already went on."""
    interp, _ = interpret(text)
    assert [a.phrase for a in interp.anchors] == [name], interp.anchors


@pytest.mark.parametrize(("text", "names"), [
    ("The garden by St Paul's by the river.", ["St Paul's", "river"]),
    ("The fountain by St Mary by Ludgate Hill.", ["St Mary", "Ludgate Hill"]),
])
def test_by_after_a_possessive_or_without_its_article_stays_near(text: str,
                                                                 names: list[str]) -> None:
    interp, _ = interpret(text)
    assert sorted(a.phrase for a in interp.anchors) == sorted(names), interp.anchors


@pytest.mark.parametrize(("text", "phrase", "relation"), [
    (WEST, "Midtown 322", "west_of"),
    ("From Terminal 2 head south to the car park.", "Terminal 2", "south_of"),
    ("The car park behind Gate 20 is small.", "Gate 20", "behind"),
])
def test_a_number_before_a_verb_of_going_or_a_copula_ends_the_name(text: str, phrase: str,
                                                       relation: str) -> None:
    """Before: "Midtown 322 go west" cut the name before its number, and "From Midtown 322 go"
    read no direction (near "Midtown"); so did "Gate 20 is", "Lounge 33 and" (the map's names
    end in such numbers)."""
    interp, _ = interpret(text)
    assert [(a.phrase, a.relation) for a in interp.anchors] == [(phrase, relation)], interp


def test_a_number_before_and_ends_the_name() -> None:
    interp, _ = interpret("The cafe beside Lounge 33 and close to the river.")
    assert [(a.phrase, a.relation) for a in interp.anchors] == [
        ("Lounge 33", "next_to"), ("river", "near")], interp.anchors


@pytest.fixture(scope="module")
def churches():
    """St Andrew by the Wardrobe, the Church of Scientology (a point 23 m east of it) and a
    church 110 m off."""
    return world([
        mapped("osm:way/1", box(0, 0, 30, 20), {"amenity": "place_of_worship",
                                                 "religion": "christian", "building": "church",
                                                 "name": "St Andrew by the Wardrobe"}),
        mapped("osm:node/2", Point(53, 10), {"amenity": "place_of_worship",
                                             "religion": "scientologist",
                                             "name": "Church of Scientology"}),
        mapped("osm:way/3", box(140, 0, 170, 20), {"amenity": "place_of_worship",
                                                   "religion": "christian", "building": "church",
                                                   "name": "St Benet"}),
    ], "v10churches")


def test_the_picked_member_is_committed_not_the_one_beside_it(churches) -> None:
    interp, parse = interpret(PICK)
    g = ground(interp, parse, churches, seed=0, instruction=PICK)
    assert g.candidates[0].object_id == "osm:node/2", g.candidates

