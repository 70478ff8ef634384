"""Reading classes found by a blind held-out set (issue 11, read4): attributes a modifier
separates from their noun, attributes stated after the noun, storey counts before a use
adjective, negated look-alikes. Invented sentences, one failure class per test."""

from __future__ import annotations

import pytest

from worlds_flow.agents.heuristic_interpret import parse_instruction


@pytest.mark.parametrize(("text", "key", "value"), [
    ("A warehouse with a grey corrugated roof beside the canal.", "roof_colour", "gray"),
    ("The chapel with a green copper roof on Orchard Lane.", "roof_colour", "green"),
    ("A house with a white rendered front and a brown roof.", "wall_colour", "white"),
    ("A house with a white rendered front and a brown roof.", "roof_colour", "brown"),
    ("The office with a blue glass facade near the bridge.", "wall_colour", "blue"),
])
def test_colour_reaches_its_surface_past_a_finish_word(text: str, key: str, value: str) -> None:
    assert parse_instruction(text).attributes.get(key) == value


def test_a_front_door_is_no_wall() -> None:
    p = parse_instruction("The house with a white front door next to the school.")
    assert "wall_colour" not in p.attributes


@pytest.mark.parametrize(("text", "want"), [
    ("The cottage is small and red.", {"size": "small", "colour": "red"}),
    ("Find the shed behind the pub. It is fairly big and rectangular.",
     {"size": "large", "shape": "rectangular"}),
    ("A garage near Hill Road. Its rectangular and it has only one floor.",
     {"shape": "rectangular", "levels": "1"}),
])
def test_predicative_attributes_of_the_target(text: str, want: dict[str, str]) -> None:
    attrs = parse_instruction(text).attributes
    for k, v in want.items():
        assert attrs.get(k) == v, (k, attrs)


def test_an_anchor_predicate_is_not_the_targets() -> None:
    p = parse_instruction("A van next to the church. The church is small and white.")
    assert "colour" not in p.attributes and "size" not in p.attributes


@pytest.mark.parametrize(("text", "levels", "subtype"), [
    ("A 14-storey residential block on Quarry Road.", "14", "residential"),
    ("The nine-storey commercial tower beside the square.", "9", "commercial"),
])
def test_storey_count_before_a_use_adjective(text: str, levels: str, subtype: str) -> None:
    p = parse_instruction(text)
    assert p.target_class == "building"
    assert p.attributes.get("levels") == levels
    assert p.target_subtype == subtype


@pytest.mark.parametrize(("text", "want"), [
    ("It is a parked van, small and white, right next to the pub.",
     {"size": "small", "colour": "white"}),
    ("The cottage, red and tall, beside the school.", {"colour": "red", "size": "tall"}),
])
def test_appositive_adjectives_after_the_target(text: str, want: dict[str, str]) -> None:
    attrs = parse_instruction(text).attributes
    for k, v in want.items():
        assert attrs.get(k) == v, (k, attrs)


def test_an_appositive_participle_gives_no_attribute() -> None:
    p = parse_instruction("A van, parked next to the pub.")
    assert set(p.attributes) <= {"vehicle_type"}


def test_a_shape_outside_the_vocabulary_does_not_hide_the_colour_after_it() -> None:
    """(issue 11) "kidney shape and light blue": the predicate runs on past a named shape."""
    p = parse_instruction("the pond is kidney shape and dark green, near the bench")
    assert p.attributes.get("colour") == "dark green", p.attributes
