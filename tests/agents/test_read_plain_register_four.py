"""Reading classes that blind set 14 found misread (issue 11), on invented sentences: a thing
said to be "on the other side of" the target borders it; a clause spliced on with a comma that
places a thing at the target's front; practice and service nouns ("the dentist") and a level
crossing as generic anchors; a vocabulary word used as a noun in a lower-case text ("the
green") is no name; a slip in a preposition of place ("Oppposite"); what lies under the target
is covered by it; a superlative split around its noun ("the closest house to X")."""

from __future__ import annotations

import pytest

from tests.agents.reading_views import anchors_of, flat_anchors
from worlds_flow.agents.heuristic_interpret import parse_instruction


@pytest.mark.parametrize(("text", "phrase"), [
    ("This is the tennis court beside Holloway School. The school's car park is on the other "
     "side of the court.", "school's car park"),
    ("The pub on Mill Lane. On the other side of it is a car park.", "car park"),
    ("A small chapel near Ferris Road. A garden is on the far side of the chapel.", "garden"),
])
def test_a_thing_on_the_other_side_of_the_target_borders_it(text: str, phrase: str) -> None:
    assert (phrase, "next_to") in flat_anchors(text), flat_anchors(text)


def test_the_target_on_the_other_side_of_a_road_is_still_across_from_it() -> None:
    text = "A grey car parked on the other side of the road from the church."
    assert ("church", "across_from") in flat_anchors(text), flat_anchors(text)


@pytest.mark.parametrize(("text", "expected"), [
    ("A square building with a red roof near Fenwick Street, the car park of the building is "
     "at its front.", ("car park", "behind")),
    ("A stone cottage by the pond, the garden of the cottage is at its back.",
     ("garden", "in_front_of")),
    ("A white house near the church, the garden is at its back.", ("garden", "in_front_of")),
])
def test_a_comma_spliced_clause_places_a_thing_at_the_targets_side(
        text: str, expected: tuple[str, str]) -> None:
    assert expected in flat_anchors(text), flat_anchors(text)


@pytest.mark.parametrize(("text", "phrase", "cls"), [
    ("its the small car park behind the dentist on pelham road", "dentist", "amenity"),
    ("the red car outside the hairdressers on fenwick street", "hairdressers", "shop"),
    ("The house next to the level crossing.", "level crossing", "railway"),
])
def test_practices_and_a_level_crossing_are_generic_anchors(
        text: str, phrase: str, cls: str) -> None:
    p = parse_instruction(text)
    a = next((a for a in p.anchors if a.phrase == phrase), None)
    assert a is not None and not a.named and a.head_class == cls, p.anchors


def test_a_vocabulary_word_as_a_noun_in_a_lower_case_text_is_no_name() -> None:
    p = parse_instruction("the tall pine in the corner of the green on mill lane")
    green = next((a for a in p.anchors if a.phrase == "green"), None)
    assert green is not None and not green.named and green.head_class == "grass", p.anchors


def test_an_unknown_word_in_a_lower_case_text_is_still_a_name() -> None:
    assert ("aldi", "behind") in flat_anchors("the red car behind the aldi")


@pytest.mark.parametrize(("text", "expected"), [
    ("Oppposite the post office on Hale Road there is a tall block of flats.",
     ("post office", "across_from")),
    ("A red van parked bhind the pub.", ("pub", "behind")),
    ("Besdie the library there is a small car park.", ("library", "next_to")),
])
def test_a_slip_in_a_preposition_of_place_is_still_that_preposition(
        text: str, expected: tuple[str, str]) -> None:
    p = parse_instruction(text)
    assert expected in flat_anchors(text) and all(a.named is False or a.phrase[0] != "O"
                                                  for a in p.anchors), p.anchors


def test_the_target_after_a_misspelt_opening_preposition_keeps_its_attributes() -> None:
    p = parse_instruction("Oppposite the bank there is a big block of flats with a flat roof.")
    assert p.target_class == "building" and p.attributes.get("size") == "large" and \
        p.attributes.get("roof_shape") == "flat", p


@pytest.mark.parametrize(("text", "thing"), [
    ("the old chestnut tree in the park, theres a bench under it", "bench"),
    ("A big tree by the pond. There are two benches underneath it.", "two benches"),
])
def test_what_lies_under_the_target_is_covered_by_it_no_anchor(text: str, thing: str) -> None:
    p = parse_instruction(text)
    assert thing in p.context and all(a.phrase != thing for a in p.anchors), p


def test_what_the_target_spans_is_still_an_anchor() -> None:
    assert anchors_of("A footbridge with a canal under it.") == [
        ("canal", "on_top_of", "waterway")]


@pytest.mark.parametrize(("text", "kind", "phrase"), [
    ("The closest house to the church on Fenwick Road.", "closest_to", "church"),
    ("the nearest car to the bus stop", "closest_to", "bus stop"),
    ("The furthest bench from the fountain in Hale Park.", "farthest_from", "fountain"),
])
def test_a_superlative_split_around_its_noun_takes_its_anchor(
        text: str, kind: str, phrase: str) -> None:
    p = parse_instruction(text)
    assert p.superlative is not None and p.superlative[0] == kind and \
        p.superlative[1] is not None and phrase in p.anchors[p.superlative[1]].phrase, p


def test_a_superlative_with_no_noun_before_to_takes_no_anchor() -> None:
    p = parse_instruction("The biggest car park, next to the station.")
    assert p.superlative is not None and p.superlative[0] == "largest", p
