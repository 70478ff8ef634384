"""Notes, forms and afterthoughts (issue 11, held-out set 5): attribute labels ("Colour: blue"),
"Target = ...", slash corners ("Mill Rd / High St"), an abbreviation's period before a new
sentence, a bare house number as a building, and the target's attributes said after it: "..., its
white and round", "The red brick one ...", "There are 3 of them, green". Invented sentences, one
failure class per test."""

from __future__ import annotations

import pytest

from worlds_flow.agents.heuristic_interpret import parse_instruction


def _anchors(text: str) -> list[tuple[str, str | None, str]]:
    out = []
    for a in parse_instruction(text).anchors:
        out.append((a.phrase, a.head_class, a.relation))
        if a.second is not None:  # "the corner of A and B": B
            out.append((a.second.phrase, a.second.head_class, a.second.relation))
    return out


@pytest.mark.parametrize(("text", "key", "value"), [
    ("Target: van. Colour: red. Where: outside the bank on Hill Street.", "colour", "red"),
    ("Object: house. Roof: grey. Where: behind the chapel.", "roof_colour", "gray"),
    ("Object: shed. Size: small. Location: next to the pond.", "size", "small"),
])
def test_an_attribute_label_gives_the_targets_attribute(text: str, key: str, value: str) -> None:
    p = parse_instruction(text)
    assert p.attributes.get(key) == value, p.attributes
    assert not any(ph.lower() in ("colour", "roof", "size") for ph, _c, _r in _anchors(text))


def test_an_equals_sign_is_a_field_label() -> None:
    p = parse_instruction("Target = the white van. It is behind the library.")
    assert (p.target_class, p.attributes.get("colour")) == ("vehicle", "white"), p
    assert [ph for ph, _c, _r in _anchors("Target = the white van. It is behind the library.")
            ] == ["library"]


def test_a_slash_between_street_names_joins_two_streets() -> None:
    anchors = _anchors("The bank on the corner of Mill Rd / High St, with a flat roof.")
    assert [(ph, r) for ph, _c, r in anchors] == [("Mill Rd", "at_corner_of"),
                                                   ("High St", "at_corner_of")], anchors


def test_an_abbreviation_period_before_a_sentence_opener_ends_the_sentence() -> None:
    anchors = _anchors("The pub is on Mill Rd. Opposite it is a small car park.")
    assert ("Mill Rd", "road", "along") in anchors, anchors
    assert any(c == "parking" and r == "across_from" for _p, c, r in anchors), anchors


@pytest.mark.parametrize("text", [
    "the grey car parked outside number 27 on Elm Street",
    "the grey car parked outside No. 27 on Elm Street",
])
def test_a_house_number_is_a_building_anchor(text: str) -> None:
    anchors = _anchors(text)
    # (parked outside a house: at its front, as every gold with "outside number N" has it)
    assert anchors[0][1:] == ("building", "in_front_of") and "27" in anchors[0][0], anchors


def test_a_route_number_before_a_vehicle_is_no_house() -> None:
    """Guard (passes before and after): "the number 9 bus" is a bus, no address."""
    assert not any(c == "building" for _p, c, _r in _anchors(
        "the red car waiting behind the number 9 bus"))


def test_its_and_adjectives_after_a_comma_are_the_targets() -> None:
    p = parse_instruction("the hut by the gate, its small and green")
    assert (p.attributes.get("size"), p.attributes.get("colour")) == ("small", "green"), p
    q = parse_instruction("the shed behind the barn, its red door faces the lane")
    assert "colour" not in q.attributes, q.attributes  # a possessive: the door's colour


def test_the_material_one_after_a_question_is_the_target() -> None:
    p = parse_instruction("Is that a chapel? The grey stone one, beside the old church.")
    assert (p.attributes.get("colour"), p.attributes.get("material")) == ("gray", "stone"), p
    assert [c for _p, c, _r in _anchors("Is that a chapel? The grey stone one, beside the "
                                        "old church.")] == ["place_of_worship"]


def test_a_count_of_them_goes_on_about_the_target() -> None:
    text = "Find the netball courts. There are 2 of them, blue, behind the school."
    p = parse_instruction(text)
    assert p.attributes.get("colour") == "blue", p.attributes
    assert [(c, r) for _p, c, r in _anchors(text)] == [("school", "behind")]


def test_a_group_laid_out_in_a_shape_is_no_place() -> None:
    anchors = _anchors("Find the benches. There are six of them in a circle, next to the pond.")
    assert [c for _p, c, _r in anchors] == ["water"], anchors


def test_a_storey_number_is_no_count() -> None:
    p = parse_instruction("the 5 storey office block next to the station")
    assert (p.count, p.attributes.get("levels")) == (1, "5"), p


@pytest.mark.parametrize(("text", "want"), [
    ("grey estate car 5th from right, back row, Aldi car park", (5, "right")),
    ("Car is white colour, stop at parking of the market, third line.", (3, None)),
    ("Go north along the canal, take the first right, and the shed is at the end.", (1, "right")),
])
def test_terse_ordinals_are_read(text: str, want: tuple[int, str | None]) -> None:
    got = [(o.n, o.side) for o in parse_instruction(text).ordinals]
    assert want in got, got


def test_the_first_left_is_a_turn_not_a_count_of_the_target() -> None:
    o = [o for o in parse_instruction("take the second left and the red van is on the right")
         .ordinals if o.n == 2]
    assert o and o[0].unit == "road", o


def test_a_noun_used_as_a_field_label_is_no_target() -> None:
    p = parse_instruction("Vehicle: white van. Where: outside the bakery.")
    assert (p.target_class, p.attributes.get("colour")) == ("vehicle", "white"), p


def test_both_before_a_colour_fragment_keeps_the_colour() -> None:
    p = parse_instruction("Find the garages. There are two of them, both blue, by the hotel.")
    assert p.attributes.get("colour") == "blue", p.attributes
