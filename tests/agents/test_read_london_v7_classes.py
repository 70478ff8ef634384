"""Reading and grounding classes of issue 11 found by blind london-unseen-v7. Invented
sentences and invented maps."""

from __future__ import annotations

from types import MappingProxyType

import pytest
from shapely.geometry import LineString, box

from tests.agents.invented_maps import building, world
from worlds_flow.agents.geometry import check_relation
from worlds_flow.agents.grounding.relation_facts import apart
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.records import Outcome
from worlds_flow.sws.model import WorldObject
from worlds_flow.sws.state import StructuredWorldState


def _road(oid: str, coords: list[tuple[float, float]], name: str) -> WorldObject:
    return WorldObject(id=oid, cls="road", subtype="residential", footprint=LineString(coords),
                       also=(), names=MappingProxyType({"name": name}),
                       tags=MappingProxyType({"highway": "residential", "name": name}))


def _world(objs: list[WorldObject], tag: str) -> StructuredWorldState:
    return world(objs, tag)


@pytest.mark.parametrize(("text", "cls"), [
    ("The hall by the church, its height similar to that of the tower.", "building"),
    ("A small livery hall on the corner of Elm Street and Oak Lane.", "building"),
])
def test_a_hall_is_a_building_sought(text: str, cls: str) -> None:
    """Before: "hall" was a name head only ("Ash Hall"), no object noun, so "the small livery
    hall" was no mention: the tower compared with, or a street, was sought."""
    interp, _ = interpret(text)
    assert (interp.target_class, interp.target.split()[-1]) == (cls, "hall"), interp


@pytest.mark.parametrize("text", [
    "From Elm Street turn into Oak Lane. The small hall right on the corner of Elm Street and "
    "Oak Lane is the one.",
    "From Elm Street, turn into Oak Lane. The small hall on the corner of Elm Street and Oak "
    "Lane is the one.",
])
def test_a_way_that_says_its_start_first_is_a_way(text: str) -> None:
    """Before: only a sentence opening with a verb of going was a way ("Turn into Oak Lane"),
    so in "From Elm Street turn into Oak Lane." the lane named was taken as the target."""
    interp, _ = interpret(text)
    assert interp.target_class == "building", interp
    assert [(a.relation, a.phrase) for a in interp.anchors][:1] == [
        ("at_corner_of", "Elm Street")], interp.anchors


@pytest.mark.parametrize("text", [
    "The small hall just beside the much bigger Ash Hall.",
    "The small hall next to the larger Ash Hall.",
])
def test_a_compared_name_after_a_relation_is_its_object(text: str) -> None:
    """Before: "the much bigger Ash Hall" after "beside" was no object of the relation (only
    articles were passed over), so the hall was a bare mention, read as the target's name."""
    interp, _ = interpret(text)
    assert [(a.relation, a.phrase) for a in interp.anchors] == [("next_to", "Ash Hall")], \
        interp.anchors


def test_what_the_target_stands_beside_is_not_the_target() -> None:
    """Before: only "inside" and compass relations set the anchor apart, so a named hall the
    target is beside, carrying the sought noun "hall", was itself a candidate and led by the
    bonus for a name of the instruction."""
    assert apart("next_to") and apart("behind") and not apart("near")
    big = building("w:big", box(0, 0, 40, 40), name="Ash Hall")
    small = building("w:small", box(42, 0, 52, 12))
    other = building("w:other", box(80, 30, 90, 40))
    street = _road("w:st", [(-20, -3), (100, -3)], "Elm Street")
    text = "The small hall right beside Ash Hall on Elm Street."
    interp, parse = interpret(text)
    g = ground(interp, parse, _world([big, small, other, street], "beside01"), seed=0,
               instruction=text)
    assert g.candidates[0].object_id == "w:small", g.candidates


def test_right_on_the_corner_prefers_the_nearer() -> None:
    """Before: every object within 30 m of where the two streets meet passed "at the corner of"
    with the same confidence, so a building 29 m off tied with one on the corner."""
    a = _road("w:a", [(0, 0), (100, 0)], "Elm Street")
    b = _road("w:b", [(50, 0), (50, 100)], "Oak Lane")
    near = building("w:n", box(52, 2, 60, 10))
    far = building("w:f", box(52, 25, 60, 33))
    on_near = check_relation(near, [a, b], "at_corner_of", None, None)
    on_far = check_relation(far, [a, b], "at_corner_of", None, None)
    assert on_near[0] is Outcome.PASS and on_far[0] is Outcome.PASS
    assert on_near[1] > on_far[1] + 0.05, (on_near, on_far)


def test_there_is_introduces_a_new_object_not_the_target() -> None:
    """Before: "there is a much bigger garden ..., it is not that one" predicated the bigger
    garden of the target (a copula), so the target was sought as the largest garden."""
    interp, _ = interpret("A small garden beside Elm Hall. It is tucked against the hall; there "
                          "is a much bigger garden on the other side of the hall, it is not "
                          "that one, it is the small one.")
    assert interp.superlative is None and interp.attributes.get("size") == "small", interp


@pytest.mark.parametrize(("text", "cls"), [
    ("The school's top playground, an artificial pitch of about 1,600 m2, beside Elm Road.",
     "pitch"),
    ("The little park, a lawn of about 300 m2, next to Ash Hall.", "grass"),
])
def test_an_appositive_says_which_open_ground_the_map_holds(text: str, cls: str) -> None:
    """Before: the first noun gave the class (a playground is a park), and the appositive of
    another open ground ("an artificial pitch") was dropped, so no pitch was sought."""
    interp, _ = interpret(text)
    assert interp.target_class == cls, interp


def test_a_size_as_a_multiple_of_the_bigger_one_is_no_superlative() -> None:
    """Before: "about twice the bigger of the two soccer pitches" read "the bigger of" as the
    target's own superlative (the largest of the candidates)."""
    interp, _ = interpret("The big pitch, about twice the bigger of the two soccer pitches "
                          "beside it, on Elm Road.")
    assert interp.superlative is None, interp


def test_in_the_gardens_of_a_named_place_is_in_that_place() -> None:
    """Before: "In the gardens of Ash Churchyard" placed the lawn in any garden ("gardens", a
    generic anchor) and only near the churchyard; "that garden" was one more generic."""
    interp, _ = interpret("In the gardens of Ash Churchyard there is a lawn of about 400 m2, "
                          "the only patch of grass inside that garden.")
    assert [(a.relation, a.phrase) for a in interp.anchors] == [("inside", "Ash Churchyard")], \
        interp.anchors


def test_a_name_listed_with_the_other_lookalikes_is_no_anchor() -> None:
    """Before: "the other lawns nearby, and Elm Green, are outside it" left Elm Green a bare
    name, read as a place the target is near (and, as a lawn, the named target's look-alike
    led by the bonus for a name of the instruction)."""
    interp, _ = interpret("Inside Ash Churchyard there is a lawn of about 400 m2; the other "
                          "lawns nearby, and Elm Green, are outside it.")
    assert "Elm Green" not in [a.phrase for a in interp.anchors], interp.anchors


def test_a_paved_open_area_is_a_paved_area() -> None:
    """Before: "open" between the words of "paved area" broke the compound, so "an unnamed
    paved open area" was no mention and the whole route sentence became the target."""
    interp, _ = interpret("Go along Elm Street to where Oak Lane joins it; there is an unnamed "
                          "paved open area there of about 900 m2, right against Ash Hospital.")
    assert interp.target_class == "plaza", interp


def test_the_noun_of_a_dedicated_relation_object_is_no_target() -> None:
    """Before: "turn left at the church of St Anne" gave the relation the name only, so "the
    church" before it was still free and taken as the sought object, ahead of the hall."""
    interp, _ = interpret("Coming up Elm Street, turn left at the church of St Anne; the hall "
                          "behind the church is the one.")
    assert (interp.target_class, interp.target) == ("building", "hall"), interp


def test_a_clause_after_a_semicolon_named_by_its_copula_names_the_target() -> None:
    """Before: only a sentence opening with the target and no comma before its "is" was named
    by its copula, so "...; the hall directly behind the church, north of it on Elm Court, is
    Ash Hall" left the hall unnamed (Ash Hall only a bare place near it)."""
    interp, _ = interpret("Coming up Elm Street, turn left at the church of St Anne; the hall "
                          "directly behind the church, north of it on Elm Court, is Ash Hall.")
    assert (interp.target, interp.target_name) == ("hall", "Ash Hall"), interp


def test_an_open_space_with_garden_beds_and_trees_in_it() -> None:
    """Before: "open space" read grass (the map's public open spaces are leisure=park), "garden
    beds" was no noun, and of "four tiny garden beds and four trees inside it" only the trees
    were held by the target."""
    interp, _ = interpret("The little open space in the middle of Ash Square. It has four tiny "
                          "garden beds and four trees inside it.")
    assert interp.target_class == "park", interp
    assert {(a.relation, a.cls) for a in interp.anchors} == {
        ("inside", "plaza"), ("contains", "tree"), ("contains", "park")}, interp.anchors


def _park(oid: str, sub: str, geom, **names: str) -> WorldObject:
    return WorldObject(id=oid, cls="park", subtype=sub, footprint=geom, also=(),
                       names=MappingProxyType(names), tags=MappingProxyType({"leisure": sub}))


def _tree(oid: str, x: float, y: float) -> WorldObject:
    return WorldObject(id=oid, cls="tree", subtype=None, footprint=box(x, y, x + 0.5, y + 0.5),
                       also=(), names=MappingProxyType({}),
                       tags=MappingProxyType({"natural": "tree"}))


def test_the_open_space_named_after_its_square_holding_what_is_said_is_the_target() -> None:
    """Before: the park the map names after the square ("Ash Square") was the anchor only: it
    was never pooled (the sought noun "space" is not in its name), and the garden beds lying
    in it set it apart as a sibling; the beds themselves led, holding the trees."""
    square = _park("w:sq", "park", box(0, 0, 20, 12), name="Ash Square")
    beds = [_park(f"w:b{i}", "garden", box(x, y, x + 5, y + 4))
            for i, (x, y) in enumerate([(1, 1), (14, 1), (1, 7), (14, 7)])]
    trees = [_tree(f"n:t{i}", x + 2, y + 2) for i, (x, y) in
             enumerate([(1, 1), (14, 1), (1, 7), (14, 7)])]
    other = _park("w:o", "garden", box(60, 0, 75, 12))
    text = ("The little open space in the middle of Ash Square. It has four tiny garden beds "
            "and four trees inside it.")
    interp, parse = interpret(text)
    g = ground(interp, parse, _world([square, *beds, *trees, other], "opensq01"), seed=0,
               instruction=text)
    assert g.candidates[0].object_id == "w:sq", g.candidates


def test_a_street_walked_before_a_turn_is_near_the_target() -> None:
    """Before: "Coming up Elm Street, turn left at the church ..." read the target along Elm
    Street, though the walk leaves the street at the turn (the hall behind the church stood 25
    m off it and failed "along", 15 m)."""
    interp, _ = interpret("Coming up Elm Street, turn left at the church of St Anne; the hall "
                          "directly behind the church is Ash Hall.")
    assert ("Elm Street", "near") in [(a.phrase, a.relation) for a in interp.anchors], \
        interp.anchors


def test_a_titled_hall_stays_a_name() -> None:
    """"west of the Memorial Hall": a capitalised run closing in "Hall" is a name, though "hall"
    is an object noun now (it read as a generic hall with the modifier "memorial")."""
    interp, _ = interpret("The tennis courts are the target, they lie just west of the "
                          "Memorial Hall.")
    assert [(a.phrase, a.relation, a.named) for a in interp.anchors] == [
        ("Memorial Hall", "west_of", True)], interp.anchors


def test_the_noun_of_a_dedication_the_speaker_is_after_is_sought() -> None:
    """"I'm after the old church of St Anne": the speaker seeks the church; the noun before "of
    NAME" stays sought, named by the dedication."""
    interp, _ = interpret("I'm after the old church of St Anne. It's the big church that sits "
                          "right on Elm Street.")
    assert (interp.target_class, interp.target_name) == ("place_of_worship", "St Anne"), interp


def test_a_new_subject_after_a_comma_does_not_name_the_target() -> None:
    """"The parking area ..., the road in front of the parking area is Elm Place": the name is
    the road's (a new subject after the comma), not the target's."""
    interp, _ = interpret("The parking area at the left side of the building named YMCA, the "
                          "road in front of the parking area is Elm Place")
    assert interp.target_name is None, interp
