"""Reading and grounding classes of issue 11 (blind london-unseen-v6): a paved court or area is
a square; "a X called Fountain Lane" names the target though its words are object nouns; "the
target is the ..." after a preamble whose only object is a name; "between A on one side and B on
the other"; "X has N trees in it. Take the one ..."; a definite "the <word>" that repeats the last
word of a name said before; look-alikes stay below the target's own name once scores are capped;
"in the X" where the map marks X with a point. Invented sentences and shapes."""

from __future__ import annotations

from types import MappingProxyType

import pytest
from shapely.geometry import Point, box

from worlds_flow.agents.geometry import check_relation
from worlds_flow.agents.grounding.facts import separate_own
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.records import Outcome
from worlds_flow.sws.model import WorldObject


@pytest.mark.parametrize("text", [
    "A paved court behind the old library, with two benches.",
    "The paved area beside Mill Road.",
    "The little paved yard next to the chapel.",
])
def test_a_paved_open_space_is_a_square(text: str) -> None:
    """Before: "paved court" read as a sports pitch, "paved area" / "paved yard" as no class."""
    interp, _ = interpret(text)
    assert interp.target_class == "plaza", interp


def test_capitalised_object_nouns_after_called_name_the_target() -> None:
    """Before: "Garden Court" after "called" was a second object (a pitch), no name."""
    interp, _ = interpret("Near the old inn there is a small square called Garden Court, with "
                          "a bench in it.")
    assert interp.target_class == "plaza"
    assert interp.target_name == "Garden Court", interp


def test_the_target_is_after_a_preamble_naming_only_a_landmark() -> None:
    """Before: the preamble's name was held as the target's name and nothing was sought (or the
    walk's street was): what "the target is" names is the sought object."""
    interp, _ = interpret("Coming up Mill Lane from High Street, you pass the old Hollow Mews: "
                          "the target is the paved area beside Mill Lane.")
    assert interp.target_class == "plaza", interp
    assert interp.target_name is None, interp
    interp, _ = interpret("Heading east on Mill Lane, look for Tanners' Hall; the target is the "
                          "garden just south of the hall.")
    assert interp.target_class == "park", interp
    assert interp.target_name is None, interp


def test_the_hall_repeats_the_name_said_before() -> None:
    """"the hall" after "Tanners' Hall" is that hall (before: no object, so "south of" was lost
    and only "near Tanners' Hall" stood)."""
    interp, _ = interpret("Heading east on Mill Lane, look for Tanners' Hall; the target is the "
                          "garden just south of the hall.")
    rels = {(a.phrase, a.relation) for a in interp.anchors}
    assert ("Tanners' Hall", "south_of") in rels, interp.anchors


def test_between_a_on_one_side_and_b_on_the_other() -> None:
    """Before: "on one side" closed the pair, so A and B were two one-place "between" anchors
    (UNKNOWN: between needs two anchors)."""
    interp, _ = interpret("The lawn that lies between the Old Rectory on one side and the "
                          "Parish Hall on the other.")
    pair = [a for a in interp.anchors if a.relation == "between"]
    assert len(pair) == 1, interp.anchors
    assert pair[0].phrase == "Old Rectory"
    assert pair[0].second is not None and pair[0].second.phrase == "Parish Hall"


def test_take_the_one_picks_from_the_named_places_objects() -> None:
    """Before: "Elm Gardens" (a road by its head) was sought and the trees were an anchor; "the
    one" picks one of the trees, inside the garden, nearest to the street."""
    interp, _ = interpret("Elm Gardens has seven trees in it. Take the one that is nearest to "
                          "Cross Lane.")
    assert interp.target_class == "tree", interp
    rels = {(a.phrase, a.relation) for a in interp.anchors}
    assert ("Elm Gardens", "inside") in rels, interp.anchors
    assert interp.superlative is not None and interp.superlative.kind == "closest_to"


def _obj(oid: str, cls: str, subtype: str | None, geom) -> WorldObject:
    return WorldObject(id=oid, cls=cls, subtype=subtype, footprint=geom,
                       tags=MappingProxyType({}))


def test_look_alikes_stay_below_the_own_name_after_the_cap() -> None:
    """Before: the named square (raw 1.95) and an unnamed one of the stated size (raw 0.99) both
    read 1.0 on the record, and the Judge saw a tie."""
    own = _obj("w:own", "plaza", None, box(0, 0, 20, 20))
    alike = _obj("w:alike", "plaza", None, box(50, 0, 70, 20))
    weak = _obj("w:weak", "plaza", None, box(90, 0, 95, 5))
    out = separate_own([(1.95, own, ""), (0.99, alike, ""), (0.5, weak, "")],
                       frozenset({"w:own"}))
    score = {o.id: s for s, o, _w in out}
    assert score["w:own"] == pytest.approx(1.0)
    assert score["w:alike"] <= 0.85  # the Judge's default commit margin below it
    assert score["w:weak"] == pytest.approx(0.5)  # below the knee nothing moves
    assert [o.id for _s, o, _w in out] == ["w:own", "w:alike", "w:weak"]


def test_inside_a_district_mapped_as_a_point() -> None:
    """A quarter mapped only as a place node: "in the X" is a distance from it (before: 0 % of
    any footprint is inside a point, a FAIL for every object)."""
    quarter = _obj("n:q", "poi", "quarter", Point(0, 0))
    near = _obj("w:near", "plaza", None, box(100, 0, 120, 20))
    far = _obj("w:far", "plaza", None, box(1000, 0, 1020, 20))  # past any district's radius
    assert check_relation(near, [quarter], "inside", None, None)[0] is Outcome.PASS
    assert check_relation(far, [quarter], "inside", None, None)[0] is Outcome.FAIL
    # any other point anchor: the near distance, not a district's
    kiosk = _obj("n:k", "amenity", "kiosk", Point(0, 0))
    assert check_relation(near, [kiosk], "inside", None, None)[0] is Outcome.FAIL


@pytest.mark.parametrize("text", [
    "The tallest building around the little square at the end of Rope Walk.",
    "Biggest house around the village green.",
])
def test_buildings_around_an_open_space_border_it(text: str) -> None:
    """"the buildings around the square" ring it: the superlative's set is the buildings that
    border it (before: near, 60 m, so a taller block a street away won)."""
    interp, _ = interpret(text)
    rels = [a.relation for a in interp.anchors if a.cls in ("plaza", "park", "grass")]
    assert rels == ["next_to"], interp.anchors


def test_touching_it_after_a_relation_is_the_relations_object() -> None:
    """", touching it" right after "south of the hall": "it" is the hall (before: no mention stood
    before the comma, so the touch was lost and a garden 40 m off passed as well)."""
    interp, _ = interpret("Heading east on Mill Lane, look for Tanners' Hall; the target is the "
                          "garden just south of the hall, touching it.")
    rels = {(a.phrase, a.relation) for a in interp.anchors}
    assert ("Tanners' Hall", "south_of") in rels, interp.anchors
    assert ("Tanners' Hall", "attached_to") in rels, interp.anchors


def test_it_followed_by_more_words_is_not_the_earlier_object() -> None:
    """", in front of it across the street is X": "it" does not end the clause, so it is not the
    corner's street (the check that keeps the rule above to clause-final "it")."""
    interp, _ = interpret("a tall brown building on the corner of Elm Av and Oak street, in "
                          "front of it across the street is Linden Square")
    rels = {(a.phrase, a.relation) for a in interp.anchors}
    assert ("Elm Av", "in_front_of") not in rels, interp.anchors
