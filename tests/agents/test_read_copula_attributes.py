"""Attributes said where the reader did not look (issue 11, reading set 8): a copula in the
target's own sentence ("The shed is a small green hut"), a plural target's pronoun ("They are
blue"), what a building is built of, and the one line a railway's tracks are. Invented sentences,
one failure class per test."""

from __future__ import annotations

from worlds_flow.agents.heuristic_interpret import parse_instruction


def test_a_copula_in_the_targets_own_sentence_describes_it() -> None:
    p = parse_instruction("The shed is a small green hut behind the barn.")
    assert (p.attributes.get("colour"), p.attributes.get("size")) == ("green", "small"), \
        p.attributes
    # a noun of another class (a school) still gives its shape
    p = parse_instruction("This building is a U-shaped school near the quay.")
    assert p.attributes.get("shape") == "u_shaped", p.attributes
    # Guard: a noun phrase after a relation is another object, not a predicate of the target
    p = parse_instruction("The church is next to a small red house.")
    assert "colour" not in p.attributes and "size" not in p.attributes, p.attributes


def test_a_plural_targets_pronoun_predicates_its_colour() -> None:
    p = parse_instruction("There are three small huts by the lake. They are blue with white "
                          "doors.")
    assert p.attributes.get("colour") == "blue", p.attributes
    # Guard: "they" of a single target are other things
    p = parse_instruction("There is a shed by the lake. Two boats lie beside it, they are blue.")
    assert "colour" not in p.attributes, p.attributes


def test_what_a_building_is_built_of_is_its_material() -> None:
    p = parse_instruction("A barn next to the lane, built of grey stone.")
    assert (p.attributes.get("material"), p.attributes.get("wall_colour")) == ("stone", "gray"), \
        p.attributes
    p = parse_instruction("The chapel made from red brick behind the mill.")
    assert p.attributes.get("material") == "brick", p.attributes


def test_a_railways_tracks_are_one_line() -> None:
    assert parse_instruction("fly to the railway tracks behind the gasworks").count == 1
    # Guard: a number still counts lines
    assert parse_instruction("Two railway lines cross the river.").count == 2


def test_a_colour_before_a_feature_noun_is_the_features() -> None:
    p = parse_instruction("The courts are red with white lines.")
    assert p.attributes.get("colour") == "red", p.attributes
    p = parse_instruction("There are two sheds at the end of the garden. They are both green.")
    assert p.attributes.get("colour") == "green", p.attributes


def test_a_building_predicated_of_a_kind_of_building_gives_its_colour() -> None:
    p = parse_instruction("The chapel is a small grey building beside the green.")
    assert (p.attributes.get("colour"), p.attributes.get("size")) == ("gray", "small"), \
        p.attributes


def test_a_letters_shape_however_typed_is_that_shape() -> None:
    for text in ("The target is an L shaped building with a grey roof.",
                 "It is a T-shape building next to the road.",
                 "The building is shaped like an L, next to Elm Road."):
        shape = parse_instruction(text).attributes.get("shape")
        assert shape in ("l_shaped", "t_shaped"), (text, shape)
    # Guard: an article before "shape" is no letter
    assert "shape" not in parse_instruction("A shape like a barn by the river.").attributes
