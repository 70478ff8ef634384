"""Targets named late (issue 11, held-out set 5): directions before the target ("Start at X. Go
east along Y, ... and the car park you want is ..."), a clause that points back at it ("..., that
is the one", "..., this is what I search"), places introduced on the way ("there is a big park
..., there is an island and on it a white building"), "go down the X" (along it) and "with round
shape". Invented sentences, one failure class per test."""

from __future__ import annotations

from worlds_flow.agents.heuristic_interpret import parse_instruction


def _anchors(text: str) -> list[tuple[str, str | None, str]]:
    return [(a.phrase, a.head_class, a.relation) for a in parse_instruction(text).anchors]


def test_a_route_verb_opening_a_sentence_is_no_name() -> None:
    text = "Start at the library. Walk north along the canal and the red van is by the lock."
    p = parse_instruction(text)
    assert p.target_class == "vehicle", p.target
    assert not any(ph in ("Start", "Walk") for ph, _c, _r in _anchors(text)), _anchors(text)


def test_a_clause_pointing_back_names_the_target() -> None:
    text = ("if you walk past the church you see a pub and then there is this small grey house "
            "with a red roof which i think is a kind of shop, that is the one, behind the pub")
    p = parse_instruction(text)
    assert (p.target_class, p.attributes.get("roof_colour")) == ("building", "red"), p


def test_this_is_what_i_search_names_the_object_before_it() -> None:
    p = parse_instruction("there is a big square and in it a white tower like a church maybe, "
                          "this is what i search")
    assert (p.target_class, p.attributes.get("colour")) == ("building", "white"), p


def test_a_place_introduced_on_the_way_locates_the_target() -> None:
    anchors = _anchors("so there is a big park and in the middle a pond, there is a small "
                       "island and on it a wooden hut, this is what i search")
    assert {c for _p, c, _r in anchors} >= {"park", "landuse"}, anchors


def test_on_it_before_the_target_places_it_on_the_object_before() -> None:
    anchors = _anchors("There is a car park and on it a blue van, that is the one.")
    assert anchors == [("car park", "parking", "inside")], anchors


def test_going_down_a_road_is_along_it() -> None:
    anchors = _anchors("go down the main road and the grey shed is just after the pub")
    assert ("main road", "road", "along") in anchors, anchors


def test_a_shape_named_with_the_word_shape_is_the_targets() -> None:
    p = parse_instruction("the building with round shape next to the lake")
    assert p.attributes.get("shape") == "round", p.attributes


def test_a_route_verb_before_a_street_suffix_is_a_street_name() -> None:
    anchors = _anchors("Cross Street is where the red van is parked, near the bank.")
    assert ("Cross Street", "road", "near") in anchors, anchors


def test_an_object_placed_against_it_after_an_introduction_is_sought() -> None:
    text = "there is a big church and behind it a small white house."
    p = parse_instruction(text)
    assert (p.target_class, p.attributes.get("colour"), p.attributes.get("size")) == (
        "building", "white", "small"), p
    assert [(c, r) for _p, c, r in _anchors(text)] == [("place_of_worship", "behind")]


def test_it_after_this_is_stays_the_target() -> None:
    """Guard (passes before and after): "this is a black car, ... behind it are silver cars":
    "it" is the car itself, the cars behind it are context."""
    p = parse_instruction("this is a black car, behind it are silver and white cars.")
    assert p.attributes.get("colour") == "black", p.attributes
