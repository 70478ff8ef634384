"""Reading classes found on held-out set 3 (issue 11, read5): attribute phrasings without a rule
(a roof stated as "the roof is X and Y", a hedged colour, a shade compound, a sentence-case shape,
a verbless adjective sentence, a dome, a brick colour, an apposition's "with"), classes of nouns
("department store", "alleyway", "a triangle of grass"), anchors of phrasings without a rule
("a strip of lawn", "the green", "the Methodist church"), spurious anchors ("Tudor-style", "the
grounds of"). Invented sentences, one failure class per test."""

from __future__ import annotations

import pytest

from worlds_flow.agents.heuristic_interpret import parse_instruction

from .reading_views import anchors_of


# --- attributes ------------------------------------------------------------------------------
@pytest.mark.parametrize(("text", "want"), [
    ("Near the old mill, a wide warehouse. The roof is white and gabled.",
     {"roof_colour": "white", "roof_shape": "gable"}),
    ("Find the shed by the pond; the roof is red and flat.",
     {"roof_colour": "red", "roof_shape": "flat"}),
])
def test_a_roof_predicate_after_a_semicolon(text: str, want: dict[str, str]) -> None:
    attrs = parse_instruction(text).attributes
    for k, v in want.items():
        assert attrs.get(k) == v, (k, attrs)


@pytest.mark.parametrize(("text", "colour"), [
    ("A racing-green hatchback outside the bakery on Dove Street.", "green"),
    ("The bottle-green van behind the library.", "green"),
])
def test_a_shade_compound_is_its_colour(text: str, colour: str) -> None:
    assert parse_instruction(text).attributes.get("colour") == colour


def test_a_hedged_predicate_colour_gives_alternatives() -> None:
    p = parse_instruction("The van we want is white, possibly cream, beside the garage.")
    assert p.attributes.get("colour") == "white"
    assert p.colour_options == ("white", "beige")  # cream is the lexicon's beige


def test_a_colour_after_a_contact_clause_is_the_targets() -> None:
    p = parse_instruction("The car I am searching for is yellow, near the post office.")
    assert p.attributes.get("colour") == "yellow"


@pytest.mark.parametrize(("text", "shape"), [
    ("A U-shaped accommodation block beside the river.", "u_shaped"),
    ("T-shaped dormitory building next to Orchard Road.", "t_shaped"),
])
def test_a_sentence_case_shape_word_is_no_name(text: str, shape: str) -> None:
    p = parse_instruction(text)
    assert p.attributes.get("shape") == shape
    assert all("shaped" not in a.phrase for a in p.anchors)


@pytest.mark.parametrize(("text", "size"), [
    ("The grass beside the car park on Mill Road. Small and square, with a bench.", "small"),
    ("A footpath behind the church. Long, narrow and straight.", "long"),
])
def test_a_verbless_adjective_sentence_describes_the_target(text: str, size: str) -> None:
    assert parse_instruction(text).attributes.get("size") == size


def test_a_dome_is_a_roof() -> None:
    p = parse_instruction("The museum building by the square, it has a green dome.")
    assert p.attributes.get("roof_colour") == "green"


def test_a_colour_of_brick_is_the_walls() -> None:
    p = parse_instruction("A yellow-brick cottage next to the bakery.")
    assert p.attributes.get("wall_colour") == "yellow"
    assert p.attributes.get("material") == "brick"


def test_an_apposition_with_phrase_is_the_targets() -> None:
    p = parse_instruction("The largest house on Bell Lane, a detached home with a red slate roof.")
    assert p.attributes.get("roof_colour") == "red"


@pytest.mark.parametrize(("text", "want"), [
    ("Behind the bus stop, a little square of lawn next to the pub.",
     {"size": "small", "shape": "square"}),
    ("A large triangle of grass beside Cedar Road.", {"size": "large", "shape": "triangular"}),
])
def test_a_shape_noun_of_grass_is_grass_with_that_shape(text: str, want: dict[str, str]) -> None:
    p = parse_instruction(text)
    assert p.target_class == "grass"
    for k, v in want.items():
        assert p.attributes.get(k) == v, (k, p.attributes)


def test_a_make_type_modifier_is_no_name() -> None:
    p = parse_instruction("A red Volvo-type estate car outside the chemist.")
    assert p.attributes.get("colour") == "red"
    assert [a.head_class for a in p.anchors] == ["amenity"] or all(
        "Volvo" not in a.phrase for a in p.anchors)


# --- target class ----------------------------------------------------------------------------
@pytest.mark.parametrize("text", [
    "The department store north of the market square.",
    "A large department store with a flat roof next to the station.",
])
def test_a_department_store_is_a_building(text: str) -> None:
    assert parse_instruction(text).target_class == "building"


def test_an_alleyway_is_a_road() -> None:
    p = parse_instruction("The alleyway between the bakery and the post office.")
    assert p.target_class == "road"


# --- anchors ---------------------------------------------------------------------------------
@pytest.mark.parametrize("text", [
    "A black car parked beside the small triangle of grass on Ash Grove.",
    "The bench next to a narrow strip of lawn behind the church.",
])
def test_a_shape_noun_of_grass_is_an_anchor(text: str) -> None:
    assert any(cls == "grass" for _p, _r, cls in anchors_of(text))


@pytest.mark.parametrize(("text", "relation"), [
    ("The cottage facing the green, next to the pub.", "facing"),
    ("A red car parked by the village green.", "near"),
])
def test_the_green_is_grass(text: str, relation: str) -> None:
    assert any(cls == "grass" and r == relation for _p, r, cls in anchors_of(text))


def test_a_denomination_before_a_generic_noun_is_no_name() -> None:
    anchors = parse_instruction("The house next to the Methodist church on Park Road.").anchors
    church = next(a for a in anchors if a.head_class == "place_of_worship")
    assert not church.named


def test_a_make_type_modifier_gives_no_anchor() -> None:
    assert all("Tudor" not in p for p, _r, _c in anchors_of(
        "A white Tudor-style house opposite the school."))


def test_the_grounds_of_x_are_x() -> None:
    anchors = anchors_of("The chapel inside the grounds of Hillside College.")
    assert anchors == [("Hillside College", "inside", "school")]

