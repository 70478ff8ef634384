"""Failure classes found by blind set 11 (the plain CityNav annotator register), each read on
invented sentences (issue 11)."""

from __future__ import annotations

import pytest

from tests.agents.reading_views import anchors_of, flat_anchors
from worlds_flow.agents.heuristic_interpret import parse_instruction


@pytest.mark.parametrize(("text", "side"), [
    ("It is the small shed to the right of the footpath near the allotments.", "right_of"),
    ("this is the hut to the left of the towpath.", "left_of"),
])
def test_to_the_side_of_a_way_places_the_target_beside_it(text: str, side: str) -> None:
    """"to the left of the path" puts the target beside the way (its side), where "on the left
    side of X Road" puts it on the road's kerb (along)."""
    assert flat_anchors(text)[0][1] == side, flat_anchors(text)


def test_on_the_side_of_a_road_stays_along_it() -> None:
    text = "A blue car parked on the left side of Fenwick Road."
    assert flat_anchors(text) == [("Fenwick Road", "along")], flat_anchors(text)


@pytest.mark.parametrize(("text", "side"), [
    ("The house with a green door on Elm Row that is 3 houses to the left of the house with the "
     "big hedge.", "left_of"),
    ("It's the cottage two houses to the right of the cottage with the red gate.", "right_of"),
])
def test_where_a_count_of_houses_starts_is_another_house(text: str, side: str) -> None:
    """"N houses to the right of the house with ...": the house the count starts from shares the
    target's noun but is another object, an anchor on the stated side (and the count's anchor);
    it is no mention of the target."""
    p = parse_instruction(text)
    counted = [a for a in p.anchors if a.head_class == "building"]
    assert [(a.relation, a.phrase) for a in counted] == [(side, counted[0].phrase)], p.anchors
    assert "house" in counted[0].phrase or "cottage" in counted[0].phrase
    assert [o.anchor for o in p.ordinals] == [p.anchors.index(counted[0])], p.ordinals


def test_an_article_before_a_house_is_no_count() -> None:
    text = "A grey car parked in front of a house at the right side of the road named Pike Lane."
    assert flat_anchors(text) == [("house", "in_front_of"), ("Pike Lane", "along")], \
        flat_anchors(text)


@pytest.mark.parametrize("text", [
    "this is a footpath that runs across Elm Common from the bowling green to the car park.",
    "It's the track that cuts across Elm Common from the bowling green to the car park.",
])
def test_a_way_across_an_area_from_a_to_b(text: str) -> None:
    """"goes / runs / cuts across X": through X (inside), not across from it; "from A to B"
    after a verb of going or extent: the way lies between A and B."""
    assert flat_anchors(text) == [("Elm Common", "inside"), ("bowling green", "between"),
                                  ("car park", "between")], flat_anchors(text)


def test_a_route_from_a_to_the_target_is_no_span() -> None:
    """"go from A to the red van": the target ends the route; no span between A and it."""
    text = "Go from the church to the red van parked on Hill Street."
    assert ("church", "between") not in flat_anchors(text), flat_anchors(text)


def test_a_drive_down_a_named_street_is_along_it_and_the_count_starts_after_a_place() -> None:
    """"If you're walking down Holt Street ..., this is the second shop on your left after the
    pub": the viewer goes along the street (a capitalised name after "down" is the route's
    object too), and the count of houses starts at the pub, an anchor near the target."""
    p = parse_instruction("If you're walking down Holt Street towards the station, this is the "
                          "second house on your left after the pub.")
    rel = {a.phrase: a.relation for a in p.anchors}
    assert rel["Holt Street"] == "along" and rel["pub"] == "near", p.anchors
    assert [(o.n, o.side, o.anchor) for o in p.ordinals] == [
        (2, "left", [a.phrase for a in p.anchors].index("pub"))], p.ordinals


def test_after_a_place_is_near_it() -> None:
    text = "The bungalow after the petrol station on Fern Road."
    assert ("petrol station", "near") in flat_anchors(text), flat_anchors(text)


@pytest.mark.parametrize("text", [
    "This is the car park behind the Co-op. It is large and there are about 20 cars parked in it.",
    "this is a parking lot off Mill Road. it is quite empty but there are 3 vans in the corner.",
])
def test_vehicles_a_later_clause_lists_in_a_sought_place_are_its_contents(text: str) -> None:
    """"It is small and there are about 12 cars parked in it": the copula says the place's size;
    the vehicles of the clause "there are ..." are what it holds, not what is sought."""
    p = parse_instruction(text)
    assert (p.target_class, p.count) == ("parking", 1), (p.target, p.target_class, p.count)


def test_a_vehicle_the_later_copula_names_is_still_sought() -> None:
    p = parse_instruction("Parking lot behind the library. it's the fourth row, sixth car from "
                          "the left: a dark blue pickup.")
    assert p.target_class == "vehicle", p.target


@pytest.mark.parametrize(("text", "name"), [
    ("The red car parked outside Kettle Corner on Mill Road.", "Kettle Corner"),
    ("It is the shop next to Riverside Front on Quay Street.", "Riverside Front"),
])
def test_a_capital_part_word_with_no_article_is_in_the_name(text: str, name: str) -> None:
    """A singular part noun needs its article ("the Mill Lane side" is a side of Mill Lane);
    capitalised after a name with no article before it, it is the last word of that name."""
    assert name in [a[0] for a in flat_anchors(text)], flat_anchors(text)


def test_a_part_word_after_the_article_is_a_part_of_the_named_place() -> None:
    text = "This grassy area is next to the library, with trees on the Mill Lane Side."
    assert "Mill Lane" in [a[0] for a in flat_anchors(text)], flat_anchors(text)


@pytest.mark.parametrize(("text", "phrase"), [
    ("This is a blue car parked on the drive of a semi detached house on Alder Road.",
     "semi detached house"),
    ("a red car in front of a whitewashed thatched cottage.", "whitewashed thatched cottage"),
])
def test_participles_before_a_building_noun_describe_it_and_name_nothing(text: str,
                                                                          phrase: str) -> None:
    """"a semi detached house": "detached", "thatched", "whitewashed" are English participles,
    not the unknown words of a lower-case name; the anchor is a generic building."""
    p = parse_instruction(text)
    a = next(a for a in p.anchors if a.phrase == phrase)
    assert (a.named, a.head_class) == (False, "building"), p.anchors


def test_a_lower_case_street_name_is_still_a_name() -> None:
    p = parse_instruction("A white van parked on leslie road.")
    assert [(a.phrase, a.named) for a in p.anchors] == [("leslie road", True)], p.anchors


@pytest.mark.parametrize(("text", "anchor"), [
    ("A red car beside a church.", ("church", "next_to")),
    ("the green van parked beside a terraced house.", ("terraced house", "next_to")),
    ("A tree beside a pond.", ("pond", "next_to")),
])
def test_a_relation_word_the_vocabulary_does_not_know_starts_no_noun_phrase(
        text: str, anchor: tuple[str, str]) -> None:
    """"beside a church": a relation phrase followed by an article opens the relation's object;
    it is not an unknown modifier of one noun phrase "beside a church" (which hid the relation
    and the anchor)."""
    assert flat_anchors(text) == [anchor], flat_anchors(text)


@pytest.mark.parametrize("text", [
    "this is a lake in the middle of Alder Park. it has a small island with trees on it.",
    "this is a field behind the school. it has a small hut with a tree next to it.",
])
def test_what_stands_on_a_part_of_the_target_is_no_anchor(text: str) -> None:
    """"it has a small island with trees on it": "it" is the island (what "with" follows), so
    the trees stand on the island, not beside the target."""
    assert "tree" not in " ".join(a[0] for a in flat_anchors(text)), flat_anchors(text)


def test_what_the_target_has_beside_itself_is_still_an_anchor() -> None:
    text = "This is a house with a tree in front of it."
    assert [a[0] for a in flat_anchors(text)] == ["tree"], flat_anchors(text)


@pytest.mark.parametrize(("text", "anchor"), [
    ("The grey church across the road from the Fern Street car park.",
     ("Fern Street car park", "across_from", "parking")),
    ("It is the tall office block next to the Quarry Lane car park.",
     ("Quarry Lane car park", "next_to", "parking")),
])
def test_a_car_park_named_after_its_street_is_one_named_anchor(
        text: str, anchor: tuple[str, str, str]) -> None:
    """"the Marsh Lane car park": a street owns no parking; the car park is named after the
    street it is on, so the relation is to that one named car park (not to a generic car park
    plus the street as its owner)."""
    assert anchors_of(text) == [anchor], anchors_of(text)


def test_a_car_park_of_a_shop_keeps_its_owner() -> None:
    text = "It is the tall office block next to the Bunnings car park."
    assert anchors_of(text) == [("car park", "next_to", "parking"),
                                ("Bunnings", "in_parking_of", None)], anchors_of(text)
